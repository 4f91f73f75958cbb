// shapeblend studio — the page. Plain JS, no build step, no external resources.
// It talks to the local server: GET /api/session, POST /api/run (see the studio module).
'use strict';

(() => {
  const SVG_NS = 'http://www.w3.org/2000/svg';
  const DEBOUNCE_MS = 250;
  const $ = (sel) => document.querySelector(sel);

  // ---------------------------------------------------------------- state
  const state = {
    keys: [], // {name, text}
    frames: { intrinsic: null, linear: null }, // {frames: [{t, closed, contours}]}
    index: 0,
    viewBox: [0, 0, 24, 24],
    pins: [], // "C:I:J"
    matched: null, // {a, b, pairs}
    report: null, // {json, svg}
    command: '',
    limits: { body_bytes: 16777216, keys: 8 },
    version: '',
    pendingPin: null, // {contour, index} of A, waiting for B
    // Kept distances (--distance C:I,J): {contour: k, c: C, i: I, j: J}, k the matched (output)
    // contour, state.matched.a.contours[k], whose points I and J number; C the contour of A as
    // read that k comes from (the flag's numbering, like a pin's). k and C differ when A has an
    // open path before a closed contour: the closed pairs come first.
    distances: [],
    pendingDistance: null, // {contour: k, index: i} of A's matched points, waiting for the second
    corrMode: 'pin', // what a click in the correspondence view does: 'pin' or 'distance'
    matchedFor: '', // the matching options state.matched answers (see matchingKey)
    playing: false,
  };

  // Messages come from several sources; each answer replaces its own source's lines.
  const messages = new Map(); // source -> [{level, text}]

  // ------------------------------------------------------ pending / idle
  let pending = 0; // requests and file reads in flight
  let debounceTimer = null;
  let idleWaiters = [];
  function isIdle() { return pending === 0 && debounceTimer === null; }
  function checkIdle() {
    if (!isIdle()) return;
    const waiters = idleWaiters;
    idleWaiters = [];
    // Let the DOM settle (rendering happens synchronously on answers, images load async).
    requestAnimationFrame(() => {
      if (isIdle()) waiters.forEach((w) => w()); else idleWaiters.push(...waiters);
    });
  }
  function idle() {
    return new Promise((resolve) => {
      idleWaiters.push(resolve);
      checkIdle();
    });
  }
  async function track(promise) {
    pending++;
    try { return await promise; } finally { pending--; checkIdle(); }
  }

  // ------------------------------------------------------------ messages
  function setMessages(source, list) {
    if (list && list.length) messages.set(source, list); else messages.delete(source);
    renderMessages();
  }
  function say(source, level, text) { setMessages(source, [{ level, text }]); }
  function renderMessages() {
    const ul = $('#messages');
    ul.textContent = '';
    const seen = new Set();
    for (const [source, list] of messages) {
      for (const m of list) {
        // The same line from the linear blend or the report as from the blend: said once.
        const key = m.base || m.text;
        if (seen.has(key)) continue;
        seen.add(key);
        const li = document.createElement('li');
        li.className = m.level;
        li.dataset.source = source;
        li.textContent = m.text;
        ul.appendChild(li);
      }
    }
  }
  // A line from the command line: "warning: …" is said by the line's colour, not twice.
  const plain = (line) => String(line).replace(/^(shapeblend: )?warning: /, '');
  const warningsOf = (answer, prefix = '') =>
    (answer.warnings || []).map((w) => ({ level: 'warning', text: prefix + plain(w), base: plain(w) }));
  const errorLine = (err, prefix = '') => ({ level: 'error', text: prefix + err.message, base: err.message });

  // ---------------------------------------------------------------- keys
  function uniqueName(name) {
    const taken = new Set(state.keys.map((k) => k.name));
    if (!taken.has(name)) return name;
    const m = /^(.*?)(\.svg|\.json)$/i.exec(name);
    const stem = m ? m[1] : name;
    const ext = m ? m[2] : '';
    for (let n = 2; ; n++) {
      const candidate = `${stem}-${n}${ext}`;
      if (!taken.has(candidate)) return candidate;
    }
  }

  function addKey(name, text) {
    if (!/\.(svg|json)$/i.test(name)) {
      say('keys', 'error', `${name}: a key must be an .svg or .json file`);
      return false;
    }
    if (state.keys.length >= state.limits.keys) {
      say('keys', 'error', `${name}: at most ${state.limits.keys} keys; remove one first`);
      return false;
    }
    state.keys.push({ name: uniqueName(name), text });
    return true;
  }

  async function addFiles(fileList) {
    const files = Array.from(fileList || []);
    if (!files.length) return;
    await track((async () => {
      setMessages('keys', []);
      let added = 0;
      for (const f of files) {
        let text;
        try { text = await f.text(); } catch (e) {
          say('keys', 'error', `${f.name}: could not be read (${e.message || e})`);
          continue;
        }
        if (addKey(f.name, text)) added++;
      }
      if (added) keysChanged();
    })());
  }

  function keysChanged() {
    // Pins and the matching belong to one pair of keys; a new set of keys drops them.
    for (const k in seq) seq[k]++; // answers in flight are for the old keys
    messages.delete('export');
    messages.delete('pins');
    messages.delete('distances');
    state.pins = [];
    state.pendingPin = null;
    state.distances = [];
    state.pendingDistance = null;
    if (state.keys.length > 2) state.corrMode = 'pin';
    state.matched = null;
    state.matchedFor = '';
    state.report = null;
    renderPanels();
    updateOptionAvailability();
    if (state.keys.length < 2) {
      state.frames = { intrinsic: null, linear: null };
      state.command = '';
      for (const s of ['frames', 'linear', 'matched', 'report']) messages.delete(s);
      renderMessages();
      renderCommand();
      renderFrames(true);
      return;
    }
    schedule(0);
  }

  function keyThumbURL(key) {
    let svg = key.text;
    if (/\.json$/i.test(key.name)) {
      try { svg = jsonKeyToSvg(JSON.parse(key.text)); } catch (e) { return null; }
    }
    return URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' }));
  }

  function jsonKeyToSvg(value) {
    const contours = Array.isArray(value) ? [value] : value.contours;
    const [x, y, w, h] = boxToRect(bbox(contours));
    const pad = Math.max(w, h) * 0.05 || 1;
    const d = contours.map((c) => ringPath(c, true)).join(' ');
    return `<svg xmlns="${SVG_NS}" viewBox="${x - pad} ${y - pad} ${w + 2 * pad} ${h + 2 * pad}">` +
      `<path fill-rule="evenodd" d="${d}"/></svg>`;
  }

  let thumbURLs = [];
  function renderKeys() {
    thumbURLs.forEach((u) => URL.revokeObjectURL(u));
    thumbURLs = [];
    const ol = $('#key-list');
    ol.textContent = '';
    state.keys.forEach((key, i) => {
      const li = document.createElement('li');
      li.className = 'key';
      const letter = document.createElement('span');
      letter.className = 'key-letter';
      letter.textContent = String.fromCharCode(65 + i);
      const img = document.createElement('img');
      img.className = 'thumb';
      img.alt = '';
      const url = keyThumbURL(key);
      img.addEventListener('error', () => img.classList.add('broken'));
      if (url) { thumbURLs.push(url); img.src = url; } else img.classList.add('broken');
      const name = document.createElement('span');
      name.className = 'key-name';
      name.textContent = key.name;
      name.title = key.name;
      const up = button('↑', 'move up', () => moveKey(i, -1));
      up.disabled = i === 0;
      const down = button('↓', 'move down', () => moveKey(i, 1));
      down.disabled = i === state.keys.length - 1;
      const rm = button('✕', 'remove', () => { state.keys.splice(i, 1); keysChanged(); });
      rm.classList.add('remove');
      li.append(letter, img, name, up, down, rm);
      ol.appendChild(li);
    });
    const hint = $('#key-hint');
    hint.hidden = state.keys.length >= 2;
    hint.textContent = state.keys.length === 0
      ? 'No keys yet. Drop two icons to start.'
      : 'One more key and the blend starts.';
  }

  function button(text, label, onClick) {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = text;
    b.title = label;
    b.setAttribute('aria-label', label);
    b.addEventListener('click', onClick);
    return b;
  }

  function moveKey(i, delta) {
    const j = i + delta;
    if (j < 0 || j >= state.keys.length) return;
    const [k] = state.keys.splice(i, 1);
    state.keys.splice(j, 0, k);
    keysChanged();
  }

  let pasteCount = 0;
  function addPasted() {
    const raw = $('#paste-path').value.trim();
    if (!raw) { say('keys', 'error', 'paste: nothing to add — paste the d attribute of an SVG path'); return; }
    let text;
    if (/^<(\?xml|svg|!DOCTYPE)/i.test(raw)) {
      text = raw;
    } else {
      let d = raw;
      const m = /\bd\s*=\s*["']([^"']*)["']/.exec(raw); // a whole <path …/> element
      if (m) d = m[1];
      const path = $('#measure-path');
      path.setAttribute('d', d);
      let box;
      try { box = path.getBBox(); } catch (e) { box = null; }
      if (!box || !(box.width > 0 && box.height > 0) || !isFinite(box.width + box.height)) {
        say('keys', 'error', 'paste: not SVG path data with an area (expected something like "M0,0 L10,0 L5,8 Z")');
        return;
      }
      const pad = Math.max(box.width, box.height) * 0.05;
      const vb = [box.x - pad, box.y - pad, box.width + 2 * pad, box.height + 2 * pad].map((v) => +v.toFixed(6));
      const esc = d.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/"/g, '&quot;');
      text = `<svg xmlns="${SVG_NS}" viewBox="${vb.join(' ')}"><path d="${esc}"/></svg>\n`;
    }
    pasteCount++;
    setMessages('keys', []);
    if (addKey(`pasted-${pasteCount}.svg`, text)) {
      $('#paste-path').value = '';
      keysChanged();
    }
  }

  // ------------------------------------------------------------- options
  function val(id) { return $(id).value.trim(); }
  function intIn(id, lo, hi, fallback) {
    const n = Number($(id).value);
    return Number.isInteger(n) && n >= lo && n <= hi ? n : fallback;
  }

  function currentOptions() {
    const opts = [];
    const twoKeys = state.keys.length === 2;
    opts.push(['--frames', String(intIn('#opt-frames', 2, 1000, 41))]);
    const corr = val('#opt-correspond');
    if (corr !== 'auto') opts.push(['--correspond', corr]);
    const anchor = val('#opt-anchor');
    if (anchor === 'vertex') opts.push(['--anchor', `vertex:${intIn('#opt-anchor-vertex', 0, 1e9, 0)}`]);
    else if (anchor !== 'auto') opts.push(['--anchor', anchor]);
    const angle = val('#opt-angle-line');
    if (angle === 'edge') opts.push(['--angle-line', `edge:${intIn('#opt-angle-edge', 0, 1e9, 0)}`]);
    else if (angle !== 'auto') opts.push(['--angle-line', angle]);
    const closure = val('#opt-closure');
    if (closure !== 'auto') opts.push(['--closure', closure]);
    if ($('#opt-keep-area').checked && twoKeys) opts.push(['--keep-area']);
    let ease = val('#opt-ease');
    if (ease === 'custom') ease = val('#opt-ease-custom') || 'linear';
    if (ease !== 'linear') opts.push(['--ease', ease]);
    const fps = intIn('#opt-fps', 1, 120, 24);
    if (fps !== 24) opts.push(['--fps', String(fps)]);
    const size = intIn('#opt-size', 16, 4096, 480);
    if (size !== 480) opts.push(['--size', String(size)]);
    if (twoKeys) for (const p of state.pins) opts.push(['--pin', p]);
    if (twoKeys) for (const d of state.distances) opts.push(['--distance', distanceFlag(d)]);
    return opts;
  }

  // The options that make the matching (and so the numbering of its points), as one string.
  const matchingKey = (opts) => JSON.stringify(opts.filter((o) => o[0] === '--correspond' || o[0] === '--pin'));

  function updateOptionAvailability() {
    $('#opt-anchor-vertex').hidden = val('#opt-anchor') !== 'vertex';
    $('#opt-angle-edge').hidden = val('#opt-angle-line') !== 'edge';
    $('#opt-ease-custom').hidden = val('#opt-ease') !== 'custom';
    const many = state.keys.length > 2;
    $('#opt-keep-area').disabled = many;
    $('#keep-area-hint').textContent = many ? 'two keys only' : 'exact interpolated area';
  }

  // ------------------------------------------------------------ requests
  const seq = { frames: 0, linear: 0, matched: 0, report: 0 };

  async function post(output, options) {
    const body = JSON.stringify({ keys: state.keys, options, output });
    const bytes = new TextEncoder().encode(body).length;
    if (bytes > state.limits.body_bytes) {
      throw new Error(`the keys are too large to send (${(bytes / 1048576).toFixed(1)} MiB; the studio takes ${(state.limits.body_bytes / 1048576).toFixed(0)} MiB)`);
    }
    let res;
    for (let attempt = 0; ; attempt++) {
      try {
        res = await fetch('/api/run', { method: 'POST', headers: { 'Content-Type': 'application/json' }, body });
      } catch (e) {
        throw new Error('the studio server does not answer (is `shapeblend studio` still running?)');
      }
      // 503: the server is busy with other requests; try again shortly.
      if (res.status !== 503 || attempt >= 8) break;
      await new Promise((ok) => setTimeout(ok, 200 + 150 * attempt));
    }
    let answer;
    try { answer = await res.json(); } catch (e) {
      throw new Error(`the server answered ${res.status} without JSON`);
    }
    if (!res.ok) throw new Error(answer && answer.error ? answer.error : `the server answered ${res.status}`);
    return answer;
  }

  // Send one request of a kind; only the latest answer of each kind is used.
  function request(kind, output, options, onAnswer, onError) {
    const my = ++seq[kind];
    return track(post(output, options).then(
      (answer) => { if (my === seq[kind]) onAnswer(answer); },
      (err) => { if (my === seq[kind]) onError(err); },
    ));
  }

  function schedule(delay = DEBOUNCE_MS) {
    if (debounceTimer !== null) clearTimeout(debounceTimer);
    if (state.keys.length < 2) { debounceTimer = null; checkIdle(); return; }
    debounceTimer = setTimeout(() => {
      debounceTimer = null;
      blend();
      checkIdle();
    }, delay);
  }

  // At most one batch of blend requests is in flight: a change made meanwhile runs one more
  // batch when it has settled (the server runs the command line for each request).
  let batchInFlight = false;
  let batchAgain = false;
  function blend() {
    if (state.keys.length < 2) return;
    if (batchInFlight) {
      if (!batchAgain) { batchAgain = true; pending++; }
      return;
    }
    batchInFlight = true;
    const batch = [];
    const opts = currentOptions();
    document.body.classList.add('busy');
    batch.push(request('frames', 'frames', opts, (a) => {
      state.frames.intrinsic = a.result;
      state.command = a.command || '';
      setMessages('frames', warningsOf(a));
      renderCommand();
      frameDataChanged();
    }, (err) => {
      state.frames.intrinsic = null;
      state.command = '';
      setMessages('frames', [errorLine(err)]);
      renderCommand();
      frameDataChanged();
    }));
    batch.push(request('linear', 'frames', opts.concat([['--method', 'linear']]), (a) => {
      state.frames.linear = a.result;
      setMessages('linear', warningsOf(a, 'linear: '));
      frameDataChanged();
    }, (err) => {
      state.frames.linear = null;
      setMessages('linear', [errorLine(err, 'linear: ')]);
      frameDataChanged();
    }));
    if (state.keys.length === 2) {
      const matchingFor = matchingKey(opts);
      batch.push(request('matched', 'matched', opts, (a) => {
        state.matched = a.result;
        state.matchedFor = matchingFor;
        setMessages('matched', warningsOf(a));
        renderCorr();
      }, (err) => {
        state.matched = null;
        setMessages('matched', [errorLine(err)]);
        renderCorr();
      }));
      batch.push(request('report', 'report', opts, (a) => {
        state.report = a.result;
        setMessages('report', []);
        renderReport();
      }, (err) => {
        state.report = null;
        setMessages('report', [Object.assign(errorLine(err, 'report: '), { level: 'warning' })]);
        renderReport();
      }));
    } else {
      seq.matched++;
      seq.report++;
      state.matched = null;
      state.report = null;
      messages.delete('matched');
      messages.delete('report');
      renderMessages();
      renderCorr();
      renderReport();
    }
    track(Promise.allSettled(batch).then(() => {
      batchInFlight = false;
      if (batchAgain) {
        batchAgain = false;
        pending--; // the deferred batch's placeholder
        blend();
      } else {
        document.body.classList.remove('busy');
      }
    }));
  }

  // ---------------------------------------------------------- geometry
  function bbox(contours, box = [Infinity, Infinity, -Infinity, -Infinity], dx = 0) {
    for (const c of contours) for (const p of c) {
      const x = p[0] + dx;
      if (x < box[0]) box[0] = x;
      if (p[1] < box[1]) box[1] = p[1];
      if (x > box[2]) box[2] = x;
      if (p[1] > box[3]) box[3] = p[1];
    }
    return box;
  }
  function boxToRect(b) { return [b[0], b[1], b[2] - b[0], b[3] - b[1]]; }
  const fmt = (v) => String(Number(Number(v).toPrecision(8)));
  function ringPath(points, closed, dx = 0) {
    if (!points.length) return '';
    let d = `M${fmt(points[0][0] + dx)} ${fmt(points[0][1])}`;
    for (let i = 1; i < points.length; i++) d += `L${fmt(points[i][0] + dx)} ${fmt(points[i][1])}`;
    return closed ? d + 'Z' : d;
  }
  function el(name, attrs, parent) {
    const e = document.createElementNS(SVG_NS, name);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }
  function framePaths(frame) {
    let filled = '';
    let open = '';
    frame.contours.forEach((c, k) => {
      const closed = frame.closed ? frame.closed[k] !== false : true;
      if (closed) filled += ringPath(c, true); else open += ringPath(c, false);
    });
    return { filled, open };
  }

  // ------------------------------------------------------- frame views
  function frameCount() {
    const f = state.frames.intrinsic || state.frames.linear;
    return f ? f.frames.length : 0;
  }

  function frameDataChanged() {
    const n = frameCount();
    const slider = $('#frame-slider');
    const oldMax = Number(slider.max) || 0;
    if (n > 0) {
      // Keep the place in time when the frame count changes; a first blend opens in the middle.
      const idx = oldMax > 0 ? Math.round((state.index / oldMax) * (n - 1)) : Math.floor((n - 1) / 2);
      slider.max = String(n - 1);
      state.index = Math.max(0, Math.min(n - 1, idx));
      slider.value = String(state.index);
    } else {
      slider.max = '0';
      slider.value = '0';
    }
    computeViewBox();
    renderFrames(true);
  }

  function computeViewBox() {
    let box = [Infinity, Infinity, -Infinity, -Infinity];
    for (const f of [state.frames.intrinsic, state.frames.linear]) {
      if (!f) continue;
      for (const fr of f.frames) bbox(fr.contours, box);
    }
    if (!isFinite(box[0])) return;
    let [x, y, w, h] = boxToRect(box);
    const pad = Math.max(w, h) * 0.06 || 1;
    state.viewBox = [x - pad, y - pad, w + 2 * pad, h + 2 * pad].map((v) => +v.toFixed(6));
  }

  function keyFrameIndices(frames) {
    // The frames nearest to the keys' times (the studio places the keys evenly in time).
    const nk = Math.max(2, state.keys.length);
    const times = Array.from({ length: nk }, (_, i) => i / (nk - 1));
    return times.map((t) => {
      let best = 0;
      frames.forEach((f, i) => { if (Math.abs(f.t - t) < Math.abs(frames[best].t - t)) best = i; });
      return best;
    });
  }

  function renderView(svg, data, isMain, full) {
    const vb = state.viewBox;
    svg.setAttribute('viewBox', vb.join(' '));
    const size = Math.max(vb[2], vb[3]);
    if (full || !svg.querySelector('g.frame-layer')) {
      svg.textContent = '';
      if (!data || !data.frames || !data.frames.length) return;
      const frames = data.frames;
      el('g', { class: 'onion-layer' }, svg);
      el('g', { class: 'frame-layer' }, svg);
      // Static layers over the frame: the keys and the vertex paths over all frames.
      const keys = el('g', { class: 'keys-layer' }, svg);
      for (const i of keyFrameIndices(frames)) {
        const p = framePaths(frames[i]);
        el('path', { class: 'key-ghost', d: p.filled + p.open, 'fill-rule': 'evenodd', 'stroke-width': fmt(size * 0.003) }, keys);
      }
      const paths = el('g', { class: 'paths-layer' }, svg);
      const first = frames[0];
      first.contours.forEach((c, k) => {
        const step = Math.max(1, Math.ceil(c.length / 24));
        for (let i = 0; i < c.length; i += step) {
          const pts = frames.filter((f) => f.contours[k] && f.contours[k][i])
            .map((f) => `${fmt(f.contours[k][i][0])},${fmt(f.contours[k][i][1])}`).join(' ');
          el('polyline', { class: 'vertex-path', points: pts, 'stroke-width': fmt(size * 0.0035) }, paths);
        }
      });
    }
    if (!data || !data.frames || !data.frames.length) return;
    const frames = data.frames;
    const idx = Math.min(state.index, frames.length - 1);
    const onion = svg.querySelector('g.onion-layer');
    onion.textContent = '';
    if ($('#toggle-onion').checked) {
      for (const off of [-6, -4, -2, 2, 4, 6]) {
        const j = idx + off;
        if (j < 0 || j >= frames.length) continue;
        const p = framePaths(frames[j]);
        const g = el('path', { class: 'onion ' + (off < 0 ? 'before' : 'after'), d: p.filled, 'fill-rule': 'evenodd' }, onion);
        g.style.opacity = String(0.32 - 0.04 * Math.abs(off));
      }
    }
    const layer = svg.querySelector('g.frame-layer');
    layer.textContent = '';
    const p = framePaths(frames[idx]);
    const attrs = { class: 'frame', d: p.filled, 'fill-rule': 'evenodd' };
    if (isMain) attrs.id = 'frame-path';
    el('path', attrs, layer);
    if (p.open) el('path', { class: 'frame-open', d: p.open, 'stroke-width': fmt(size * 0.008) }, layer);
  }

  function renderFrames(full = false) {
    const hasFrames = !!(state.frames.intrinsic || state.frames.linear);
    $('#empty-note').hidden = hasFrames;
    $('#empty-note').textContent = state.keys.length < 2
      ? 'Drop two shapes to see their in-betweens.'
      : (hasFrames ? '' : 'No in-betweens: see the messages below.');
    $('#views').classList.toggle('no-linear', !$('#toggle-linear').checked);
    $('#views').classList.toggle('has-frames', hasFrames);
    $('#views').classList.toggle('show-onion', $('#toggle-onion').checked);
    $('#views').classList.toggle('show-paths', $('#toggle-paths').checked);
    $('#views').classList.toggle('show-keys', $('#toggle-keys').checked);
    renderView($('#view-intrinsic'), state.frames.intrinsic, true, full);
    renderView($('#view-linear'), state.frames.linear, false, full);
    const f = state.frames.intrinsic || state.frames.linear;
    const label = $('#t-label');
    if (f && f.frames.length) {
      const fr = f.frames[Math.min(state.index, f.frames.length - 1)];
      label.textContent = `t = ${fr.t.toFixed(3)}  ·  frame ${state.index + 1} / ${f.frames.length}`;
    } else {
      label.textContent = 't = –';
    }
    $('#play').disabled = !f;
  }

  function setIndex(i) {
    const n = frameCount();
    if (!n) return;
    state.index = ((i % n) + n) % n;
    $('#frame-slider').value = String(state.index);
    renderFrames(false);
  }

  let playTimer = null;
  function setPlaying(on) {
    state.playing = on && frameCount() > 0;
    if (playTimer) { clearInterval(playTimer); playTimer = null; }
    const b = $('#play');
    b.textContent = state.playing ? '❚❚ Pause' : '▶ Play';
    b.setAttribute('aria-label', state.playing ? 'pause' : 'play');
    b.classList.toggle('playing', state.playing);
    if (state.playing) {
      const fps = intIn('#opt-fps', 1, 120, 24);
      playTimer = setInterval(() => setIndex(state.index + 1), 1000 / fps);
    }
  }

  // ------------------------------------------------------ correspondence
  function corrLayout() {
    const m = state.matched;
    if (!m || !m.pairs || !m.pairs.keys) return null;
    const ka = m.pairs.keys.a.map((c) => c.points);
    const kb = m.pairs.keys.b.map((c) => c.points);
    const ba = bbox(ka.concat(m.a ? m.a.contours : []));
    const bb = bbox(kb.concat(m.b ? m.b.contours : []));
    if (!isFinite(ba[0]) || !isFinite(bb[0])) return null;
    const gap = Math.max(ba[2] - ba[0], bb[2] - bb[0], ba[3] - ba[1], bb[3] - bb[1]) * 0.3;
    const dx = ba[2] + gap - bb[0];
    const all = [Math.min(ba[0], bb[0] + dx), Math.min(ba[1], bb[1]), Math.max(ba[2], bb[2] + dx), Math.max(ba[3], bb[3])];
    const [x, y, w, h] = boxToRect(all);
    const pad = Math.max(w, h) * 0.04;
    return { dx, viewBox: [x - pad, y - pad, w + 2 * pad, h + 2 * pad], gapMid: ba[2] + gap / 2 };
  }

  // The contour of B paired with contour ca of A (null when none), and the pair.
  function partnerOf(ca) {
    const m = state.matched;
    if (!m) return null;
    return m.pairs.pairs.find((p) => p.from && p.from[0] === ca) || null;
  }

  function renderCorr() {
    const svg = $('#corr-view');
    svg.textContent = '';
    const section = $('#corr-section');
    const note = $('#corr-note');
    const L = state.keys.length === 2 ? corrLayout() : null;
    section.classList.toggle('unavailable', !L);
    note.hidden = !!L;
    svg.classList.toggle('empty', !L);
    if (!L) {
      note.textContent = state.keys.length < 2 ? 'Two keys: their matching shows here.'
        : state.keys.length > 2 ? 'The matching view, pins and kept distances need exactly two keys.'
          : (messages.has('matched') && messages.get('matched').some((m) => m.level === 'error') ? 'No matching: see the messages above.' : 'Matching…');
      return;
    }
    const m = state.matched;
    const vb = L.viewBox.map((v) => +v.toFixed(6));
    svg.setAttribute('viewBox', vb.join(' '));
    const size = Math.max(vb[2], vb[3]);
    const r = size * 0.006;
    // Labels
    const la = el('text', { x: fmt(vb[0] + size * 0.01), y: fmt(vb[1] + size * 0.035), class: 'corr-label', 'font-size': fmt(size * 0.03) }, svg);
    la.textContent = 'A';
    const lb = el('text', { x: fmt(vb[0] + vb[2] - size * 0.01), y: fmt(vb[1] + size * 0.035), class: 'corr-label', 'text-anchor': 'end', 'font-size': fmt(size * 0.03) }, svg);
    lb.textContent = 'B';
    // Keys as read, filled lightly.
    const shape = (contours, dx, cls) => {
      let filled = '';
      let open = '';
      for (const c of contours) {
        if (c.closed !== false) filled += ringPath(c.points, true, dx); else open += ringPath(c.points, false, dx);
      }
      el('path', { class: 'corr-key ' + cls, d: filled, 'fill-rule': 'evenodd', 'stroke-width': fmt(size * 0.002) }, svg);
      if (open) el('path', { class: 'corr-key-open ' + cls, d: open, 'stroke-width': fmt(size * 0.004) }, svg);
    };
    shape(m.pairs.keys.a, 0, 'key-a');
    shape(m.pairs.keys.b, L.dx, 'key-b');
    // Matched points.
    const lines = el('g', { class: 'match-lines', 'stroke-width': fmt(size * 0.0015) }, svg);
    if (m.a && m.b) {
      m.a.contours.forEach((ca, k) => {
        const cb = m.b.contours[k];
        if (!cb) return;
        const n = Math.min(ca.length, cb.length);
        for (let i = 0; i < n; i++) {
          el('line', { class: 'match-line', x1: fmt(ca[i][0]), y1: fmt(ca[i][1]), x2: fmt(cb[i][0] + L.dx), y2: fmt(cb[i][1]) }, lines);
        }
      });
    }
    // Pins drawn over the lines.
    const pinLayer = el('g', { class: 'pin-lines', 'stroke-width': fmt(size * 0.004) }, svg);
    const pinned = { a: new Set(), b: new Set() };
    for (const p of state.pins) {
      const [c, i, j] = p.split(':').map(Number);
      const pair = partnerOf(c);
      const pa = m.pairs.keys.a[c] && m.pairs.keys.a[c].points[i];
      const pb = pair && pair.from[1] !== null && m.pairs.keys.b[pair.from[1]] && m.pairs.keys.b[pair.from[1]].points[j];
      if (!pa || !pb) continue;
      pinned.a.add(`${c}:${i}`);
      pinned.b.add(`${pair.from[1]}:${j}`);
      el('line', { class: 'pin-line', x1: fmt(pa[0]), y1: fmt(pa[1]), x2: fmt(pb[0] + L.dx), y2: fmt(pb[1]) }, pinLayer);
    }
    drawDistances(svg, m, L.dx);
    section.classList.toggle('distance-mode', state.corrMode === 'distance');
    section.classList.toggle('picking-distance', !!state.pendingDistance);
    if (state.corrMode === 'distance') {
      section.classList.remove('picking');
      drawMatchedPoints(svg, m, r);
      return;
    }
    // Vertices of the keys as read, clickable.
    const pend = state.pendingPin;
    const partner = pend ? partnerOf(pend.contour) : null;
    const verts = el('g', { class: 'vertices', 'stroke-width': fmt(r * 1.6) }, svg);
    const drawVerts = (keyName, contours, dx) => {
      contours.forEach((c, ci) => {
        c.points.forEach((pt, i) => {
          const cls = ['vertex', 'key-' + keyName];
          if (pinned[keyName].has(`${ci}:${i}`)) cls.push('pinned');
          if (pend && keyName === 'a' && pend.contour === ci && pend.index === i) cls.push('selected');
          if (pend && keyName === 'b' && partner && partner.from[1] === ci) cls.push('partner');
          if (pend && keyName === 'a' && pend.contour === ci) cls.push('same-contour');
          const circ = el('circle', {
            class: cls.join(' '), cx: fmt(pt[0] + dx), cy: fmt(pt[1]), r: fmt(r),
            'data-key': keyName, 'data-contour': ci, 'data-index': i,
          }, verts);
          const title = el('title', {}, circ);
          title.textContent = `${keyName.toUpperCase()} contour ${ci}, vertex ${i}`;
        });
      });
    };
    drawVerts('a', m.pairs.keys.a, 0);
    drawVerts('b', m.pairs.keys.b, L.dx);
    section.classList.toggle('picking', !!pend);
  }

  // The kept distances as dashed lines between their two points, on A and (lighter) on B.
  function drawDistances(svg, m, dx) {
    const layer = el('g', { class: 'distance-lines' }, svg);
    for (const d of state.distances) {
      for (const [side, keyData, off] of [['a', m.a, 0], ['b', m.b, dx]]) {
        const c = keyData && keyData.contours[d.contour];
        if (!c || !c[d.i] || !c[d.j]) continue;
        const line = el('line', {
          class: 'distance-line key-' + side,
          x1: fmt(c[d.i][0] + off), y1: fmt(c[d.i][1]), x2: fmt(c[d.j][0] + off), y2: fmt(c[d.j][1]),
        }, layer);
        el('title', {}, line).textContent = `kept distance --distance ${distanceFlag(d)} (${side.toUpperCase()}: ${fmt(Math.hypot(c[d.j][0] - c[d.i][0], c[d.j][1] - c[d.i][1]))})`;
      }
    }
  }

  // The matched points of A, clickable in distance mode: the points --distance numbers.
  function drawMatchedPoints(svg, m, r) {
    if (!m.a) return;
    const pend = state.pendingDistance;
    const kept = new Set(state.distances.flatMap((d) => [`${d.contour}:${d.i}`, `${d.contour}:${d.j}`]));
    const layer = el('g', { class: 'matched-points', 'stroke-width': fmt(r * 1.4) }, svg);
    m.a.contours.forEach((c, k) => {
      const name = contourName(k);
      c.forEach((pt, i) => {
        const cls = ['matched-vertex'];
        if (kept.has(`${k}:${i}`)) cls.push('kept');
        if (pend && pend.contour === k) cls.push(pend.index === i ? 'selected' : 'same-contour');
        const circ = el('circle', {
          class: cls.join(' '), cx: fmt(pt[0]), cy: fmt(pt[1]), r: fmt(r * 0.7),
          'data-contour': k, 'data-index': i,
        }, layer);
        el('title', {}, circ).textContent = `${name}, matched point ${i}`;
      });
    });
  }

  function onCorrClick(ev) {
    if (state.corrMode === 'distance') { onDistanceClick(ev); return; }
    const c = ev.target.closest && ev.target.closest('circle.vertex');
    if (!c) {
      if (state.pendingPin) { state.pendingPin = null; setMessages('pins', []); renderCorr(); }
      return;
    }
    const key = c.dataset.key;
    const contour = Number(c.dataset.contour);
    const index = Number(c.dataset.index);
    const m = state.matched;
    if (!m) return;
    if (key === 'a') {
      const a = m.pairs.keys.a[contour];
      if (state.pendingPin && state.pendingPin.contour === contour && state.pendingPin.index === index) {
        state.pendingPin = null;
        setMessages('pins', []);
        renderCorr();
        return;
      }
      if (a && a.closed === false) {
        say('pins', 'error', `contour ${contour} of A is an open path; pins apply to closed contours (open paths are matched by arc length)`);
        return;
      }
      const pair = partnerOf(contour);
      if (!pair || pair.from[1] === null || pair.from[1] === undefined) {
        say('pins', 'error', `contour ${contour} of A has no partner in B (it shrinks to a point), so it cannot be pinned`);
        state.pendingPin = null;
        renderCorr();
        return;
      }
      state.pendingPin = { contour, index };
      say('pins', 'info', `A contour ${contour}, vertex ${index}: now click the vertex of B it should go to (on B's contour ${pair.from[1]}, highlighted)`);
      renderCorr();
      return;
    }
    // key b
    const pend = state.pendingPin;
    if (!pend) {
      say('pins', 'info', 'pick a vertex of A first (left), then the vertex of B (right) it should go to');
      return;
    }
    const pair = partnerOf(pend.contour);
    if (!pair || pair.from[1] !== contour) {
      const other = m.pairs.pairs.find((p) => p.from && p.from[1] === contour);
      const whose = other && other.from[0] !== null && other.from[0] !== undefined
        ? `which is paired with contour ${other.from[0]} of A`
        : 'which has no partner in A';
      say('pins', 'error', `that vertex is on contour ${contour} of B, ${whose}; contour ${pend.contour} of A is paired with contour ${pair ? pair.from[1] : '–'} of B: click one of its vertices (highlighted)`);
      return;
    }
    const pin = `${pend.contour}:${pend.index}:${index}`;
    // A vertex has one destination: a new pin for it replaces an old one.
    state.pins = state.pins.filter((p) => !p.startsWith(`${pend.contour}:${pend.index}:`));
    state.pins.push(pin);
    state.pendingPin = null;
    say('pins', 'info', `pinned: vertex ${pend.index} of A's contour ${pend.contour} goes to vertex ${index} of B's contour ${contour} (--pin ${pin})`);
    matchingChanged();
    renderPins();
    renderCorr();
    schedule(0);
  }

  // One entry of the pins' or the distances' list: its flag, what it means, a remove button
  // that runs `onRemove` and then re-blends.
  function flagItem(ul, kind, flag, title, onRemove) {
    const li = document.createElement('li');
    li.className = kind;
    const code = document.createElement('code');
    code.textContent = flag;
    code.title = title;
    const rm = button('✕', `remove ${flag}`, () => {
      onRemove();
      renderCorr();
      schedule(0);
    });
    rm.classList.add('remove');
    li.append(code, rm);
    ul.appendChild(li);
  }

  function renderPins() {
    const ul = $('#pins');
    ul.textContent = '';
    for (const p of state.pins) {
      const [c, i, j] = p.split(':');
      flagItem(ul, 'pin', '--pin ' + p,
        `vertex ${i} of contour ${c} of A goes to vertex ${j} of its partner in B`, () => {
          state.pins = state.pins.filter((q) => q !== p);
          setMessages('pins', []);
          matchingChanged();
          renderPins();
        });
    }
    $('#pins-hint').textContent = state.keys.length > 2
      ? 'Pins need exactly two keys.'
      : 'Fix the matching: click a vertex of A, then the vertex of B it should go to, in the correspondence view.';
  }

  // ---------------------------------------------------- kept distances
  function distanceFlag(d) { return `${d.c}:${d.i},${d.j}`; }

  // The matched contour k by the name the messages use: A's contour as read it comes from.
  function contourName(k) {
    const pair = state.matched && state.matched.pairs.pairs[k];
    const c = pair && pair.from ? pair.from[0] : null;
    return c === null || c === undefined ? `A's grown contour (matched contour ${k})` : `A's contour ${c}`;
  }

  // Why no distance can be kept on matched contour k ('' when one can).
  function distanceRefusal(k) {
    const pair = state.matched.pairs.pairs[k];
    if (!pair || !pair.from) return `matched contour ${k} is not in the matching`;
    const [ca, cb] = pair.from;
    if (ca === null || ca === undefined) {
      return `that contour grows from a point in A (it is contour ${cb} of B); distances are kept on matched contours`;
    }
    if (pair.closed === false) return `contour ${ca} of A is an open path; distances are kept on closed contours (by the wire)`;
    if (cb === null || cb === undefined) {
      return `contour ${ca} of A has no partner in B (it shrinks to a point); distances are kept on matched contours`;
    }
    return '';
  }

  // Whether the matching drawn is the one the options ask for (a pin or a correspondence
  // change renumbers its points; the new one is on its way).
  function matchingCurrent() {
    return !!state.matched && state.matchedFor === matchingKey(currentOptions());
  }

  function onDistanceClick(ev) {
    const c = ev.target.closest && ev.target.closest('circle.matched-vertex');
    if (!c) { cancelPicks(); return; }
    if (!state.matched) return;
    if (!matchingCurrent()) {
      say('distances', 'info', 'the matching is being recomputed; pick the points once it is drawn again');
      return;
    }
    const k = Number(c.dataset.contour);
    const i = Number(c.dataset.index);
    const why = distanceRefusal(k);
    if (why) {
      state.pendingDistance = null;
      say('distances', 'error', why);
      renderCorr();
      return;
    }
    const pend = state.pendingDistance;
    if (pend && pend.contour === k && pend.index === i) { cancelPicks(); return; }
    if (!pend) {
      state.pendingDistance = { contour: k, index: i };
      say('distances', 'info', `${contourName(k)}, matched point ${i}: now click another matched point of the same contour (Escape cancels)`);
      renderCorr();
      return;
    }
    if (pend.contour !== k) {
      say('distances', 'error', `that point is on ${contourName(k)}, the first on ${contourName(pend.contour)}: a kept distance joins two points of one contour (--distance C:I,J); click another point of ${contourName(pend.contour)} (highlighted), or Escape to start again`);
      return;
    }
    addDistance(k, pend.index, i);
  }

  function addDistance(k, i1, i2) {
    const [i, j] = i1 < i2 ? [i1, i2] : [i2, i1];
    const d = { contour: k, c: state.matched.pairs.pairs[k].from[0], i, j };
    state.pendingDistance = null;
    if (state.distances.some((e) => distanceFlag(e) === distanceFlag(d))) {
      say('distances', 'info', `that distance is kept already (--distance ${distanceFlag(d)})`);
      renderCorr();
      return;
    }
    state.distances.push(d);
    say('distances', 'info', `kept: the distance between matched points ${i} and ${j} of ${contourName(k)} is interpolated (--distance ${distanceFlag(d)})`);
    renderDistances();
    renderCorr();
    schedule(0);
  }

  // A pin or a correspondence option changed: the matched points are numbered anew, so the
  // kept distances, which name them, no longer hold.
  function matchingChanged() {
    if (!state.distances.length && !state.pendingDistance) return;
    state.distances = [];
    state.pendingDistance = null;
    say('distances', 'warning', 'kept distances cleared: the matching changed');
    renderDistances();
    renderCorr();
  }

  function renderDistances() {
    const ul = $('#distances');
    ul.textContent = '';
    for (const d of state.distances) {
      flagItem(ul, 'distance', '--distance ' + distanceFlag(d),
        `the distance between matched points ${d.i} and ${d.j} of contour ${d.c} of A (and their partners in B) is interpolated`, () => {
          state.distances = state.distances.filter((e) => e !== d);
          setMessages('distances', []);
          renderDistances();
        });
    }
    $('#distances-hint').textContent = state.keys.length > 2
      ? 'Kept distances need exactly two keys.'
      : 'Click “Keep a distance” in the correspondence view, then two points of A: their distance is interpolated (by the wire). A pin or a new correspondence clears them.';
  }

  // ------------------------------------------------------ click modes
  const MODE_HINTS = {
    pin: 'click a vertex of A, then its vertex in B',
    distance: 'click two points of one contour of A',
  };

  function setCorrMode(mode) {
    if (mode === state.corrMode) return;
    cancelPicks();
    state.corrMode = mode;
    renderCorrMode();
    renderCorr();
  }

  function renderCorrMode() {
    const two = state.keys.length === 2;
    for (const b of document.querySelectorAll('#corr-mode button[data-mode]')) {
      const on = b.dataset.mode === state.corrMode;
      b.setAttribute('aria-pressed', String(on));
      b.classList.toggle('active', on);
      b.disabled = !two;
    }
    $('#mode-hint').textContent = state.keys.length > 2 ? 'two keys only' : (two ? MODE_HINTS[state.corrMode] : '');
  }

  // Drops a half-made pin or distance; whether there was one.
  function cancelPicks() {
    if (!state.pendingPin && !state.pendingDistance) return false;
    if (state.pendingPin) setMessages('pins', []);
    if (state.pendingDistance) setMessages('distances', []);
    state.pendingPin = null;
    state.pendingDistance = null;
    renderCorr();
    return true;
  }

  // -------------------------------------------------------------- report
  let reportURL = null;
  function renderReport() {
    const img = $('#report-img');
    const table = $('#report-table');
    if (reportURL) { URL.revokeObjectURL(reportURL); reportURL = null; }
    table.textContent = '';
    const r = state.report;
    $('#report').classList.toggle('unavailable', !r);
    $('#report-note').hidden = !!r;
    $('#report-note').textContent = state.keys.length > 2 ? 'The report compares two keys.'
      : state.keys.length === 2 ? 'Measuring…' : 'Two keys: charts of every method show here.';
    if (!r) { img.removeAttribute('src'); img.hidden = true; return; }
    reportURL = URL.createObjectURL(new Blob([r.svg], { type: 'image/svg+xml' }));
    img.src = reportURL;
    img.hidden = false;
    const methods = (r.json && r.json.methods) || {};
    const head = document.createElement('tr');
    for (const h of ['method', 'area', 'largest edge change', 'self-crossing frames']) {
      const th = document.createElement('th');
      th.textContent = h;
      head.appendChild(th);
    }
    table.appendChild(head);
    for (const [name, m] of Object.entries(methods)) {
      const fr = m.frames || [];
      if (!fr.length) continue;
      const areas = fr.map((f) => f.area).filter(Number.isFinite);
      const change = Math.max(...fr.map((f) => f.max_length_change || 0));
      const crossing = fr.filter((f) => f.self_intersections > 0).length;
      const tr = document.createElement('tr');
      const cells = [name,
        areas.length ? `${sig(Math.min(...areas))}–${sig(Math.max(...areas))}` : '–',
        `${(100 * change).toFixed(1)} %`,
        `${crossing} / ${fr.length}`];
      for (const c of cells) {
        const td = document.createElement('td');
        td.textContent = c;
        tr.appendChild(td);
      }
      table.appendChild(tr);
    }
  }
  const sig = (v) => Number(v.toPrecision(4)).toString();

  // ------------------------------------------------------------- command
  function renderCommand() {
    $('#command').textContent = state.command || '–';
    $('#copy-command').disabled = !state.command;
  }
  async function copyCommand() {
    const text = state.command;
    if (!text) return;
    let ok = false;
    try { await navigator.clipboard.writeText(text); ok = true; } catch (e) {
      const range = document.createRange();
      range.selectNodeContents($('#command'));
      const sel = getSelection();
      sel.removeAllRanges();
      sel.addRange(range);
      try { ok = document.execCommand('copy'); } catch (e2) { ok = false; }
    }
    const b = $('#copy-command');
    b.textContent = ok ? 'Copied ✓' : 'Select & copy';
    setTimeout(() => { b.textContent = 'Copy'; }, 1500);
  }

  // -------------------------------------------------------------- export
  async function exportFile(kind, btn) {
    if (state.keys.length < 2) { say('export', 'error', 'export: add two keys first'); return; }
    btn.disabled = true;
    btn.classList.add('working');
    const label = btn.textContent;
    btn.textContent = 'Exporting…';
    try {
      await track((async () => {
        try {
          const a = await post(kind, currentOptions());
          if (!a.file) throw new Error('the server sent no file');
          const bytes = Uint8Array.from(atob(a.file.base64), (ch) => ch.charCodeAt(0));
          const blob = new Blob([bytes], { type: a.file.mime || 'application/octet-stream' });
          const url = URL.createObjectURL(blob);
          const link = $('#download-link');
          link.href = url;
          link.download = a.file.name || `shapeblend-${kind}`;
          link.click();
          setTimeout(() => URL.revokeObjectURL(url), 60000);
          const kb = (bytes.length / 1024).toFixed(bytes.length < 10240 ? 1 : 0);
          setMessages('export', [{ level: 'info', text: `exported ${link.download} (${kb} KiB)` }].concat(warningsOf(a, 'export: ')));
        } catch (err) {
          setMessages('export', [{ level: 'error', text: `export ${kind}: ${err.message}` }]);
        }
      })());
    } finally {
      btn.textContent = label;
      btn.disabled = false;
      btn.classList.remove('working');
    }
  }

  // ---------------------------------------------------------------- init
  function wire() {
    $('#file-input').addEventListener('change', (e) => {
      addFiles(e.target.files).finally(() => { e.target.value = ''; });
    });
    // Drag and drop: anywhere on the window; the drop zone lights up.
    let dragDepth = 0;
    const hasFiles = (e) => e.dataTransfer && Array.from(e.dataTransfer.types || []).includes('Files');
    window.addEventListener('dragenter', (e) => {
      if (!hasFiles(e)) return;
      e.preventDefault();
      dragDepth++;
      document.body.classList.add('dragging');
    });
    window.addEventListener('dragover', (e) => {
      if (!hasFiles(e)) return;
      e.preventDefault();
      e.dataTransfer.dropEffect = 'copy';
    });
    window.addEventListener('dragleave', () => {
      dragDepth = Math.max(0, dragDepth - 1);
      if (!dragDepth) document.body.classList.remove('dragging');
    });
    window.addEventListener('drop', (e) => {
      e.preventDefault();
      dragDepth = 0;
      document.body.classList.remove('dragging');
      if (e.dataTransfer && e.dataTransfer.files) addFiles(e.dataTransfer.files);
    });
    $('#drop-zone').addEventListener('keydown', (e) => {
      if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); $('#file-input').click(); }
    });
    $('#paste-add').addEventListener('click', addPasted);

    // Options: any change re-blends, debounced.
    for (const input of document.querySelectorAll('#options select, #options input')) {
      const onChange = () => {
        if (input.id === 'opt-correspond') matchingChanged();
        updateOptionAvailability();
        if (input.id === 'opt-fps' && state.playing) setPlaying(true);
        schedule();
      };
      input.addEventListener('input', onChange);
      input.addEventListener('change', onChange);
    }
    // Frames.
    $('#frame-slider').addEventListener('input', (e) => {
      setPlaying(false);
      setIndex(Number(e.target.value));
    });
    $('#play').addEventListener('click', () => setPlaying(!state.playing));
    for (const id of ['#toggle-linear', '#toggle-onion', '#toggle-paths', '#toggle-keys']) {
      $(id).addEventListener('change', () => renderFrames(false));
    }
    document.addEventListener('keydown', (e) => {
      const tag = (e.target && e.target.tagName) || '';
      // Escape drops a half-made pick wherever the focus is (the mode buttons keep it), but a
      // select's own Escape (closing its list) is its own.
      if (e.key === 'Escape' && tag !== 'SELECT') { cancelPicks(); return; }
      if (/^(INPUT|TEXTAREA|SELECT|BUTTON)$/.test(tag)) return;
      if (e.key === 'ArrowRight') { setPlaying(false); setIndex(state.index + 1); }
      else if (e.key === 'ArrowLeft') { setPlaying(false); setIndex(state.index - 1); }
      else if (e.key === ' ') { e.preventDefault(); setPlaying(!state.playing); }
    });
    $('#corr-view').addEventListener('click', onCorrClick);
    for (const b of document.querySelectorAll('#corr-mode button[data-mode]')) {
      b.addEventListener('click', () => setCorrMode(b.dataset.mode));
    }
    $('#copy-command').addEventListener('click', copyCommand);
    for (const b of document.querySelectorAll('button[data-export]')) {
      b.addEventListener('click', () => exportFile(b.dataset.export, b));
    }
  }

  async function loadSession() {
    await track((async () => {
      try {
        const res = await fetch('/api/session');
        const s = await res.json();
        if (s.limits) state.limits = Object.assign(state.limits, s.limits);
        state.version = s.version || '';
        $('#version').textContent = state.version ? 'v' + state.version : '';
        let added = 0;
        for (const k of s.keys || []) if (addKey(k.name, k.text)) added++;
        if (added) keysChanged();
      } catch (e) {
        say('session', 'error', 'the studio server does not answer (is `shapeblend studio` still running?)');
      }
    })());
  }

  // Every panel that shows the keys, the pins, the distances, the matching and the report.
  function renderPanels() {
    renderKeys();
    renderPins();
    renderDistances();
    renderCorrMode();
    renderCorr();
    renderReport();
  }

  function start() {
    wire();
    updateOptionAvailability();
    renderPanels();
    renderCommand();
    renderFrames(true);
    loadSession();
  }

  window.studio = { state, idle };
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', start); else start();
})();
