# This file is part of sphFoam, GPL-3.0-or-later (see LICENSE).
"""Closed triangulated bodies written as ASCII STL, for the packing tests
and tutorials (sphPacking's triSurface shape).

    python3 stlbody.py ellipsoid OUT.stl --centre 0.2 0.2 0.2 --axes 0.12 0.1 0.08
    python3 stlbody.py ellipsoid OUT.stl ... --open     (one triangle left out)

ellipsoid(): a latitude-longitude mesh with single pole vertices, outward
normals; every edge is shared by exactly two triangles.
"""
import argparse
import math


def ellipsoid(centre, axes, n_lat=24, n_lon=48):
    cx, cy, cz = centre
    a, b, c = axes
    verts = [(cx, cy, cz + c)]
    for i in range(1, n_lat):
        th = math.pi * i / n_lat
        for j in range(n_lon):
            ph = 2 * math.pi * j / n_lon
            verts.append((cx + a * math.sin(th) * math.cos(ph),
                          cy + b * math.sin(th) * math.sin(ph),
                          cz + c * math.cos(th)))
    verts.append((cx, cy, cz - c))
    south = len(verts) - 1

    def ring(i, j):
        return 1 + (i - 1) * n_lon + (j % n_lon)

    tris = []
    for j in range(n_lon):
        tris.append((0, ring(1, j), ring(1, j + 1)))
    for i in range(1, n_lat - 1):
        for j in range(n_lon):
            p, q = ring(i, j), ring(i, j + 1)
            r, s = ring(i + 1, j), ring(i + 1, j + 1)
            tris.append((p, r, s))
            tris.append((p, s, q))
    for j in range(n_lon):
        tris.append((south, ring(n_lat - 1, j + 1), ring(n_lat - 1, j)))
    return verts, tris


def write_stl(path, verts, tris, name="body"):
    def sub(u, v):
        return (u[0] - v[0], u[1] - v[1], u[2] - v[2])

    with open(path, "w") as f:
        f.write("solid %s\n" % name)
        for t in tris:
            p0, p1, p2 = (verts[k] for k in t)
            u, v = sub(p1, p0), sub(p2, p0)
            n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
            m = math.sqrt(sum(x * x for x in n)) or 1.0
            f.write("  facet normal %.9e %.9e %.9e\n    outer loop\n" % tuple(x / m for x in n))
            for p in (p0, p1, p2):
                f.write("      vertex %.12e %.12e %.12e\n" % p)
            f.write("    endloop\n  endfacet\n")
        f.write("endsolid %s\n" % name)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("shape", choices=["ellipsoid"])
    ap.add_argument("out")
    ap.add_argument("--centre", type=float, nargs=3, default=(0, 0, 0))
    ap.add_argument("--axes", type=float, nargs=3, default=(1, 1, 1))
    ap.add_argument("--n-lat", type=int, default=24)
    ap.add_argument("--n-lon", type=int, default=48)
    ap.add_argument("--open", action="store_true", help="leave one triangle out (not closed)")
    args = ap.parse_args()
    verts, tris = ellipsoid(args.centre, args.axes, args.n_lat, args.n_lon)
    if args.open:
        tris = tris[1:]
    write_stl(args.out, verts, tris)
    print("wrote %s: %d triangles" % (args.out, len(tris)))


if __name__ == "__main__":
    main()
