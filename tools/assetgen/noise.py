"""Deterministic noise for the textures.

`grid` / `fbm` make value noise on a periodic lattice with an integer number of
cells across the image, so every texture built from them tiles seamlessly by
construction. `Noise2` is an unbounded hashed value noise sampled at arbitrary
points (the sky uses it on a continuous function of the view direction, which
keeps the cube faces seamless).
"""
import math
import random


def _smooth(t):
    return t * t * (3.0 - 2.0 * t)


def grid(w, h, cx, cy, seed):
    """Periodic value noise in [0, 1]: cx cells across the width, cy down the height."""
    rng = random.Random(seed)
    lat = [[rng.random() for _ in range(cx)] for _ in range(cy)]
    xs = []
    for x in range(w):
        fx = x * cx / w
        i = int(fx)
        xs.append((i % cx, (i + 1) % cx, _smooth(fx - i)))
    out = []
    for y in range(h):
        fy = y * cy / h
        j = int(fy)
        s = _smooth(fy - j)
        r0 = lat[j % cy]
        r1 = lat[(j + 1) % cy]
        row = [a + (b - a) * s for a, b in zip(r0, r1)]
        out.extend([row[i0] + (row[i1] - row[i0]) * t for i0, i1, t in xs])
    return out


def fbm(w, h, cx, cy, octaves, seed, gain=0.5):
    """Sum of `octaves` periodic grids, cells doubling, normalised to about [0, 1]."""
    total = [0.0] * (w * h)
    amp = 1.0
    norm = 0.0
    for o in range(octaves):
        g = grid(w, h, cx << o, cy << o, seed * 131 + o)
        total = [t + amp * v for t, v in zip(total, g)]
        norm += amp
        amp *= gain
    inv = 1.0 / norm
    return [t * inv for t in total]


class Noise2:
    """Hashed 2D value noise at arbitrary points, plus fbm over it."""

    def __init__(self, seed, size=1024):
        rng = random.Random(seed)
        self.size = size
        self.vals = [rng.random() for _ in range(size)]
        perm = list(range(size))
        rng.shuffle(perm)
        self.perm = perm + perm

    def _lat(self, i, j):
        m = self.size - 1
        return self.vals[self.perm[self.perm[i & m] + (j & m)]]

    def __call__(self, x, y):
        i = math.floor(x)
        j = math.floor(y)
        tx = _smooth(x - i)
        ty = _smooth(y - j)
        a = self._lat(i, j)
        b = self._lat(i + 1, j)
        c = self._lat(i, j + 1)
        d = self._lat(i + 1, j + 1)
        ab = a + (b - a) * tx
        cd = c + (d - c) * tx
        return ab + (cd - ab) * ty

    def fbm(self, x, y, octaves, gain=0.5, lacunarity=2.03):
        total = 0.0
        amp = 1.0
        norm = 0.0
        for o in range(octaves):
            total += amp * self(x + o * 17.31, y - o * 9.77)
            norm += amp
            amp *= gain
            x *= lacunarity
            y *= lacunarity
        return total / norm
