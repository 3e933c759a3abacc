"""Software z-buffer preview of a generated OBJ, for eyeballing the assets.

    python3 -B tools/assetgen/preview.py assets/meshes/house.obj /tmp/house.png \
        [--eye X Y Z] [--target X Y Z] [--fov DEG] [--size W H] [--curtains] [--backfaces]

Flat shading from the face normal and a sun, colours from the .mtl (Kd, or the
map_Kd texture sampled with the OBJ's UVs), translucent materials (d < 1) blended
in a second pass. --backfaces paints back faces magenta instead of culling them,
which shows wrong winding at a glance. Writes previews wherever it is told
(keep them out of the repository). Standard library only.
"""
import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from assetgen import png  # noqa: E402


def load_mtl(path):
    mats = {}
    cur = None
    base = os.path.dirname(path)
    with open(path) as f:
        for line in f:
            t = line.split()
            if not t:
                continue
            if t[0] == "newmtl":
                cur = {"Kd": (0.8, 0.8, 0.8), "d": 1.0, "tex": None}
                mats[t[1]] = cur
            elif cur is None:
                continue
            elif t[0] == "Kd":
                cur["Kd"] = tuple(float(x) for x in t[1:4])
            elif t[0] == "d":
                cur["d"] = float(t[1])
            elif t[0] == "map_Kd":
                tp = os.path.normpath(os.path.join(base, t[1]))
                if os.path.exists(tp) and not os.environ.get("PREVIEW_NO_TEX"):
                    cur["tex"] = png.read_png(tp)
    return mats


def load_obj(path):
    vs, vts, vns, tris = [], [], [], []
    mats = {}
    mtl = None
    with open(path) as f:
        for line in f:
            t = line.split()
            if not t:
                continue
            if t[0] == "v":
                vs.append(tuple(float(x) for x in t[1:4]))
            elif t[0] == "vt":
                vts.append(tuple(float(x) for x in t[1:3]))
            elif t[0] == "vn":
                vns.append(tuple(float(x) for x in t[1:4]))
            elif t[0] == "mtllib":
                mats.update(load_mtl(os.path.join(os.path.dirname(path), t[1])))
            elif t[0] == "usemtl":
                mtl = t[1]
            elif t[0] == "f":
                corners = []
                for c in t[1:]:
                    parts = c.split("/")
                    vi = int(parts[0]) - 1
                    ti = int(parts[1]) - 1 if len(parts) > 1 and parts[1] else None
                    ni = int(parts[2]) - 1 if len(parts) > 2 and parts[2] else None
                    corners.append((vi, ti, ni))
                for k in range(1, len(corners) - 1):
                    tris.append((corners[0], corners[k], corners[k + 1], mtl))
    return vs, vts, vns, tris, mats


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def normalize(a):
    n = math.sqrt(dot(a, a)) or 1.0
    return (a[0] / n, a[1] / n, a[2] / n)


def render(objs, out, eye, target, fov=35.0, size=(800, 600), backfaces=False, extra=(),
           sun=(0.45, 0.8, 0.55), override=None):
    W, H = size
    fwd = normalize(sub(target, eye))
    right = normalize(cross(fwd, (0.0, 1.0, 0.0)))
    up = cross(right, fwd)
    f = 0.5 * H / math.tan(math.radians(fov) / 2)
    sun = normalize(sun)
    zbuf = [float("inf")] * (W * H)
    img = bytearray(W * H * 3)
    for y in range(H):
        t = y / H
        r, g, b = 0.45 + 0.35 * t, 0.62 + 0.25 * t, 0.90 + 0.05 * t
        for x in range(W):
            i = 3 * (y * W + x)
            img[i], img[i + 1], img[i + 2] = int(r * 255), int(g * 255), int(b * 255)

    def project(p):
        d = sub(p, eye)
        z = dot(d, fwd)
        return (W / 2 + f * dot(d, right) / z, H / 2 - f * dot(d, up) / z, z)

    tris = []
    for (vs, vts, vns, faces, mats) in objs:
        for (a, b, c, mtl) in faces:
            tris.append(((vs[a[0]], vs[b[0]], vs[c[0]]),
                         tuple(vts[k[1]] if k[1] is not None else (0.0, 0.0) for k in (a, b, c)),
                         mats.get(mtl, {"Kd": (0.8, 0.8, 0.8), "d": 1.0, "tex": None}), mtl))
    for (pts, mats, col, name) in extra:
        tris.append((pts, ((0, 0), (0, 0), (0, 0)), {"Kd": col, "d": 1.0, "tex": None}, name))

    opaque = [t for t in tris if t[2]["d"] >= 0.999]
    clear = [t for t in tris if t[2]["d"] < 0.999]
    for pass_tris, blend in ((opaque, False), (clear, True)):
        for (P, UV, mat, name) in pass_tris:
            n = normalize(cross(sub(P[1], P[0]), sub(P[2], P[0])))
            s = [project(p) for p in P]
            if min(q[2] for q in s) < 0.05:
                continue
            area = (s[1][0] - s[0][0]) * (s[2][1] - s[0][1]) - (s[2][0] - s[0][0]) * (s[1][1] - s[0][1])
            back = area > 0  # screen y points down: counter-clockwise in 3D shows as negative area
            if abs(area) < 1e-9:
                continue
            if back and not backfaces and not blend:
                continue
            if override and name in override:
                base = override[name]
            else:
                base = mat["Kd"]
            if back and backfaces:
                base = (1.0, 0.0, 1.0)
                light = 1.0
            else:
                nn = n if not back else (-n[0], -n[1], -n[2])
                light = 0.42 + 0.58 * max(0.0, dot(nn, sun)) + 0.12 * max(0.0, nn[1])
            tex = mat["tex"] if not (back and backfaces) and not (override and name in override) else None
            x0 = max(0, int(min(q[0] for q in s)))
            x1 = min(W - 1, int(max(q[0] for q in s)) + 1)
            y0 = max(0, int(min(q[1] for q in s)))
            y1 = min(H - 1, int(max(q[1] for q in s)) + 1)
            if x0 > x1 or y0 > y1:
                continue
            inv_area = 1.0 / area
            iz = [1.0 / q[2] for q in s]
            alpha = mat["d"]
            for py in range(y0, y1 + 1):
                cy = py + 0.5
                for px in range(x0, x1 + 1):
                    cx = px + 0.5
                    w0 = ((s[1][0] - cx) * (s[2][1] - cy) - (s[2][0] - cx) * (s[1][1] - cy)) * inv_area
                    w1 = ((s[2][0] - cx) * (s[0][1] - cy) - (s[0][0] - cx) * (s[2][1] - cy)) * inv_area
                    w2 = 1.0 - w0 - w1
                    if w0 < 0 or w1 < 0 or w2 < 0:
                        continue
                    zi = w0 * iz[0] + w1 * iz[1] + w2 * iz[2]
                    z = 1.0 / zi
                    k = py * W + px
                    if z >= zbuf[k]:
                        continue
                    if tex is not None:
                        u = (w0 * UV[0][0] * iz[0] + w1 * UV[1][0] * iz[1] + w2 * UV[2][0] * iz[2]) * z
                        v = (w0 * UV[0][1] * iz[0] + w1 * UV[1][1] * iz[1] + w2 * UV[2][1] * iz[2]) * z
                        tw, th, ch, data = tex
                        tx = int((u % 1.0) * tw) % tw
                        ty = int((1.0 - (v % 1.0)) * th) % th
                        j = (ty * tw + tx) * ch
                        col = (data[j] / 255.0, data[j + 1] / 255.0, data[j + 2] / 255.0)
                    else:
                        col = base
                    r = min(1.0, col[0] * light)
                    g = min(1.0, col[1] * light)
                    b = min(1.0, col[2] * light)
                    i = 3 * k
                    if blend:
                        img[i] = int(img[i] * (1 - alpha) + 255 * r * alpha)
                        img[i + 1] = int(img[i + 1] * (1 - alpha) + 255 * g * alpha)
                        img[i + 2] = int(img[i + 2] * (1 - alpha) + 255 * b * alpha)
                    else:
                        zbuf[k] = z
                        img[i], img[i + 1], img[i + 2] = int(r * 255), int(g * 255), int(b * 255)
    png.write_png(out, W, H, img)


def curtain_quads():
    """Stand-in curtains where the simulation hangs them (up scene): to check they show."""
    tris = []
    for c in (-1.1, 1.1):
        z = 1.42
        x0, x1, y0, y1 = c - 0.4, c + 0.4, 0.95, 1.95
        n = 8
        for i in range(n):
            xa = x0 + (x1 - x0) * i / n
            xb = x0 + (x1 - x0) * (i + 1) / n
            za = z + (0.02 if i % 2 else -0.02)
            zb = z + (-0.02 if i % 2 else 0.02)
            col = (0.92, 0.86, 0.70) if i % 2 else (0.85, 0.78, 0.62)
            a, b, cc, d = (xa, y0, za), (xb, y0, zb), (xb, y1, zb), (xa, y1, za)
            tris.append(((a, b, cc), None, col, "curtain"))
            tris.append(((a, cc, d), None, col, "curtain"))
    return tris


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("obj", nargs="+")
    ap.add_argument("--out", required=True)
    ap.add_argument("--eye", type=float, nargs=3, default=(7.0, 3.0, 9.0))
    ap.add_argument("--target", type=float, nargs=3, default=(0.0, 1.6, 0.0))
    ap.add_argument("--fov", type=float, default=35.0)
    ap.add_argument("--size", type=int, nargs=2, default=(800, 600))
    ap.add_argument("--curtains", action="store_true")
    ap.add_argument("--backfaces", action="store_true")
    ap.add_argument("--color", type=float, nargs=3, default=None, help="override every Kd")
    args = ap.parse_args()
    objs = [load_obj(p) for p in args.obj]
    if args.color:
        for o in objs:
            for m in o[4].values():
                m["Kd"] = tuple(args.color)
    extra = curtain_quads() if args.curtains else ()
    render(objs, args.out, tuple(args.eye), tuple(args.target), args.fov, tuple(args.size),
           args.backfaces, extra)


if __name__ == "__main__":
    main()
