"""Tileable material textures: clapboard siding, roof shingles, brick, lawn, porch boards.

Every texture is 512x512 RGB (sRGB) and tiles by construction: noise comes from
periodic lattices (noise.grid), board/brick/shingle layouts are laid out modulo
the image size. Image up is +v (OBJ convention: v = 0 is the bottom row).
Scale: walls, roof, brick and porch_wood cover 1 x 1 scene unit per tile; the
lawn is meant to repeat every 4 scene units.
"""
import bisect
import math
import random

from . import noise
from . import png

N = 512


def _to_bytes(rgb_rows):
    out = bytearray(N * N * 3)
    i = 0
    for r, g, b in rgb_rows:
        out[i] = max(0, min(255, int(r * 255.0 + 0.5)))
        out[i + 1] = max(0, min(255, int(g * 255.0 + 0.5)))
        out[i + 2] = max(0, min(255, int(b * 255.0 + 0.5)))
        i += 3
    return out


def _smooth(a, b, x):
    t = min(1.0, max(0.0, (x - a) / (b - a)))
    return t * t * (3 - 2 * t)


def walls(path):
    """Painted horizontal lap siding: 8 boards per unit, shadow under each butt edge."""
    rng = random.Random(101)
    boards = 8
    bh = N // boards
    base = (0.64, 0.73, 0.75)   # faded blue-grey paint
    fade = noise.fbm(N, N, 4, 4, 4, seed=11)            # chalky blotches
    grain = noise.fbm(N, N, 3, 96, 3, seed=12, gain=0.6)  # streaks along the boards
    fine = noise.grid(N, N, 256, 512, seed=13)
    tints = [rng.uniform(-0.025, 0.025) for _ in range(boards)]
    joints = []
    for b in range(boards):
        joints.append([rng.randrange(N) for _ in range(rng.choice((1, 1, 2)))])
    px = []
    for y in range(N):
        b = y // bh
        t = (y % bh + 0.5) / bh  # 0 at the top of the board, 1 at its bottom
        if t < 0.10:
            prof = 0.58 + 0.30 * _smooth(0.0, 0.10, t)
        else:
            prof = 0.88 + 0.12 * _smooth(0.10, 0.93, t)
        if t > 0.95:
            prof = 1.04
        row_j = joints[b]
        for x in range(N):
            k = y * N + x
            figure = math.sin(14.0 * grain[k] + 5.0 * fade[k])
            v = prof * (1.0 + tints[b] + 0.09 * (fade[k] - 0.5) + 0.025 * (grain[k] - 0.5)
                        + 0.022 * figure + 0.03 * (fine[k] - 0.5))
            for jx in row_j:
                d = (x - jx) % N
                if d < 2 and t > 0.08:
                    v *= 0.72
                elif d == 2 and t > 0.08:
                    v *= 1.06
            chalk = 0.16 * max(0.0, fade[k] - 0.52)
            px.append((base[0] * v + chalk, base[1] * v + chalk, base[2] * v + chalk))
    png.write_png(path, N, N, _to_bytes(px))


def _row_layout(rng, min_w, max_w):
    """Widths of units (shingles, bricks) that fill one periodic row exactly."""
    ws = []
    while sum(ws) < N:
        ws.append(rng.uniform(min_w, max_w))
    k = N / sum(ws)
    ws = [w * k for w in ws]
    edges = [0.0]
    for w in ws:
        edges.append(edges[-1] + w)
    return edges


def roof(path):
    """Staggered asphalt/wood shingles, dark warm grey, 8 rows per unit."""
    rng = random.Random(202)
    rows = 8
    rh = N // rows
    grain = noise.grid(N, N, 256, 256, seed=21)
    mottle = noise.fbm(N, N, 4, 4, 3, seed=22)
    streak = noise.fbm(N, N, 64, 6, 2, seed=23)
    layouts = []
    for r in range(rows):
        edges = _row_layout(rng, 34.0, 74.0)
        shift = rng.uniform(0, N)
        tones = []
        for _ in range(len(edges) - 1):
            base = rng.uniform(0.80, 1.12)
            hue = rng.uniform(-0.04, 0.04)
            tones.append((base, hue))
        layouts.append((edges, shift, tones))
    col = (0.34, 0.305, 0.30)
    px = []
    for y in range(N):
        r = y // rh
        t = (y % rh + 0.5) / rh
        edges, shift, tones = layouts[r]
        if t < 0.16:
            shade = 0.45 + 0.45 * _smooth(0.0, 0.16, t)
        else:
            shade = 0.90 + 0.12 * _smooth(0.16, 0.97, t)
        if t > 0.96:
            shade *= 0.85
        for x in range(N):
            xs = (x + 0.5 + shift) % N
            idx = min(len(tones) - 1, bisect.bisect_right(edges, xs) - 1)
            base, hue = tones[idx]
            dl = xs - edges[idx]
            dr = edges[idx + 1] - xs
            gap = 1.0
            if min(dl, dr) < 1.6 and t > 0.06:
                gap = 0.35
            elif min(dl, dr) < 2.6 and t > 0.06:
                gap = 0.8
            k = y * N + x
            v = shade * gap * base * (1.0 + 0.16 * (grain[k] - 0.5) + 0.10 * (mottle[k] - 0.5)
                                      + 0.06 * (streak[k] - 0.5))
            px.append((col[0] * v * (1 + hue), col[1] * v, col[2] * v * (1 - hue)))
    png.write_png(path, N, N, _to_bytes(px))


def brick(path):
    """Running-bond red-brown bricks in pale mortar: 16 courses and 6 bricks per unit."""
    rng = random.Random(303)
    courses = 16
    ch = N // courses
    per_row = 6
    bw = N / per_row
    mortar = 3.5
    grit = noise.grid(N, N, 256, 256, seed=31)
    blot = noise.fbm(N, N, 32, 32, 3, seed=32)
    mort_n = noise.grid(N, N, 128, 128, seed=33)
    tones = [[(rng.uniform(0.82, 1.12), rng.uniform(-0.06, 0.06)) for _ in range(per_row)]
             for _ in range(courses)]
    px = []
    for y in range(N):
        c = y // ch
        ty = y % ch + 0.5
        off = (bw / 2) if c % 2 else 0.0
        for x in range(N):
            k = y * N + x
            xs = (x + 0.5 + off) % N
            i = int(xs // bw)
            tx = xs - i * bw
            dx = min(tx, bw - tx)
            dy = min(ty, ch - ty)
            d = min(dx, dy)
            if d < mortar / 2:
                m = 0.70 + 0.08 * (mort_n[k] - 0.5)
                shade = 0.9 if ty < ch / 2 else 1.0  # mortar joint slightly shaded under a brick
                px.append((m * shade, m * 0.97 * shade, m * 0.92 * shade))
                continue
            base, hue = tones[c][i % per_row]
            edge = 0.86 + 0.14 * _smooth(mortar / 2, mortar / 2 + 3.0, d)
            v = base * edge * (1.0 + 0.20 * (grit[k] - 0.5) + 0.16 * (blot[k] - 0.5))
            px.append((0.56 * v * (1 + hue), 0.27 * v, 0.20 * v * (1 - hue)))
    png.write_png(path, N, N, _to_bytes(px))


def ground(path):
    """Lawn: patches, clumps and blades, green with a few dry tints. Repeats every 4 units."""
    rng = random.Random(404)
    patch = noise.fbm(N, N, 4, 4, 3, seed=41)
    clump = noise.fbm(N, N, 32, 32, 2, seed=42)
    fine = noise.grid(N, N, 256, 256, seed=43)
    val = [0.0] * (N * N)
    for k in range(N * N):
        val[k] = 0.86 + 0.22 * (clump[k] - 0.5) + 0.18 * (fine[k] - 0.5)
    # Blades: short strokes laid modulo the tile, lighter tips, darker bases.
    for _ in range(26000):
        x = rng.uniform(0, N)
        y = rng.uniform(0, N)
        a = rng.uniform(0, 2 * math.pi)
        ln = rng.uniform(3.0, 9.0)
        lum = rng.uniform(-0.22, 0.26)
        steps = int(ln * 1.5) + 1
        for s in range(steps):
            f = s / steps
            xi = int(x + math.cos(a) * ln * f) % N
            yi = int(y + math.sin(a) * ln * f) % N
            k = yi * N + xi
            val[k] = val[k] * 0.5 + 0.5 * (0.86 + lum * (0.4 + 0.6 * f))
    px = []
    for k in range(N * N):
        p = patch[k]
        dry = _smooth(0.58, 0.78, p)
        lush = _smooth(0.45, 0.22, p)
        v = val[k]
        r = (0.27 + 0.16 * dry - 0.04 * lush) * v
        g = (0.50 + 0.04 * dry + 0.02 * lush) * v
        b = (0.17 + 0.02 * dry - 0.02 * lush) * v
        px.append((r, g, b))
    png.write_png(path, N, N, _to_bytes(px))


def porch_wood(path):
    """Stained floor boards along u, 8 per unit, with gaps, grain and butt joints."""
    rng = random.Random(505)
    boards = 8
    bh = N // boards
    grain = noise.fbm(N, N, 4, 128, 3, seed=51, gain=0.6)
    rings = noise.fbm(N, N, 8, 24, 2, seed=52)
    fine = noise.grid(N, N, 256, 256, seed=53)
    tones = [rng.uniform(0.85, 1.12) for _ in range(boards)]
    joints = [rng.randrange(N) for _ in range(boards)]
    col = (0.63, 0.49, 0.35)
    px = []
    for y in range(N):
        b = y // bh
        t = (y % bh + 0.5) / bh
        edge = 1.0
        if t < 0.035 or t > 0.965:
            edge = 0.45
        elif t < 0.08 or t > 0.92:
            edge = 0.85
        for x in range(N):
            k = y * N + x
            g = grain[k]
            figure = 0.5 + 0.5 * math.sin(18.0 * g + 6.0 * rings[k])
            v = tones[b] * edge * (0.92 + 0.12 * figure + 0.06 * (fine[k] - 0.5))
            d = (x - joints[b]) % N
            if d < 2:
                v *= 0.5
            px.append((col[0] * v, col[1] * v, col[2] * v))
    png.write_png(path, N, N, _to_bytes(px))


def generate(tex_dir):
    out = []
    for name, fn in (("walls", walls), ("roof", roof), ("brick", brick), ("ground", ground),
                     ("porch_wood", porch_wood)):
        fn("%s/%s.png" % (tex_dir, name))
        out.append(name)
    return out
