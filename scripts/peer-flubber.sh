#!/usr/bin/env bash
# Peer comparison with flubber 0.4.2 (linear vertex paths with resampling and a best start
# vertex), in one run: installs flubber from the npm registry into a temporary folder (nothing
# of flubber is kept in the repo), exports the articulated benchmark cases and the timing limbs
# from shapeblend, measures flubber's frames per second (points and SVG path strings) and its
# error against the true in-betweens, and prints markdown tables beside shapeblend's own
# figures (`shapeblend bench` on the same limbs, in the same run).
#
# Usage: scripts/peer-flubber.sh   (needs cargo, node and npm; writes only to a temp folder)
set -euo pipefail
cd "$(dirname "$0")/.."
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
npm install --silent --no-audit --no-fund --prefix "$work" flubber@0.4.2 >/dev/null
cargo run -q --release -p shapeblend --example quality_table -- \
  --export "$work/cases.json" --export-timing "$work" >/dev/null
cargo run -q --release -p shapeblend-cli -- bench --sizes 230,10000 --json >"$work/bench.json"
node scripts/peer-flubber.mjs "$work" "$work/cases.json" "$work" "$work/bench.json"
