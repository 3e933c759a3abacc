"""The clapboard house (assets/meshes/house.obj + house.mtl).

House frame: origin at the centre of the base, y up, front (porch, door) toward +z,
one unit = one scene unit. The numbers the simulation relies on are the module
constants below (chimney top, curtain rods, window openings, porch extents) and
are printed into the OBJ header and docs/assets.md.
"""
import math

from . import mesh as M

# Main body.
W = 2.2            # half width of the walls (x)
D = 1.5            # half depth of the walls (z)
FH = 0.25          # foundation top = ground floor level
WH = 2.4           # wall top (eave line)
RIDGE = 3.4        # ridge line of the roof planes, along x at z = 0
SLOPE = 0.95 / 1.5  # roof top surface: y = RIDGE - SLOPE * |z| (2.45 above the wall line)
RT = 0.09          # roof slab thickness (vertical)
RX = W + 0.22      # rake overhang (x)
ZE = 1.72          # eave overhang (|z| of the eave edge)

# Chimney (brick column through the front roof slope; strings gather at its top).
CHIMNEY_X = (-0.6, -0.2)
CHIMNEY_Z = (0.6, 1.0)
CHIMNEY_TOP = 3.35

# Front windows with curtains (openings in the front wall).
FRONT_WINDOWS = (-1.1, 1.1)   # centre x
WIN_W = 0.8
WIN_Y = (0.9, 2.0)
ROD_Y = 1.95
ROD_Z = 1.42
ROD_HALF = 0.48
GLASS_INSET = 0.03           # glass plane of the front windows: z = D - GLASS_INSET
ROOM_DEPTH = 0.44            # the little lit room box behind each front window

# Door and porch.
DOOR_X = (-0.3, 0.3)
DOOR_TOP = 2.0
DOOR_INSET = 0.05
PORCH_X = (-1.4, 1.4)
PORCH_Z = (D, 2.4)
PORCH_ROOF = ((D, 2.2), (2.52, 2.0))  # (z, y) of the porch roof top surface, wall and front
PORCH_RX = 1.52

# Dormer on the front slope, above the right front window.
DORMER_X = 1.1
DORMER_HALF = 0.36
DORMER_FRONT = 1.3
DORMER_WALL_TOP = 2.98
DORMER_PEAK = 3.2

MATERIALS = [
    {"name": "walls", "Kd": (0.63, 0.72, 0.74), "map_Kd": "../textures/walls.png"},
    {"name": "roof", "Kd": (0.33, 0.29, 0.30), "map_Kd": "../textures/roof.png"},
    {"name": "trim", "Kd": (0.93, 0.92, 0.88), "Ks": (0.08, 0.08, 0.08), "Ns": 24.0},
    {"name": "trim2", "Kd": (0.93, 0.84, 0.60)},
    {"name": "accent", "Kd": (0.66, 0.23, 0.20), "Ks": (0.10, 0.10, 0.10), "Ns": 32.0},
    {"name": "brick", "Kd": (0.58, 0.28, 0.21), "map_Kd": "../textures/brick.png"},
    {"name": "foundation", "Kd": (0.60, 0.60, 0.58)},
    {"name": "porch_wood", "Kd": (0.62, 0.49, 0.35), "map_Kd": "../textures/porch_wood.png"},
    {"name": "interior", "Kd": (0.36, 0.27, 0.20)},
    {"name": "soot", "Kd": (0.07, 0.06, 0.06)},
    {"name": "metal", "Kd": (0.42, 0.35, 0.22), "Ks": (0.50, 0.45, 0.35), "Ns": 64.0},
    {"name": "glass", "Kd": (0.20, 0.26, 0.32), "Ks": (0.60, 0.60, 0.60), "Ns": 96.0, "d": 0.35},
]

# Wall frames: a point (a, y, d) on a wall is origin + a*u + y*up + d*n, n outward.
WALLS = {
    "front": ((0.0, 0.0, D), (1.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
    "back": ((0.0, 0.0, -D), (-1.0, 0.0, 0.0), (0.0, 0.0, -1.0)),
    "right": ((W, 0.0, 0.0), (0.0, 0.0, -1.0), (1.0, 0.0, 0.0)),
    "left": ((-W, 0.0, 0.0), (0.0, 0.0, 1.0), (-1.0, 0.0, 0.0)),
}


def roof_y(z):
    return RIDGE - SLOPE * abs(z)


def L(wall, a, y, d):
    o, u, n = WALLS[wall]
    return (o[0] + a * u[0] + d * n[0], y, o[2] + a * u[2] + d * n[2])


class House:
    def __init__(self):
        self.m = M.Mesh()

    # ---- helpers in wall-local coordinates -------------------------------------------
    def lbox(self, obj, mtl, wall, a0, a1, y0, y1, d0, d1):
        p, q = L(wall, a0, y0, d0), L(wall, a1, y1, d1)
        self.m.box(obj, mtl, tuple(min(p[i], q[i]) for i in range(3)),
                   tuple(max(p[i], q[i]) for i in range(3)))

    def lquad(self, obj, mtl, wall, a0, a1, y0, y1, d, out_sign=1.0):
        n = WALLS[wall][2]
        pts = [L(wall, a0, y0, d), L(wall, a1, y0, d), L(wall, a1, y1, d), L(wall, a0, y1, d)]
        self.m.face(obj, mtl, pts, out=M.scale(n, out_sign))

    def wall_with_holes(self, wall, a_min, a_max, y_min, y_max, holes):
        """Wall rectangle minus rectangular holes, as row strips of grid cells."""
        xs = sorted({a_min, a_max} | {h[0] for h in holes} | {h[1] for h in holes})
        ys = sorted({y_min, y_max} | {h[2] for h in holes} | {h[3] for h in holes})
        for j in range(len(ys) - 1):
            y0, y1 = ys[j], ys[j + 1]
            run = None
            for i in range(len(xs) - 1):
                x0, x1 = xs[i], xs[i + 1]
                cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
                inside = any(h[0] <= cx <= h[1] and h[2] <= cy <= h[3] for h in holes)
                if inside:
                    if run:
                        self.lquad("walls", "walls", wall, run[0], run[1], y0, y1, 0.0)
                    run = None
                else:
                    run = (run[0], x1) if run else (x0, x1)
            if run:
                self.lquad("walls", "walls", wall, run[0], run[1], y0, y1, 0.0)

    # ---- parts ------------------------------------------------------------------------
    def window(self, wall, ac, y0, y1, width, hole=False, shutters=True, muntins=True):
        a0, a1 = ac - width / 2, ac + width / 2
        cw = 0.07
        t = "trim"
        self.lbox("trim", t, wall, a0 - cw, a0, y0, y1, 0.0, 0.035)
        self.lbox("trim", t, wall, a1, a1 + cw, y0, y1, 0.0, 0.035)
        self.lbox("trim", t, wall, a0 - cw - 0.01, a1 + cw + 0.01, y1, y1 + 0.075, 0.0, 0.035)
        self.lbox("trim", t, wall, a0 - cw - 0.03, a1 + cw + 0.03, y1 + 0.075, y1 + 0.095, 0.0, 0.05)
        self.lbox("trim", t, wall, a0 - cw - 0.02, a1 + cw + 0.02, y0 - 0.04, y0, 0.0, 0.07)
        self.lbox("trim", t, wall, a0 - 0.01, a1 + 0.01, y0 - 0.11, y0 - 0.04, 0.0, 0.02)
        if hole:
            # Jamb liners give the opening a wall thickness; the room box lies behind.
            dl = -0.06
            uu = WALLS[wall][1]
            self.m.face("trim", t, [L(wall, a0, y0, dl), L(wall, a0, y0, 0), L(wall, a0, y1, 0),
                                    L(wall, a0, y1, dl)], out=uu)
            self.m.face("trim", t, [L(wall, a1, y0, dl), L(wall, a1, y0, 0), L(wall, a1, y1, 0),
                                    L(wall, a1, y1, dl)], out=M.scale(uu, -1))
            self.m.face("trim", t, [L(wall, a0, y1, dl), L(wall, a1, y1, dl), L(wall, a1, y1, 0),
                                    L(wall, a0, y1, 0)], out=(0, -1, 0))
            self.m.face("trim", t, [L(wall, a0, y0, dl), L(wall, a1, y0, dl), L(wall, a1, y0, 0),
                                    L(wall, a0, y0, 0)], out=(0, 1, 0))
            gd = -GLASS_INSET
            sd = (-0.045, -0.012)
            self.room(wall, ac, y0, y1, width)
        else:
            self.lquad("interior", "interior", wall, a0, a1, y0, y1, 0.003)
            gd = 0.012
            sd = (0.004, 0.026)
        self.lquad("glass", "glass", wall, a0, a1, y0, y1, gd)
        # Sash: stiles, rails, meeting rail, muntins (two over two).
        s = 0.035
        ym = 0.5 * (y0 + y1) + 0.02
        self.lbox("trim", t, wall, a0, a0 + s, y0, y1, sd[0], sd[1])
        self.lbox("trim", t, wall, a1 - s, a1, y0, y1, sd[0], sd[1])
        self.lbox("trim", t, wall, a0 + s, a1 - s, y1 - s, y1, sd[0], sd[1])
        self.lbox("trim", t, wall, a0 + s, a1 - s, y0, y0 + 0.05, sd[0], sd[1])
        self.lbox("trim", t, wall, a0 + s, a1 - s, ym - 0.022, ym + 0.022, sd[0], sd[1])
        if muntins:
            m = 0.011
            self.lbox("trim", t, wall, ac - m, ac + m, y0 + 0.05, ym - 0.022, sd[0] + 0.004, sd[1] - 0.004)
            self.lbox("trim", t, wall, ac - m, ac + m, ym + 0.022, y1 - s, sd[0] + 0.004, sd[1] - 0.004)
        if shutters:
            sw = 0.2
            for lo in (a0 - cw - 0.02 - sw, a1 + cw + 0.02):
                self.shutter(wall, lo, lo + sw, y0 - 0.02, y1 + 0.02)

    def shutter(self, wall, a0, a1, y0, y1):
        acc = "accent"
        self.lbox("shutters", acc, wall, a0, a1, y0, y1, 0.0, 0.025)
        mid = 0.5 * (y0 + y1)
        # Louvres in two panels around a centre rail.
        for (p0, p1) in ((y0 + 0.04, mid - 0.025), (mid + 0.025, y1 - 0.04)):
            n = max(3, int((p1 - p0) / 0.055))
            step = (p1 - p0) / n
            for k in range(n):
                yy = p0 + (k + 0.5) * step
                self.lbox("shutters", acc, wall, a0 + 0.03, a1 - 0.03, yy - 0.012, yy + 0.012, 0.025, 0.037)

    def room(self, wall, ac, y0, y1, width):
        """Open box behind a front window, facing out: what one sees past the curtain."""
        a0, a1 = ac - width / 2 - 0.16, ac + width / 2 + 0.16
        b0, b1 = y0 - 0.12, y1 + 0.12
        dd = -ROOM_DEPTH
        n = WALLS[wall][2]
        u = WALLS[wall][1]
        obj = "interior"
        self.m.face(obj, obj, [L(wall, a0, b0, dd), L(wall, a1, b0, dd), L(wall, a1, b1, dd),
                               L(wall, a0, b1, dd)], out=n)
        self.m.face(obj, obj, [L(wall, a0, b0, dd), L(wall, a0, b0, 0), L(wall, a0, b1, 0),
                               L(wall, a0, b1, dd)], out=u)
        self.m.face(obj, obj, [L(wall, a1, b0, dd), L(wall, a1, b0, 0), L(wall, a1, b1, 0),
                               L(wall, a1, b1, dd)], out=M.scale(u, -1))
        self.m.face(obj, obj, [L(wall, a0, b0, dd), L(wall, a1, b0, dd), L(wall, a1, b0, 0),
                               L(wall, a0, b0, 0)], out=(0, 1, 0))
        self.m.face(obj, obj, [L(wall, a0, b1, dd), L(wall, a1, b1, dd), L(wall, a1, b1, 0),
                               L(wall, a0, b1, 0)], out=(0, -1, 0))
        # Curtain rod with finials, inside the opening.
        z = ROD_Z
        self.m.prism("rods", "metal", (ac - ROD_HALF, ROD_Y, z), (ac + ROD_HALF, ROD_Y, z), 0.012, 8)
        for e in (ac - ROD_HALF, ac + ROD_HALF):
            self.m.box("rods", "metal", (e - 0.02, ROD_Y - 0.02, z - 0.02), (e + 0.02, ROD_Y + 0.02, z + 0.02))
        # Brackets from the rod up to the ceiling of the room box.
        for e in (ac - ROD_HALF + 0.05, ac + ROD_HALF - 0.05):
            self.m.box("rods", "metal", (e - 0.008, ROD_Y, z - 0.008), (e + 0.008, b1, z + 0.008))

    def body(self):
        m = self.m
        # Foundation, slightly wider than the walls.
        m.box("foundation", "foundation", (-W - 0.08, 0.0, -D - 0.08), (W + 0.08, FH, D + 0.08))
        # Walls.
        holes = [(c - WIN_W / 2, c + WIN_W / 2, WIN_Y[0], WIN_Y[1]) for c in FRONT_WINDOWS]
        holes.append((DOOR_X[0], DOOR_X[1], FH, DOOR_TOP))
        self.wall_with_holes("front", -W, W, FH, WH, holes)
        self.wall_with_holes("back", -W, W, FH, WH, [])
        for wall in ("left", "right"):
            pts = [L(wall, -D, FH, 0), L(wall, D, FH, 0), L(wall, D, WH, 0),
                   L(wall, 0, RIDGE - RT, 0), L(wall, -D, WH, 0)]
            m.face("walls", "walls", pts, out=WALLS[wall][2])
        # Corner boards and the water table, in the second trim colour.
        for sx in (-1, 1):
            for sz in (-1, 1):
                x0, x1 = sorted((sx * (W - 0.1), sx * (W + 0.025)))
                z0, z1 = sorted((sz * (D - 0.1), sz * (D + 0.025)))
                m.box("trim2", "trim2", (x0, FH, z0), (x1, WH, z1))
        m.box("trim2", "trim2", (-W - 0.02, FH, -D - 0.02), (W + 0.02, FH + 0.1, -D + 0.1))
        for sx in (-1, 1):
            x0, x1 = sorted((sx * (W - 0.1), sx * (W + 0.02)))
            m.box("trim2", "trim2", (x0, FH, -D + 0.1), (x1, FH + 0.1, D - 0.1))
        m.box("trim2", "trim2", (-W - 0.02, FH, D - 0.1), (DOOR_X[0] - 0.07, FH + 0.1, D + 0.02))
        m.box("trim2", "trim2", (DOOR_X[1] + 0.07, FH, D - 0.1), (W + 0.02, FH + 0.1, D + 0.02))
        # Frieze boards under the eaves.
        for sz in (-1, 1):
            z0, z1 = sorted((sz * (D - 0.05), sz * (D + 0.02)))
            m.box("trim2", "trim2", (-W + 0.1, WH - 0.14, z0), (W - 0.1, WH, z1))

    def roof(self):
        m = self.m
        kslope = math.sqrt(1.0 + SLOPE * SLOPE)
        ye = roof_y(ZE)

        for sz in (-1, 1):
            out = (0.0, 1.0, sz * SLOPE)
            top = [(-RX, RIDGE, 0.0), (RX, RIDGE, 0.0), (RX, ye, sz * ZE), (-RX, ye, sz * ZE)]
            m.face("roof", "roof", top, out=out,
                   uv_fn=lambda p, n, sz=sz: (sz * p[0], (ZE - abs(p[2])) * kslope))
            under = [(x, y - RT, z) for x, y, z in top]
            m.face("soffit", "trim2", under, out=(0.0, -1.0, -sz * SLOPE))
            # Fascia board along the eave.
            z0, z1 = sorted((sz * (ZE - 0.03), sz * ZE))
            m.box("soffit", "trim2", (-RX, ye - RT - 0.03, z0), (RX, ye + 0.005, z1))
            # Bargeboards along the rakes (gable edges), thick enough to read.
            for sx in (-1, 1):
                for xo, xi in ((sx * RX, sx * (RX - 0.04)),):
                    for xx, outx in ((xo, sx), (xi, -sx)):
                        pts = [(xx, RIDGE + 0.005, 0.0), (xx, ye + 0.005, sz * ZE),
                               (xx, ye - 0.17, sz * ZE), (xx, RIDGE - 0.17, 0.0)]
                        m.face("soffit", "trim2", pts, out=(outx, 0, 0))
                    bot = [(xo, RIDGE - 0.17, 0.0), (xo, ye - 0.17, sz * ZE),
                           (xi, ye - 0.17, sz * ZE), (xi, RIDGE - 0.17, 0.0)]
                    m.face("soffit", "trim2", bot, out=(0, -1, -sz * SLOPE))
                    topb = [(xo, RIDGE + 0.005, 0.0), (xo, ye + 0.005, sz * ZE),
                            (xi, ye + 0.005, sz * ZE), (xi, RIDGE + 0.005, 0.0)]
                    m.face("soffit", "trim2", topb, out=out)
                    endf = [(xo, ye + 0.005, sz * ZE), (xi, ye + 0.005, sz * ZE),
                            (xi, ye - 0.17, sz * ZE), (xo, ye - 0.17, sz * ZE)]
                    m.face("soffit", "trim2", endf, out=(0, 0, sz))
        # Ridge cap.
        hw = 0.09
        yb = RIDGE - SLOPE * hw + 0.012
        for sz in (-1, 1):
            m.face("roof", "roof", [(-RX - 0.01, RIDGE + 0.035, 0.0), (RX + 0.01, RIDGE + 0.035, 0.0),
                                    (RX + 0.01, yb, sz * hw), (-RX - 0.01, yb, sz * hw)],
                   out=(0, 1, sz * 0.5), uv_fn=lambda p, n: (p[0], p[2] * 3))
        for sx in (-1, 1):
            m.face("roof", "roof", [(sx * (RX + 0.01), RIDGE + 0.035, 0.0), (sx * (RX + 0.01), yb, hw),
                                    (sx * (RX + 0.01), yb, -hw)], out=(sx, 0, 0))

    def chimney(self):
        m = self.m
        x0, x1 = CHIMNEY_X
        z0, z1 = CHIMNEY_Z
        cap = 0.11
        m.box("chimney", "brick", (x0, 2.55, z0), (x1, CHIMNEY_TOP - cap, z1), skip=("-y",))
        # A corbelled course, then the concrete cap; its top face is CHIMNEY_TOP.
        m.box("chimney", "brick", (x0 - 0.025, CHIMNEY_TOP - cap - 0.07, z0 - 0.025),
              (x1 + 0.025, CHIMNEY_TOP - cap, z1 + 0.025))
        m.box("chimney_cap", "foundation", (x0 - 0.04, CHIMNEY_TOP - cap, z0 - 0.04),
              (x1 + 0.04, CHIMNEY_TOP, z1 + 0.04))
        # Flue opening: a dark square just above the cap.
        f = 0.1
        cx, cz = 0.5 * (x0 + x1), 0.5 * (z0 + z1)
        m.face("chimney_cap", "soot", [(cx - f, CHIMNEY_TOP + 0.002, cz - f), (cx + f, CHIMNEY_TOP + 0.002, cz - f),
                                       (cx + f, CHIMNEY_TOP + 0.002, cz + f), (cx - f, CHIMNEY_TOP + 0.002, cz + f)],
               out=(0, 1, 0))

    def front(self):
        m = self.m
        for c in FRONT_WINDOWS:
            self.window("front", c, WIN_Y[0], WIN_Y[1], WIN_W, hole=True)
        # Door: recessed panel, jambs, casing, panels, a small light, a knob.
        a0, a1 = DOOR_X
        dz = D - DOOR_INSET
        m.face("door", "accent", [(a0, FH, dz), (a1, FH, dz), (a1, DOOR_TOP, dz), (a0, DOOR_TOP, dz)], out=(0, 0, 1))
        m.face("trim", "trim", [(a0, FH, dz), (a0, FH, D), (a0, DOOR_TOP, D), (a0, DOOR_TOP, dz)], out=(1, 0, 0))
        m.face("trim", "trim", [(a1, FH, dz), (a1, FH, D), (a1, DOOR_TOP, D), (a1, DOOR_TOP, dz)], out=(-1, 0, 0))
        m.face("trim", "trim", [(a0, DOOR_TOP, dz), (a1, DOOR_TOP, dz), (a1, DOOR_TOP, D), (a0, DOOR_TOP, D)],
               out=(0, -1, 0))
        m.face("trim", "trim", [(a0, FH + 0.001, dz), (a1, FH + 0.001, dz), (a1, FH + 0.001, D),
                                (a0, FH + 0.001, D)], out=(0, 1, 0))
        cw = 0.07
        m.box("trim", "trim", (a0 - cw, FH, D), (a0, DOOR_TOP, D + 0.035))
        m.box("trim", "trim", (a1, FH, D), (a1 + cw, DOOR_TOP, D + 0.035))
        m.box("trim", "trim", (a0 - cw - 0.01, DOOR_TOP, D), (a1 + cw + 0.01, DOOR_TOP + 0.08, D + 0.035))
        m.box("trim", "trim", (a0 - cw - 0.03, DOOR_TOP + 0.08, D), (a1 + cw + 0.03, DOOR_TOP + 0.1, D + 0.05))
        # Raised panels (two tall below, a glazed light above).
        pw = (a1 - a0 - 0.18) / 2
        for k in range(2):
            x0 = a0 + 0.06 + k * (pw + 0.06)
            m.box("door", "accent", (x0, FH + 0.12, dz), (x0 + pw, 1.1, dz + 0.02))
        gl = (a0 + 0.08, 1.22, a1 - 0.08, DOOR_TOP - 0.1)
        m.face("interior", "interior", [(gl[0], gl[1], dz + 0.002), (gl[2], gl[1], dz + 0.002),
                                        (gl[2], gl[3], dz + 0.002), (gl[0], gl[3], dz + 0.002)], out=(0, 0, 1))
        m.face("glass", "glass", [(gl[0], gl[1], dz + 0.01), (gl[2], gl[1], dz + 0.01),
                                  (gl[2], gl[3], dz + 0.01), (gl[0], gl[3], dz + 0.01)], out=(0, 0, 1))
        for (x0, y0, x1, y1) in ((gl[0] - 0.025, gl[1] - 0.025, gl[2] + 0.025, gl[1]),
                                 (gl[0] - 0.025, gl[3], gl[2] + 0.025, gl[3] + 0.025),
                                 (gl[0] - 0.025, gl[1], gl[0], gl[3]), (gl[2], gl[1], gl[2] + 0.025, gl[3]),
                                 (-0.01, gl[1], 0.01, gl[3]), (gl[0], 0.5 * (gl[1] + gl[3]) - 0.01, gl[2],
                                                                0.5 * (gl[1] + gl[3]) + 0.01)):
            m.box("door", "accent", (x0, y0, dz), (x1, y1, dz + 0.025))
        m.box("door", "metal", (a1 - 0.1, 1.0, dz), (a1 - 0.07, 1.2, dz + 0.02))
        m.prism("door", "metal", (a1 - 0.085, 1.08, dz + 0.02), (a1 - 0.085, 1.08, dz + 0.06), 0.02, 8)

    def other_windows(self):
        for wall in ("left", "right"):
            self.window(wall, 0.0, WIN_Y[0], WIN_Y[1], 0.7)
            self.window(wall, 0.0, 2.5, 2.92, 0.36, shutters=False, muntins=False)
        for a in (-1.25, 1.25):
            self.window("back", a, WIN_Y[0], WIN_Y[1], 0.7)
        self.window("back", 0.0, 1.3, 1.95, 0.5, shutters=False)

    def dormer(self):
        m = self.m
        xc, hw = DORMER_X, DORMER_HALF
        x0, x1 = xc - hw, xc + hw
        zf = DORMER_FRONT
        yb = roof_y(zf) - 0.08
        wt, pk = DORMER_WALL_TOP, DORMER_PEAK
        ztop = (RIDGE - wt) / SLOPE   # where the wall top line meets the main roof
        # Front wall: rectangle with the window, and its little gable.
        wa0, wa1, wy0, wy1 = xc - 0.18, xc + 0.18, roof_y(zf) + 0.09, wt - 0.06
        for (p0, p1, q0, q1) in ((x0, wa0, yb, wt), (wa1, x1, yb, wt), (wa0, wa1, yb, wy0), (wa0, wa1, wy1, wt)):
            m.face("walls", "walls", [(p0, q0, zf), (p1, q0, zf), (p1, q1, zf), (p0, q1, zf)], out=(0, 0, 1))
        m.face("walls", "walls", [(x0, wt, zf), (x1, wt, zf), (xc, pk - 0.05, zf)], out=(0, 0, 1))
        for xx, sx in ((x0, -1), (x1, 1)):
            m.face("walls", "walls", [(xx, yb, zf), (xx, wt, zf), (xx, wt, ztop), (xx, wt - 0.08, ztop - 0.08 / SLOPE)],
                   out=(sx, 0, 0))
        # Corner boards.
        for xx in (x0, x1):
            m.box("trim2", "trim2", (xx - 0.035, yb, zf - 0.06), (xx + 0.035, wt, zf + 0.02))
        # Window (flat, on a dark backing) with a white frame.
        m.face("interior", "interior", [(wa0, wy0, zf + 0.003), (wa1, wy0, zf + 0.003), (wa1, wy1, zf + 0.003),
                                        (wa0, wy1, zf + 0.003)], out=(0, 0, 1))
        m.face("glass", "glass", [(wa0, wy0, zf + 0.012), (wa1, wy0, zf + 0.012), (wa1, wy1, zf + 0.012),
                                  (wa0, wy1, zf + 0.012)], out=(0, 0, 1))
        c = 0.05
        for (p0, p1, q0, q1) in ((wa0 - c, wa0, wy0 - c, wy1 + c), (wa1, wa1 + c, wy0 - c, wy1 + c),
                                 (wa0, wa1, wy0 - c, wy0), (wa0, wa1, wy1, wy1 + c),
                                 (xc - 0.01, xc + 0.01, wy0, wy1), (wa0, wa1, 0.5 * (wy0 + wy1) - 0.01,
                                                                    0.5 * (wy0 + wy1) + 0.01)):
            m.box("trim", "trim", (p0, q0, zf), (p1, q1, zf + 0.03))
        # Dormer roof: two slopes from the peak, meeting the main roof at the back.
        k = (pk - wt) / hw
        ov = 0.08
        ze = zf + 0.1
        xe = hw + ov
        ye = pk - k * xe
        kslope = math.sqrt(1 + k * k)
        for sx in (-1, 1):
            peak_back = (RIDGE - pk) / SLOPE
            eave_back = (RIDGE - ye) / SLOPE
            top = [(xc, pk, ze), (xc + sx * xe, ye, ze), (xc + sx * xe, ye, eave_back), (xc, pk, peak_back)]
            m.face("roof", "roof", top, out=(sx * k, 1, 0),
                   uv_fn=lambda p, n: (p[2], (xe - abs(p[0] - xc)) * kslope))
            under = [(x, y - 0.05, z) for x, y, z in top]
            m.face("soffit", "trim2", under, out=(-sx * k, -1, 0))
            m.face("soffit", "trim2", [top[0], top[1], under[1], under[0]], out=(0, 0, 1))
            m.face("soffit", "trim2", [top[1], top[2], under[2], under[1]], out=(sx, 0, 0))

    def porch(self):
        m = self.m
        px0, px1 = PORCH_X
        pz0, pz1 = PORCH_Z
        fl = FH
        m.box("porch", "trim2", (px0 + 0.02, 0.0, pz0), (px1 - 0.02, fl - 0.08, pz1 - 0.02))
        wood_uv = lambda p, n: (p[2], p[0]) if abs(n[1]) > 0.5 else M.box_uv(p, n)
        m.box("porch", "porch_wood", (px0, fl - 0.08, pz0), (px1, fl, pz1 + 0.02), uv_fn=wood_uv)
        # Steps to the door.
        m.box("porch", "porch_wood", (-0.46, 0.0, pz1 + 0.02), (0.46, fl - 0.085, pz1 + 0.24), uv_fn=wood_uv)
        m.box("porch", "porch_wood", (-0.46, 0.0, pz1 + 0.24), (0.46, (fl - 0.085) / 2, pz1 + 0.46), uv_fn=wood_uv)
        # Posts: base block, octagonal shaft, capital.
        (zr0, yr0), (zr1, yr1) = PORCH_ROOF
        rslope = (yr0 - yr1) / (zr1 - zr0)
        pt = 0.06
        beam_z = pz1 - 0.05
        beam_top = yr0 - rslope * (beam_z - zr0) - pt
        beam_bot = beam_top - 0.1
        post_x = (px0 + 0.06, -0.5, 0.5, px1 - 0.06)
        for x in post_x:
            m.box("porch_posts", "trim", (x - 0.05, fl, beam_z - 0.05), (x + 0.05, fl + 0.3, beam_z + 0.05))
            m.prism("porch_posts", "trim", (x, fl + 0.3, beam_z), (x, beam_bot - 0.1, beam_z), 0.032, 8,
                    phase=math.pi / 8, caps=False)
            m.box("porch_posts", "trim", (x - 0.045, beam_bot - 0.1, beam_z - 0.045),
                  (x + 0.045, beam_bot, beam_z + 0.045))
        # Half posts against the wall.
        for x in (px0 + 0.06, px1 - 0.06):
            m.box("porch_posts", "trim", (x - 0.04, fl, D), (x + 0.04, beam_bot, D + 0.04))
        m.box("porch_posts", "trim2", (px0 - 0.02, beam_bot, beam_z - 0.05), (px1 + 0.02, beam_top, beam_z + 0.05))
        # Side beams back to the wall.
        for x in (px0 + 0.06, px1 - 0.06):
            m.box("porch_posts", "trim2", (x - 0.04, beam_bot + 0.02, D),
                  (x + 0.04, beam_top - 0.01, beam_z - 0.05))
        # Railings: top rail, bottom rail, balusters; a gap for the steps.
        def rail_x(xa, xb, z):
            m.box("railing", "trim", (xa, 0.78, z - 0.03), (xb, 0.83, z + 0.03))
            m.box("railing", "trim", (xa, fl + 0.06, z - 0.02), (xb, fl + 0.1, z + 0.02))
            n = max(2, int(round((xb - xa) / 0.11)))
            for k in range(n):
                x = xa + (k + 0.5) * (xb - xa) / n
                m.box("railing", "trim", (x - 0.013, fl + 0.1, z - 0.013), (x + 0.013, 0.78, z + 0.013))

        def rail_z(za, zb, x):
            m.box("railing", "trim", (x - 0.03, 0.78, za), (x + 0.03, 0.83, zb))
            m.box("railing", "trim", (x - 0.02, fl + 0.06, za), (x + 0.02, fl + 0.1, zb))
            n = max(2, int(round((zb - za) / 0.11)))
            for k in range(n):
                z = za + (k + 0.5) * (zb - za) / n
                m.box("railing", "trim", (x - 0.013, fl + 0.1, z - 0.013), (x + 0.013, 0.78, z + 0.013))

        rail_x(post_x[0] + 0.05, post_x[1] - 0.05, beam_z)
        rail_x(post_x[2] + 0.05, post_x[3] - 0.05, beam_z)
        rail_z(D + 0.04, beam_z - 0.05, post_x[0])
        rail_z(D + 0.04, beam_z - 0.05, post_x[3])
        # Shed roof over the porch.
        kslope = math.sqrt(1 + rslope * rslope)
        top = [(-PORCH_RX, yr0, zr0), (PORCH_RX, yr0, zr0), (PORCH_RX, yr1, zr1), (-PORCH_RX, yr1, zr1)]
        m.face("porch_roof", "roof", top, out=(0, 1, rslope),
               uv_fn=lambda p, n: (p[0], (zr1 - p[2]) * kslope))
        under = [(x, y - pt, z) for x, y, z in top]
        m.face("porch_roof", "trim2", under, out=(0, -1, -rslope))
        m.face("porch_roof", "trim2", [top[2], top[3], under[3], under[2]], out=(0, 0, 1))
        for i, sx in ((0, -1), (1, 1)):
            j = 3 if i == 0 else 2
            m.face("porch_roof", "trim2", [top[i], top[j], under[j], under[i]], out=(sx, 0, 0))
        # Flashing strip where it meets the wall.
        m.box("porch_roof", "trim2", (-PORCH_RX, yr0 - 0.01, D), (PORCH_RX, yr0 + 0.04, D + 0.03))

    def build(self):
        self.body()
        self.roof()
        self.chimney()
        self.front()
        self.other_windows()
        self.dormer()
        self.porch()
        return self.m


def generate(mesh_dir):
    m = House().build()
    header = [
        "Lahaut house, generated by tools/gen_assets.py: do not edit by hand.",
        "Frame: origin at the centre of the base, y up, front toward +z, scene units.",
        "Walls x in [%.2f, %.2f], z in [%.2f, %.2f], y in [%.2f, %.2f]; foundation y in [0, %.2f]."
        % (-W, W, -D, D, FH, WH, FH),
        "Roof ridge along x at y = %.2f (z = 0); eaves at |z| = %.2f." % (RIDGE, ZE),
        "Chimney x in [%.2f, %.2f], z in [%.2f, %.2f], top at y = %.2f (cap top, strings gather here)."
        % (CHIMNEY_X + CHIMNEY_Z + (CHIMNEY_TOP,)),
        "Front windows (openings) centred x = %s, width %.2f, y in [%.2f, %.2f]; glass at z = %.2f."
        % (", ".join("%.2f" % c for c in FRONT_WINDOWS), WIN_W, WIN_Y[0], WIN_Y[1], D - GLASS_INSET),
        "Curtain rods at y = %.2f, z = %.2f, x = centre +- %.2f." % (ROD_Y, ROD_Z, ROD_HALF),
        "Porch floor x in [%.2f, %.2f], z in [%.2f, %.2f], top y = %.2f." % (PORCH_X + PORCH_Z + (FH,)),
        "Object 'glass' (material 'glass') holds every pane: draw it translucent or skip it.",
    ]
    M.write_mtl(mesh_dir + "/house.mtl", MATERIALS,
                header=["Lahaut house materials, generated by tools/gen_assets.py.",
                        "Kd is the flat colour; where map_Kd is given the texture carries the colour."])
    return M.write_obj(mesh_dir + "/house.obj", m, mtllib="house.mtl", header=header)
