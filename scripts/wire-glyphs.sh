#!/usr/bin/env bash
# The wire with an extra row on real glyphs: every ordered pair of 36 glyphs of Inter (a–z, A,
# B, E, K, M, R, S, 2, 5, 8; 1 260 pairs) blended with `--keep-area --frames 11`, defaults
# otherwise. Prints how many pairs fail (the wire does not converge at some frame), each with
# its message, and in how many some frame folds (a closed edge length not positive).
#
# Usage: scripts/wire-glyphs.sh [path/to/shapeblend]   (default: target/release/shapeblend)
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-target/release/shapeblend}"
font=crates/shapeblend-io/tests/data/Inter.var.ttf
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
glyphs="a b c d e f g h i j k l m n o p q r s t u v w x y z A B E K M R S 2 5 8"
failed=0 total=0 folds=0
for x in $glyphs; do
  for y in $glyphs; do
    [ "$x" = "$y" ] && continue
    total=$((total + 1))
    if ! "$bin" blend "$font#$x" "$font#$y" --keep-area --frames 11 -o "$out/k.json" >"$out/log" 2>&1; then
      failed=$((failed + 1))
      echo "$x → $y: $(sed 's/.*Inter.var.ttf#.: //' "$out/log" | tail -1)"
    fi
    if grep -q fold "$out/log"; then folds=$((folds + 1)); fi
  done
done
echo "failed: $failed of $total pairs; a frame folds in $folds"
