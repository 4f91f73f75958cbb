// What a user gets with no options: `shapeblend blend A B` against straight lines
// (`--method linear`, the same correspondence), the paper's hand settings (where the
// vertex correspondence is known), flubber 0.4.2 and GSAP MorphSVG (default type and
// `type: "rotational"`), on keys given as a user gives them (other vertex counts, other
// start vertices). Run by scripts/peer-defaults.sh, which installs the peers into a
// temporary folder; prints markdown tables.
//
// Usage: node peer-defaults.mjs PEERS_DIR SHAPEBLEND_BIN CASES.json SILHOUETTES_DIR LANDMARKS.json WORK_DIR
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
import { mkdirSync, readFileSync, writeFileSync } from "node:fs";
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
function distToRings(q, rings) {
  let best = Infinity;
  for (const p of rings) for (let i = 0; i < p.length; i++) best = Math.min(best, segDist(q, p[i], p[(i + 1) % p.length])[0]);
  return best;
}
// Hausdorff distance between the boundaries: points of each, at most h apart, to the other's segments.
function hausdorff(A, B, h) {
  let d = 0;
  for (const [X, Y] of [[A, B], [B, A]]) for (const p of X) for (const q of densify(p, h)) d = Math.max(d, distToRings(q, Y));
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
const HAND = ["--correspond", "index", "--anchor", "vertex:0", "--angle-line", "edge:0"];
const lines = [];
const say = (s = "") => lines.push(s);
const safe = (f) => { try { return f(); } catch (e) { process.stderr.write(`${e.message.split("\n")[0]}\n`); return null; } };

// 1. articulated limbs
{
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
// The puppet at angle θ (radians): the points of the limb arc (i forward to j) turned about the
// chord's midpoint by a fraction of θ ramped smoothly (smoothstep) over a band as wide as half the
// chord beyond the cut; `isLimb(k)` says whether vertex k of `ring` is on the arc.
function pose(ring, isLimb, cut, theta) {
  const { pivot, normal, band } = cut;
  return ring.map((q, k) => {
    if (!isLimb(k)) return q;
    const s = Math.max(0, Math.min(1, ((q[0] - pivot[0]) * normal[0] + (q[1] - pivot[1]) * normal[1]) / band));
    const a = theta * s * s * (3 - 2 * s), c = Math.cos(a), sn = Math.sin(a);
    const dx = q[0] - pivot[0], dy = q[1] - pivot[1];
    return [pivot[0] + c * dx - sn * dy, pivot[1] + sn * dx + c * dy];
  });
}
// A ring resampled to m points evenly by arc length, starting `start` of the way round.
function resampleRing(p, m, start) {
  const d = densify(p, perimeter(p) / (20 * m));
  const per = perimeter(d);
  const out = [];
  let k = 0, acc = 0;
  for (let s = 0; s < m; s++) {
    const target = (((start + s / m) % 1) + 1) % 1 * per;
    if (target < acc) { k = 0; acc = 0; }
    for (;;) {
      const a = d[k % d.length], b = d[(k + 1) % d.length], l = Math.hypot(b[0] - a[0], b[1] - a[1]);
      if (acc + l >= target || k >= d.length) { const u = l > 0 ? (target - acc) / l : 0; out.push([a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1])]); break; }
      acc += l; k++;
    }
  }
  return out;
}
function makePuppet(rel, wanted) {
  const p = silhouette(rel);
  const limb = findLimb(p);
  const { i, j } = limb;
  const n = p.length;
  const onArc = (k) => (j > i ? k >= i && k <= j : k >= i || k <= j);
  const arcMid = (() => { const ks = []; for (let k = 0; k < n; k++) if (onArc(k)) ks.push(p[k]); return [mean(ks.map((q) => q[0])), mean(ks.map((q) => q[1]))]; })();
  const pivot = [(p[i][0] + p[j][0]) / 2, (p[i][1] + p[j][1]) / 2];
  const chord = Math.hypot(p[j][0] - p[i][0], p[j][1] - p[i][1]);
  let normal = [-(p[j][1] - p[i][1]) / chord, (p[j][0] - p[i][0]) / chord];
  if ((arcMid[0] - pivot[0]) * normal[0] + (arcMid[1] - pivot[1]) * normal[1] < 0) normal = normal.map((v) => -v);
  const cut = { pivot, normal, band: 0.5 * chord };
  // Dense copy of the outline (the limb arc marked) for the truth.
  const size = Math.sqrt(shapeArea([p]));
  const dense = [], denseLimb = [];
  for (let k = 0; k < n; k++) {
    const a = p[k], b = p[(k + 1) % n], m = Math.max(1, Math.ceil(Math.hypot(b[0] - a[0], b[1] - a[1]) / (size / 400)));
    for (let s = 0; s < m; s++) { dense.push([a[0] + ((b[0] - a[0]) * s) / m, a[1] + ((b[1] - a[1]) * s) / m]); denseLimb.push(onArc(k) && (s === 0 || onArc((k + 1) % n))); }
  }
  const truth = (theta) => [pose(dense, (k) => denseLimb[k], cut, theta)];
  // The largest angle, from the wanted one down by 15° steps, whose poses stay simple.
  let theta = wanted;
  const simple = (th) => [0.25, 0.5, 0.75, 1].every((t) => !selfIntersects(pose(p, onArc, cut, t * th)));
  while (Math.abs(theta) > 30 && !simple((theta * Math.PI) / 180)) theta -= 15 * Math.sign(theta);
  const th = (theta * Math.PI) / 180;
  // Key B: the outline resampled to about 0.8 of A's count plus 7, start moved by 0.37 of the way round.
  const m = Math.round(0.8 * n) + 7;
  const bBase = resampleRing(p, m, 0.37);
  // Which resampled points are on the limb arc: nearest dense point's flag.
  const bLimb = bBase.map((q) => { let bi = 0, bd = Infinity; dense.forEach((r, k) => { const dd = Math.hypot(r[0] - q[0], r[1] - q[1]); if (dd < bd) { bd = dd; bi = k; } }); return denseLimb[bi]; });
  const B = pose(bBase, (k) => bLimb[k], cut, th);
  return { name: rel.replace(/\.json$/, ""), A: [p], B: [B], truth, theta, th, size };
}
{
  const puppets = [
    ["mpeg7/horse/horse-01.json", 120], ["mpeg7/deer/deer-01.json", -120], ["mpeg7/camel/camel-01.json", 90],
    ["mpeg7/elephant/elephant-01.json", -90], ["mpeg7/lizzard/lizzard-01.json", 120], ["mpeg7/octopus/octopus-01.json", -120],
    ["mpeg7/chicken/chicken-01.json", 90], ["kimia99/figure/figure-01.json", 120],
  ];
  const ts = [0.25, 0.5, 0.75];
  const rows = [], sums = METHODS.map(() => [[], [], []]);
  let floor = 0;
  for (const [rel, wanted] of puppets) {
    const pup = safe(() => makePuppet(rel, wanted));
    if (!pup) continue;
    floor = Math.max(floor, (100 * hausdorff(pup.B, pup.truth(pup.th), pup.size / 500)) / pup.size);
    const truths = ts.map((t) => pup.truth(t * pup.th));
    const row = [pup.name, `${pup.A[0].length} / ${pup.B[0].length}`, `${pup.theta}°`];
    METHODS.forEach(([, f], k) => {
      const frames = safe(() => f(pup.A, pup.B, ts));
      const errs = frames ? frames.map((fr, q) => (100 * hausdorff(fr, truths[q], pup.size / 500)) / pup.size) : ts.map(() => NaN);
      const ious = frames ? frames.map((fr, q) => iou(fr, truths[q])) : ts.map(() => NaN);
      row.push(`${fmt(errs[1], 1)} / ${fmt(Math.max(...errs), 1)} / ${fmt(Math.min(...ious), 3)}`);
      sums[k][0].push(errs[1]); sums[k][1].push(Math.max(...errs)); sums[k][2].push(Math.min(...ious));
    });
    rows.push(row);
  }
  rows.push(["**mean**", "", "", ...sums.map(([a, b, c]) => `**${fmt(mean(a), 1)} / ${fmt(mean(b), 1)} / ${fmt(mean(c), 3)}**`)]);
  say("### Puppets: one limb of a real silhouette turned");
  say();
  say("Silhouettes from `../shared/data/silhouettes` (MPEG-7, Kimia; research data, read at run time,");
  say("not in the repo). The limb is the narrowest neck that cuts off 8–35 % of the perimeter (chord");
  say("inside the shape, least chord ÷ arc length); its points turn about the chord's midpoint by a");
  say("fraction of θ ramped by smoothstep over a band of half the chord's length beyond the cut. The");
  say("truth at t is the same construction at t·θ (on the outline densified to √area/400). θ is");
  say("the wanted angle, reduced by 15° steps until the poses at t = 0.25, 0.5, 0.75, 1 do not");
  say("cross themselves. Key A: the silhouette's vertices; key B: the outline resampled evenly to");
  say("0.8·n + 7 points starting 37 % of the way round, then posed. Cells: **Hausdorff at t = 0.5 /");
  say("largest over t = 0.25, 0.5, 0.75, in % of √area of A / smallest IoU with the truth** (even-odd");
  say("fill, 400-pixel grid over both shapes' bounding box). Resampling alone puts key B within");
  say(`${fmt(floor)} % of its truth (the floor of the distance).`);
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
{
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
{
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
