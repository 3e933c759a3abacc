#!/usr/bin/env python3
"""Writes a small house mesh with two front windows of different sizes, for the picture in
docs/assets.md of each curtain hung in its own window (curtains.sizes, set by the house mesh
fit): an OBJ of boxes, walls and a chimney, and each window a frame of four bars standing out of
the front wall (window_small 1 x 1 and window_big 3 x 2.4 outside, mesh units), so that the
curtain hung at the frame's middle shows through it. The windows' sizes are those of
tests/app/house_mesh_test.cpp's kTwoWindowHouse.

    python3 -B tools/two_window_house.py /tmp/two_windows.obj
"""
import sys

BAR = 0.08  # frame bar width


def frame(lo, hi):
    """The four bars of a window frame filling the box lo..hi (its opening in the middle)."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    return [((x0, y1 - BAR, z0), (x1, y1, z1)), ((x0, y0, z0), (x1, y0 + BAR, z1)),
            ((x0, y0, z0), (x0 + BAR, y1, z1)), ((x1 - BAR, y0, z0), (x1, y1, z1))]


PARTS = [
    ("walls", [((-4, 0, -3), (4, 4, 2.9))]),
    ("Chimney", [((1, 4, 0), (2, 6, 1))]),
    ("window_small", frame((-3.5, 2, 2.9), (-2.5, 3, 3.1))),
    ("window_big", frame((0.5, 0.8, 2.9), (3.5, 3.2, 3.1))),
]
# The 12 triangles of a box whose corner i has x, y, z from bits 0, 1, 2, wound outward.
FACES = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
         (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: two_window_house.py OUT.obj")
    lines, base = [], 1
    for name, boxes in PARTS:
        lines.append(f"o {name}")
        for lo, hi in boxes:
            for i in range(8):
                p = [hi[a] if i >> a & 1 else lo[a] for a in range(3)]
                lines.append("v {} {} {}".format(*p))
            lines += [f"f {base + a} {base + b} {base + c}" for a, b, c in FACES]
            base += 8
    with open(sys.argv[1], "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
