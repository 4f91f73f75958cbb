#!/usr/bin/env bash
# What a user gets with no options, against the peers: `shapeblend blend A B` (defaults),
# `--method linear`, the paper's hand settings where the correspondence is known, flubber
# 0.4.2 and GSAP MorphSVG 3.15 (default type and rotational; MorphSVGPlugin ships in the npm
# package `gsap`, run in Node on a jsdom <path>). Installs the peers from the npm registry into
# a temporary folder (nothing of them is kept in the repo), writes the articulated cases
# (`examples/default_cases.rs`), reads the silhouettes from ../shared/data/silhouettes (or
# $SILHOUETTES), and prints the markdown tables of BENCHMARKS.md's `## Defaults against peers`.
#
# Usage: scripts/peer-defaults.sh [path/to/shapeblend]
#   (default: builds and uses target/release/shapeblend; needs cargo, node and npm)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -ge 1 ]; then
  bin="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
else
  cargo build -q --release -p shapeblend-cli
  bin="$PWD/target/release/shapeblend"
fi
silhouettes="${SILHOUETTES:-$PWD/../shared/data/silhouettes}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
npm install --silent --no-audit --no-fund --prefix "$work" flubber@0.4.2 gsap@3.15 jsdom >/dev/null
cargo run -q --release -p shapeblend --example default_cases -- "$work/cases.json"
node scripts/peer-defaults.mjs "$work" "$bin" "$work/cases.json" "$silhouettes" \
  crates/shapeblend/tests/data/kimia-landmarks.json "$work/runs"
