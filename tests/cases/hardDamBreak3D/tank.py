"""Writes the tank of tests/cases/hardDamBreak3D as a closed ASCII STL: a box with a block on its floor.

Usage: tank.py <file.stl>

The geometry of the dam break with an obstacle of Kleefsman et al. (2005, J. Comput. Phys. 206, 363-393;
the SPHERIC benchmark 2): tank 3.22 x 1.0 x 1.0 m, a block 0.161 x 0.403 x 0.161 m on the floor at
x = 0.6635-0.8245 m, centred in y (y = 0.2985-0.7015 m). The liquid domain is the union of the cells of
the grid xs x ys x zs below, less the block's cell; its boundary is made of the cell faces between a
domain cell and a non-domain one, two triangles each, oriented outwards (out of the liquid). All faces
lie on one grid, so the surface is closed and conforming (every edge used once in each direction).
"""
import sys

xs = [0.0, 0.6635, 0.8245, 3.22]
ys = [0.0, 0.2985, 0.7015, 1.0]
zs = [0.0, 0.161, 1.0]
block = (1, 1, 0)


def inside(i, j, k):
    return 0 <= i < 3 and 0 <= j < 3 and 0 <= k < 2 and (i, j, k) != block


def corner(i, j, k):
    return (xs[i], ys[j], zs[k])


tris = []
for i in range(3):
    for j in range(3):
        for k in range(2):
            if not inside(i, j, k):
                continue
            # The six faces: (axis, side, neighbour, the face's 4 corners counter-clockwise seen from outside)
            faces = [
                ((i - 1, j, k), [(i, j, k), (i, j, k + 1), (i, j + 1, k + 1), (i, j + 1, k)]),
                ((i + 1, j, k), [(i + 1, j, k), (i + 1, j + 1, k), (i + 1, j + 1, k + 1), (i + 1, j, k + 1)]),
                ((i, j - 1, k), [(i, j, k), (i + 1, j, k), (i + 1, j, k + 1), (i, j, k + 1)]),
                ((i, j + 1, k), [(i, j + 1, k), (i, j + 1, k + 1), (i + 1, j + 1, k + 1), (i + 1, j + 1, k)]),
                ((i, j, k - 1), [(i, j, k), (i, j + 1, k), (i + 1, j + 1, k), (i + 1, j, k)]),
                ((i, j, k + 1), [(i, j, k + 1), (i + 1, j, k + 1), (i + 1, j + 1, k + 1), (i, j + 1, k + 1)]),
            ]
            for nb, quad in faces:
                if not inside(*nb):
                    a, b, c, d = [corner(*q) for q in quad]
                    tris.append((a, b, c))
                    tris.append((a, c, d))


def normal(a, b, c):
    u = [b[n] - a[n] for n in range(3)]
    v = [c[n] - a[n] for n in range(3)]
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


with open(sys.argv[1], "w") as f:
    f.write("solid tank\n")
    for t in tris:
        nrm = normal(*t)
        f.write("  facet normal %g %g %g\n    outer loop\n" % nrm)
        for p in t:
            f.write("      vertex %.6f %.6f %.6f\n" % p)
        f.write("    endloop\n  endfacet\n")
    f.write("endsolid tank\n")
