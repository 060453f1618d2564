#!/usr/bin/env python3
"""Natural sloshing frequencies of the chamfered prismatic tank by linear potential theory.

This file is part of cpmSloshFoam.

The tank (src/cpmParticles/geometry/prismaticTank): length L along x, breadth B along y, height H
along z (up); the four chamfers run along the whole length and cut the corners of the y-z
cross-section (lower ones lowerHeight high, upper ones upperHeight high, at the given angles to the
horizontal). The liquid fills it to the depth d.

Linear potential theory: velocity potential Phi = phi(x, y, z) cos(omega t) with
    Laplace(phi) = 0 in the liquid,  d phi/dn = 0 on the walls,  d phi/dz = (omega^2/g) phi on the
    still surface z = d.
Because the tank is a prism along x with vertical end walls x = +-L/2, the modes separate:
    phi = cos(m pi (x + L/2)/L) f(y, z),
and f solves, on the liquid's y-z cross-section (chamfered corners included),
    -Laplace_yz(f) + k^2 f = 0,  k = m pi/L,  df/dn = 0 on the walls,  df/dz = lambda f on the
    surface,  lambda = omega^2/g.
  - first length mode (waves along x, 'omega_L0'): m = 1, f even in y (the lowest such f);
  - first breadth mode (waves along y, 'omega_B0'): m = 0, f odd in y (f = 0 on y = 0).
Below the lower chamfers' top the breadth of the section shrinks with depth, so even the length mode
is not the rectangular tank's one: the 2D problem is solved numerically.

Method: Galerkin finite elements, linear triangles, on the half section 0 <= y <= w(z) (w the
half-breadth at height z) with a mapped structured mesh whose rows include the chamfer knuckle
heights, so that the walls are represented exactly. The generalised eigenproblem
K f = lambda M_s f (K: stiffness + k^2 mass, M_s: mass on the free surface) is solved for its
smallest lambda by inverse iteration with a banded Cholesky factor of K (positive definite: k > 0,
or the Dirichlet condition of the odd mode). Three meshes (n, 2n, 4n cells across the half breadth)
give a Richardson extrapolation with the observed order (about 2) and an error estimate.

Rectangular estimate: omega^2 = g k tanh(k d) with k = pi/L (length) and pi/B (breadth), i.e. the
tank without chamfers (what one gets with lowerHeight = upperHeight = 0; the script checks that its
FE solution reproduces this).

Usage
    naturalFrequencies.py [options]
        --case DIR          read the tank from DIR/constant/tankProperties (default: the tutorial
                            next to this script, if that file exists, else the built-in dimensions)
        --length L --breadth B --height H --lowerHeight h --lowerAngle a --upperHeight h
        --upperAngle a      override the dimensions [m, deg]
        --fillRatio r ...   d/H values (default 0.5 0.3)
        --n N               coarsest mesh: N cells across the half breadth (default 16)
        --fit wL wB         find L and B (H and chamfers fixed) such that the extrapolated
                            frequencies at the first fill ratio are wL and wB [rad/s]
        --g G               gravity [m/s^2] (default 9.81)
Python 3 standard library only.
"""

import argparse
import math
import operator
import os
import re
import sys

# The tutorial's tank (constant/tankProperties): chosen with --fit 6.618 8.364 at d/H = 0.5
DEFAULT = dict(length=0.5546, breadth=0.4018, height=0.4, lowerHeight=0.4 / 6, lowerAngle=45.0,
               upperHeight=0.4 / 3, upperAngle=45.0)

# Paper (Luo et al.), Sections 3 and 4.1: linear-theory values for the experiment's tank [rad/s]
PAPER = {0.5: (6.618, 8.364), 0.3: (5.598, 7.471)}


class Tank:
    def __init__(self, length, breadth, height, lowerHeight, lowerAngle, upperHeight, upperAngle):
        self.L, self.B, self.H = length, breadth, height
        self.hl, self.hu = lowerHeight, upperHeight
        self.wl = lowerHeight / math.tan(math.radians(lowerAngle)) if lowerHeight > 0 else 0.0
        self.wu = upperHeight / math.tan(math.radians(upperAngle)) if upperHeight > 0 else 0.0

    def halfBreadth(self, z):
        """Half-breadth of the cross-section at height z above the bottom."""
        inset = 0.0
        if self.hl > 0 and z < self.hl:
            inset = self.wl * (self.hl - z) / self.hl
        zu = self.H - self.hu
        if self.hu > 0 and z > zu:
            inset = max(inset, self.wu * (z - zu) / self.hu)
        return 0.5 * self.B - inset

    def kinks(self, d):
        """Heights strictly between 0 and d where the wall changes direction."""
        return sorted(z for z in (self.hl, self.H - self.hu) if 0 < z < d and 0 < z < self.H)


def meshRows(tank, d, n):
    """z levels of the mesh rows: the kinks are rows, cells about (B/2)/n high."""
    h = 0.5 * tank.B / n
    edges = [0.0] + tank.kinks(d) + [d]
    zs = [0.0]
    for a, b in zip(edges[:-1], edges[1:]):
        m = max(1, int(round((b - a) / h)))
        zs += [a + (b - a) * (i + 1) / m for i in range(m)]
    return zs


def smallestEigen(tank, d, n, k, odd):
    """Smallest lambda of K f = lambda M_s f on the half section with n cells across."""
    zs = meshRows(tank, d, n)
    nx = n + 1                                      # nodes per row
    nRows = len(zs)
    N = nx * nRows
    bw = nx + 1                                     # half bandwidth of the row-wise numbering

    def node(i, j):
        return i * nx + j

    y = [[tank.halfBreadth(z) * j / n for j in range(nx)] for z in zs]

    # Lower band of K: row r holds columns r - bw .. r at index c - r + bw
    K = [[0.0] * (bw + 1) for _ in range(N)]
    fixed = [False] * N
    if odd:
        for i in range(nRows):
            fixed[node(i, 0)] = True

    def addTriangle(nodes, pts):
        (x1, y1), (x2, y2), (x3, y3) = pts
        area2 = (x2 - x1) * (y3 - y1) - (x3 - x1) * (y2 - y1)
        area = 0.5 * abs(area2)
        b = (y2 - y3, y3 - y1, y1 - y2)
        c = (x3 - x2, x1 - x3, x2 - x1)
        for a in range(3):
            ra = nodes[a]
            if fixed[ra]:
                continue
            for bb in range(3):
                rb = nodes[bb]
                if rb > ra or fixed[rb]:
                    continue
                stiff = (b[a] * b[bb] + c[a] * c[bb]) / (4.0 * area)
                mass = area / 12.0 * (2.0 if a == bb else 1.0)
                K[ra][rb - ra + bw] += stiff + k * k * mass

    for i in range(nRows - 1):
        for j in range(n):
            n00, n01 = node(i, j), node(i, j + 1)
            n10, n11 = node(i + 1, j), node(i + 1, j + 1)
            p00, p01 = (y[i][j], zs[i]), (y[i][j + 1], zs[i])
            p10, p11 = (y[i + 1][j], zs[i + 1]), (y[i + 1][j + 1], zs[i + 1])
            addTriangle((n00, n01, n11), (p00, p01, p11))
            addTriangle((n00, n11, n10), (p00, p11, p10))
    for r in range(N):
        if fixed[r]:
            K[r][bw] = 1.0

    # Surface mass matrix (tridiagonal on the top row), applied as a function
    top = nRows - 1
    seg = [y[top][j + 1] - y[top][j] for j in range(n)]

    def applyMs(u):
        out = [0.0] * N
        for j in range(n):
            a, b = node(top, j), node(top, j + 1)
            s = seg[j] / 6.0
            out[a] += s * (2.0 * u[a] + u[b])
            out[b] += s * (u[a] + 2.0 * u[b])
        for r in range(N):
            if fixed[r]:
                out[r] = 0.0
        return out

    # Banded Cholesky K = C C^T in place (C lower, same band storage)
    C = K
    for r in range(N):
        row = C[r]
        c0 = max(0, r - bw)
        for c in range(c0, r + 1):
            lo = max(c0, c - bw)
            colRow = C[c]
            # sum_{m=lo}^{c-1} C[r][m] C[c][m]
            s = sum(map(operator.mul,
                        row[lo - r + bw:c - r + bw],
                        colRow[lo - c + bw:bw]))
            v = row[c - r + bw] - s
            if c == r:
                if v <= 0.0:
                    raise ArithmeticError("stiffness matrix not positive definite")
                row[bw] = math.sqrt(v)
            else:
                row[c - r + bw] = v / colRow[bw]

    def solve(rhs):
        x = list(rhs)
        for r in range(N):                          # forward: C z = rhs
            c0 = max(0, r - bw)
            row = C[r]
            s = sum(map(operator.mul, row[c0 - r + bw:bw], x[c0:r]))
            x[r] = (x[r] - s) / row[bw]
        for r in range(N - 1, -1, -1):              # backward: C^T x = z
            x[r] /= C[r][bw]
            xr = x[r]
            row = C[r]
            c0 = max(0, r - bw)
            for c in range(c0, r):
                x[c] -= row[c - r + bw] * xr
        return x

    # Inverse iteration from a start of the wanted symmetry: cos(k_y y) on the surface
    u = [0.0] * N
    for i in range(nRows):
        w = tank.halfBreadth(zs[i])
        for j in range(nx):
            u[node(i, j)] = math.sin(math.pi * y[i][j] / (2 * w)) if odd else 1.0
    lam, lamOld = 0.0, -1.0
    for it in range(200):
        Mu = applyMs(u)
        v = solve(Mu)
        Mv = applyMs(v)
        num = sum(a * b for a, b in zip(v, Mu))     # v^T M u = v^T K v (K v = M u)
        den = sum(a * b for a, b in zip(v, Mv))     # v^T M v
        lam = num / den
        scale = 1.0 / math.sqrt(den)
        u = [a * scale for a in v]
        if abs(lam - lamOld) < 1e-13 * abs(lam):
            break
        lamOld = lam
    return lam, N


def frequencies(tank, d, n, g, verbose=False):
    """Extrapolated (omega_L, omega_B) with error estimates, and the three meshes' values."""
    out = {}
    for name, k, odd in (("length", math.pi / tank.L, False), ("breadth", 0.0, True)):
        lams = []
        for m in (n, 2 * n, 4 * n):
            lam, N = smallestEigen(tank, d, m, k, odd)
            lams.append(lam)
            if verbose:
                print("    %-7s mode, %3d cells across the half breadth (%5d nodes): omega = %.5f rad/s"
                      % (name, m, N, math.sqrt(g * lam)))
        d1, d2 = lams[0] - lams[1], lams[1] - lams[2]
        if d2 != 0 and d1 / d2 > 1.0:
            p = math.log(d1 / d2, 2)
        else:
            p = 2.0
        ext = lams[2] - d2 / (2 ** p - 1)
        out[name] = (math.sqrt(g * ext), abs(math.sqrt(g * ext) - math.sqrt(g * lams[2])), p)
    return out


def rectangular(tank, d, g):
    """Rectangular-tank estimate omega^2 = g k tanh(k d), k = pi/L and pi/B."""
    kL, kB = math.pi / tank.L, math.pi / tank.B
    return (math.sqrt(g * kL * math.tanh(kL * d)), math.sqrt(g * kB * math.tanh(kB * d)))


def readTankProperties(path):
    """The tank sub-dictionary's scalar entries of a tankProperties file (simple parser)."""
    text = open(path).read()
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    m = re.search(r"\btank\s*\{([^}]*)\}", text)
    if not m:
        raise ValueError("%s: no tank { } sub-dictionary" % path)
    vals = {}
    for key, val in re.findall(r"(\w+)\s+([-+0-9.eE]+)\s*;", m.group(1)):
        vals[key] = float(val)
    aliases = {"depth": "length", "width": "breadth"}
    out = {}
    for key in DEFAULT:
        for k2 in [key] + [a for a, b in aliases.items() if b == key]:
            if k2 in vals:
                out[key] = vals[k2]
    if "type" in m.group(1) and not re.search(r"type\s+prismatic\s*;", m.group(1)):
        raise ValueError("%s: the tank is not of type prismatic" % path)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--case")
    for key in DEFAULT:
        ap.add_argument("--" + key, type=float)
    ap.add_argument("--fillRatio", type=float, nargs="+", default=[0.5, 0.3])
    ap.add_argument("--n", type=int, default=16)
    ap.add_argument("--fit", type=float, nargs=2, metavar=("wL", "wB"))
    ap.add_argument("--g", type=float, default=9.81)
    ap.add_argument("--verbose", action="store_true")
    args = ap.parse_args()

    dims = dict(DEFAULT)
    source = "built-in dimensions"
    case = args.case
    if case is None:
        here = os.path.dirname(os.path.abspath(__file__))
        if os.path.isfile(os.path.join(here, "constant", "tankProperties")):
            case = here
    if case is not None:
        path = os.path.join(case, "constant", "tankProperties")
        dims.update(readTankProperties(path))
        source = path
    for key in DEFAULT:
        if getattr(args, key) is not None:
            dims[key] = getattr(args, key)
            source = "command line"
    g = args.g

    if args.fit:
        r = args.fillRatio[0]
        wL, wB = args.fit

        def secant(f, x0, x1, tol=1e-7):
            f0, f1 = f(x0), f(x1)
            for _ in range(30):
                x2 = x1 - f1 * (x1 - x0) / (f1 - f0)
                x0, f0, x1, f1 = x1, f1, x2, f(x2)
                if abs(x1 - x0) < tol:
                    break
            return x1

        def omega(mode, L, B):
            t = Tank(**dict(dims, length=L, breadth=B))
            return frequencies(t, r * t.H, args.n, g)[mode][0]

        B = secant(lambda B: omega("breadth", dims["length"], B) - wB,
                   dims["breadth"], dims["breadth"] * 1.01)
        L = secant(lambda L: omega("length", L, B) - wL, dims["length"], dims["length"] * 1.01)
        print("fit at d/H = %g: length %.5f m, breadth %.5f m (height %g m, chamfers %g/%g m)"
              % (r, L, B, dims["height"], dims["lowerHeight"], dims["upperHeight"]))
        dims["length"], dims["breadth"] = L, B

    tank = Tank(**dims)
    print("Tank (%s): L = %g m (x), B = %g m (y), H = %g m (z); lower chamfers %g m high at %g deg,"
          " upper chamfers %g m high at %g deg" % (source, dims["length"], dims["breadth"],
                                                  dims["height"], dims["lowerHeight"],
                                                  dims["lowerAngle"], dims["upperHeight"],
                                                  dims["upperAngle"]))
    print("g = %g m/s^2; FE on the chamfered y-z section, meshes %d/%d/%d cells across the half"
          " breadth, Richardson-extrapolated" % (g, args.n, 2 * args.n, 4 * args.n))
    ok = True
    for r in args.fillRatio:
        d = r * tank.H
        res = frequencies(tank, d, args.n, g, args.verbose)
        rect = rectangular(tank, d, g)
        print("d/H = %g (d = %.4f m):" % (r, d))
        for name, i in (("length ", 0), ("breadth", 1)):
            w, err, p = res[name.strip()]
            line = ("  %s mode: omega = %.4f rad/s (+- %.1e, order %.2f), T = %.4f s;"
                    " rectangular estimate %.4f rad/s" % (name, w, err, p, 2 * math.pi / w, rect[i]))
            if r in PAPER:
                ref = PAPER[r][i]
                line += "; paper %.3f (%+.2f %%)" % (ref, 100 * (w - ref) / ref)
            print(line)

    # Self-check: without chamfers the FE must give the rectangular value
    flat = Tank(**dict(dims, lowerHeight=0.0, upperHeight=0.0))
    d = args.fillRatio[0] * flat.H
    res = frequencies(flat, d, max(4, args.n // 2), g)
    rect = rectangular(flat, d, g)
    for name, i in (("length", 0), ("breadth", 1)):
        e = abs(res[name][0] - rect[i]) / rect[i]
        ok = ok and e < 1e-4
        print("check: no chamfers, d/H = %g, %s mode: FE %.5f, analytic %.5f rad/s (%.1e relative)"
              % (args.fillRatio[0], name, res[name][0], rect[i], e))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
