"""Polygon soup builder and OBJ/MTL writer shared by the mesh generators.

Faces are planar convex polygons given in any order: `face(..., out=dir)` turns
them counter-clockwise as seen from `out`, so builders say which side is the
outside instead of counting vertex order. Flat faces get one normal; smooth
surfaces pass per-corner normals. The writer triangulates, deduplicates v/vt/vn
and prints fixed-precision numbers, so output is byte-stable.
"""
import math


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def scale(a, k):
    return (a[0] * k, a[1] * k, a[2] * k)


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def norm(a):
    n = math.sqrt(dot(a, a))
    if n < 1e-12:
        return (0.0, 1.0, 0.0)
    return (a[0] / n, a[1] / n, a[2] / n)


def poly_normal(pts):
    # Newell's method: robust for any planar polygon.
    nx = ny = nz = 0.0
    for i, p in enumerate(pts):
        q = pts[(i + 1) % len(pts)]
        nx += (p[1] - q[1]) * (p[2] + q[2])
        ny += (p[2] - q[2]) * (p[0] + q[0])
        nz += (p[0] - q[0]) * (p[1] + q[1])
    return norm((nx, ny, nz))


def box_uv(p, n):
    """Planar box projection in world units, oriented so the texture reads upright."""
    ax, ay, az = abs(n[0]), abs(n[1]), abs(n[2])
    if ax >= ay and ax >= az:
        return (-p[2] if n[0] > 0 else p[2], p[1])
    if az >= ay:
        return (p[0] if n[2] > 0 else -p[0], p[1])
    return (p[0], -p[2] if n[1] > 0 else p[2])


class Mesh:
    def __init__(self):
        self.objects = []  # [(name, material, [(pts, uvs, normals)])]
        self._index = {}

    def _obj(self, name, mtl):
        key = (name, mtl)
        if key not in self._index:
            self._index[key] = len(self.objects)
            self.objects.append((name, mtl, []))
        return self.objects[self._index[key]][2]

    def face(self, obj, mtl, pts, out=None, uvs=None, uv_fn=None, normals=None):
        pts = [tuple(float(c) for c in p) for p in pts]
        n = poly_normal(pts)
        if out is not None and dot(n, out) < 0:
            pts = pts[::-1]
            if uvs is not None:
                uvs = uvs[::-1]
            if normals is not None:
                normals = normals[::-1]
            n = scale(n, -1.0)
        if uvs is None:
            uvs = [uv_fn(p, n) if uv_fn else box_uv(p, n) for p in pts]
        if normals is None:
            normals = [n] * len(pts)
        self._obj(obj, mtl).append((pts, list(uvs), list(normals)))

    def box(self, obj, mtl, lo, hi, skip=(), uv_fn=None):
        x0, y0, z0 = lo
        x1, y1, z1 = hi
        faces = {
            "+x": ([(x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1)], (1, 0, 0)),
            "-x": ([(x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0)], (-1, 0, 0)),
            "+y": ([(x0, y1, z0), (x0, y1, z1), (x1, y1, z1), (x1, y1, z0)], (0, 1, 0)),
            "-y": ([(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)], (0, -1, 0)),
            "+z": ([(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)], (0, 0, 1)),
            "-z": ([(x0, y0, z0), (x0, y1, z0), (x1, y1, z0), (x1, y0, z0)], (0, 0, -1)),
        }
        for key in ("+x", "-x", "+y", "-y", "+z", "-z"):
            if key in skip:
                continue
            pts, out = faces[key]
            self.face(obj, mtl, pts, out=out, uv_fn=uv_fn)

    def prism(self, obj, mtl, a, b, radius, sides, phase=0.0, caps=True, smooth=False):
        """Closed n-gon prism from point a to point b (rods, posts)."""
        axis = norm(sub(b, a))
        ref = (0.0, 1.0, 0.0) if abs(axis[1]) < 0.9 else (1.0, 0.0, 0.0)
        e1 = norm(cross(axis, ref))
        e2 = cross(axis, e1)
        ring = []
        for i in range(sides):
            t = phase + 2.0 * math.pi * i / sides
            ring.append(add(scale(e1, math.cos(t)), scale(e2, math.sin(t))))
        for i in range(sides):
            d0, d1 = ring[i], ring[(i + 1) % sides]
            pts = [add(a, scale(d0, radius)), add(a, scale(d1, radius)),
                   add(b, scale(d1, radius)), add(b, scale(d0, radius))]
            mid = norm(add(d0, d1))
            nrm = [d0, d1, d1, d0] if smooth else None
            self.face(obj, mtl, pts, out=mid, normals=nrm)
        if caps:
            self.face(obj, mtl, [add(a, scale(d, radius)) for d in ring], out=scale(axis, -1.0))
            self.face(obj, mtl, [add(b, scale(d, radius)) for d in ring], out=axis)

    def triangle_count(self):
        return sum(len(f[0]) - 2 for _, _, faces in self.objects for f in faces)


def fmt(x, digits=5):
    s = "%.*f" % (digits, x)
    if s.startswith("-") and float(s) == 0.0:
        s = s[1:]
    return s


def _faces(faces, vs, vlist, vts, vtlist, vns, vnlist, idx):
    out = []
    for pts, uvs, nrms in faces:
        corners = []
        for p, t, n in zip(pts, uvs, nrms):
            vi = idx(vs, vlist, " ".join(fmt(c) for c in p))
            ti = idx(vts, vtlist, " ".join(fmt(c) for c in t))
            ni = idx(vns, vnlist, " ".join(fmt(c, 4) for c in norm(n)))
            corners.append("%d/%d/%d" % (vi, ti, ni))
        for k in range(1, len(corners) - 1):
            out.append("f %s %s %s" % (corners[0], corners[k], corners[k + 1]))
    return out


def write_obj(path, mesh, mtllib=None, header=()):
    vs, vts, vns = {}, {}, {}
    vlist, vtlist, vnlist = [], [], []

    def idx(table, lst, key):
        if key not in table:
            table[key] = len(lst) + 1
            lst.append(key)
        return table[key]

    body = []
    order = []
    for name, _, _ in mesh.objects:
        if name not in order:
            order.append(name)
    for oname in order:
        body.append("o %s" % oname)
        for name, mtl, faces in mesh.objects:
            if name != oname or not faces:
                continue
            body.append("usemtl %s" % mtl)
            body.extend(_faces(faces, vs, vlist, vts, vtlist, vns, vnlist, idx))
    lines = ["# " + h for h in header]
    if mtllib:
        lines.append("mtllib %s" % mtllib)
    lines += ["v " + v for v in vlist]
    lines += ["vt " + t for t in vtlist]
    lines += ["vn " + n for n in vnlist]
    lines += body
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")
    return len(vlist), mesh.triangle_count()


def write_mtl(path, materials, header=()):
    """materials: list of dicts with name, Kd and optional Ks, Ns, d, map_Kd."""
    lines = ["# " + h for h in header]
    for m in materials:
        lines.append("")
        lines.append("newmtl %s" % m["name"])
        lines.append("Ka 0.000 0.000 0.000")
        lines.append("Kd %s" % " ".join("%.3f" % c for c in m["Kd"]))
        lines.append("Ks %s" % " ".join("%.3f" % c for c in m.get("Ks", (0.04, 0.04, 0.04))))
        lines.append("Ns %.1f" % m.get("Ns", 16.0))
        lines.append("d %.3f" % m.get("d", 1.0))
        lines.append("illum 2")
        if "map_Kd" in m:
            lines.append("map_Kd %s" % m["map_Kd"])
    with open(path, "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")
