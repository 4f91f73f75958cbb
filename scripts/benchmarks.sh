#!/usr/bin/env bash
# Regenerate the `## Quality`, `## Speed` and `## Defaults against peers` sections of
# BENCHMARKS.md (other sections are left as they are): the articulated benchmark table,
# `shapeblend bench`, the flubber comparison of scripts/peer-flubber.sh, and the CLI's
# defaults against the peers (scripts/peer-defaults.sh), with the machine they ran on.
#
# Usage: scripts/benchmarks.sh   (release builds; takes a few minutes)
#        scripts/benchmarks.sh --defaults-only [path/to/shapeblend]
#          (only `## Defaults against peers`, with that binary; default: a release build)
set -euo pipefail
cd "$(dirname "$0")/.."
only=""
defaults_bin="$PWD/target/release/shapeblend"
if [ "${1:-}" = "--defaults-only" ]; then
  only=defaults
  if [ -n "${2:-}" ]; then
    defaults_bin="$(cd "$(dirname "$2")" && pwd)/$(basename "$2")"
  else
    cargo build -q --release -p shapeblend-cli
  fi
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
sizes=230,1000,10000,100000,1000000,3000000
machine="$(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(date -u +%Y-%m-%d), load average $(cut -d' ' -f1 /proc/loadavg) at the start (the machine is shared)"
if [ -z "$only" ]; then
{
  echo "## Quality"
  echo
  echo "Articulated limbs (\`crates/shapeblend/examples/quality_table.rs\`): two poses of a chain of"
  echo "rigid segments; the true in-between at \`t\` is the outline of the pose with interpolated base"
  echo "direction and joint bends. 21 evenly spaced frames per case. **error**: the largest distance"
  echo "between corresponding vertices after aligning area centroids (rotation not aligned), in % of"
  echo "the limb's total segment length, largest over the frames; **area**: largest relative change of"
  echo "area against the truth at the same \`t\`; **folded**: frames with a self-intersection (exact"
  echo "predicates); **non-monotonic**: vertices whose turning angle is not monotone over the frames"
  echo "(tolerance 1e-7 rad)."
  echo
  echo "Regenerate: \`scripts/benchmarks.sh\` (this section alone:"
  echo "\`cargo run --release -p shapeblend --example quality_table\`). Machine: $machine."
  echo
  cargo run -q --release -p shapeblend --example quality_table >"$work/tables.md"
  sed -n '1,/^$/p' "$work/tables.md"
  echo "Real pairs (second table): MPEG-7 horses and the Kimia human figure (copies in"
  echo "\`crates/shapeblend/tests/data\`), matched by least-work correspondence (\`shapeblend::correspond\`,"
  echo "default options), 21 frames. There is no true in-between, so: **folded** frames, largest"
  echo "**area** change from the interpolated area \`(1 − t)·A_A + t·A_B\` (in %), largest relative"
  echo "**length change** against eq. 5 (in %), and **non-monotonic** angles. Without a truth"
  echo "these say where a method is in trouble, not which in-between is right."
  echo
  sed -n '/^$/,$p' "$work/tables.md" | sed '1d'
  echo
} >"$work/quality.md"
{
  echo "## Speed"
  echo
  echo "One frame at t = 0.37, in process, into reused buffers (\`shapeblend bench\`), per vertex:"
  echo "batches of ≥ 2 ms of every method in turn, 32 rounds that cycle through eight placements of"
  echo "the output within a 4 KiB page, fastest batch of each; the *slowest placement* column is the"
  echo "linear floor at its worst placement (see below). Keys: \`articulated::timing_limb\` (3"
  echo "segments, round caps). The ratio is to the linear floor of the same run; *sequence* is one"
  echo "frame of a 101-frame \`Blend::sequence\` (directions turned by a complex multiplication per"
  echo "edge instead of a sine and a cosine, inside the previous frame's walk). *P₀* columns: the"
  echo "edge tweak anchored at vertex 0, the paper's anchor (CLI: \`--anchor vertex:0\`;"
  echo "\`Anchor::Vertex(0)\`), whose translation is known before the walk. Edge-tweak frames run"
  echo "in the eight-lane kernel (\`crates/shapeblend/src/closure/lanes.rs\`, compiled for AVX-512,"
  echo "AVX2 + FMA and the baseline, chosen at run time; this machine takes AVX-512). Machine:"
  echo "$machine."
  echo
  echo "Regenerate: \`cargo run --release -p shapeblend-cli -- bench --sizes $sizes\` (criterion:"
  echo "\`cargo bench -p shapeblend --bench blend\`)."
  echo
  cargo run -q --release -p shapeblend-cli -- bench --sizes "$sizes" --json >"$work/bench.json"
  node - "$work/bench.json" <<'JS'
const rows = JSON.parse(require("fs").readFileSync(process.argv[2], "utf8")).results;
const f = (x, d = 2) => (Number.isFinite(x) ? x.toFixed(d) : "–");
const wire = rows.some((r) => "wire_ns_per_vertex" in r);
console.log(`| vertices | linear ns/v | linear, slowest placement | edges ns/v | edges ÷ linear | sequence ns/v | sequence ÷ linear | P₀: edges ns/v | P₀: edges ÷ linear | P₀: sequence ns/v | P₀: sequence ÷ linear |${wire ? " wire ns/v | wire ÷ linear |" : ""}`);
console.log(`|---|---|---|---|---|---|---|---|---|---|---|${wire ? "---|---|" : ""}`);
for (const r of rows) {
  console.log(`| ${r.n} | ${f(r.linear_ns_per_vertex)} | ${f(r.linear_slowest_placement_ns_per_vertex)} | ${f(r.edges_ns_per_vertex)} | ${f(r.edges_ratio, 1)}× | ${f(r.edges_sequence_ns_per_vertex)} | ${f(r.edges_sequence_ratio, 1)}× | ${f(r.edges_p0_ns_per_vertex)} | ${f(r.edges_p0_ratio, 1)}× | ${f(r.edges_p0_sequence_ns_per_vertex)} | ${f(r.edges_p0_sequence_ratio, 1)}× |${wire ? ` ${f(r.wire_ns_per_vertex)} | ${f(r.wire_ratio, 1)}× |` : ""}`);
}
const at = (n) => rows.reduce((b, r) => (Math.abs(r.n - n) < Math.abs(b.n - n) ? r : b));
const small = at(1e4), big = at(1e6), tiny = at(230);
console.log("");
const met = (x) => (x <= 3 ? "met" : "not met");
console.log(`Goals: edge-tweak frame ≤ 3× a linear frame at 10^4 vertices — measured ${f(small.edges_ratio)}× ` +
  `(${met(small.edges_ratio)}; ${f(small.edges_sequence_ratio)}× on the sequence path, ${met(small.edges_sequence_ratio)}) with the default anchor, the area centroid; ` +
  `${f(small.edges_p0_ratio)}× (${met(small.edges_p0_ratio)}; ${f(small.edges_p0_sequence_ratio)}× on the sequence path, ${met(small.edges_p0_sequence_ratio)}) with the paper's anchor P₀. Cost linear in n: edges ns/vertex ` +
  `${f(tiny.edges_ns_per_vertex)} at ${tiny.n}, ${f(small.edges_ns_per_vertex)} at ${small.n}, ` +
  `${f(big.edges_ns_per_vertex)} at ${big.n} (linear: ${f(tiny.linear_ns_per_vertex)}, ` +
  `${f(small.linear_ns_per_vertex)}, ${f(big.linear_ns_per_vertex)}).`);
JS
  echo
  echo "Until 2026-12-14 the floor at 10^4 vertices swung between 0.44 and 0.86 ns/vertex from run"
  echo "to run and from build to build, which was put down to the load of this shared machine. It"
  echo "was the address of the output: the linear frame alone, with its keys fixed and its output"
  echo "moved within a page, runs at 0.44 at most offsets and at 0.85 at a few (most likely 4K"
  echo "aliasing of loads with earlier stores), and the allocator's choice differed between"
  echo "builds. The bench now times every method at eight placements and reports the fastest; the"
  echo "*slowest placement* column shows the other. Five more runs of"
  echo "\`shapeblend bench --sizes 10000\`, a minute apart — linear ns/v, edges ns/v, edges ÷ linear,"
  echo "sequence ÷ linear, P₀: edges ÷ linear, P₀: sequence ÷ linear:"
  echo
  for k in 1 2 3 4 5; do
    [ "$k" = 1 ] || sleep 60
    cargo run -q --release -p shapeblend-cli -- bench --sizes 10000 --json
  done | node -e '
const lines = require("fs").readFileSync(0, "utf8").trim().split("\n");
const rows = lines.map((l) => JSON.parse(l).results[0]);
for (const r of rows) {
  console.log(`- ${r.linear_ns_per_vertex.toFixed(2)}, ${r.edges_ns_per_vertex.toFixed(2)}, ` +
    `${r.edges_ratio.toFixed(2)}×, ${r.edges_sequence_ratio.toFixed(2)}×, ` +
    `${r.edges_p0_ratio.toFixed(2)}×, ${r.edges_p0_sequence_ratio.toFixed(1)}×`);
}
const ratios = rows.map((r) => r.edges_ratio);
const floors = rows.map((r) => r.linear_ns_per_vertex);
console.log("");
const seq = rows.map((r) => r.edges_sequence_ratio);
const p0 = rows.map((r) => r.edges_p0_ratio);
console.log(`Over these runs edges ÷ linear is ${Math.min(...ratios).toFixed(2)}–${Math.max(...ratios).toFixed(2)}× ` +
  `and sequence ÷ linear ${Math.min(...seq).toFixed(2)}–${Math.max(...seq).toFixed(2)}× ` +
  `(P₀: ${Math.min(...p0).toFixed(2)}–${Math.max(...p0).toFixed(2)}×), ` +
  `with the floor at ${Math.min(...floors).toFixed(2)}–${Math.max(...floors).toFixed(2)} ns/vertex.`);
'
  echo
  echo "Where the time goes (by count of what each pass reads and writes, \`perf record\` of"
  echo "\`examples/wire_profile edges\`, and \`llvm-mca\` of the AVX-512 loops): a linear frame moves"
  echo "48 bytes per vertex (two key points in, one out) and does almost no arithmetic. An"
  echo "edge-tweak frame needs the closure's sums (eq. 9–14) over every edge before it can walk"
  echo "(eq. 18), and its area centroid before it can be placed (section 3). A frame alone (the"
  echo "timed one) near one of the up to four reference times kept with the keys takes the sums"
  echo "from power series in \`t − t_r\` kept with the reference (\`SumSeries\` in \`lanes.rs\`; a few"
  echo "hundred operations whatever n), so its first pass only turns the reference's directions"
  echo "by at most π/4 (a sine and cosine without range reduction, then a complex"
  echo "multiplication; 3 numbers in, 2 out per edge, 40 B). The walk (56 B: lengths, weight and"
  echo "direction in, the point out; with the anchor P₀, 45 vector instructions per 8 edges, 14 of"
  echo "them shuffles and 8 stores for writing the points; \`llvm-mca\` puts it at 18 cycles, bound"
  echo "by ports 0 and 5) then writes every vertex in place: with P₀ by the known translation, and"
  echo "with the area centroid by a predicted centroid (\`CentroidPredictor\`: Chebyshev"
  echo "interpolation over the reference's interval, built from 16 frames once 32 frames have used"
  echo "it), checked against the centroid of the walk's own moments (within 3·10⁻¹⁴ of the size,"
  echo "else the frame is computed again in three passes). So a frame alone is two passes, 96 B"
  echo "per vertex, twice the floor's traffic, with either anchor. A frame of a sequence makes"
  echo "two passes of another kind: the walk also turns the directions ahead and sums the next"
  echo "frame (88 B), and with the area centroid a translation follows (32 B); with P₀ it does not."
  echo "Frames beyond the references' reach (far outside [0, 1], or rings of more than 24 576"
  echo "edges) sum in the first pass (56 B) and translate in a third."
  echo "The kernel's arrays start at staggered offsets within a page (\`PageSlot\`), so no pass"
  echo "loses time to 4K aliasing between its own arrays whatever the allocator does (that cost up"
  echo "to 10 % of a sequence frame before). Beyond the 2 MB L2 every method is bound by memory,"
  echo "and the ratios fall below the ratios of bytes moved: at 10^6 vertices a P₀ sequence frame,"
  echo "88 B per vertex, took less time than a linear frame, 48 B (the plain lerp loop draws less"
  echo "of this machine's memory bandwidth than the kernel's vector loops; measured, not"
  echo "profiled). The cost per vertex rises with n for every method (the cache hierarchy); the"
  echo "algorithm is O(n) (no step is more than a pass)."
  echo
  echo "### Peer: flubber 0.4.2"
  echo
  echo "\`scripts/peer-flubber.sh\` (installs flubber from the npm registry into a temporary folder;"
  echo "node $(node --version)): frames per second of \`interpolate(a, b, {string: false})\` (points)"
  echo "and \`interpolate(a, b)\` (SVG path strings) on the same limbs, over t = 0, 0.01, …, 1, and its"
  echo "error on the articulated cases with the same measure (flubber may relabel the start vertex,"
  echo "so its frames are compared at the best cyclic shift — in its favour). The JS column of plain"
  echo "linear paths reproduces shapeblend's linear column, which checks the two measures agree."
  echo
  scripts/peer-flubber.sh
  echo
} >"$work/speed.md"
cargo build -q --release -p shapeblend-cli
fi
{
  echo "## Defaults against peers"
  echo
  echo "What a user gets with **no options** (\`shapeblend blend A.json B.json --t 0.25 --t 0.5 --t 0.75\`)"
  echo "against straight lines (\`--method linear\`, the same correspondence), the paper's hand"
  echo "settings where the vertex correspondence is known, flubber 0.4.2 (\`interpolate(a, b, {string:"
  echo "false})\`) and GSAP MorphSVG (npm \`gsap\` 3.15, MorphSVGPlugin, in Node on a jsdom \`<path>\`: a"
  echo "paused tween with \`ease: \"none\"\`, \`progress(t)\`, the \`d\` attribute read back; its default type"
  echo "and \`type: \"rotational\"\`, both with \`precision: 6\` instead of its 2 decimals). The keys are"
  echo "given as a user gives them: other vertex counts, other start vertices. Every method gets the same"
  echo "two rings; shapes are compared as outlines (MorphSVG's cubics flattened into 8 pieces each)."
  echo
  echo "Regenerate: \`scripts/peer-defaults.sh [path/to/shapeblend]\` (installs the peers into a"
  echo "temporary folder, writes the cases with \`cargo run --release -p shapeblend --example"
  echo "default_cases\`, runs \`scripts/peer-defaults.mjs\`; this section alone:"
  echo "\`scripts/benchmarks.sh --defaults-only [path/to/shapeblend]\`). This run: \`$("$defaults_bin" --version)\`"
  echo "(scripts at commit \`$(git rev-parse --short HEAD)\`), node $(node --version). Machine: $machine."
  echo
  scripts/peer-defaults.sh "$defaults_bin"
  echo "Peer notes. flubber takes one ring per shape (its \`interpolate\`; multi-contour shapes need"
  echo "\`separate\`/\`combine\`, not used here: every case is one ring); it adds points to the ring with"
  echo "fewer (and to edges longer than \`maxSegmentLength\`, 10 units) and picks the start offset with the"
  echo "least sum of squared distances, so its frame at t = 0 is already a resampled, rotated A."
  echo "MorphSVG converts every segment to a cubic, subdivides the path with fewer points, moves the"
  echo "start point (its output at progress 0 starts elsewhere than A), pairs several subpaths by its"
  echo "\`map\` option (not exercised: one ring each here); at progress exactly 1 it writes B's own"
  echo "string back (hence 1 − 10⁻⁶ for the correspondence). \`rotational\` changes the paths, not the"
  echo "point correspondence, so its landmark errors equal the default type's. A new \`gsap.to\` starts"
  echo "from the \`d\` the element has, so the harness resets \`d\` to A before each tween."
  echo
} >"$work/defaults.md"
touch BENCHMARKS.md
node - "$work" <<'JS'
const fs = require("fs");
const path = require("path");
const dir = process.argv[2];
let text = fs.readFileSync("BENCHMARKS.md", "utf8");
if (!text.trim()) text = "# Benchmarks\n\n";
for (const [title, file] of [["## Quality", "quality.md"], ["## Speed", "speed.md"], ["## Defaults against peers", "defaults.md"]]) {
  if (!fs.existsSync(path.join(dir, file))) continue;
  const body = fs.readFileSync(path.join(dir, file), "utf8");
  const start = text.search(new RegExp(`^${title}\\s*$`, "m"));
  if (start < 0) {
    text = text.replace(/\n*$/, "\n\n") + body;
    continue;
  }
  const rest = text.slice(start + title.length);
  const next = rest.search(/^## /m);
  const end = next < 0 ? text.length : start + title.length + next;
  text = text.slice(0, start) + body + (next < 0 ? "" : "\n") + text.slice(end).replace(/^\n+/, "");
}
fs.writeFileSync("BENCHMARKS.md", text.replace(/\n{3,}/g, "\n\n"));
JS
echo "BENCHMARKS.md: $( [ -n "$only" ] && echo "## Defaults against peers" || echo "## Quality, ## Speed and ## Defaults against peers") regenerated"
