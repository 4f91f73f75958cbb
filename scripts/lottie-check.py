#!/usr/bin/env python3
"""Lottie out, checked with a real Lottie consumer: the Python `lottie` package (0.7.1, PyPI,
`scripts/requirements-lottie.txt`) loads the file that `shapeblend blend ... -o x.lottie.json`
writes and renders frames of it to SVG; each rendered frame's filled area and vertices must
match the frame that `shapeblend` computed (its JSON frames, moved and scaled onto the Lottie
canvas: the scale and offset are read off two vertices of frame 0, and every vertex of every
frame checked must follow them).

Chosen over lottie-web in headless Chromium because it needs no browser (only PyPI, which the
CI machine reaches), and it parses the Bodymovin schema independently of this project.

Usage: scripts/lottie-check.py path/to/shapeblend   (exit 1 on a mismatch)
"""
import io
import json
import os
import re
import subprocess
import sys
import tempfile

from lottie.exporters.svg import export_svg
from lottie.importers.core import import_lottie

BIN = sys.argv[1] if len(sys.argv) > 1 else "target/release/shapeblend"
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MDI = os.path.join(ROOT, "crates/shapeblend-cli/assets/mdi")
CASES = [
    # Three keys (the README's motion through keys), and a pair with a hole-free icon.
    ["human-handsdown.svg", "human-greeting.svg", "human-handsup.svg"],
    ["walk.svg", "run.svg"],
]


def area(points):
    n = len(points)
    return 0.5 * sum(
        points[i][0] * points[(i + 1) % n][1] - points[(i + 1) % n][0] * points[i][1]
        for i in range(n)
    )


def rendered_contours(svg_text):
    """The vertices of every path of the rendered SVG (Lottie's straight edges come out as
    cubics whose control points are their ends), with the groups' translations applied."""
    out = []
    for m in re.finditer(r'<path d="([^"]*)"', svg_text):
        for sub in m.group(1).split("M")[1:]:
            nums = [float(x) for x in re.findall(r"-?\d+(?:\.\d+)?(?:e-?\d+)?", sub)]
            # x y, then C c1 c2 p per edge (6 numbers): the end points.
            pts = [(nums[0], nums[1])]
            for k in range(2, len(nums) - 5, 6):
                pts.append((nums[k + 4], nums[k + 5]))
            if len(pts) > 1 and pts[-1] == pts[0]:
                pts.pop()
            out.append(pts)
    for t in re.findall(r'transform="matrix\(([^)]*)\)"', svg_text):
        a, b, c, d, e, f = (float(x) for x in t.split(","))
        if (a, b, c, d, e, f) != (1.0, 0.0, 0.0, 1.0, 0.0, 0.0):
            sys.exit(f"unexpected transform {t}: the check reads untransformed paths")
    return out


def main():
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        for keys in CASES:
            args = [os.path.join(MDI, k) for k in keys] + ["--frames", "13"]
            lot = os.path.join(tmp, "x.lottie.json")
            frames = os.path.join(tmp, "x.json")
            for out in (lot, frames):
                subprocess.run([BIN, "blend", *args, "-o", out], check=True, capture_output=True)
            computed = json.load(open(frames))["frames"]
            animation = import_lottie(lot)
            assert animation.out_point == len(computed), (animation.out_point, len(computed))
            for k in (0, 3, 6, 9, 12):
                buf = io.StringIO()
                export_svg(animation, buf, k)
                got = rendered_contours(buf.getvalue())
                want = computed[k]["contours"]
                if len(got) != len(want):
                    print(f"{keys} frame {k}: {len(got)} paths rendered, {len(want)} computed")
                    failures += 1
                    continue
                # The canvas: the computed frame moved and scaled (p ↦ s·p + o); s and o from
                # two far-apart vertices, then every vertex must follow.
                (p0, p1) = (want[0][0], max(want[0], key=lambda q: abs(q[0] - want[0][0][0]) + abs(q[1] - want[0][0][1])))
                i1 = want[0].index(p1)
                (g0, g1) = (got[0][0], got[0][i1])
                s = ((g1[0] - g0[0]) ** 2 + (g1[1] - g0[1]) ** 2) ** 0.5 / (
                    (p1[0] - p0[0]) ** 2 + (p1[1] - p0[1]) ** 2
                ) ** 0.5
                ox, oy = g0[0] - s * p0[0], g0[1] - s * p0[1]
                a_got = sum(abs(area(c)) for c in got)
                a_want = s * s * sum(abs(area(c)) for c in want)
                worst = max(
                    max(abs(s * p[0] + ox - q[0]), abs(s * p[1] + oy - q[1]))
                    for g, w in zip(got, want)
                    for p, q in zip(w, g)
                )
                rel = abs(a_got - a_want) / a_want
                ok = rel < 1e-9 and worst < 1e-9 * max(animation.width, animation.height)
                print(
                    f"{' -> '.join(keys)} frame {k}: area {a_got:.3f} rendered, {a_want:.3f} computed (scaled by {s:.4f})"
                    f" (relative difference {rel:.1e}), largest vertex difference {worst:.1e}"
                    f" {'ok' if ok else 'MISMATCH'}"
                )
                failures += not ok
    if failures:
        sys.exit(f"{failures} frame(s) differ")


main()
