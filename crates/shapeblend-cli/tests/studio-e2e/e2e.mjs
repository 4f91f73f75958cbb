// End-to-end test of `shapeblend studio` in Debian's headless Chromium (playwright-core).
//
//   node e2e.mjs path/to/shapeblend [screenshot.png]
//
// Starts `shapeblend studio --port 0`, opens its page and checks, as a user would: dropping
// two MDI icons, scrubbing (the drawn frame's pixel area against the frame's own shoelace
// area), pinning a vertex in the correspondence view, an error shown in the messages, and
// exporting a GIF. Prints one line per check and `N passed, N failed`; exits non-zero on any
// failure. Then keeps a distance picked in the correspondence view's distance mode (the
// in-between's distance against the interpolated one) and sees it cleared by a pin's removal.
// With a second argument, saves a full-page screenshot there (for the README).
// No browser is downloaded: CHROMIUM (default /usr/bin/chromium) is used as it is.

import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

const started = Date.now();
const here = path.dirname(fileURLToPath(import.meta.url));
const repo = path.resolve(here, '../../../..');
const [binArg, shotArg] = process.argv.slice(2);
if (!binArg) {
  console.error('usage: node e2e.mjs path/to/shapeblend [screenshot.png]');
  process.exit(2);
}
const bin = path.resolve(binArg);
const shot = shotArg ? path.resolve(shotArg) : null;

let passed = 0;
let failed = 0;
function check(ok, what, detail = '') {
  if (ok) passed++; else failed++;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${detail ? ' — ' + detail : ''}`);
  return ok;
}

// ------------------------------------------------------------------ helpers

function findKeys() {
  for (const dir of ['crates/shapeblend-cli/tests/data', 'crates/shapeblend/tests/data']) {
    const walk = path.join(repo, dir, 'walk.svg');
    const run = path.join(repo, dir, 'run.svg');
    if (fs.existsSync(walk) && fs.existsSync(run)) return [walk, run];
  }
  throw new Error('walk.svg and run.svg not found in crates/shapeblend-cli/tests/data or crates/shapeblend/tests/data');
}

let server = null; // the studio's process, ended whatever happens
function stopServer() {
  if (server && server.exitCode === null && server.signalCode === null) server.kill('SIGTERM');
}
process.on('exit', stopServer);
for (const sig of ['SIGINT', 'SIGTERM']) process.on(sig, () => { stopServer(); process.exit(130); });

/** Starts the studio; resolves with {child, url} once it printed its address. */
function startStudio() {
  return new Promise((resolve, reject) => {
    const child = spawn(bin, ['studio', '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
    server = child;
    let out = '';
    let err = '';
    const timer = setTimeout(() => reject(new Error(`no address printed in 30 s; stderr: ${err.trim()}`)), 30000);
    child.stdout.on('data', (chunk) => {
      out += chunk;
      const m = /shapeblend studio: (http:\/\/127\.0\.0\.1:\d+\/)/.exec(out);
      if (m) { clearTimeout(timer); resolve({ child, url: m[1] }); }
    });
    child.stderr.on('data', (chunk) => { err += chunk; });
    child.on('error', (e) => { clearTimeout(timer); reject(e); });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`studio exited with ${code}: ${err.trim()}`)); });
  });
}

/** Decodes an 8-bit, non-interlaced RGB or RGBA PNG: {width, height, channels, data}. */
function decodePNG(buf) {
  const sig = Buffer.from([137, 80, 78, 71, 13, 10, 26, 10]);
  if (!buf.subarray(0, 8).equals(sig)) throw new Error('not a PNG');
  let pos = 8;
  let width = 0, height = 0, depth = 0, colorType = 0, interlace = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos);
    const type = buf.toString('latin1', pos + 4, pos + 8);
    const data = buf.subarray(pos + 8, pos + 8 + len);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      depth = data[8];
      colorType = data[9];
      interlace = data[12];
    } else if (type === 'IDAT') {
      idat.push(data);
    } else if (type === 'IEND') {
      break;
    }
    pos += 12 + len;
  }
  if (depth !== 8 || (colorType !== 2 && colorType !== 6) || interlace !== 0) {
    throw new Error(`unsupported PNG: depth ${depth}, colour type ${colorType}, interlace ${interlace}`);
  }
  const channels = colorType === 6 ? 4 : 3;
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const out = Buffer.alloc(stride * height);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const cur = out.subarray(y * stride, (y + 1) * stride);
    const prev = y > 0 ? out.subarray((y - 1) * stride, y * stride) : null;
    for (let x = 0; x < stride; x++) {
      const a = x >= channels ? cur[x - channels] : 0;
      const b = prev ? prev[x] : 0;
      const c = prev && x >= channels ? prev[x - channels] : 0;
      let v = line[x];
      switch (filter) {
        case 0: break;
        case 1: v += a; break;
        case 2: v += b; break;
        case 3: v += (a + b) >> 1; break;
        case 4: {
          const p = a + b - c;
          const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
          v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default: throw new Error(`bad PNG filter ${filter}`);
      }
      cur[x] = v & 255;
    }
  }
  return { width, height, channels, data: out };
}

const luminance = (r, g, b) => 0.299 * r + 0.587 * g + 0.114 * b;
function parseRGB(css) {
  const m = /rgba?\(\s*([\d.]+)[,\s]+([\d.]+)[,\s]+([\d.]+)/.exec(css);
  if (!m) throw new Error(`cannot read colour ${css}`);
  return [Number(m[1]), Number(m[2]), Number(m[3])];
}

/** Shoelace area of the closed contours of a frame, in user units². */
function frameArea(frame) {
  let total = 0;
  frame.contours.forEach((c, k) => {
    if (frame.closed && frame.closed[k] === false) return;
    let s = 0;
    for (let i = 0; i < c.length; i++) {
      const [x0, y0] = c[i];
      const [x1, y1] = c[(i + 1) % c.length];
      s += x0 * y1 - x1 * y0;
    }
    total += Math.abs(s) / 2;
  });
  return total;
}

/** Waits until the page has no request pending or debounced (at most 60 s). */
const idle = (page) => Promise.race([
  page.evaluate(() => window.studio.idle()),
  new Promise((_, reject) => setTimeout(() => reject(new Error('studio.idle() did not resolve in 60 s')), 60000).unref()),
]);
const matchLines = (page) => page.$$eval('#corr-view line.match-line',
  (ls) => ls.map((l) => ['x1', 'y1', 'x2', 'y2'].map((a) => l.getAttribute(a)).join(',')).join(' '));
const errorsShown = (page) => page.$$eval('#messages li.error', (ls) => ls.map((l) => l.textContent));

/** Page coordinates of the centre of the element `selector`, if a click there lands on it. */
async function clickable(page, selector) {
  return page.evaluate((selector) => {
    const c = document.querySelector(selector);
    if (!c) return null;
    c.scrollIntoView({ block: 'center' });
    const r = c.getBoundingClientRect();
    const x = r.left + r.width / 2;
    const y = r.top + r.height / 2;
    return document.elementFromPoint(x, y) === c ? { x, y } : null;
  }, selector);
}
/** The same for a vertex circle of a key as read (pin mode). */
const clickableVertex = (page, key, contour, index) =>
  clickable(page, `#corr-view circle.vertex[data-key="${key}"][data-contour="${contour}"][data-index="${index}"]`);
/** The same for a matched point of A (distance mode): point `index` of matched contour `contour`. */
const clickableMatched = (page, contour, index) =>
  clickable(page, `#corr-view circle.matched-vertex[data-contour="${contour}"][data-index="${index}"]`);

// ---------------------------------------------------------------------- run

let studio = null;
let browser = null;
// Nothing here should take minutes: a hung step fails the test rather than hanging it.
setTimeout(() => {
  check(false, 'the test finished within 5 minutes');
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(1); // the 'exit' handler ends the studio; the browser goes with this process
}, 300000).unref();
try {
  check(fs.existsSync(bin), `binary ${path.relative(process.cwd(), bin) || bin} exists`);
  const [walkPath, runPath] = findKeys();
  studio = await startStudio();
  check(true, `studio started at ${studio.url}`);

  // Chromium now and then exits while it starts on a loaded machine ("Target page, context or
  // browser has been closed" with no log): that says nothing of the studio, so a launch is
  // tried up to three times, and every failed attempt is reported.
  const launch = () => chromium.launch({
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync'],
  });
  for (let attempt = 1; ; attempt++) {
    try {
      browser = await launch();
      break;
    } catch (e) {
      if (attempt >= 3) throw e;
      console.log(`note Chromium did not start (attempt ${attempt} of 3): ${String(e.message || e).split('\n')[0]}`);
      await new Promise((r) => setTimeout(r, 1000));
    }
  }
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(String(e.message || e)));
  page.on('console', (m) => {
    // The 400 answers the test provokes on purpose are logged by the browser; nothing else may be.
    if (m.type() === 'error' && !/status of 400/.test(m.text())) pageErrors.push(m.text());
  });
  const outside = [];
  page.on('request', (r) => { if (!r.url().startsWith(studio.url) && !/^(blob|data):/.test(r.url())) outside.push(r.url()); });

  await page.goto(studio.url);
  await page.waitForFunction(() => window.studio && typeof window.studio.idle === 'function');
  await idle(page);
  check(await page.isVisible('#drop-zone'), 'page loaded, drop zone visible', await page.title());

  // 1. Drop two MDI icons onto the drop zone.
  const files = [walkPath, runPath].map((p) => ({ name: path.basename(p), text: fs.readFileSync(p, 'utf8') }));
  const dt = await page.evaluateHandle((files) => {
    const dt = new DataTransfer();
    for (const f of files) dt.items.add(new File([f.text], f.name, { type: 'image/svg+xml' }));
    return dt;
  }, files);
  for (const type of ['dragenter', 'dragover', 'drop']) {
    await page.dispatchEvent('#drop-zone', type, { dataTransfer: dt });
  }
  let t1 = Date.now();
  await idle(page);
  const s1 = await page.evaluate(() => {
    const s = window.studio.state;
    return {
      keys: s.keys.map((k) => k.name),
      intrinsic: s.frames.intrinsic && s.frames.intrinsic.frames.length,
      linear: s.frames.linear && s.frames.linear.frames.length,
      matched: !!s.matched,
      listed: document.querySelectorAll('#key-list li').length,
      framePath: !!document.querySelector('#view-intrinsic #frame-path.frame'),
      linearPath: !!document.querySelector('#view-linear path.frame'),
      vertices: document.querySelectorAll('#corr-view circle.vertex').length,
      lines: document.querySelectorAll('#corr-view line.match-line').length,
      report: !!document.querySelector('#report img[src^="blob:"]'),
      command: document.querySelector('#command').textContent,
    };
  });
  check(s1.keys.join(',') === 'walk.svg,run.svg' && s1.listed === 2, '1. drop two icons: keys listed', s1.keys.join(', '));
  check(s1.intrinsic === 41 && s1.linear === 41 && s1.framePath && s1.linearPath,
    '1. blended: 41 frames, intrinsic and linear panels drawn', `in ${Date.now() - t1} ms`);
  check(s1.matched && s1.vertices > 0 && s1.lines > 0, '1. correspondence drawn', `${s1.vertices} vertices, ${s1.lines} match lines`);
  check(s1.report, '1. report chart shown');
  check(/^shapeblend blend walk\.svg run\.svg/.test(s1.command), '1. command line shown', s1.command);

  // 2. Scrub to the middle; the drawn frame's pixel area is the frame's area.
  for (const id of ['#toggle-onion', '#toggle-paths', '#toggle-keys']) await page.setChecked(id, false);
  await page.setChecked('#toggle-linear', true);
  const mid = Math.floor((s1.intrinsic - 1) / 2);
  await page.locator('#frame-slider').fill(String(mid));
  await idle(page);
  const s2 = await page.evaluate(() => {
    const s = window.studio.state;
    const svg = document.querySelector('#view-intrinsic');
    const r = svg.getBoundingClientRect();
    return {
      index: s.index,
      t: s.frames.intrinsic.frames[s.index].t,
      frame: s.frames.intrinsic.frames[s.index],
      viewBox: s.viewBox,
      attr: svg.getAttribute('viewBox'),
      par: svg.getAttribute('preserveAspectRatio'),
      size: [r.width, r.height],
      label: document.querySelector('#t-label').textContent,
      bg: getComputedStyle(svg).backgroundColor,
      fill: getComputedStyle(document.querySelector('#frame-path')).fill,
    };
  });
  check(s2.index === mid && s2.label.includes(s2.t.toFixed(3)), `2. slider at frame ${mid}`, s2.label);
  check(s2.attr.split(/\s+/).map(Number).every((v, i) => Math.abs(v - s2.viewBox[i]) < 1e-9) && s2.par === 'xMidYMid meet',
    '2. panel viewBox is state.viewBox', s2.attr);
  const png = decodePNG(await page.locator('#view-intrinsic').screenshot({ type: 'png' }));
  const lbg = luminance(...parseRGB(s2.bg));
  const lfill = luminance(...parseRGB(s2.fill));
  let dark = 0;
  for (let i = 0; i < png.width * png.height; i++) {
    const o = i * png.channels;
    const l = luminance(png.data[o], png.data[o + 1], png.data[o + 2]);
    dark += Math.max(0, (lbg - l) / (lbg - lfill));
  }
  const [w, h] = [s2.viewBox[2], s2.viewBox[3]];
  const scale = Math.min(s2.size[0] / w, s2.size[1] / h); // xMidYMid meet: the smaller scale
  const drawn = dark / (scale * scale);
  const computed = frameArea(s2.frame);
  const rel = Math.abs(drawn - computed) / computed;
  check(rel < 0.03, '2. drawn area matches the frame\'s area',
    `pixels ${drawn.toFixed(3)} vs shoelace ${computed.toFixed(3)} user units² (${(100 * rel).toFixed(2)} % off; ${png.width}×${png.height} px, ${scale.toFixed(2)} px/unit)`);

  // 5. The README screenshot: walk → run at the middle, the linear panel beside.
  if (shot) {
    // Tall enough for the whole page and the whole sidebar (which scrolls on its own at 800 px).
    const tall = await page.evaluate(() => Math.max(document.documentElement.scrollHeight,
      document.querySelector('#sidebar').scrollHeight + document.querySelector('#sidebar').offsetTop));
    await page.setViewportSize({ width: 1280, height: Math.max(800, tall) });
    await page.setChecked('#toggle-paths', true); // arcs against straight lines
    await idle(page);
    await page.evaluate(() => { document.activeElement.blur(); window.scrollTo(0, 0); });
    await page.screenshot({ path: shot, fullPage: true });
    await page.setViewportSize({ width: 1280, height: 800 });
    await page.setChecked('#toggle-paths', false);
    check(fs.statSync(shot).size > 0, '5. full-page screenshot saved', shot);
  }

  // 3. Pin a vertex of A to a vertex of B in the correspondence view.
  const m = await page.evaluate(() => window.studio.state.matched);
  const pairIndex = m.pairs.pairs.findIndex((p) => p.closed !== false && p.from[0] !== null && p.from[1] !== null);
  const [ca, cb] = m.pairs.pairs[pairIndex].from;
  const ka = m.pairs.keys.a[ca].points;
  const kb = m.pairs.keys.b[cb].points;
  const near = (p, q) => Math.hypot(p[0] - q[0], p[1] - q[1]) < 1e-6;
  // Where A's vertex i goes now: its matched point in the matched keys, the nearest vertex of B.
  const matchedTo = (mm, k, pa) => {
    const idx = mm.a.contours[k].findIndex((p) => near(p, pa));
    return idx < 0 ? null : mm.b.contours[k][idx];
  };
  let pick = null;
  for (let i = 0; i < ka.length && !pick; i++) {
    const at = await clickableVertex(page, 'a', ca, i);
    if (!at) continue;
    const q = matchedTo(m, pairIndex, ka[i]);
    let j0 = 0;
    if (q) kb.forEach((p, j) => { if (Math.hypot(p[0] - q[0], p[1] - q[1]) < Math.hypot(kb[j0][0] - q[0], kb[j0][1] - q[1])) j0 = j; });
    for (let step = Math.floor(kb.length / 4); step < kb.length && !pick; step++) {
      const j = (j0 + step) % kb.length;
      const bt = await clickableVertex(page, 'b', cb, j);
      if (bt) pick = { i, j };
    }
  }
  if (!check(!!pick, '3. a clickable vertex of A and of its partner contour in B', pick ? `A ${ca}:${pick.i}, B ${cb}:${pick.j}` : '')) {
    throw new Error('cannot go on without vertices to click');
  }
  const before = await matchLines(page);
  // Clicks a vertex where a user would (found afresh: finding one may scroll the page).
  const clickVertex = async (key, contour, index) => {
    const p = await clickableVertex(page, key, contour, index);
    if (!p) throw new Error(`vertex ${key} ${contour}:${index} cannot be clicked`);
    await page.mouse.click(p.x, p.y);
  };
  await clickVertex('a', ca, pick.i);
  // A click on a vertex of B's other contour says why it is refused.
  const other = m.pairs.keys.b.findIndex((c, k) => k !== cb);
  if (other >= 0) {
    let wrong = -1;
    for (let j = 0; j < m.pairs.keys.b[other].points.length && wrong < 0; j++) {
      if (await clickableVertex(page, 'b', other, j)) wrong = j;
    }
    if (wrong >= 0) {
      await clickVertex('b', other, wrong);
      const errs = await errorsShown(page);
      const pins = await page.locator('#pins li').count();
      check(pins === 0 && errs.some((e) => /paired with/.test(e)), '3. a vertex of the wrong contour of B is refused, with why', errs.join(' | '));
    }
  }
  await clickVertex('b', cb, pick.j);
  t1 = Date.now();
  await idle(page);
  const s3 = await page.evaluate(() => ({
    pins: Array.from(document.querySelectorAll('#pins li code')).map((l) => l.textContent),
    statePins: window.studio.state.pins,
    command: document.querySelector('#command').textContent,
    matched: window.studio.state.matched,
  }));
  const expectPin = `${ca}:${pick.i}:${pick.j}`;
  check(s3.pins.length === 1 && s3.statePins.join() === expectPin, '3. #pins gained one pin', `${s3.pins.join(', ')} (re-blended in ${Date.now() - t1} ms)`);
  check(s3.command.includes(`--pin ${expectPin}`), '3. command line has --pin', s3.command);
  const after = await matchLines(page);
  check(after.length > 0 && after !== before, '3. matched lines changed');
  const q = s3.matched && matchedTo(s3.matched, pairIndex, ka[pick.i]);
  check(!!q && near(q, kb[pick.j]), `3. A's vertex ${pick.i} is now matched to B's vertex ${pick.j}`);

  // An option the command line refuses: its message is shown, and the page goes on.
  await page.selectOption('#opt-ease', 'custom');
  await page.fill('#opt-ease-custom', 'wobbly');
  await idle(page);
  const errs = await errorsShown(page);
  check(errs.length > 0 && errs.some((e) => /wobbly/.test(e)), '3. a bad option\'s error is shown in the messages', errs[0] || 'no error shown');
  await page.selectOption('#opt-ease', 'linear');
  await idle(page);
  const errs2 = await errorsShown(page);
  const frames3 = await page.evaluate(() => window.studio.state.frames.intrinsic && window.studio.state.frames.intrinsic.frames.length);
  check(errs2.length === 0 && frames3 === 41, '3. fixed: the error is gone and the frames are back');

  // 6. Keep a distance: two far-apart matched points of A's contour 0, in distance mode.
  await page.click('#mode-distance');
  await idle(page);
  const s6 = await page.evaluate(() => ({
    matched: window.studio.state.matched,
    frames: window.studio.state.frames.intrinsic.frames,
    markers: document.querySelectorAll('#corr-view circle.matched-vertex').length,
    vertices: document.querySelectorAll('#corr-view circle.vertex').length,
    pressed: document.querySelector('#mode-distance').getAttribute('aria-pressed'),
  }));
  const nMatched = s6.matched.a.contours.reduce((n, c) => n + c.length, 0);
  check(s6.pressed === 'true' && s6.markers === nMatched && s6.vertices === 0,
    '6. distance mode: the matched points of A are the clickable markers', `${s6.markers} markers (${s6.matched.a.contours.map((c) => c.length).join(' + ')})`);
  // The distance of matched points i and j of contour 0 in a frame; the interpolated one at mid.
  const gap = (fr, i, j) => Math.hypot(fr.contours[0][i][0] - fr.contours[0][j][0], fr.contours[0][i][1] - fr.contours[0][j][1]);
  const lerpGap = (frs, i, j) => (1 - frs[mid].t) * gap(frs[0], i, j) + frs[mid].t * gap(frs[frs.length - 1], i, j);
  const gapOff = (frs, i, j) => Math.abs(gap(frs[mid], i, j) - lerpGap(frs, i, j)) / lerpGap(frs, i, j);
  // Far apart (half the contour round), and among those the pair the blend keeps least as it is.
  const n0 = s6.matched.a.contours[0].length;
  const pairs0 = Array.from({ length: n0 }, (_, i) => [i, (i + Math.floor(n0 / 2)) % n0])
    .map(([i, j]) => [Math.min(i, j), Math.max(i, j)])
    .sort((p, q) => gapOff(s6.frames, ...q) - gapOff(s6.frames, ...p));
  let dpick = null;
  for (const [i, j] of pairs0) {
    if (await clickableMatched(page, 0, i) && await clickableMatched(page, 0, j)) { dpick = { i, j }; break; }
  }
  if (!check(!!dpick, '6. two clickable matched points of A\'s contour 0, far apart',
    dpick ? `points ${dpick.i} and ${dpick.j} of ${n0}; without --distance the mid frame's distance is ${(100 * gapOff(s6.frames, dpick.i, dpick.j)).toFixed(3)} % off the interpolated one` : '')) {
    throw new Error('cannot go on without matched points to click');
  }
  const clickMatched = async (contour, index) => {
    const p = await clickableMatched(page, contour, index);
    if (!p) throw new Error(`matched point ${contour}:${index} cannot be clicked`);
    await page.mouse.click(p.x, p.y);
  };
  // A half-made pick: a point of another contour is refused with why; Escape drops the pick.
  await clickMatched(0, dpick.i);
  const selected = await page.$$eval('#corr-view circle.matched-vertex.selected', (cs) => cs.map((c) => `${c.dataset.contour}:${c.dataset.index}`));
  check(selected.join() === `0:${dpick.i}`, '6. the first point is picked', selected.join());
  let wrong1 = -1;
  for (let j = 0; j < (s6.matched.a.contours[1] || []).length && wrong1 < 0; j++) {
    if (await clickableMatched(page, 1, j)) wrong1 = j;
  }
  if (wrong1 >= 0) {
    await clickMatched(1, wrong1);
    const errs6 = await errorsShown(page);
    const n6 = await page.locator('#distances li').count();
    check(n6 === 0 && errs6.some((e) => /one contour/.test(e)), '6. a point of another contour is refused, with why', errs6.join(' | '));
  }
  await page.keyboard.press('Escape');
  const escaped = await page.evaluate(() => ({
    pending: window.studio.state.pendingDistance,
    selected: document.querySelectorAll('#corr-view circle.matched-vertex.selected').length,
  }));
  check(escaped.pending === null && escaped.selected === 0, '6. Escape drops the half-made pick');
  await clickMatched(0, dpick.i);
  await clickMatched(0, dpick.j);
  t1 = Date.now();
  await idle(page);
  const expectDistance = `0:${dpick.i},${dpick.j}`;
  const s6b = await page.evaluate(() => ({
    listed: Array.from(document.querySelectorAll('#distances li code')).map((l) => l.textContent),
    command: document.querySelector('#command').textContent,
    frames: window.studio.state.frames.intrinsic && window.studio.state.frames.intrinsic.frames,
    drawn: !!document.querySelector('#view-intrinsic #frame-path.frame'),
    lines: document.querySelectorAll('#corr-view line.distance-line.key-a').length,
    errors: Array.from(document.querySelectorAll('#messages li.error')).map((l) => l.textContent),
  }));
  check(s6b.listed.length === 1 && s6b.listed[0] === `--distance ${expectDistance}`, '6. #distances gained one entry',
    `${s6b.listed.join(', ')} (re-blended in ${Date.now() - t1} ms)`);
  check(s6b.command.includes(`--distance ${expectDistance}`) && s6b.command.includes('--distance 0:'), '6. command line has --distance', s6b.command);
  check(!!s6b.frames && s6b.frames.length === 41 && s6b.drawn && s6b.errors.length === 0, '6. the frames still render', s6b.errors.join(' | '));
  check(s6b.lines === 1, '6. the kept distance is drawn as a dashed line on A');
  if (s6b.frames) {
    const rel = gapOff(s6b.frames, dpick.i, dpick.j);
    check(rel < 1e-6, `6. at t = ${s6b.frames[mid].t} the distance of points ${dpick.i} and ${dpick.j} is the interpolated one`,
      `${gap(s6b.frames[mid], dpick.i, dpick.j).toFixed(9)} vs (1 − t)·${gap(s6b.frames[0], dpick.i, dpick.j).toFixed(6)} + t·${gap(s6b.frames[s6b.frames.length - 1], dpick.i, dpick.j).toFixed(6)} = ${lerpGap(s6b.frames, dpick.i, dpick.j).toFixed(9)} (${rel.toExponential(2)} relative)`);
  }
  // Removed: gone from the list and the command line.
  await page.click('#distances li button.remove');
  await idle(page);
  const s6c = await page.evaluate(() => ({
    listed: document.querySelectorAll('#distances li').length,
    command: document.querySelector('#command').textContent,
  }));
  check(s6c.listed === 0 && !s6c.command.includes('--distance'), '6. removed: the command line no longer has --distance', s6c.command);
  // Kept again, then the pin removed: the matching changes, and the distance is cleared, said once.
  await clickMatched(0, dpick.i);
  await clickMatched(0, dpick.j);
  await idle(page);
  const again = await page.evaluate(() => document.querySelector('#command').textContent);
  await page.click('#pins li button.remove');
  await idle(page);
  const s6d = await page.evaluate(() => ({
    listed: document.querySelectorAll('#distances li').length,
    command: document.querySelector('#command').textContent,
    said: Array.from(document.querySelectorAll('#messages li')).map((l) => l.textContent).filter((t) => /kept distances cleared/.test(t)),
  }));
  check(again.includes(`--distance ${expectDistance}`) && s6d.listed === 0 && !/--distance|--pin/.test(s6d.command) && s6d.said.length === 1,
    '6. a pin removed clears the kept distances, and says so once', s6d.said.join(' | '));
  await page.click('#mode-pin');
  await idle(page);

  // 4. Export a GIF.
  t1 = Date.now();
  const [download] = await Promise.all([
    page.waitForEvent('download', { timeout: 60000 }),
    page.click('button[data-export=gif]'),
  ]);
  const gifPath = await download.path();
  const gif = fs.readFileSync(gifPath);
  check(gif.subarray(0, 4).toString('latin1') === 'GIF8', '4. GIF exported',
    `${download.suggestedFilename()}, ${gif.length} bytes, in ${Date.now() - t1} ms`);

  await idle(page);
  check(pageErrors.length === 0, 'no errors in the page console', pageErrors.slice(0, 3).join(' | '));
  check(outside.length === 0, 'no request left the studio', outside.slice(0, 3).join(' '));
} catch (e) {
  check(false, 'the test ran to its end', String(e && e.stack ? e.stack.split('\n').slice(0, 3).join(' ') : e));
} finally {
  if (browser) await browser.close().catch(() => {});
  if (server) server.removeAllListeners('exit');
  stopServer();
}
console.log(`studio e2e took ${((Date.now() - started) / 1000).toFixed(1)} s`);
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
