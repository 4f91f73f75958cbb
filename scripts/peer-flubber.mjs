// Measure flubber (installed by scripts/peer-flubber.sh into a temporary folder) on the
// inputs that shapeblend exports: frames per second on the timing limbs, as points and as
// SVG path strings, and the error on the articulated benchmark cases, with the same measure
// as shapeblend's `metrics::truth_error` (largest vertex distance after aligning area
// centroids, relative to the limb length). flubber may rotate the start vertex of one key
// (it picks the offset with the least sum of squared distances), so its frames are compared
// with the truth at the cyclic shift that fits best — a choice in flubber's favour.
//
// Usage: node peer-flubber.mjs FLUBBER_DIR CASES.json TIMING_DIR [SHAPEBLEND_BENCH.json]
// prints JSON, or markdown tables beside shapeblend's figures when the bench JSON is given.
import { createRequire } from "node:module";
import { readFileSync } from "node:fs";
import { join } from "node:path";

const [flubberDir, casesPath, timingDir, benchPath] = process.argv.slice(2);
const require = createRequire(join(flubberDir, "package.json"));
const flubber = require("flubber");

function centroid(p) {
  const n = p.length;
  let mx = 0, my = 0;
  for (const q of p) { mx += q[0]; my += q[1]; }
  mx /= n; my /= n;
  let a2 = 0, cx = 0, cy = 0, per = 0;
  for (let i = 0; i < n; i++) {
    const [px, py] = [p[i][0] - mx, p[i][1] - my];
    const [qx, qy] = [p[(i + 1) % n][0] - mx, p[(i + 1) % n][1] - my];
    const c = px * qy - py * qx;
    a2 += c; cx += (px + qx) * c; cy += (py + qy) * c;
    per += Math.hypot(qx - px, qy - py);
  }
  const area = a2 / 2;
  if (!(Math.abs(area) > 1e-14 * per * per)) return [mx, my];
  return [mx + cx / (6 * area), my + cy / (6 * area)];
}

// Largest vertex distance after aligning centroids, at the best cyclic shift and direction
// (or vertex by vertex when `anyShift` is false, exactly as shapeblend measures).
function truthError(points, truth, reference, anyShift = true) {
  const n = truth.length;
  if (points.length !== n) return NaN;
  const [cx, cy] = centroid(points);
  const [tx, ty] = centroid(truth);
  let best = Infinity;
  for (const dir of anyShift ? [1, -1] : [1]) {
    for (let s = 0; s < (anyShift ? n : 1); s++) {
      let worst = 0;
      for (let i = 0; i < n && worst < best; i++) {
        const p = points[(((dir * i + s) % n) + n) % n];
        worst = Math.max(worst, Math.hypot(p[0] - cx - (truth[i][0] - tx), p[1] - cy - (truth[i][1] - ty)));
      }
      best = Math.min(best, worst);
    }
  }
  return best / reference;
}

function timeFrames(interp, n) {
  const ts = Array.from({ length: 101 }, (_, k) => k / 100);
  let sink = 0;
  for (const t of ts) sink += interp(t).length; // warm up
  let reps = 1, elapsed = 0;
  for (;;) {
    const start = process.hrtime.bigint();
    for (let r = 0; r < reps; r++) for (const t of ts) sink += interp(t).length;
    elapsed = Number(process.hrtime.bigint() - start) / 1e9;
    if (elapsed > 0.5) break;
    reps *= 2;
  }
  // Fastest of five runs of `reps`, as shapeblend bench takes the fastest batch.
  let best = elapsed;
  for (let k = 0; k < 4; k++) {
    const start = process.hrtime.bigint();
    for (let r = 0; r < reps; r++) for (const t of ts) sink += interp(t).length;
    best = Math.min(best, Number(process.hrtime.bigint() - start) / 1e9);
  }
  const perFrame = best / (reps * ts.length);
  return { fps: 1 / perFrame, nsPerVertex: 1e9 * perFrame / n, sink };
}

const out = { timing: [], cases: [] };
for (const n of [230, 10000]) {
  const { a, b } = JSON.parse(readFileSync(join(timingDir, `timing-${n}.json`), "utf8"));
  const points = flubber.interpolate(a, b, { string: false });
  const strings = flubber.interpolate(a, b);
  const p = timeFrames(points, a.length);
  const s = timeFrames(strings, a.length);
  out.timing.push({ n: a.length, points_fps: p.fps, points_ns_per_vertex: p.nsPerVertex,
                    string_fps: s.fps, string_ns_per_vertex: s.nsPerVertex });
}
const cases = JSON.parse(readFileSync(casesPath, "utf8"));
const frames = cases.frames;
for (const c of cases.cases) {
  const interp = flubber.interpolate(c.a, c.b, { string: false });
  let error = 0;
  for (let k = 0; k < frames; k++) {
    const t = frames > 1 ? k / (frames - 1) : 0;
    error = Math.max(error, truthError(interp(t), c.truth[k], c.reference));
  }
  // The same measure on plain linear paths without flubber's rotation: this must reproduce
  // shapeblend's own "linear" column, which checks that the two measures agree.
  let linear = 0;
  for (let k = 0; k < frames; k++) {
    const t = frames > 1 ? k / (frames - 1) : 0;
    const pts = c.a.map((p, i) => [p[0] + t * (c.b[i][0] - p[0]), p[1] + t * (c.b[i][1] - p[1])]);
    linear = Math.max(linear, truthError(pts, c.truth[k], c.reference, false));
  }
  out.cases.push({ name: c.name, error, linear_check: linear, shapeblend: c.shapeblend });
}
if (!benchPath) {
  console.log(JSON.stringify(out));
} else {
  const bench = JSON.parse(readFileSync(benchPath, "utf8")).results;
  const f = (x, d = 1) => (Number.isFinite(x) ? x.toFixed(d) : "–");
  const lines = [];
  lines.push("| vertices | flubber points ns/v (fps) | flubber string ns/v (fps) | shapeblend linear ns/v | shapeblend edges ns/v (fps) | edges sequence ns/v | flubber points ÷ edges | flubber string ÷ edges |");
  lines.push("|---|---|---|---|---|---|---|---|");
  for (const r of out.timing) {
    const s = bench.find((b) => b.n === r.n) || {};
    const e = s.edges_ns_per_vertex;
    lines.push(`| ${r.n} | ${f(r.points_ns_per_vertex)} (${f(r.points_fps, 0)}) | ${f(r.string_ns_per_vertex)} (${f(r.string_fps, 0)}) | ${f(s.linear_ns_per_vertex, 2)} | ${f(e, 2)} (${f(1e9 / (e * r.n), 0)}) | ${f(s.edges_sequence_ns_per_vertex, 2)} | ${f(r.points_ns_per_vertex / e)}× | ${f(r.string_ns_per_vertex / e)}× |`);
  }
  const big = out.timing[out.timing.length - 1];
  const ownBench = bench.find((b) => b.n === big.n) || {};
  lines.push("");
  lines.push(`Goal ≥ 10× faster per vertex than flubber, at ${big.n} vertices: ` +
    `${f(big.points_ns_per_vertex / ownBench.edges_ns_per_vertex)}× against its points and ` +
    `${f(big.string_ns_per_vertex / ownBench.edges_ns_per_vertex)}× against its strings in this run ` +
    `(against the figures measured earlier on this machine, 45 and 430 ns/vertex: ` +
    `${f(45 / ownBench.edges_ns_per_vertex)}× and ${f(430 / ownBench.edges_ns_per_vertex)}×).`);
  lines.push("");
  const own = out.cases.length ? Object.keys(out.cases[0].shapeblend || {}) : [];
  lines.push(`| case | flubber error % | linear paths (same measure, in JS) % |${own.map((m) => ` shapeblend ${m} % |`).join("")}`);
  lines.push(`|---|---|---|${own.map(() => "---|").join("")}`);
  for (const c of out.cases) {
    const mine = c.shapeblend || {};
    lines.push(`| ${c.name} | ${f(100 * c.error, 3)} | ${f(100 * c.linear_check, 3)} |${own.map((m) => ` ${f(100 * mine[m], 3)} |`).join("")}`);
  }
  console.log(lines.join("\n"));
}
