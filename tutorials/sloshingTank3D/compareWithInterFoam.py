#!/usr/bin/env python3
"""Compare the force and moment of the liquid on the tank: cpmSloshFoam (this tutorial) against
interFoam (OpenFOAM's sloshingTank3D, run as in README.md with a forces function object added).

This file is part of cpmSloshFoam.

Usage: compareWithInterFoam.py <interFoamCase> [<cpmCase> [smooth]]
    interFoamCase  needs postProcessing/forces/0/force.dat and moment.dat of a `forces` function object
                   on patch walls with CofR (0 0 0) (README.md shows the entry)
    cpmCase        default: this folder; needs postProcessing/liquid/0/liquidState.dat (cpmLiquidState,
                   F = sum m (g - a) and M about CofG (0 0 0), global frame)
    smooth         [s] width of a centred moving average applied to both series (default 0.2 s, a tenth
                   of the roll period); 0: none
Both are the force of the liquid on the tank walls, weight included: interFoam's wall force also holds the
air's (its 1e5 Pa reference integrates to zero over the closed tank; the air's weight and inertia are
about 0.1 % of the water's). For each of F_y (across the tank, the roll direction), F_z and M_x (roll
moment) it prints mean, standard deviation, largest magnitude, the correlation of the two series and
the rms difference in units of interFoam's standard deviation, over the common times (interFoam's).
Standard library only.
"""
import bisect
import math
import os
import re
import sys


def readVof(path):
    t, v = [], []
    for line in open(path):
        if line.startswith("#"):
            continue
        nums = [float(x) for x in re.findall(r"[-+0-9.eE]+", line.replace("(", " ").replace(")", " "))]
        if len(nums) >= 4:
            t.append(nums[0])
            v.append(nums[1:4])
    return t, v


def readCpm(path):
    t, f, m = [], [], []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        v = [float(x) for x in line.split()]
        t.append(v[0])
        f.append(v[7:10])
        m.append(v[10:13])
    return t, f, m


def smoothed(t, y, width):
    """Centred moving average of the rows y over [t - width/2, t + width/2] (prefix sums)."""
    if width <= 0:
        return y
    n, nc = len(t), len(y[0])
    pre = [[0.0] * nc]
    for row in y:
        pre.append([a + b for a, b in zip(pre[-1], row)])
    out = []
    for i, ti in enumerate(t):
        lo = bisect.bisect_left(t, ti - width / 2)
        hi = bisect.bisect_right(t, ti + width / 2)
        out.append([(pre[hi][c] - pre[lo][c]) / (hi - lo) for c in range(nc)])
    return out


def at(t, y, x):
    k = bisect.bisect_left(t, x)
    if k <= 0:
        return y[0]
    if k >= len(t):
        return y[-1]
    a = (x - t[k - 1]) / (t[k] - t[k - 1])
    return [y0 + a * (y1 - y0) for y0, y1 in zip(y[k - 1], y[k])]


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    vofCase = sys.argv[1]
    cpmCase = sys.argv[2] if len(sys.argv) > 2 else os.path.dirname(os.path.abspath(__file__))
    width = float(sys.argv[3]) if len(sys.argv) > 3 else 0.2

    tv, fv = readVof(os.path.join(vofCase, "postProcessing", "forces", "0", "force.dat"))
    _, mv = readVof(os.path.join(vofCase, "postProcessing", "forces", "0", "moment.dat"))
    tc, fc, mc = readCpm(os.path.join(cpmCase, "postProcessing", "liquid", "0", "liquidState.dat"))
    fv, mv = smoothed(tv, fv, width), smoothed(tv, mv, width)
    fc, mc = smoothed(tc, fc, width), smoothed(tc, mc, width)
    tEnd = min(tv[-1], tc[-1])
    print("interFoam %d steps to %.2f s, cpmSloshFoam %d steps to %.2f s; moving average %g s; compared on"
          " interFoam's times up to %.2f s" % (len(tv), tv[-1], len(tc), tc[-1], width, tEnd))
    for name, yv, yc, comp, unit in (("F_y", fv, fc, 1, "N"), ("F_z", fv, fc, 2, "N"), ("M_x", mv, mc, 0, "N m")):
        a, b = [], []
        for i, t in enumerate(tv):
            if t <= tEnd:
                a.append(yv[i][comp])
                b.append(at(tc, yc, t)[comp])
        n = len(a)
        ma, mb = sum(a) / n, sum(b) / n
        sa = math.sqrt(sum((x - ma) ** 2 for x in a) / n)
        sb = math.sqrt(sum((x - mb) ** 2 for x in b) / n)
        cor = sum((x - ma) * (y - mb) for x, y in zip(a, b)) / n / (sa * sb)
        rd = math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)) / n) / sa
        print("%s [%s]: mean interFoam %.3e, CPM %.3e; std %.3e, %.3e (CPM/interFoam %.2f);"
              " max |.| %.3e, %.3e; correlation %.3f; rms difference %.2f std(interFoam)"
              % (name, unit, ma, mb, sa, sb, sb / sa, max(map(abs, a)), max(map(abs, b)), cor, rd))
    return 0


if __name__ == "__main__":
    sys.exit(main())
