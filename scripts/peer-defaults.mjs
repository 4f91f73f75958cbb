// What a user gets with no options: `shapeblend blend A B` against straight lines
// (`--method linear`, the same correspondence), the paper's hand settings (where the
// vertex correspondence is known), flubber 0.4.2 and GSAP MorphSVG (default type and
// `type: "rotational"`), on keys given as a user gives them (other vertex counts, other
// start vertices). Run by scripts/peer-defaults.sh, which installs the peers into a
// temporary folder; prints markdown tables.
//
// Usage: node peer-defaults.mjs PEERS_DIR SHAPEBLEND_BIN CASES.json SILHOUETTES_DIR LANDMARKS.json WORK_DIR
// (FAMILIES=2,3 runs only those tables; DUMP=DIR writes each puppet's keys, truth and mid frame
// per method as JSON, for looking at.)
//
// Families (each a table):
//  1. articulated limbs (crates/shapeblend/examples/default_cases.rs): Hausdorff distance
//     between a frame's outline and the true in-between's, in % of the limb length;
//  2. puppets: real silhouettes with one limb turned about a cut (built here), Hausdorff in %
//     of √area of the first key, and IoU with the truth;
//  3. Kimia figure landmarks: where the correspondence sends head, hands and feet, along the
//     second key's outline in % of its perimeter;
//  4. Kimia pose triplets: blend of poses k−1 and k+1 at t = 0.5 against pose k (IoU after
//     normalising position and size).
import { createRequire } from "node:module";
import { execFileSync } from "node:child_process";
import { mkdirSync, readdirSync, readFileSync, writeFileSync } from "node:fs";
import { join } from "node:path";

const [peersDir, bin, casesPath, silDir, landmarksPath, work] = process.argv.slice(2);
const require = createRequire(join(peersDir, "package.json"));
const flubber = require("flubber");
const { JSDOM } = require("jsdom");
const dom = new JSDOM(`<!DOCTYPE html><svg xmlns="http://www.w3.org/2000/svg"><path id="p" d=""/></svg>`);
globalThis.window = dom.window;
globalThis.document = dom.window.document;
const { gsap } = require("gsap/dist/gsap.js");
const { MorphSVGPlugin } = require("gsap/dist/MorphSVGPlugin.js");
gsap.registerPlugin(MorphSVGPlugin);
const gsapVersion = JSON.parse(readFileSync(join(peersDir, "node_modules/gsap/package.json"), "utf8")).version;
const flubberVersion = JSON.parse(readFileSync(join(peersDir, "node_modules/flubber/package.json"), "utf8")).version;

// ---------------------------------------------------------------- geometry (shapes: arrays of rings)
const signedArea = (p) => {
  let a = 0;
  for (let i = 0; i < p.length; i++) {
    const q = p[(i + 1) % p.length];
    a += p[i][0] * q[1] - q[0] * p[i][1];
  }
  return a / 2;
};
const shapeArea = (rings) => Math.abs(rings.reduce((s, r) => s + signedArea(r), 0));
function centroid(rings) {
  let a = 0, cx = 0, cy = 0;
  for (const p of rings) {
    for (let i = 0; i < p.length; i++) {
      const q = p[(i + 1) % p.length];
      const c = p[i][0] * q[1] - q[0] * p[i][1];
      a += c; cx += (p[i][0] + q[0]) * c; cy += (p[i][1] + q[1]) * c;
    }
  }
  return [cx / (3 * a), cy / (3 * a)];
}
const perimeter = (p) => p.reduce((s, q, i) => s + Math.hypot(p[(i + 1) % p.length][0] - q[0], p[(i + 1) % p.length][1] - q[1]), 0);
// Points along the ring no further than h apart (the vertices included).
function densify(p, h) {
  const out = [];
  for (let i = 0; i < p.length; i++) {
    const a = p[i], b = p[(i + 1) % p.length];
    const k = Math.max(1, Math.ceil(Math.hypot(b[0] - a[0], b[1] - a[1]) / h));
    for (let j = 0; j < k; j++) out.push([a[0] + ((b[0] - a[0]) * j) / k, a[1] + ((b[1] - a[1]) * j) / k]);
  }
  return out;
}
function segDist(q, a, b) {
  const dx = b[0] - a[0], dy = b[1] - a[1];
  const l2 = dx * dx + dy * dy;
  let u = l2 > 0 ? ((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / l2 : 0;
  u = Math.max(0, Math.min(1, u));
  return [Math.hypot(q[0] - a[0] - u * dx, q[1] - a[1] - u * dy), u];
}
// Segments of rings bucketed in a uniform grid, for nearest-segment queries.
function segmentGrid(rings) {
  const [x0, y0, x1, y1] = bbox(rings);
  const cell = Math.max(x1 - x0, y1 - y0, 1e-12) / 64;
  const cells = new Map();
  for (const p of rings) for (let i = 0; i < p.length; i++) {
    const a = p[i], b = p[(i + 1) % p.length];
    const [i0, i1] = [Math.floor((Math.min(a[0], b[0]) - x0) / cell), Math.floor((Math.max(a[0], b[0]) - x0) / cell)];
    const [j0, j1] = [Math.floor((Math.min(a[1], b[1]) - y0) / cell), Math.floor((Math.max(a[1], b[1]) - y0) / cell)];
    for (let u = i0; u <= i1; u++) for (let v = j0; v <= j1; v++) {
      const k = u * 100003 + v;
      if (!cells.has(k)) cells.set(k, []);
      cells.get(k).push([a, b]);
    }
  }
  return { x0, y0, cell, cells, reach: Math.ceil(Math.max(x1 - x0, y1 - y0) / cell) + 2 };
}
// Distance from q to the nearest segment: cells in square rings round q's cell until the best
// distance found is no more than the ring's inner radius.
function distToGrid(q, g) {
  const ci = Math.floor((q[0] - g.x0) / g.cell), cj = Math.floor((q[1] - g.y0) / g.cell);
  let best = Infinity;
  const outside = Math.max(0, -ci, -cj, ci - g.reach, cj - g.reach);
  for (let r = 0; r <= outside + 2 * g.reach; r++) {
    for (let u = ci - r; u <= ci + r; u++) for (let v = cj - r; v <= cj + r; v++) {
      if (Math.max(Math.abs(u - ci), Math.abs(v - cj)) !== r) continue;
      const segs = g.cells.get(u * 100003 + v);
      if (segs) for (const [a, b] of segs) best = Math.min(best, segDist(q, a, b)[0]);
    }
    if (best <= r * g.cell) break;
  }
  return best;
}
// Hausdorff distance between the boundaries: points of each, at most h apart, to the other's segments.
function hausdorff(A, B, h) {
  let d = 0;
  for (const [X, Y] of [[A, B], [B, A]]) {
    const g = segmentGrid(Y);
    for (const p of X) for (const q of densify(p, h)) d = Math.max(d, distToGrid(q, g));
  }
  return d;
}
function bbox(rings) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const p of rings) for (const [x, y] of p) { x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y); }
  return [x0, y0, x1, y1];
}
// Even-odd coverage of pixel centres on a grid over both shapes' bounding box.
function iou(A, B, grid = 400) {
  const [x0, y0, x1, y1] = bbox([...A, ...B]);
  const s = Math.max(x1 - x0, y1 - y0) / grid;
  const w = Math.ceil((x1 - x0) / s) + 1, hgt = Math.ceil((y1 - y0) / s) + 1;
  const raster = (rings) => {
    const m = new Uint8Array(w * hgt);
    for (let r = 0; r < hgt; r++) {
      const y = y0 + (r + 0.5) * s;
      const xs = [];
      for (const p of rings) for (let i = 0; i < p.length; i++) {
        const a = p[i], b = p[(i + 1) % p.length];
        if ((a[1] <= y) !== (b[1] <= y)) xs.push(a[0] + ((y - a[1]) * (b[0] - a[0])) / (b[1] - a[1]));
      }
      xs.sort((u, v) => u - v);
      for (let k = 0; k + 1 < xs.length; k += 2) {
        const c0 = Math.max(0, Math.ceil((xs[k] - x0) / s - 0.5)), c1 = Math.min(w - 1, Math.floor((xs[k + 1] - x0) / s - 0.5));
        for (let c = c0; c <= c1; c++) m[r * w + c] ^= 1;
      }
    }
    return m;
  };
  const a = raster(A), b = raster(B);
  let inter = 0, uni = 0;
  for (let i = 0; i < a.length; i++) { inter += a[i] & b[i]; uni += a[i] | b[i]; }
  return uni ? inter / uni : 1;
}
// Even-odd point in ring.
function inside(q, p) {
  let c = false;
  for (let i = 0; i < p.length; i++) {
    const a = p[i], b = p[(i + 1) % p.length];
    if ((a[1] <= q[1]) !== (b[1] <= q[1]) && q[0] < a[0] + ((q[1] - a[1]) * (b[0] - a[0])) / (b[1] - a[1])) c = !c;
  }
  return c;
}
// Does a ring cross itself (segments other than neighbours intersect)?
function selfIntersects(p) {
  const n = p.length;
  const orient = (a, b, c) => Math.sign((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
  for (let i = 0; i < n; i++) for (let j = i + 2; j < n; j++) {
    if (i === 0 && j === n - 1) continue;
    const a = p[i], b = p[(i + 1) % n], c = p[j], d = p[(j + 1) % n];
    if (orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0) return true;
  }
  return false;
}
const normalise = (rings) => {
  const [cx, cy] = centroid(rings), k = 1 / Math.sqrt(shapeArea(rings));
  return rings.map((p) => p.map(([x, y]) => [(x - cx) * k, (y - cy) * k]));
};

// ---------------------------------------------------------------- the methods
const T_END = 1 - 1e-6;
mkdirSync(work, { recursive: true });
let fileNo = 0;
const keyFile = (rings) => {
  const f = join(work, `key-${fileNo++}.json`);
  writeFileSync(f, JSON.stringify({ contours: rings }));
  return f;
};
// shapeblend's frames at ts (each a list of rings), with extra CLI options.
function shapeblend(A, B, ts, extra = []) {
  const out = join(work, `out-${fileNo++}.json`);
  execFileSync(bin, ["blend", keyFile(A), keyFile(B), ...ts.flatMap((t) => ["--t", String(t)]), "-o", out, ...extra], { stdio: ["ignore", "ignore", "pipe"] });
  const frames = JSON.parse(readFileSync(out, "utf8")).frames;
  return ts.map((t) => frames.find((f) => Math.abs(f.t - t) < 1e-12).contours);
}
// shapeblend's matched keys (`--export-matched`): the first contour of each side.
function shapeblendMatched(A, B) {
  const dir = join(work, `matched-${fileNo++}`);
  shapeblend(A, B, [0.5], ["--export-matched", dir]);
  const side = (s) => JSON.parse(readFileSync(join(dir, `${s}.json`), "utf8")).contours[0];
  return [side("a"), side("b")];
}
// flubber on the first rings (it takes one ring per shape).
function flubberFrames(A, B, ts) {
  const f = flubber.interpolate(A[0], B[0], { string: false });
  return ts.map((t) => [f(t)]);
}
const pathData = (rings) => rings.map((p) => "M" + p.map(([x, y]) => `${x} ${y}`).join(" L") + " Z").join(" ");
// MorphSVG's `d` (M … C … z subpaths) as rings: the on-curve points (`anchors`) or each cubic
// flattened into 8 pieces.
function parsePath(d, anchorsOnly) {
  const rings = [];
  const tokens = d.match(/[MmCcLlZz]|-?[\d.]+(?:e-?\d+)?/g);
  let ring = null, i = 0, cmd = null;
  const num = () => parseFloat(tokens[i++]);
  while (i < tokens.length) {
    const tk = tokens[i];
    if (/[A-Za-z]/.test(tk)) { cmd = tk; i++; if (cmd === "z" || cmd === "Z") { if (ring) rings.push(ring); ring = null; } continue; }
    if (cmd === "M") { ring = [[num(), num()]]; cmd = "L"; continue; }
    if (cmd === "L") { ring.push([num(), num()]); continue; }
    if (cmd === "C") {
      const p0 = ring[ring.length - 1], p1 = [num(), num()], p2 = [num(), num()], p3 = [num(), num()];
      if (!anchorsOnly) for (let k = 1; k < 8; k++) {
        const u = k / 8, v = 1 - u;
        ring.push([0, 1].map((c) => v * v * v * p0[c] + 3 * v * v * u * p1[c] + 3 * v * u * u * p2[c] + u * u * u * p3[c]));
      }
      ring.push(p3);
      continue;
    }
    throw new Error(`unexpected path command ${cmd} in ${d.slice(0, 80)}`);
  }
  if (ring) rings.push(ring);
  // A closed subpath ends on its first point: drop the repeat.
  for (const r of rings) {
    const a = r[0], b = r[r.length - 1];
    if (r.length > 1 && Math.hypot(a[0] - b[0], a[1] - b[1]) < 1e-9 * (1 + Math.abs(a[0]) + Math.abs(a[1]))) r.pop();
  }
  return rings;
}
// precision: 6 instead of MorphSVG's 2 decimals (the articulated limbs are a few units long).
function morphFrames(A, B, ts, type, anchorsOnly = false) {
  const p = document.getElementById("p");
  p.setAttribute("d", pathData(A));
  const tw = gsap.to(p, { morphSVG: { shape: pathData(B), precision: 6, ...(type ? { type } : {}) }, ease: "none", paused: true, duration: 1 });
  const out = ts.map((t) => { tw.progress(t); return parsePath(p.getAttribute("d"), anchorsOnly); });
  tw.kill();
  return out;
}

// ---------------------------------------------------------------- tables
const fmt = (x, d = 2) => (Number.isFinite(x) ? x.toFixed(d) : "–");
const mean = (xs) => xs.reduce((s, x) => s + x, 0) / xs.length;
function table(head, rows, digits = 2) {
  const lines = [`| ${head.join(" | ")} |`, `|${head.map(() => "---").join("|")}|`];
  for (const r of rows) lines.push(`| ${r.map((x) => (typeof x === "number" ? fmt(x, digits) : x)).join(" | ")} |`);
  return lines.join("\n");
}
const METHODS = [
  ["shapeblend defaults", (A, B, ts) => shapeblend(A, B, ts)],
  ["shapeblend `--method linear`", (A, B, ts) => shapeblend(A, B, ts, ["--method", "linear"])],
  [`flubber ${flubberVersion}`, flubberFrames],
  [`MorphSVG ${gsapVersion}`, (A, B, ts) => morphFrames(A, B, ts, null)],
  ["MorphSVG rotational", (A, B, ts) => morphFrames(A, B, ts, "rotational")],
];
const HAND = ["--correspond", "index", "--anchor", "vertex:0", "--angle-line", "edge:0", "--rotation-window", "0"];
const lines = [];
const say = (s = "") => lines.push(s);
// FAMILIES=1,3 runs only those tables (all by default).
const want = (k) => !process.env.FAMILIES || process.env.FAMILIES.split(",").includes(String(k));
const safe = (f) => { try { return f(); } catch (e) { process.stderr.write(`${e.message.split("\n")[0]}\n`); return null; } };

// 1. articulated limbs
if (want(1)) {
  const doc = JSON.parse(readFileSync(casesPath, "utf8"));
  const ts = doc.times;
  const mid = ts.indexOf(0.5);
  const cols = [["paper's hand settings, unresampled keys", (c) => shapeblend([c.a], [c.b0], ts, HAND)], ...METHODS.map(([name, f]) => [name, (c) => f([c.a], [c.b], ts)])];
  const rows = [], sums = cols.map(() => [[], []]);
  for (const c of doc.cases) {
    const truth = c.truth.map((x) => [x.ring]);
    const row = [c.name, `${c.a.length} / ${c.b.length}`];
    cols.forEach(([, f], k) => {
      const frames = safe(() => f(c));
      const errs = frames ? frames.map((fr, j) => (100 * hausdorff(fr, truth[j], c.scale / 500)) / c.scale) : ts.map(() => NaN);
      const m = errs[mid], w = Math.max(...errs);
      row.push(`${fmt(m)} / ${fmt(w)}`);
      sums[k][0].push(m); sums[k][1].push(w);
    });
    rows.push(row);
  }
  rows.push(["**mean**", "", ...sums.map(([m, w]) => `**${fmt(mean(m))} / ${fmt(mean(w))}**`)]);
  say("### Articulated limbs, second key resampled");
  say();
  say("Each case of `articulated::benchmark_cases()` (`crates/shapeblend/examples/default_cases.rs`):");
  say("the first key as it is, the second **resampled** (a vertex inserted in the middle of every");
  say("third edge, two on every fifth, start vertex moved by a third of the ring), so no vertex");
  say("correspondence is given. Hausdorff distance between the frame's outline and the true");
  say("in-between's (boundaries sampled every 1/500 of the limb length), no alignment, in % of the");
  say("limb length: **t = 0.5 / largest of t = 0.25, 0.5, 0.75**. The hand-settings column blends the");
  say("unresampled keys vertex by vertex (`" + HAND.join(" ") + "`), the reference.");
  say();
  say(table(["case", "vertices A / B", ...cols.map(([n]) => n)], rows));
  say();
}

// 2. puppets: one limb of a real silhouette turned about a cut
const silhouette = (rel) => JSON.parse(readFileSync(join(silDir, rel), "utf8")).contours[0];
// The narrowest neck that cuts off between 8 % and 35 % of the perimeter: vertices i, j with
// the chord inside the shape, least chord length ÷ arc length from i forward to j.
function findLimb(p) {
  const n = p.length, per = perimeter(p);
  const arcTo = new Float64Array(n + 1);
  for (let i = 0; i < n; i++) arcTo[i + 1] = arcTo[i] + Math.hypot(p[(i + 1) % n][0] - p[i][0], p[(i + 1) % n][1] - p[i][1]);
  const size = Math.sqrt(shapeArea([p]));
  let best = null;
  for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) {
    if (i === j) continue;
    const arc = j > i ? arcTo[j] - arcTo[i] : per - arcTo[i] + arcTo[j];
    if (arc < 0.08 * per || arc > 0.35 * per) continue;
    const chord = Math.hypot(p[j][0] - p[i][0], p[j][1] - p[i][1]);
    if (chord < 0.08 * size) continue;
    const score = chord / arc;
    if (best && score >= best.score) continue;
    const mid = [(p[i][0] + p[j][0]) / 2, (p[i][1] + p[j][1]) / 2];
    if (!inside(mid, p)) continue;
    // The chord must not cross the outline.
    let crosses = false;
    const orient = (a, b, c) => Math.sign((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    for (let k = 0; k < n && !crosses; k++) {
      const a = p[k], b = p[(k + 1) % n];
      if (k === i || k === j || (k + 1) % n === i || (k + 1) % n === j) continue;
      if (orient(p[i], p[j], a) * orient(p[i], p[j], b) < 0 && orient(a, b, p[i]) * orient(a, b, p[j]) < 0) crosses = true;
    }
    if (!crosses) best = { i, j, score };
  }
  return best;
}
// The puppet at angle θ (radians): the points of the limb arc (flagged by `isLimb(k)`) turned
// about the pivot by a fraction of θ ramped smoothly (smoothstep) over a band beyond the cut.
function pose(ring, isLimb, cut, theta) {
  const { pivot, base, normal, band } = cut;
  return ring.map((q, k) => {
    if (!isLimb(k)) return q;
    const s = Math.max(0, Math.min(1, ((q[0] - base[0]) * normal[0] + (q[1] - base[1]) * normal[1]) / band));
    const a = theta * s * s * (3 - 2 * s), c = Math.cos(a), sn = Math.sin(a);
    const dx = q[0] - pivot[0], dy = q[1] - pivot[1];
    return [pivot[0] + c * dx - sn * dy, pivot[1] + sn * dx + c * dy];
  });
}
// A ring resampled to m points evenly by arc length, starting `start` of the way round; each
// point with its arc-length position on the ring.
function resampleRing(p, m, start) {
  const n = p.length, per = perimeter(p);
  const out = [], at = [];
  let k = 0, acc = 0;
  for (let s = 0; s < m; s++) {
    const target = ((start + s / m) % 1) * per;
    if (target < acc) { k = 0; acc = 0; }
    for (;;) {
      const a = p[k % n], b = p[(k + 1) % n], l = Math.hypot(b[0] - a[0], b[1] - a[1]);
      if (acc + l >= target || k >= n - 1) {
        const u = l > 0 ? Math.min(1, (target - acc) / l) : 0;
        out.push([a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1])]);
        at.push(target);
        break;
      }
      acc += l; k++;
    }
  }
  return [out, at];
}
function makePuppet(rel, wanted, minAngle) {
  const p = silhouette(rel);
  const { i, j } = findLimb(p);
  const n = p.length, per = perimeter(p), size = Math.sqrt(shapeArea([p]));
  const arcAt = [0];
  for (let k = 0; k < n; k++) arcAt.push(arcAt[k] + Math.hypot(p[(k + 1) % n][0] - p[k][0], p[(k + 1) % n][1] - p[k][1]));
  const [si, sj] = [arcAt[i], arcAt[j]];
  const onArc = (s) => (sj > si ? s >= si && s <= sj : s >= si || s <= sj);
  const limbPts = p.filter((_, k) => onArc(arcAt[k]));
  const arcMid = [mean(limbPts.map((q) => q[0])), mean(limbPts.map((q) => q[1]))];
  const base = [(p[i][0] + p[j][0]) / 2, (p[i][1] + p[j][1]) / 2];
  const chord = Math.hypot(p[j][0] - p[i][0], p[j][1] - p[i][1]);
  let normal = [-(p[j][1] - p[i][1]) / chord, (p[j][0] - p[i][0]) / chord];
  if ((arcMid[0] - base[0]) * normal[0] + (arcMid[1] - base[1]) * normal[1] < 0) normal = normal.map((v) => -v);
  // The dense outline (every original vertex kept) with arc-length positions, for the truth.
  const [dense, denseAt] = resampleRing(p, Math.ceil(per / (size / 400)), 0);
  for (let k = 0; k < n; k++) { dense.push(p[k]); denseAt.push(arcAt[k]); }
  const order = dense.map((_, k) => k).sort((x, y) => denseAt[x] - denseAt[y]);
  const truthRing = order.map((k) => dense[k]), truthAt = order.map((k) => denseAt[k]);
  // The largest angle, from the wanted one down by 15° steps, and a pivot (either end of the cut
  // or its middle) whose poses at t = 0.25, 0.5, 0.75, 1 do not cross themselves.
  const vertexOnArc = (k) => onArc(arcAt[k]);
  let cut = null, theta = wanted;
  for (; Math.abs(theta) >= 15 && !cut; theta -= 15 * Math.sign(theta)) {
    for (const pivot of [p[i], p[j], base]) {
      const c = { pivot, base, normal, band: chord };
      const th = (theta * Math.PI) / 180;
      if ([0.25, 0.5, 0.75, 1].every((t) => !selfIntersects(pose(p, vertexOnArc, c, t * th)))) { cut = c; break; }
    }
    if (cut) break;
  }
  if (!cut || Math.abs(theta) < minAngle) return null;
  const th = (theta * Math.PI) / 180;
  const truth = (a) => [pose(truthRing, (k) => onArc(truthAt[k]), cut, a)];
  // Key B: the silhouette's vertices and round(n/2) more, evenly spaced by arc length, start
  // moved 37 % of the way round; then posed.
  const [extra, extraAt] = resampleRing(p, Math.round(n / 2), 0.5 / Math.round(n / 2));
  const merged = [...p.map((q, k) => [q, arcAt[k]]), ...extra.map((q, k) => [q, extraAt[k]])].sort((x, y) => x[1] - y[1]);
  // Within the band, where the limb bends, points every √area/100, so that B's straight edges
  // follow the bent outline.
  const depth = (q) => (q[0] - base[0]) * normal[0] + (q[1] - base[1]) * normal[1];
  const all = [];
  merged.forEach(([q, at], k) => {
    all.push([q, at]);
    const [r, rAt] = merged[(k + 1) % merged.length];
    if (!onArc(at) || !onArc(rAt) || Math.min(depth(q), depth(r)) > chord) return;
    const m = Math.ceil(Math.hypot(r[0] - q[0], r[1] - q[1]) / (size / 100));
    const span = rAt >= at ? rAt - at : rAt + per - at;
    for (let u = 1; u < m; u++) all.push([[q[0] + ((r[0] - q[0]) * u) / m, q[1] + ((r[1] - q[1]) * u) / m], (at + (span * u) / m) % per]);
  });
  all.push(...all.splice(0, Math.round(0.37 * all.length)));
  const B = pose(all.map((x) => x[0]), (k) => onArc(all[k][1]), cut, th);
  const bandPoints = all.length - merged.length;
  const pivotName = cut.pivot === base ? "middle" : "end";
  return { name: rel.replace(/\.json$/, ""), A: [p], B: [B], truth, theta, th, size, pivotName, bandPoints };
}
if (want(2)) {
  // Per class, the first drawing whose limb turns by at least 60° without crossing itself.
  const puppets = [
    ["mpeg7/horse", 120], ["mpeg7/deer", -120], ["mpeg7/camel", 90], ["mpeg7/elephant", -90],
    ["mpeg7/lizzard", 120], ["mpeg7/octopus", -120], ["mpeg7/chicken", 90], ["mpeg7/children", -120],
    ["kimia99/figure", 120],
  ];
  const ts = [0.25, 0.5, 0.75];
  const rows = [], sums = METHODS.map(() => [[], [], []]);
  let floor = 0;
  for (const [cls, wanted] of puppets) {
    let pup = null;
    for (const f of readdirSync(join(silDir, cls)).filter((x) => x.endsWith(".json")).sort()) {
      pup = makePuppet(`${cls}/${f}`, wanted, 60);
      if (pup) break;
    }
    if (!pup) { process.stderr.write(`${cls}: no drawing's limb turns by 60° without crossing\n`); continue; }
    const rel = pup.name;
    const keyFloor = (100 * hausdorff(pup.B, pup.truth(pup.th), pup.size / 500)) / pup.size;
    floor = Math.max(floor, keyFloor);
    const truths = ts.map((t) => pup.truth(t * pup.th));
    const row = [pup.name, `${pup.A[0].length} / ${pup.B[0].length}`, `${pup.theta}° (${pup.pivotName})`];
    METHODS.forEach(([, f], k) => {
      const frames = safe(() => f(pup.A, pup.B, ts));
      const errs = frames ? frames.map((fr, q) => (100 * hausdorff(fr, truths[q], pup.size / 500)) / pup.size) : ts.map(() => NaN);
      const ious = frames ? frames.map((fr, q) => iou(fr, truths[q])) : ts.map(() => NaN);
      if (process.env.DUMP) writeFileSync(join(process.env.DUMP, `${rel.replace(/\//g, "_")}-${k}.json`), JSON.stringify({ A: pup.A, B: pup.B, truth: truths[1], frame: frames[1] }));
      row.push(`${fmt(errs[1], 1)} / ${fmt(Math.max(...errs), 1)} / ${fmt(Math.min(...ious), 3)}`);
      sums[k][0].push(errs[1]); sums[k][1].push(Math.max(...errs)); sums[k][2].push(Math.min(...ious));
    });
    rows.push(row);
  }
  rows.push(["**mean**", "", "", ...sums.map(([a, b, c]) => `**${fmt(mean(a), 1)} / ${fmt(mean(b), 1)} / ${fmt(mean(c), 3)}**`)]);
  say("### Puppets: one limb of a real silhouette turned");
  say();
  say("Silhouettes from `../shared/data/silhouettes` (MPEG-7, Kimia; research data, read at run time,");
  say("not in the repo). The limb is the narrowest neck that cuts off 8–35 % of the perimeter (a chord");
  say("between two vertices, inside the shape, least chord ÷ arc length: a leg, an arm, a tail, a");
  say("trunk); its points turn about one end of the chord (or its middle) by a fraction of θ ramped by");
  say("smoothstep over a band as deep as the chord is long beyond the cut. The truth at t is the same");
  say("construction at t·θ, on the outline densified to √area/400. Per class, the first drawing and");
  say("pivot whose poses at t = 0.25, 0.5, 0.75, 1 do not cross themselves at θ or at θ reduced by 15°");
  say("steps, down to 60°. Key A: the silhouette's vertices; key B: those and n/2 more, evenly spaced,");
  say("plus points every √area/100 in the band, start moved 37 % of the way round, then posed (so");
  say(`key B is within ${fmt(floor)} % of its truth). Cells: **Hausdorff at t = 0.5 / largest over`);
  say("t = 0.25, 0.5, 0.75, in % of √area of A / smallest IoU with the truth over the three** (even-odd");
  say("fill, 400-pixel grid over both shapes' bounding box). No alignment: an in-between in the wrong");
  say("place loses IoU even when its outline is right.");
  say();
  say(table(["puppet", "vertices A / B", "θ", ...METHODS.map(([n]) => n)], rows));
  say();
}

// 3. Kimia figure landmarks
const lm = JSON.parse(readFileSync(landmarksPath, "utf8"));
const LANDMARKS = ["head", "left_hand", "right_hand", "left_foot", "right_foot"];
const figure = (k) => silhouette(`kimia99/figure/figure-${String(k).padStart(2, "0")}.json`);
// Where a point lies along a ring: [edge, fraction] of the nearest point.
function locate(q, p) {
  let best = [Infinity, 0, 0];
  for (let i = 0; i < p.length; i++) {
    const [d, u] = segDist(q, p[i], p[(i + 1) % p.length]);
    if (d < best[0]) best = [d, i, u];
  }
  return best;
}
function arcParam(q, p) {
  const [, i, u] = locate(q, p);
  let s = 0;
  for (let k = 0; k < i; k++) s += Math.hypot(p[k + 1][0] - p[k][0], p[k + 1][1] - p[k][1]);
  const b = p[(i + 1) % p.length];
  return s + u * Math.hypot(b[0] - p[i][0], b[1] - p[i][1]);
}
// Landmark errors (% of B's perimeter) of a correspondence given as two rings of equal counts.
function landmarkErrors(A, B, ka, kb, MA, MB) {
  const per = perimeter(B);
  return LANDMARKS.map((name) => {
    const q = A[lm.poses[ka][name]];
    const [, i, u] = locate(q, MA);
    const a = MB[i], b = MB[(i + 1) % MB.length];
    const mapped = [a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1])];
    const d = Math.abs(arcParam(mapped, B) - arcParam(B[lm.poses[kb][name]], B));
    return (100 * Math.min(d, per - d)) / per;
  });
}
const figPairs = [[1, 2], [2, 3], [3, 4], [4, 5], [5, 6], [6, 7], [7, 8], [8, 9], [9, 10], [10, 11], [1, 6], [3, 9], [2, 11], [4, 8]];
if (want(3)) {
  const corr = [
    ["shapeblend defaults (`--export-matched`)", (A, B) => shapeblendMatched([A], [B])],
    [`flubber ${flubberVersion}`, (A, B) => [flubberFrames([A], [B], [1e-6])[0][0], flubberFrames([A], [B], [T_END])[0][0]]],
    [`MorphSVG ${gsapVersion}`, (A, B) => morphFrames([A], [B], [0, T_END], null, true).map((f) => f[0])],
    ["MorphSVG rotational", (A, B) => morphFrames([A], [B], [0, T_END], "rotational", true).map((f) => f[0])],
  ];
  const rows = [], sums = corr.map(() => [[], []]);
  for (const [x, y] of figPairs) {
    const ka = `figure-${String(x).padStart(2, "0")}`, kb = `figure-${String(y).padStart(2, "0")}`;
    const A = figure(x), B = figure(y);
    const row = [`${x} → ${y}`];
    corr.forEach(([, f], k) => {
      const m = safe(() => f(A, B));
      const e = m && m[0].length === m[1].length ? landmarkErrors(A, B, ka, kb, m[0], m[1]) : LANDMARKS.map(() => NaN);
      row.push(`${fmt(mean(e), 1)} / ${fmt(Math.max(...e), 1)}`);
      sums[k][0].push(mean(e)); sums[k][1].push(Math.max(...e));
    });
    rows.push(row);
  }
  rows.push(["**mean**", ...sums.map(([a, b]) => `**${fmt(mean(a), 1)} / ${fmt(mean(b), 1)}**`)]);
  say("### Kimia figure: where the correspondence sends head, hands and feet");
  say();
  say("The 11 poses of `kimia99/figure`, five landmarks each (`crates/shapeblend/tests/data/kimia-landmarks.json`,");
  say("its `method` field says how they were chosen). A landmark vertex of A is located on the");
  say("correspondence's version of A (nearest point: edge and fraction) and carried to the same place");
  say("on its version of B; the error is the distance along B's outline from there to B's landmark, in");
  say("% of B's perimeter: **mean / largest of the five**. shapeblend: the matched keys of");
  say("`--export-matched` (`--method linear` uses the same correspondence); flubber: its frames at");
  say("t = 10⁻⁶ and 1 − 10⁻⁶; MorphSVG: the on-curve points of its `d` at progress 0 and 1 − 10⁻⁶.");
  say();
  say(table(["poses", ...corr.map(([n]) => n)], rows));
  say();
}

// 4. Kimia pose triplets
if (want(4)) {
  const rows = [], sums = METHODS.map(() => []);
  const floorIous = [];
  for (let k = 2; k <= 10; k++) {
    const A = [figure(k - 1)], B = [figure(k + 1)], K = normalise([figure(k)]);
    const floorIou = Math.max(iou(normalise(A), K), iou(normalise(B), K));
    floorIous.push(floorIou);
    const row = [`${k - 1}, ${k + 1} → ${k}`, fmt(floorIou, 3)];
    METHODS.forEach(([, f], j) => {
      const fr = safe(() => f(A, B, [0.5]));
      const v = fr ? iou(normalise(fr[0]), K) : NaN;
      row.push(fmt(v, 3));
      sums[j].push(v);
    });
    rows.push(row);
  }
  rows.push(["**mean**", `**${fmt(mean(floorIous), 3)}**`, ...sums.map((s) => `**${fmt(mean(s), 3)}**`)]);
  rows.push(["**worst**", `**${fmt(Math.min(...floorIous), 3)}**`, ...sums.map((s) => `**${fmt(Math.min(...s), 3)}**`)]);
  say("### Kimia figure: the middle pose from its neighbours");
  say();
  say("Poses k − 1 and k + 1 blended at t = 0.5 against pose k: IoU after moving each to its area");
  say("centroid and scaling to unit area (even-odd fill, 400-pixel grid). *Key unchanged*: the better of");
  say("the two keys themselves against pose k, the floor a blend should beat.");
  say();
  say(table(["poses", "key unchanged", ...METHODS.map(([n]) => n)], rows));
  say();
}
console.log(lines.join("\n"));
