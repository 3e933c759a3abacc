"""Sky cubemap: assets/textures/sky_{px,nx,py,ny,pz,nz}.png.

OpenGL cubemap conventions (face order +x, -x, +y, -y, +z, -z; row 0 of each PNG
is t = 0, so upload the files without a vertical flip). Bright blue zenith,
lighter horizon, soft cumulus; a pale haze below the horizon. Everything is a
function of the view direction only, sampled on a grid that includes the face
edges (shared by neighbouring faces) and interpolated, so the faces join without
seams.
"""
import math
import random

from . import noise
from . import png

FACES = ("px", "nx", "py", "ny", "pz", "nz")
SUN = (0.45, 0.80, 0.40)  # cloud lighting only; the renderer owns the real sun


def face_dir(face, sc, tc):
    """Direction for face coordinates sc, tc in [-1, 1] (OpenGL cubemap table)."""
    if face == "px":
        return (1.0, -tc, -sc)
    if face == "nx":
        return (-1.0, -tc, sc)
    if face == "py":
        return (sc, 1.0, tc)
    if face == "ny":
        return (sc, -1.0, -tc)
    if face == "pz":
        return (sc, -tc, 1.0)
    return (-sc, -tc, -1.0)


def _mix(a, b, t):
    return (a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t)


def _smooth(a, b, x):
    t = min(1.0, max(0.0, (x - a) / (b - a)))
    return t * t * (3 - 2 * t)


ZENITH = (0.22, 0.47, 0.88)
MID = (0.42, 0.66, 0.95)
HORIZON = (0.78, 0.88, 0.97)
HAZE = (0.80, 0.85, 0.86)
NADIR = (0.66, 0.71, 0.70)


class Sky:
    """Sky colour as a function of direction.

    Two cloud layers: heaped cumulus sitting on the horizon, built from clusters of
    round puffs in (azimuth, elevation) with flat grey bases, and sparse fair-weather
    puffs overhead from billowy noise on a plane. Azimuth enters only through
    periodic distances, so there is no seam at +-pi.
    """

    def __init__(self):
        self.n = noise.Noise2(seed=77, size=1024)
        self.m = noise.Noise2(seed=78, size=1024)
        self.e = noise.Noise2(seed=79, size=1024)
        s = SUN
        k = 1.0 / math.sqrt(s[0] ** 2 + s[1] ** 2 + s[2] ** 2)
        self.sun = (s[0] * k, s[1] * k, s[2] * k)
        rng = random.Random(2009)
        self.bins = 96
        self.puffs = [[] for _ in range(self.bins)]
        count = 15
        for c in range(count):
            phi = 2 * math.pi * (c + rng.uniform(-0.3, 0.3)) / count
            width = rng.uniform(0.10, 0.30)
            base = rng.uniform(0.015, 0.07)
            height = rng.uniform(0.05, 0.16) * (0.6 + 2.0 * width)
            n = 4 + int(width * 22)
            for p in range(n):
                off = width * (2.0 * (p + rng.uniform(0.1, 0.9)) / n - 1.0)
                prof = max(0.0, 1.0 - (off / (width * 1.15)) ** 2)
                r = 0.02 + height * (0.35 + 0.65 * prof) * rng.uniform(0.45, 0.9)
                ec = base + r * rng.uniform(0.35, 0.8) + 0.5 * height * prof * rng.uniform(0.0, 1.0)
                puff = (phi + off, ec, r, base)
                lo = int(math.floor((phi + off - r * 1.3) / (2 * math.pi) * self.bins))
                hi = int(math.floor((phi + off + r * 1.3) / (2 * math.pi) * self.bins))
                for b in range(lo, hi + 1):
                    self.puffs[b % self.bins].append(puff)

    def overhead(self, x, z):
        total = 0.0
        amp = 1.0
        norm = 0.0
        f = 0.45
        for o in range(5):
            v = self.n(x * f + o * 17.31, z * f - o * 9.77)
            total += amp * ((1.0 - abs(2.0 * v - 1.0)) if o > 0 else v)
            norm += amp
            amp *= 0.45
            f *= 2.07
        cover = self.m.fbm(x * 0.15, z * 0.15, 2)
        return total / norm + 0.9 * (cover - 0.5)

    def heap(self, phi, e):
        """(coverage, lit) of the horizon cumulus at azimuth phi, elevation e (radians)."""
        if e > 0.6:
            return 0.0, 1.0
        b = int(math.floor(phi / (2 * math.pi) * self.bins)) % self.bins
        best = 0.0
        wsum = 0.0
        lsum = 0.0
        base_e = 0.0
        ce = math.cos(e)
        side = 1.0 if self.sun[0] > 0 else -1.0
        for (pp, ec, r, base) in self.puffs[b]:
            dp = (phi - pp + math.pi) % (2 * math.pi) - math.pi
            dx = dp * ce
            dy = e - ec
            d2 = (dx * dx + dy * dy) / (r * r)
            if d2 >= 1.0:
                continue
            v = 1.0 - math.sqrt(d2)
            # Soft union: shading is a smooth blend over the puffs that cover the point.
            w = v * v * v
            wsum += w
            lsum += w * (0.55 + 0.45 * (dy / r) + 0.2 * side * (dx / r) - 0.25 * (1.0 - v) ** 4)
            if v > best:
                best = v
                base_e = base
        if best <= 0.0:
            return 0.0, 1.0
        wob = self.e.fbm(phi * 40.0, e * 40.0, 3) - 0.5
        cov = _smooth(0.0, 0.10, best + 0.08 * wob)
        cov *= _smooth(base_e - 0.004, base_e + 0.012, e + 0.004 * wob)
        lit = lsum / wsum + 0.25 * _smooth(base_e, base_e + 0.08, e) - 0.1 + 0.12 * wob
        return cov, min(1.0, max(0.0, lit))

    def colour(self, d):
        x, y, z = d
        k = 1.0 / math.sqrt(x * x + y * y + z * z)
        x, y, z = x * k, y * k, z * k
        if y >= 0.0:
            e = y
            c = _mix(HORIZON, MID, _smooth(0.0, 0.25, e) ** 0.8)
            c = _mix(c, ZENITH, _smooth(0.2, 1.0, e))
            sd = x * self.sun[0] + y * self.sun[1] + z * self.sun[2]
            glow = max(0.0, sd) ** 8 * 0.15
            c = (c[0] + glow, c[1] + glow * 0.9, c[2] + glow * 0.6)
            # Overhead puffs.
            if y > 0.08:
                h = 1.0 / (y + 0.05)
                px, pz = x * h, z * h
                dens = self.overhead(px, pz)
                cov = _smooth(0.64, 0.76, dens) * _smooth(0.08, 0.3, y)
                if cov > 0.0:
                    sx, sz = self.sun[0] * 0.12, self.sun[2] * 0.12
                    toward = self.overhead(px + sx, pz + sz)
                    lit = min(1.0, max(0.0, 0.6 + 3.0 * (dens - toward)))
                    core = _smooth(0.66, 0.95, dens)
                    cloud = _mix((0.99, 0.99, 1.0), (0.74, 0.79, 0.88), 0.7 * core * (1.0 - lit))
                    c = _mix(c, cloud, cov)
            # Cumulus heaped on the horizon.
            el = math.asin(min(1.0, e))
            cov, lit = self.heap(math.atan2(z, x) % (2 * math.pi), el)
            if cov > 0.0:
                cloud = _mix((0.66, 0.72, 0.84), (1.0, 1.0, 1.0), 0.15 + 0.85 * lit)
                cloud = _mix(cloud, HORIZON, 0.25 * (1.0 - _smooth(0.0, 0.15, el)))
                c = _mix(c, cloud, cov)
            return c
        e = -y
        c = _mix(HORIZON, HAZE, _smooth(0.0, 0.05, e))
        return _mix(c, NADIR, _smooth(0.05, 0.8, e))


def generate(tex_dir, size=512, step=2):
    """Writes the six faces; colours are computed every `step` pixels (edges included)."""
    sky = Sky()
    g = size // step + 1
    for face in FACES:
        grid = []
        for j in range(g):
            tc = 2.0 * j / (g - 1) - 1.0
            grid.append([sky.colour(face_dir(face, 2.0 * i / (g - 1) - 1.0, tc)) for i in range(g)])
        out = bytearray(size * size * 3)
        o = 0
        scale = (g - 1) / size
        cols = []
        for x in range(size):
            fx = (x + 0.5) * scale
            i = min(g - 2, int(fx))
            cols.append((i, fx - i))
        for y in range(size):
            fy = (y + 0.5) * scale
            j = min(g - 2, int(fy))
            ty = fy - j
            r0, r1 = grid[j], grid[j + 1]
            for i, tx in cols:
                a, b, c, d = r0[i], r0[i + 1], r1[i], r1[i + 1]
                for ch in range(3):
                    top = a[ch] + (b[ch] - a[ch]) * tx
                    bot = c[ch] + (d[ch] - c[ch]) * tx
                    v = top + (bot - top) * ty
                    out[o] = max(0, min(255, int(v * 255.0 + 0.5)))
                    o += 1
        png.write_png("%s/sky_%s.png" % (tex_dir, face), size, size, out)
    return ["sky_" + f for f in FACES]
