#!/usr/bin/env python3
"""Writes the example patterns as binary STL, in mm (the scenes read them with scale: 0.001).

step.stl    a two-step pattern: a 70 x 40 mm block 12 mm high with a 35 mm wide step on it,
            24 mm high in all (examples/pattern-step.yaml).
pocket.stl  two 24 mm ribs, 36 mm high, on a 6 mm base, with a 12 mm slot between them: the
            narrow pocket a mold fills badly (examples/pattern-pocket.yaml).

Each is a profile in the x-z plane, a union of rectangles, extruded along y. Its faces are cut
into triangles of at most 2.5 mm, so that the pattern's load and the mold's hardness painted on
its cells make a map, not one value per face. The surface is closed (the base on the flask's
bottom is a face too), every edge shared by two triangles, the triangles facing out.
Run it again after changing a profile:
    python3 examples/patterns/make_patterns.py
"""
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
MAX_EDGE_MM = 2.5


def breaks(values):
    """The sorted coordinates, with points added so that no interval is longer than MAX_EDGE_MM."""
    values = sorted(set(values))
    out = [values[0]]
    for a, b in zip(values, values[1:]):
        n = max(1, math.ceil((b - a) / MAX_EDGE_MM - 1e-9))
        out += [a + (b - a) * k / n for k in range(1, n + 1)]
    return out


def extrude(rects, y0, y1):
    """Triangles of the union of rectangles (x0, x1, z0, z1) in the x-z plane, swept from y0 to y1."""
    xs = breaks([v for r in rects for v in r[:2]])
    zs = breaks([v for r in rects for v in r[2:]])
    ys = breaks([y0, y1])

    def solid(x, z):  # a point of the profile
        return any(r[0] < x < r[1] and r[2] < z < r[3] for r in rects)

    def cell(i, k):  # the grid cell (i, k) of the profile is solid
        return 0 <= i < len(xs) - 1 and 0 <= k < len(zs) - 1 and solid(0.5 * (xs[i] + xs[i + 1]), 0.5 * (zs[k] + zs[k + 1]))

    tris = []

    def quad(a, b, c, d):  # the corners in turn, clockwise seen from outside
        tris.extend([(a, c, b), (a, d, c)])

    for i in range(len(xs) - 1):
        for k in range(len(zs) - 1):
            if not cell(i, k):
                continue
            xa, xb, za, zb = xs[i], xs[i + 1], zs[k], zs[k + 1]
            quad((xa, y0, za), (xa, y0, zb), (xb, y0, zb), (xb, y0, za))  # the end at y0, facing -y
            quad((xa, y1, za), (xb, y1, za), (xb, y1, zb), (xa, y1, zb))  # the end at y1, facing +y
            # The profile's boundary: a cell side with no solid cell beyond it, swept along y.
            for j in range(len(ys) - 1):
                ya, yb = ys[j], ys[j + 1]
                if not cell(i, k - 1):  # below: facing -z
                    quad((xa, ya, za), (xb, ya, za), (xb, yb, za), (xa, yb, za))
                if not cell(i, k + 1):  # above: facing +z
                    quad((xa, ya, zb), (xa, yb, zb), (xb, yb, zb), (xb, ya, zb))
                if not cell(i - 1, k):  # left: facing -x
                    quad((xa, ya, za), (xa, yb, za), (xa, yb, zb), (xa, ya, zb))
                if not cell(i + 1, k):  # right: facing +x
                    quad((xb, ya, za), (xb, ya, zb), (xb, yb, zb), (xb, yb, za))
    return tris


def write_stl(name, tris):
    path = os.path.join(HERE, name)
    with open(path, "wb") as f:
        f.write(name.encode().ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for a, b, c in tris:
            u = [b[i] - a[i] for i in range(3)]
            v = [c[i] - a[i] for i in range(3)]
            n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
            length = math.sqrt(sum(x * x for x in n))
            f.write(struct.pack("<12fH", *(x / length for x in n), *a, *b, *c, 0))
    print(f"{path}: {len(tris)} triangles")


# Profiles as rectangles (x0, x1, z0, z1) in mm.
STEP = [(-35, 35, 0, 12), (-17.5, 17.5, 12, 24)]
POCKET = [(-30, 30, 0, 6), (-30, -6, 6, 36), (6, 30, 6, 36)]

if __name__ == "__main__":
    write_stl("step.stl", extrude(STEP, -20, 20))
    write_stl("pocket.stl", extrude(POCKET, -20, 20))
