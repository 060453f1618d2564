"""Checks of the hydrostatic case test (tests/cases/hydrostatic/run).

Usage: check.py <caseDir> <endTime>

1. Pressure, as the issue states it: max |p - rho g (d - z)| over fluid particles deeper than 3 L0 below
   the nominal still-water level d (top of the fluid box) <= 2 % of rho g d. The solver imposes p = 0 at
   the free-surface particle centres, half a spacing below d, so this error contains rho g L0/2 (the test
   case has d = 30 L0: 1.67 %). The error against the level zs of the top particles is printed too.
   Also: |zs - d| <= L0 (the surface stays where the fluid box put it).
   "Up" and the depth are along -g, which must be along a coordinate axis (the sideways variant of the
   test has g along -x).
2. Rest: max |x(t_last) - x(t_first)| over all particles <= 0.1 L0 (the cloud keeps particle order;
   t_first is the earliest write, 0 if the solver writes the initial state).
3. Walls: no fluid particle outside the tank box (inner wall faces) at any write time.
"""
import math
import os
import sys

import cpmCase as cc


def main():
    case = sys.argv[1]
    endTime = float(sys.argv[2])
    const = os.path.join(case, "constant")
    rho = cc.dictScalar(os.path.join(const, "transportProperties"), "rho")
    gv = cc.gravity(case)
    g = math.sqrt(sum(v * v for v in gv))
    # the axis of gravity and the sign of up along it
    ax = max(range(3), key=lambda k: abs(gv[k]))
    if any(abs(gv[k]) > 1e-9 * g for k in range(3) if k != ax):
        return cc.check(False, "hydrostatic: gravity along a coordinate axis", "g = %s" % (gv,))
    s = 1.0 if gv[ax] < 0 else -1.0
    L0 = cc.dictScalar(os.path.join(const, "cpmProperties"), "spacing")
    tankFile = os.path.join(const, "tankProperties")
    tMin = cc.dictVector(tankFile, "tank/min")
    tMax = cc.dictVector(tankFile, "tank/max")
    fMax = cc.dictVector(tankFile, "fluid/max")
    fMin = cc.dictVector(tankFile, "fluid/min")
    # height along up of a point; the tank's bottom (along up) is h = 0
    base = tMin[ax] if s > 0 else tMax[ax]
    def h(x):
        return s * (x[ax] - base)
    d = h(fMax) if s > 0 else h(fMin)
    pScale = rho * g * d

    times = cc.cloudTimes(case)
    ok = True
    if len(times) < 2 or abs(times[-1][0] - endTime) > 1e-6:
        return cc.check(False, "hydrostatic: writes up to endTime", "write times %s" % [n for _, n in times])
    first, last = times[0][1], times[-1][1]
    c0 = cc.readCloud(case, first, ("kind",))
    c1 = cc.readCloud(case, last, ("p", "kind", "freeSurface"))
    x1, p, kind, fs = c1["positions"], c1["p"], c1["kind"], c1["freeSurface"]
    n = len(x1)
    nFluid = sum(1 for k in kind if k == 0)
    print("case %s: %d particles (%d fluid, %d wall), L0 = %g, d = %g, rho g d = %g Pa, writes %s .. %s%s"
          % (case, n, nFluid, n - nFluid, L0, d, pScale, first, last,
             "" if (ax, s) == (2, 1.0) else ", up = %s%s" % ("+" if s > 0 else "-", "xyz"[ax])))

    # 1. pressure
    zTop = max(h(x1[i]) for i in range(n) if kind[i] == 0)
    top = [h(x1[i]) for i in range(n) if kind[i] == 0 and fs[i] == 1 and h(x1[i]) > zTop - 0.5 * L0]
    zs = sum(top) / len(top) if top else zTop
    errS = errD = 0.0
    worst = None
    nDeep = 0
    for i in range(n):
        if kind[i] != 0 or h(x1[i]) >= d - 3 * L0:
            continue
        nDeep += 1
        e = abs(p[i] - rho * g * (zs - h(x1[i])))
        if e > errS:
            errS, worst = e, i
        errD = max(errD, abs(p[i] - rho * g * (d - h(x1[i]))))
    okP = nDeep > 0 and errD <= 0.02 * pScale
    ok &= cc.check(
        okP,
        "hydrostatic pressure at t = %s: max |p - rho g (d - z)| / (rho g d) <= 2 %%" % last,
        "%.3f %% over %d fluid particles deeper than 3 L0 (d = %.5g m, L0/(2d) = %.2f %%); "
        "against the top-particle level zs = %.5g m: %.3f %%, worst at %s p = %.2f Pa"
        % (100 * errD / pScale, nDeep, d, 100 * L0 / (2 * d), zs, 100 * errS / pScale,
           None if worst is None else tuple(round(v, 5) for v in x1[worst]),
           p[worst] if worst is not None else float("nan")),
    )
    cc.figure("pError", 100 * errD / pScale)
    cc.figure("pErrorLevel", 100 * errS / pScale)
    okS = abs(zs - d) <= L0
    ok &= cc.check(okS, "free-surface level zs within L0 of the nominal depth d",
                   "zs - d = %.3f L0, %d surface particles in the top layer" % ((zs - d) / L0, len(top)))

    # 2. rest
    x0 = c0["positions"]
    if len(x0) != n:
        ok &= cc.check(False, "particle count constant", "%d at %s, %d at %s" % (len(x0), first, n, last))
    else:
        dmax = 0.0
        iw = 0
        for i in range(n):
            dd = math.sqrt(sum((x1[i][k] - x0[i][k]) ** 2 for k in range(3)))
            if dd > dmax:
                dmax, iw = dd, i
        ok &= cc.check(dmax <= 0.1 * L0,
                       "particles at rest: max displacement %s -> %s <= 0.1 L0" % (first, last),
                       "%.4f L0 = %.3g m, particle %d (%s) at %s"
                       % (dmax / L0, dmax, iw, "fluid" if kind[iw] == 0 else "wall",
                          tuple(round(v, 5) for v in x1[iw])))

    # 3. walls: every write time
    nOut = 0
    worstPen = 0.0
    for (_, name) in times:
        xs = cc.readPositions(case, name)
        ks = c1["kind"] if len(xs) == n else cc.readField(case, name, "kind")
        for i, x in enumerate(xs):
            if ks[i] != 0:
                continue
            pen = max(max(tMin[k] - x[k], x[k] - tMax[k]) for k in range(3))
            if pen > 0:
                nOut += 1
                worstPen = max(worstPen, pen)
    ok &= cc.check(nOut == 0, "no fluid particle inside the walls (outside the tank box) at %d write times"
                   % len(times), "%d found, deepest %.3g L0 into the wall" % (nOut, worstPen / L0))
    return ok


if __name__ == "__main__":
    sys.exit(0 if main() else 1)
