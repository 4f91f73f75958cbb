#!/usr/bin/env python3
"""Writes the seeds of the `correspond` fuzz target into seeds/correspond/ (layout: the doc
comment of fuzz_targets/correspond.rs). Run from anywhere: python3 fuzz/seeds/correspond.py"""
import math
import os
import struct

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "correspond")
os.makedirs(out, exist_ok=True)

RAW, GRID, SCALED, GENERATED = 0, 1, 2, 3


def head(what, coords, options=0, m=0, n=0, pins=0, extra=0):
    return bytes([what | coords << 3, options, m, n, pins, extra])


def grid(points):
    return b"".join(struct.pack("<bb", x, y) for x, y in points)


def raw(points):
    return b"".join(struct.pack("<dd", x, y) for x, y in points)


def pins(pairs):
    return b"".join(struct.pack("<HH", i, j) for i, j in pairs)


square = [(0, 0), (10, 0), (10, 10), (0, 10)]
# The same square starting at another corner, with two extra vertices on one side.
square6 = [(10, 0), (10, 3), (10, 7), (10, 10), (0, 10), (0, 0)]
# An octagon-ish square with midpoints, and a kite.
dense = [(0, 0), (5, 0), (10, 0), (10, 5), (10, 10), (5, 10), (0, 10), (0, 5)]
kite = [(0, -8), (6, 0), (0, 12), (-6, 0), (-3, -4)]
circle = [(round(40 * math.cos(k * math.tau / 40)), round(40 * math.sin(k * math.tau / 40)))
          for k in range(40)]

seeds = {
    "squares": head(0, GRID, 0, 4, 6) + grid(square) + grid(square6),
    # Exhaustive search, turning-angle bending in radians, the second key clockwise.
    "turning": head(1, GRID, 1 | 4 | 8, 4, 6) + grid(square) + grid(square6[::-1]),
    # Simplification (tolerance 1.0) and two pins.
    "pinned": head(2, GRID, 64, 8, 5, 2) + bytes([5]) + pins([(0, 0), (4, 2)])
    + grid(dense) + grid(kite),
    # The grid squares scaled by 1e-150 (i8 coordinates times a raw f64).
    "tiny": head(0, SCALED, 0, 4, 6) + struct.pack("<d", 1e-150) + grid(square) + grid(square6),
    # Generated rings of 200 and 300 vertices (the banded fast search); of 1510 and 400 (coarse
    # to fine); of 300 and 1505 with a pin (a banded pinned piece).
    "generated-small": head(0, GENERATED, 0, 100, 150) + bytes([0, 0, 140, 0, 40, 0, 64, 1])
    + bytes([5, 250, 150, 90, 200, 30, 33, 7]),
    "generated": head(0, GENERATED, 0, 20, 200, 0, 1) + bytes([0, 0, 140, 0, 40, 0, 64, 1])
    + bytes([5, 250, 150, 90, 200, 30, 33, 7]),
    "generated-pin": head(1, GENERATED, 0, 150, 15, 1, 3) + pins([(5, 7)])
    + bytes([0, 0, 140, 0, 40, 0, 64, 1]) + bytes([5, 250, 150, 90, 200, 30, 33, 7]),
    # Contours by area: a square and a small one beside it, against a kite with a hole (the
    # small square shrinks, the hole grows).
    "contours": head(3, GRID, 0, 1, 2) + bytes([4, 4, 5, 4])
    + grid(square) + grid([(20, 0), (22, 0), (22, 2), (20, 2)])
    + grid([(x * 3, y * 3) for x, y in kite]) + grid([(2, 2), (2, 6), (6, 6), (6, 2)]),
    "open": head(4, RAW, 0, 3, 4) + raw([(0, 0), (1, 0), (1, 2)])
    + raw([(0, 0), (0.5, 0.5), (2, 0.5), (3, 3)]),
    "index": head(5, RAW, 0, 4, 4) + raw([(0, 0), (3, 0), (3, 2), (0, 1)])
    + raw([(1, 1), (4, 1.5), (3.5, 3), (1, 2.5)]),
    "simplify": head(6, GRID, 64, 40, 0, 2) + bytes([4]) + pins([(3, 0), (17, 0)]) + grid(circle),
    # Work constants k_s = 2, e_s = 3, c_s = 0.25, k_b = 10, e_b = 1.5, m_b = 1, p_b = 1000.
    "corner": head(7, RAW, 32, 4, 0) + bytes([4, 3, 9, 5, 1, 3, 6])
    + raw([(1, 0), (0, 1), (-0.2, 3), (1, 0.1)]),
}
for name, data in seeds.items():
    with open(os.path.join(out, name), "wb") as f:
        f.write(data)
    print(name, len(data))
