#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-2.0-or-later
"""The three shipped parts of docs/parts.md, generated exactly: binary STL meshes (millimetres) and their hole lists.

  python3 scripts/make_parts.py OUT_DIR [--configs]
      writes OUT_DIR/<part>.stl; with --configs also OUT_DIR/<part>.yaml (render, detect, part-holes),
      <part>_scan.yaml (scan) and <part>_servo.yaml (servo, campaign), each with the part's hole list.
      The build writes the meshes into config/parts/ (not in git); the configs there are this script's, committed.

Parts (the part frame p: the front face at z_p = 0, material at z_p > 0, y_p "down" like the wall's frame s):
  flange      blind flange after EN 1092-1 DN100 PN16: disc D 220 x 20, 8 x D18 through on a 180 circle,
              central D50 blind bore 12 deep with a 1 x 45 deg chamfer
  boss_r150   cylindrical boss R 150 (axis along y_p), a D20 bore 30 deep tilted 15 deg off the local normal
  boss_r50    the same on R 50                          (about y_p), with a 1 x 45 deg chamfer
  plate       plate 150 x 100 x 12: D16 and D20 through, 30 apart; D16 and D17 through, 26 apart

Every surface is meshed so that its vertices lie exactly on the true surface; bores have 128 segments (the chord
error of a D50 bore is 25 (1 - cos(pi/128)) = 0.0075 mm), planar faces are triangulated coarsely (exact), curved
ones with facets under 2 mm (sag under 0.01 mm on R 50). Plain python3: no numpy.
"""
import math
import os
import struct
import sys

SEGMENTS = 128


def add(a, b):
    return (a[0] + b[0], a[1] + b[1], a[2] + b[2])


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def mul(s, a):
    return (s * a[0], s * a[1], s * a[2])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def unit(a):
    n = math.sqrt(dot(a, a))
    return (a[0] / n, a[1] / n, a[2] / n)


class MeshBuilder:
    """Triangles by their corner points; equal points (to 1e-7 mm) are one vertex, so pieces meshed apart join."""

    def __init__(self):
        self.index = {}
        self.vertices = []
        self.triangles = []

    def vertex(self, p):
        key = (round(p[0], 7), round(p[1], 7), round(p[2], 7))
        i = self.index.get(key)
        if i is None:
            i = len(self.vertices)
            self.index[key] = i
            self.vertices.append(key)
        return i

    def tri(self, a, b, c, outward):
        ia, ib, ic = self.vertex(a), self.vertex(b), self.vertex(c)
        if ia == ib or ib == ic or ic == ia:
            return
        pa, pb, pc = self.vertices[ia], self.vertices[ib], self.vertices[ic]
        n = cross(sub(pb, pa), sub(pc, pa))
        if dot(n, n) < 1e-18:
            return
        if dot(n, outward) < 0:
            ib, ic = ic, ib
        self.triangles.append((ia, ib, ic))

    def quad(self, a, b, c, d, outward):
        self.tri(a, b, c, outward)
        self.tri(a, c, d, outward)

    def check(self, name):
        """Closed and consistently wound: every directed edge once, and its reverse once."""
        edges = {}
        for t in self.triangles:
            for k in range(3):
                e = (t[k], t[(k + 1) % 3])
                edges[e] = edges.get(e, 0) + 1
        bad = [e for e, n in edges.items() if n != 1 or edges.get((e[1], e[0]), 0) != 1]
        if bad:
            a, b = self.vertices[bad[0][0]], self.vertices[bad[0][1]]
            raise SystemExit("%s: %d bad edges, e.g. %s-%s" % (name, len(bad), a, b))
        volume = 0.0
        for t in self.triangles:
            a, b, c = (self.vertices[i] for i in t)
            volume += dot(a, cross(b, c)) / 6.0
        if volume <= 0:
            raise SystemExit("%s: wound inward (volume %g)" % (name, volume))
        return volume

    def write_stl(self, path):
        with open(path, "wb") as f:
            f.write(b"p2pvs scripts/make_parts.py, millimetres".ljust(80, b" "))
            f.write(struct.pack("<I", len(self.triangles)))
            for t in self.triangles:
                a, b, c = (self.vertices[i] for i in t)
                n = cross(sub(b, a), sub(c, a))
                n = unit(n)
                f.write(struct.pack("<12fH", *n, *a, *b, *c, 0))


def zipper(mesh, outer, inner, angle, outward):
    """Triangles between two closed loops, both star-shaped in the map `angle` (point -> angle): merged by angle."""

    def angles(loop):
        out = []
        for p in loop:
            out.append((angle(p), p))
        out.sort(key=lambda x: x[0])
        return out

    A, B = angles(outer), angles(inner)
    m, n = len(A), len(B)

    def ang(L, i):
        return L[i % len(L)][0] + 2 * math.pi * (i // len(L))

    i = j = 0
    while i < m or j < n:
        if j >= n or (i < m and ang(A, i + 1) <= ang(B, j + 1)):
            mesh.tri(A[i % m][1], A[(i + 1) % m][1], B[j % n][1], outward(A[i % m][1]))
            i += 1
        else:
            mesh.tri(A[i % m][1], B[(j + 1) % n][1], B[j % n][1], outward(B[j % n][1]))
            j += 1


def bisect(f, lo, hi):
    """The root of f in [lo, hi] with f(lo) < 0 < f(hi), to double precision."""
    flo = f(lo)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if (f(mid) < 0) == (flo < 0):
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-13:
            break
    return 0.5 * (lo + hi)


class Hole:
    """A round bore: mouth centre O on the surface, axis a into the material, chamfer cone r + c - t for t <= c."""

    def __init__(self, name, origin, axis, diameter, depth, through=False, chamfer=0.0):
        self.name, self.origin, self.axis = name, origin, unit(axis)
        self.diameter, self.depth, self.through, self.chamfer = diameter, depth, through, chamfer
        ref = (0.0, 1.0, 0.0) if abs(self.axis[0]) > math.cos(math.radians(25)) else (1.0, 0.0, 0.0)
        x = sub(ref, mul(dot(ref, self.axis), self.axis))
        self.e1 = unit(x)
        self.e2 = cross(self.axis, self.e1)

    def point(self, t, rho, k):
        th = 2 * math.pi * k / SEGMENTS
        u = add(mul(math.cos(th), self.e1), mul(math.sin(th), self.e2))
        return add(add(self.origin, mul(t, self.axis)), mul(rho, u)), u

    def profile(self, depth_into):
        """Per segment: the mouth point S on the surface, K at the top of the bore, B at its bottom (or exit)."""
        r, c = 0.5 * self.diameter, self.chamfer
        S, K, Bt, U = [], [], [], []
        for k in range(SEGMENTS):
            _, u = self.point(0, 0, k)
            tb = bisect(lambda t: depth_into(self.point(t, r, k)[0]), -40.0, self.depth)
            if c > 0 and tb < c:
                tc = bisect(lambda t: depth_into(self.point(t, r + c - t, k)[0]), -40.0, c)
                S.append(self.point(tc, r + c - tc, k)[0])
                K.append(self.point(c, r, k)[0])
            else:
                S.append(self.point(tb, r, k)[0])
                K.append(S[-1])
            Bt.append(self.point(self.depth, r, k)[0])
            U.append(u)
        return S, K, Bt, U

    def mesh_cavity(self, mesh, S, K, Bt, U, blind):
        n = SEGMENTS
        for k in range(n):
            k1 = (k + 1) % n
            mid = unit(add(U[k], U[k1]))
            mesh.quad(S[k], S[k1], K[k1], K[k], mul(-1, add(mid, self.axis)))
            mesh.quad(K[k], K[k1], Bt[k1], Bt[k], mul(-1, mid))
            if blind:
                mesh.tri(Bt[k], Bt[k1], add(self.origin, mul(self.depth, self.axis)), mul(-1, self.axis))

    def yaml(self):
        o, a = self.origin, self.axis
        fmt = lambda v: "[%s]" % ", ".join(repr(round(x, 12) + 0.0) for x in v)
        lines = [
            "      %s:" % self.name,
            "        at: %s" % fmt(o),
            "        axis: %s" % fmt(a),
            "        diameter: %r" % self.diameter,
            "        depth: %r" % self.depth,
            "        through: %s" % ("true" if self.through else "false"),
            "        chamfer: [%r, %r]" % (self.chamfer, self.chamfer),
        ]
        return "\n".join(lines)


def grid_nodes(lo, hi, marks, step):
    """Sorted grid coordinates from lo to hi through every mark, no gap wider than step."""
    pts = sorted(set([lo, hi] + [m for m in marks if lo < m < hi]))
    out = [pts[0]]
    for a, b in zip(pts, pts[1:]):
        k = max(1, int(math.ceil((b - a) / step - 1e-9)))
        out += [a + (b - a) * i / k for i in range(1, k)] + [b]
    return out


class Sheet:
    """A structured grid on a surface, map(u, v) -> point; blocks of cells are left to holes' plugs."""

    def __init__(self, us, vs, point, normal, periodic_v=False):
        self.us, self.vs, self.point, self.normal, self.periodic = us, vs, point, normal, periodic_v
        self.blocks = []  # (i0, i1, j0, j1) node index ranges

    def block(self, u0, u1, v0, v1):
        i0, i1 = self.us.index(u0), self.us.index(u1)
        j0, j1 = self.vs.index(v0), self.vs.index(v1)
        self.blocks.append((i0, i1, j0, j1))
        return (i0, i1, j0, j1)

    def ncells_v(self):
        return len(self.vs) if self.periodic else len(self.vs) - 1

    def node(self, i, j):
        return self.point(self.us[i], self.vs[j % len(self.vs)])

    def in_block(self, i, j):
        return any(i0 <= i < i1 and j0 <= j < j1 for (i0, i1, j0, j1) in self.blocks)

    def mesh_cells(self, mesh):
        for i in range(len(self.us) - 1):
            for j in range(self.ncells_v()):
                if self.in_block(i, j):
                    continue
                a, b = self.node(i, j), self.node(i + 1, j)
                c, d = self.node(i + 1, j + 1), self.node(i, j + 1)
                n = self.normal(0.5 * (self.us[i] + self.us[i + 1]), self.vs[j % len(self.vs)])
                mesh.quad(a, b, c, d, n)

    def perimeter(self, blk):
        i0, i1, j0, j1 = blk
        pts = []
        for i in range(i0, i1 + 1):
            pts += [(i, j0), (i, j1)]
        for j in range(j0 + 1, j1):
            pts += [(i0, j), (i1, j)]
        return [self.node(i, j) for (i, j) in sorted(set(pts))]


def hole_angle(hole):
    """The angle of a point around a hole's axis (for faces across the axis)."""
    return lambda p: math.atan2(dot(sub(p, hole.origin), hole.e2), dot(sub(p, hole.origin), hole.e1))


def plug(mesh, sheet, blk, loop, angle, outward, rings=()):
    """The face between a block's boundary and a hole's mouth loop, through optional rings (curved faces)."""
    boundary = sheet.perimeter(blk)
    inner = loop
    for ring in rings:
        # A ring already on the surface, with one point per loop point: quads between them, then on outward.
        for k in range(len(inner)):
            k1 = (k + 1) % len(inner)
            mesh.quad(inner[k], inner[k1], ring[k1], ring[k], outward(inner[k]))
        inner = ring
    zipper(mesh, boundary, inner, angle, outward)


def flange():
    R, T, pcd = 110.0, 20.0, 90.0
    holes = [Hole("centre", (0.0, 0.0, 0.0), (0, 0, 1), 50.0, 12.0, chamfer=1.0)]
    for k in range(8):
        a = 2 * math.pi * k / 8
        holes.append(Hole("bolt%d" % (k + 1), (pcd * math.cos(a), pcd * math.sin(a), 0.0), (0, 0, 1), 18.0, T,
                          through=True))
    J, b = SEGMENTS, 5  # polar grid: phi steps of 360/128 deg; a bolt block spans 2 b of them (14 deg)
    rho_top = grid_nodes(26.0, R, [76.0, 104.0], 8.0)
    rho_bottom = grid_nodes(26.0, R, [76.0, 104.0], 8.0)
    phis = [2 * math.pi * j / J for j in range(J)]
    mesh = MeshBuilder()
    sheets = []
    for z, rhos, out in ((0.0, rho_top, (0, 0, -1)), (T, rho_bottom, (0, 0, 1))):
        s = Sheet(rhos, phis, lambda rho, phi, z=z: (rho * math.cos(phi), rho * math.sin(phi), z),
                  lambda rho, phi, out=out: out, periodic_v=True)
        blocks = []
        for k in range(8):
            jc = k * J // 8
            i0, i1 = rhos.index(76.0), rhos.index(104.0)
            s.blocks.append((i0, i1, jc - b, jc + b))
            blocks.append((i0, i1, jc - b, jc + b))
        sheets.append((s, blocks, out))
    # Blocks wrap around phi = 0: a block's j range may start below 0 (node() takes j mod J).
    for s, blocks, out in sheets:
        s.in_block = (lambda s: lambda i, j: any(i0 <= i < i1 and (j - j0) % len(s.vs) < j1 - j0
                                                   for (i0, i1, j0, j1) in s.blocks))(s)
        s.mesh_cells(mesh)
    depth_top = lambda p: p[2]
    depth_bottom = lambda p: T - p[2]
    # The centre bore: its chamfer's outer circle is the top grid's first ring (rho 26, the same 128 angles).
    c = holes[0]
    S, K, Bt, U = c.profile(depth_top)
    S = [sheets[0][0].node(0, k) for k in range(J)]  # the same points, bit for bit
    c.mesh_cavity(mesh, S, K, Bt, U, blind=True)
    # The bottom face's centre: a fan inside its first ring.
    for j in range(J):
        p, q = sheets[1][0].node(0, j), sheets[1][0].node(0, j + 1)
        mesh.tri(p, q, (0.0, 0.0, T), (0, 0, 1))
    for k, h in enumerate(holes[1:]):
        S, K, Bt, U = h.profile(depth_top)
        h.mesh_cavity(mesh, S, K, Bt, U, blind=False)
        plug(mesh, sheets[0][0], sheets[0][1][k], S, hole_angle(h), lambda p: (0, 0, -1))
        plug(mesh, sheets[1][0], sheets[1][1][k], Bt, hole_angle(h), lambda p: (0, 0, 1))
    # The rim.
    for j in range(J):
        a0, a1 = phis[j], phis[(j + 1) % J]
        p0, p1 = (R * math.cos(a0), R * math.sin(a0)), (R * math.cos(a1), R * math.sin(a1))
        out = (math.cos(0.5 * (a0 + a1)), math.sin(0.5 * (a0 + a1)), 0)
        if j == J - 1:
            out = (math.cos(a0 + math.pi / J), math.sin(a0 + math.pi / J), 0)
        mesh.quad((p0[0], p0[1], 0.0), (p1[0], p1[1], 0.0), (p1[0], p1[1], T), (p0[0], p0[1], T), out)
    return mesh, holes


def plate():
    W, H, T = 150.0, 100.0, 12.0
    holes = [
        Hole("a16", (-45.0, -20.0, 0.0), (0, 0, 1), 16.0, T, through=True),
        Hole("b20", (-15.0, -20.0, 0.0), (0, 0, 1), 20.0, T, through=True),
        Hole("c16", (10.0, 20.0, 0.0), (0, 0, 1), 16.0, T, through=True),
        Hole("d17", (36.0, 20.0, 0.0), (0, 0, 1), 17.0, T, through=True),
    ]
    half = {"a16": 14.0, "b20": 14.0, "c16": 13.0, "d17": 13.0}
    xm, ym = [], []
    for h in holes:
        xm += [h.origin[0] - half[h.name], h.origin[0] + half[h.name]]
        ym += [h.origin[1] - half[h.name], h.origin[1] + half[h.name]]
    xs = grid_nodes(-0.5 * W, 0.5 * W, xm, 8.0)
    ys = grid_nodes(-0.5 * H, 0.5 * H, ym, 8.0)
    mesh = MeshBuilder()
    sheets = []
    for z, out in ((0.0, (0, 0, -1)), (T, (0, 0, 1))):
        s = Sheet(xs, ys, lambda x, y, z=z: (x, y, z), lambda x, y, out=out: out)
        blocks = [s.block(h.origin[0] - half[h.name], h.origin[0] + half[h.name], h.origin[1] - half[h.name],
                          h.origin[1] + half[h.name]) for h in holes]
        s.mesh_cells(mesh)
        sheets.append((s, blocks))
    for k, h in enumerate(holes):
        S, K, Bt, U = h.profile(lambda p: p[2])
        h.mesh_cavity(mesh, S, K, Bt, U, blind=False)
        plug(mesh, sheets[0][0], sheets[0][1][k], S, hole_angle(h), lambda p: (0, 0, -1))
        plug(mesh, sheets[1][0], sheets[1][1][k], Bt, hole_angle(h), lambda p: (0, 0, 1))
    side(mesh, xs, ys, T)
    return mesh, holes


def side(mesh, xs, ys, T):
    """The four sides of a box-like plate from its grid's edge nodes."""
    x0, x1, y0, y1 = xs[0], xs[-1], ys[0], ys[-1]
    for a, b in zip(xs, xs[1:]):
        mesh.quad((a, y0, 0.0), (b, y0, 0.0), (b, y0, T), (a, y0, T), (0, -1, 0))
        mesh.quad((a, y1, 0.0), (b, y1, 0.0), (b, y1, T), (a, y1, T), (0, 1, 0))
    for a, b in zip(ys, ys[1:]):
        mesh.quad((x0, a, 0.0), (x0, b, 0.0), (x0, b, T), (x0, a, T), (-1, 0, 0))
        mesh.quad((x1, a, 0.0), (x1, b, 0.0), (x1, b, T), (x1, a, T), (1, 0, 0))


def boss(R, half_angle_deg, name):
    """A cylinder segment (axis along y_p through (0, 0, R)) on a flat back, with the tilted chamfered bore."""
    L, back, tilt = 50.0, 45.0, math.radians(15.0)
    hole = Hole("bore", (0.0, 0.0, 0.0), (math.sin(tilt), 0.0, math.cos(tilt)), 20.0, 30.0, chamfer=1.0)
    Phi = math.radians(half_angle_deg)
    point = lambda phi, y: (R * math.sin(phi), y, R - R * math.cos(phi))
    normal = lambda phi, y: (math.sin(phi), 0.0, -math.cos(phi))
    depth_into = lambda p: R - math.sqrt(p[0] ** 2 + (p[2] - R) ** 2)
    blockArc, blockY = 24.0, 20.0  # the hole's block: arc length and y from the mouth centre (mm)
    step = min(2.0, math.sqrt(0.08 * R))  # facet sag s^2 / (8 R) under 0.01 mm
    phis = grid_nodes(-Phi, Phi, [-blockArc / R, blockArc / R], step / R)
    ys = grid_nodes(-L, L, [-blockY, blockY], 10.0)
    s = Sheet(phis, ys, point, normal)
    blk = s.block(-blockArc / R, blockArc / R, -blockY, blockY)
    mesh = MeshBuilder()
    s.mesh_cells(mesh)
    S, K, Bt, U = hole.profile(depth_into)
    hole.mesh_cavity(mesh, S, K, Bt, U, blind=True)
    # Rings on the surface from the mouth to near the block's edge, along rays in the (arc, y) plane.
    def param(p):
        return (R * math.atan2(p[0], R - p[2]), p[1])

    def to_edge(a, y):
        # From (0, 0) along (a, y) to the block's rectangle.
        sx = blockArc / abs(a) if abs(a) > 1e-12 else float("inf")
        sy = blockY / abs(y) if abs(y) > 1e-12 else float("inf")
        return min(sx, sy)

    rings = []
    for frac in (0.2, 0.4, 0.6, 0.8, 0.93):
        ring = []
        for p in S:
            a, y = param(p)
            e = to_edge(a, y)
            a2, y2 = a + frac * (e - 1) * a, y + frac * (e - 1) * y
            ring.append(point(a2 / R, y2))
        rings.append(ring)
    outward = lambda p: normal(math.atan2(p[0], R - p[2]), p[1])
    plug(mesh, s, blk, S, lambda p: math.atan2(param(p)[1], param(p)[0]), outward, rings)
    # Sides (x = +-R sin Phi), back (z = back), ends (y = +-L).
    xs = R * math.sin(Phi)
    zs = R - R * math.cos(Phi)
    for a, b in zip(ys, ys[1:]):
        mesh.quad((-xs, a, zs), (-xs, b, zs), (-xs, b, back), (-xs, a, back), (-1, 0, 0))
        mesh.quad((xs, a, zs), (xs, b, zs), (xs, b, back), (xs, a, back), (1, 0, 0))
        mesh.quad((-xs, a, back), (xs, a, back), (xs, b, back), (-xs, b, back), (0, 0, 1))
    for y, out in ((-L, (0, -1, 0)), (L, (0, 1, 0))):
        centre = (0.0, y, 0.5 * (zs + back))
        ring = [point(phi, y) for phi in phis] + [(xs, y, back), (-xs, y, back)]
        for k in range(len(ring)):
            mesh.tri(ring[k], ring[(k + 1) % len(ring)], centre, out)
    return mesh, [hole]


PARTS = {
    "flange": (flange, "blind flange DN100 PN16 (EN 1092-1): D220 x 20, 8 x D18 through on PCD 180, "
               "central D50 blind bore 12 deep, 1 x 45 deg chamfer", "bolt1"),
    "boss_r150": (lambda: boss(150.0, 25.0, "boss_r150"), "cylindrical boss R150, D20 bore 30 deep tilted 15 deg "
                  "off the normal (about y_p), 1 x 45 deg chamfer", "bore"),
    "boss_r50": (lambda: boss(50.0, 50.0, "boss_r50"), "cylindrical boss R50, D20 bore 30 deep tilted 15 deg off "
                 "the normal (about y_p), 1 x 45 deg chamfer", "bore"),
    "plate": (plate, "plate 150 x 100 x 12: D16 and D20 through 30 apart, D16 and D17 through 26 apart", "d17"),
}


HEADER = """# SPDX-License-Identifier: GPL-2.0-or-later
# {name}: {what}.
# Written by scripts/make_parts.py (edit the script, not this file); the mesh {name}.stl is written by the build.
# Part frame p: front face at z_p = 0, material at z_p > 0, y_p down; hole lists in millimetres (docs/parts.md).
"""

SCENE = """scene:
  part:
    mesh: {name}.stl          # beside this file
    unit: mm
    pose: [0, 0, 0, 0, 0, 0]  # wMp: the part in the world (m, deg; R = Rz(a) Ry(b) Rx(c))
    target: {target}
{holes}
"""

RENDER = """{header}# p2pvs render config/parts/{name}.yaml --camera-pose 0,0,0.45,0,0,0 --out out/{name}
# p2pvs detect config/parts/{name}.yaml --camera-pose 0.02,-0.01,0.45,0,5,0
# p2pvs part-holes config/parts/{name}.yaml     (the declared holes against those found in the mesh)

seed: 1
{scene}camera:
  type: d435
"""

SCAN = """{header}# p2pvs scan config/parts/{name}_scan.yaml --out out/{name}_scan

seed: 1
scan:
  d: [0.35, 0.6, 0.125]    # m, camera to the target hole along its axis
  l: [0.0, 0.1, 0.05]      # m, along x_h
  theta: [-20, 20, 20]     # deg
  phi: [-20, 20, 20]       # deg
  trials: 5
  max_position_error: 0.005
  max_axis_error: 2.0
  threads: 0
{scene}camera:
  type: d435
"""

# The servo, its policy and the poses: the same in the kinematic servo config and the whole chain's.
SERVO_AND_POSES = """tolerance: 0.0001
axis_length: 0.1
seed: 1
servo:
  form: pseudo_inverse_tool
  tau: 0.004
  v_max: 0.05
  w_max: 40.0
  saturation: {{type: acceleration, a_max: 1.0, alpha_max: 100.0, gain_t: 10.0, gain_r: 10.0}}
poses:
  initial_cMh: [0.03, 0.12, 0.5, 0, 6, 4]   # the target seen from the camera at the start (0.5 m away)
  desired_cMh: [0, 0.15, 0.4, 0, 0, 0]      # the stand-off: 0.4 m in front of the target's mouth
  cMt: [0, 0.15, 0, 0, 0, 0]                # the tool on the camera's side, its axis 0.15 m beside the optical axis
"""

SERVO = """{header}# p2pvs servo config/parts/{name}_servo.yaml --out out/{name}_servo
# p2pvs campaign config/parts/{name}_servo.yaml --out out/{name}_campaign

duration: 6.0               # the time-optimal bound from the campaign's starts is 2 to 3 s (docs/parts.md)
start_delay: 0.5
""" + SERVO_AND_POSES + """robot: kinematic
camera: {camera}
{scene}  floor: {{enabled: false}}  # seen beside the part or through its holes the floor defeats the detector (docs/parts.md)
campaign:
  runs: 100
  seed: 1000
  d: [0.45, 0.55]
  l: [0.0, 0.05]
  theta: [-8, 8]
  phi: [-8, 8]
  fixture_error_mm: 10      # each run's part believed off its true pose by up to +-10 mm along each axis of p
  fixture_error_deg: 3      # and +-3 deg about each; runs.csv gets the drawn error and the hole the tool ended on
"""

# The whole chain (the simulated KR120, the rendered D435, the fused filter, the acceleration policy) on one hole of
# the part; scripts/part_chain.py runs it on each hole in turn. The part faces the robot as the paper's wall does,
# its centre 0.2 m nearer than the paper's hole (wMh of config/paper_experiment_full.yaml): with the 0.4 m stand-off
# the goal is then where the paper's is, in the KR120's reach (at the paper's 2.4 m the goal has no IK solution).
CHAIN = """{header}# The whole chain on one hole:   p2pvs servo config/parts/{name}_chain.yaml --out out/{name}_chain
# on each hole of the part:      python3 scripts/part_chain.py config/parts/{name}_chain.yaml --out out/{name}_chain

duration: 10.0
start_delay: 1.0
""" + SERVO_AND_POSES + """robot:
  type: kr120
  config: ../kr120r2500pro.yaml
camera:
  type: d435
  search_window: 5          # hole diameters (3 by default): the part's edge in a bolt's window tilts its wall (docs/parts.md)
measurement:
  filter: fused
fixture:                    # the part is believed a little off where it is; the detector is told its holes
  error_mm: [2, -3, 1]
  error_deg: [0.3, -0.2, 0.5]
  tolerance_mm: 5
  tolerance_deg: 1
{scene}  floor: {{enabled: false}}  # seen through the through bolt holes the floor defeats the detector (docs/parts.md)
"""


CHAIN_PARTS = ("flange",)

# The servo's camera: the bosses' faces curve off the one wall plane the detector fits within its default window of 3
# hole diameters; a window of 1.5 keeps to the mouth's neighbourhood (docs/parts.md#the-bosss-bore-axis).
SERVO_CAMERA = {"boss_r150": "{type: d435, search_window: 1.5}  # the face curves: docs/parts.md#the-bosss-bore-axis",
                "boss_r50": "{type: d435, search_window: 1.5}  # the face curves: docs/parts.md#the-bosss-bore-axis"}


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    if len(args) != 1 or any(a not in ("--configs",) for a in argv[1:] if a.startswith("--")):
        print(__doc__)
        return 2
    out = args[0]
    os.makedirs(out, exist_ok=True)
    for name, (make, what, target) in PARTS.items():
        mesh, holes = make()
        volume = mesh.check(name)
        mesh.write_stl(os.path.join(out, name + ".stl"))
        if "--configs" in argv:
            holes_yaml = "    holes:                    # the part frame, mm; chamfer [width, depth]\n" + \
                "\n".join(h.yaml() for h in holes)
            header = HEADER.format(name=name, what=what)
            scene = SCENE.format(name=name, target=target, holes=holes_yaml)
            for suffix, template in (("", RENDER), ("_scan", SCAN), ("_servo", SERVO)):
                with open(os.path.join(out, name + suffix + ".yaml"), "w") as f:
                    f.write(template.format(header=header, name=name, scene=scene,
                                            camera=SERVO_CAMERA.get(name, "d435")))
            if name in CHAIN_PARTS:
                chain_scene = scene.replace("    pose: [0, 0, 0, 0, 0, 0]  # wMp: the part in the world",
                                            "    pose: [2.2, 0, 0.6, -90, 0, -90]  # wMp: the part in the world")
                with open(os.path.join(out, name + "_chain.yaml"), "w") as f:
                    f.write(CHAIN.format(header=header, name=name, scene=chain_scene))
        print("%s: %d triangles, %d vertices, volume %.1f cm^3, %d holes" %
              (name, len(mesh.triangles), len(mesh.vertices), volume / 1000, len(holes)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
