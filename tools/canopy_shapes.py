#!/usr/bin/env python3
"""Writes the canopy shapes (closed meshes for `[canopy] shape`, docs/canopy.md) to
assets/meshes/canopy/:

    python3 tools/canopy_shapes.py [--out DIR]

  ellipsoid.obj  semi-axes 1.3 x 0.8 x 1.0 (x, y up, z): wider than tall
  box.obj        1.4 x 0.9 x 1.0, twelve triangles
  heart.obj      the classic heart surface (x^2 + 9/4 z^2 + y^2 - 1)^3 - x^2 y^3 - 9/80 z^2 y^3 = 0,
                 y up, its point down
  cloud.obj      the film's canopy: a rounded mass 1.0 x 0.62 x 0.8, flatter underneath, with
                 a few seeded lumps on its top and sides (slightly irregular, not a ball)

Standard library only, fixed seeds: two runs write byte-identical files. All but the box are
star-shaped around their centre: an icosphere (subdivided 4 times, 5,120 triangles) whose
vertices are pushed out to the surface along their directions, so every mesh is closed,
manifold and wound outward.
"""
import argparse
import math
import os
import random

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def icosphere(levels):
    t = (1.0 + 5.0 ** 0.5) / 2.0
    verts = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
             (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    verts = [normalise(v) for v in verts]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2),
             (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5),
             (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        mids = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in mids:
                va, vb = verts[a], verts[b]
                verts.append(normalise(tuple((va[i] + vb[i]) / 2 for i in range(3))))
                mids[key] = len(verts) - 1
            return mids[key]

        out = []
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            out += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = out
    return verts, faces


def normalise(v):
    n = math.sqrt(sum(x * x for x in v))
    return tuple(x / n for x in v)


def radial(levels, radius):
    """The icosphere with each unit direction d moved to radius(d) * d."""
    verts, faces = icosphere(levels)
    return [tuple(radius(d) * x for x in d) for d in verts], faces


def ellipsoid_radius(a, b, c):
    return lambda d: 1.0 / math.sqrt((d[0] / a) ** 2 + (d[1] / b) ** 2 + (d[2] / c) ** 2)


def heart_radius(d):
    # y is the heart's up (the formula's z), z its depth (the formula's y).
    def f(r):
        x, y, z = r * d[0], r * d[1], r * d[2]
        return (x * x + 2.25 * z * z + y * y - 1.0) ** 3 - x * x * y ** 3 - 0.1125 * z * z * y ** 3

    lo, hi = 0.0, 0.01
    while f(hi) < 0.0:  # the first crossing outward from the centre (f < 0 inside)
        lo, hi = hi, hi + 0.01
    for _ in range(50):
        m = 0.5 * (lo + hi)
        lo, hi = (m, hi) if f(m) < 0.0 else (lo, m)
    return 0.5 * (lo + hi)


def cloud_radius():
    rng = random.Random(14)
    base = ellipsoid_radius(1.0, 0.62, 0.8)
    lumps = []
    for _ in range(9):  # lumps on the top and sides, none underneath
        th = rng.uniform(0.0, 2.0 * math.pi)
        el = rng.uniform(-0.15, 1.0)
        d = normalise((math.cos(th) * math.cos(el), math.sin(el), math.sin(th) * math.cos(el)))
        lumps.append((d, rng.uniform(0.06, 0.14), rng.uniform(0.35, 0.6)))

    def radius(d):
        r = base(d)
        bump = 0.0
        for c, amp, width in lumps:
            cosang = max(-1.0, min(1.0, sum(d[i] * c[i] for i in range(3))))
            ang = math.acos(cosang)
            bump += amp * math.exp(-(ang / width) ** 2)
        if d[1] < 0.0:  # flatter underneath: a cloud's base
            r *= 1.0 - 0.18 * (-d[1]) ** 2
        return r * (1.0 + bump)

    return radius


def box():
    hx, hy, hz = 0.7, 0.45, 0.5
    verts = [(sx * hx, sy * hy, sz * hz) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
    # Corner index = 4 * (x > 0) + 2 * (y > 0) + (z > 0); each quad wound outward.
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    faces = []
    for a, b, c, d in quads:
        faces += [(a, b, c), (a, c, d)]
    return verts, faces


def write_obj(path, verts, faces, title):
    with open(path, "w", newline="\n") as f:
        f.write("# %s (tools/canopy_shapes.py; a canopy shape, docs/canopy.md)\n" % title)
        for v in verts:
            f.write("v %.6f %.6f %.6f\n" % v)
        for a, b, c in faces:
            f.write("f %d %d %d\n" % (a + 1, b + 1, c + 1))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "assets", "meshes", "canopy"))
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    shapes = {
        "ellipsoid": (radial(4, ellipsoid_radius(1.3, 0.8, 1.0)), "an ellipsoid 2.6 x 1.6 x 2.0"),
        "box": (box(), "a box 1.4 x 0.9 x 1.0"),
        "heart": (radial(4, heart_radius), "a heart, point down"),
        "cloud": (radial(4, cloud_radius()), "the film's canopy: a rounded, slightly irregular cloud"),
    }
    for name, ((verts, faces), title) in shapes.items():
        write_obj(os.path.join(args.out, name + ".obj"), verts, faces, title)
        print("wrote %s.obj: %d vertices, %d triangles" % (name, len(verts), len(faces)))


if __name__ == "__main__":
    main()
