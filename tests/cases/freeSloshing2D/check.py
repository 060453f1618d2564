"""Checks of the free-sloshing case tests (tests/cases/freeSloshing2D/run, freeSloshing3D/run).

Usage: check.py <caseDir> <L> <d> <a> <B> [gauge]

The tank is the box [0, L] x [0, B] x [0, H] (2D: B = 0), filled to the still depth d, the surface perturbed
by z_s = d + a cos(pi x / L) (fluid/surfaceElevation, type cosine, mode 1); the liquid starts at rest. The
cpmLiquidState function object 'liquid' records the liquid's centre of gravity every step, the wave gauge
<gauge> (default 'left', next to the wall x = 0) of the cpmWaveGauges object 'gauges' the elevation h(t).

1. Initial state (cloud of time 0): the free surface is the requested mode. Per lattice column (x, y), the
   top fluid particle's level + L0/2 must be within L0/2 (plus 1e-6 L0) of d + a cos(pi x / L): the
   lattice can only cut the surface in whole layers. The fluid particle count must equal that of the flat
   fill within one column's worth (a cosine mode keeps the volume; the cut is antisymmetric about x = L/2).
2. Period of the first mode against linear theory (analytical-oracles item 1):
   T1 = 2 pi / omega_1, omega_1^2 = g k tanh(k d), k = pi / L.
   Signal: the horizontal position of the liquid's centre of gravity in the tank frame, xG(t). For the
   standing modes cos(n pi x / L), n odd, xG - L/2 = -(4 L / (pi^2 d)) sum_n a_n(t) / n^2 (linear theory), so
   it is the first mode's amplitude with the third mode at 1/9 of its weight: a global measure of the
   sloshing mode, as the force on the tank is (xG'' gives the horizontal force).
   Method: e(t) = xG(t) - mean, the mean taken over the whole periods between the first and the last
   downward zero crossing (iterated twice, starting from the mean of the record). Zero crossings of e are
   found by linear interpolation between samples; T_down = (last - first downward crossing) / (number of
   periods between them), T_up likewise, T = (T_down + T_up)/2 (a remaining bias of the mean moves the up
   and down crossings in opposite directions and cancels in the average). At least 3 whole periods of each.
   PASS if |T - T1| <= 3 % of T1.
   Also required: xG is a clean oscillation, i.e. a least-squares sine fit (the four-parameter sine fit of
   IEEE Std 1057 with a linearly varying amplitude, h ~ c0 + c1 t + (a0 + a1 t) cos wt + (b0 + b1 t) sin wt,
   omega scanned over 0.5 ... 2 omega_1 and refined by golden-section search) leaves a relative rms residual
   below 0.2; and the first mode is there at the wall gauge, max |h - mean| over the first period >= a/2.
   Why not the wall gauge's zero crossings: the particle surface carries short, particle-scale waves (period
   about 0.1 s, up to 1 L0 high, strongest at the walls; see README "Open problems") that add zero crossings
   once the first mode has decayed towards their size; the centre of gravity averages them out.
   Information: the period of the sine fit of xG, the wall gauge's period by sine fit and by zero crossings,
   its peak times, half-cycle amplitudes and decay per period.
3. No fluid particle outside the tank box at any write time.
"""
import math
import os
import sys

import cpmCase as cc

TOL = 0.03


def crossings(ts, es):
    """Zero crossings of the sampled signal: (time, +1 upward / -1 downward)."""
    out = []
    for k in range(1, len(ts)):
        e0, e1 = es[k - 1], es[k]
        if e0 == 0:
            continue
        if (e0 < 0 <= e1) or (e0 > 0 >= e1):
            if e1 == e0:
                continue
            t = ts[k - 1] + (ts[k] - ts[k - 1]) * e0 / (e0 - e1)
            out.append((t, 1 if e1 > e0 else -1))
    # drop repeated crossings of the same direction caused by sample noise near zero: keep alternation
    clean = []
    for c in out:
        if clean and clean[-1][1] == c[1]:
            continue
        if clean and c[0] - clean[-1][0] < 1e-9:
            continue
        clean.append(c)
    return clean


def mean(vals):
    return sum(vals) / len(vals) if vals else float("nan")

def sineFitResidual(ts, hs, omega):
    """(rms residual, coefficients) of the fit h ~ c0 + c1 t + (a0 + a1 t) cos wt + (b0 + b1 t) sin wt."""
    t0 = ts[0]
    span = ts[-1] - t0
    n = 6
    M = [[0.0] * n for _ in range(n)]
    v = [0.0] * n
    rows = []
    for t, h in zip(ts, hs):
        tau = (t - t0) / span
        c, s = math.cos(omega * t), math.sin(omega * t)
        phi = (1.0, tau, c, tau * c, s, tau * s)
        rows.append(phi)
        for i in range(n):
            v[i] += phi[i] * h
            for j in range(n):
                M[i][j] += phi[i] * phi[j]
    coef = cc.solveLinear(M, v)
    if coef is None:
        return float("inf"), None
    res = 0.0
    for phi, h in zip(rows, hs):
        r = h - sum(ci * pi for ci, pi in zip(coef, phi))
        res += r * r
    return math.sqrt(res / len(hs)), coef


def periodFromSineFit(ts, hs, omega1):
    """(T, relative residual): the least-squares sine fit of the module docstring."""
    # thin very long records: the fit needs a few dozen samples per period, not every time step
    stride = max(1, len(ts) // 4000)
    ts, hs = ts[::stride], hs[::stride]
    best = None
    w = 0.5 * omega1
    while w <= 2.0 * omega1:
        r, _ = sineFitResidual(ts, hs, w)
        if best is None or r < best[0]:
            best = (r, w)
        w *= 1.002
    lo, hi = best[1] / 1.002, best[1] * 1.002
    gr = (math.sqrt(5) - 1) / 2
    a, b = hi - gr * (hi - lo), lo + gr * (hi - lo)
    fa, fb = sineFitResidual(ts, hs, a)[0], sineFitResidual(ts, hs, b)[0]
    for _ in range(40):
        if fa < fb:
            hi, b, fb = b, a, fa
            a = hi - gr * (hi - lo)
            fa = sineFitResidual(ts, hs, a)[0]
        else:
            lo, a, fa = a, b, fb
            b = lo + gr * (hi - lo)
            fb = sineFitResidual(ts, hs, b)[0]
    omega = 0.5 * (lo + hi)
    r, _ = sineFitResidual(ts, hs, omega)
    m = mean(hs)
    rms = math.sqrt(mean([(h - m) ** 2 for h in hs]))
    return 2 * math.pi / omega, (r / rms if rms > 0 else float("inf"))


def periodFromCrossings(ts, hs):
    """(T, T_down, T_up, crossings, mean level) by the method of the module docstring."""
    level = mean(hs)
    cr = []
    for _ in range(3):
        es = [h - level for h in hs]
        cr = crossings(ts, es)
        down = [t for t, s in cr if s < 0]
        if len(down) < 2:
            break
        sel = [h for t, h in zip(ts, hs) if down[0] <= t <= down[-1]]
        level = mean(sel)
    es = [h - level for h in hs]
    cr = crossings(ts, es)
    down = [t for t, s in cr if s < 0]
    up = [t for t, s in cr if s > 0]
    Td = (down[-1] - down[0]) / (len(down) - 1) if len(down) >= 2 else float("nan")
    Tu = (up[-1] - up[0]) / (len(up) - 1) if len(up) >= 2 else float("nan")
    return 0.5 * (Td + Tu), Td, Tu, cr, level, min(len(down), len(up)) - 1


def extrema(ts, es, cr):
    """Extremum (time, value) of e within each interval between successive crossings (parabolic fit)."""
    bounds = [ts[0]] + [t for t, _ in cr] + [ts[-1]]
    out = []
    for j in range(1, len(bounds)):
        lo, hi = bounds[j - 1], bounds[j]
        idx = [k for k in range(len(ts)) if lo <= ts[k] <= hi]
        if len(idx) < 3:
            continue
        k = max(idx, key=lambda m: abs(es[m]))
        if k in (0, len(ts) - 1) or k == idx[0] or k == idx[-1]:
            out.append((ts[k], es[k], False))  # at an end: not a true peak
            continue
        t0, t1, t2 = ts[k - 1], ts[k], ts[k + 1]
        y0, y1, y2 = es[k - 1], es[k], es[k + 1]
        den = (t0 - t1) * (t0 - t2) * (t1 - t2)
        if den == 0:
            out.append((t1, y1, True))
            continue
        A = (t2 * (y1 - y0) + t1 * (y0 - y2) + t0 * (y2 - y1)) / den
        Bc = (t2 * t2 * (y0 - y1) + t1 * t1 * (y2 - y0) + t0 * t0 * (y1 - y2)) / den
        C = (t1 * t2 * (t1 - t2) * y0 + t2 * t0 * (t2 - t0) * y1 + t0 * t1 * (t0 - t1) * y2) / den
        if A == 0:
            out.append((t1, y1, True))
            continue
        tp = -Bc / (2 * A)
        if not (t0 <= tp <= t2):
            tp = t1
        out.append((tp, A * tp * tp + Bc * tp + C, True))
    return out


def readGauge(case, fo, gauge):
    """(times, h) of one gauge of a cpmWaveGauges output (all start-time folders, in order)."""
    base = os.path.join(case, "postProcessing", fo)
    if not os.path.isdir(base):
        raise RuntimeError("no %s output (missing function object?)" % base)
    names = []
    rows = []
    for _, tname in cc.timeDirs(base):
        path = os.path.join(base, tname, "height.dat")
        with open(path) as f:
            for line in f:
                if line.startswith("# Location ") and ":" in line:
                    names.append(line.split()[-1])
        rows += cc.readTable(path)
    if gauge not in names:
        raise RuntimeError("gauge %s not among %s in %s" % (gauge, names, base))
    col = 1 + names.index(gauge)
    rows.sort(key=lambda r: r[0])
    return [r[0] for r in rows], [r[col] for r in rows]


def checkInitialSurface(case, L, d, a, L0, nDims):
    """Check 1; returns ok."""
    times = cc.cloudTimes(case)
    if not times or times[0][0] > 1e-12:
        return cc.check(False, "initial cloud written at time 0", "write times %s" % [n for _, n in times[:3]])
    c = cc.readCloud(case, times[0][1], ("kind",))
    cols = {}
    nFluid = 0
    for p, k in zip(c["positions"], c["kind"]):
        if k != 0:
            continue
        nFluid += 1
        key = (round(p[0] / L0, 3), round(p[1] / L0, 3) if nDims == 3 else 0)
        cols[key] = max(cols.get(key, -1e30), p[2])
    worst = 0.0
    worstAt = None
    for (ix, iy), ztop in cols.items():
        x = ix * L0
        zs = d + a * math.cos(math.pi * x / L)
        dev = abs(ztop + 0.5 * L0 - zs)
        if dev > worst:
            worst, worstAt = dev, (x, iy * L0, ztop)
    nLayersFlat = int(round(d / L0))
    nFlat = nLayersFlat * len(cols)
    nPerColumnMax = nLayersFlat + int(math.ceil(a / L0)) + 1
    ok1 = worst <= 0.5 * L0 * (1 + 1e-6)
    ok2 = abs(nFluid - nFlat) <= nPerColumnMax * (1 if nDims == 2 else max(1, int(round(len(cols) ** 0.5))))
    # the extent of the cut: layers added next to x = 0 (a cosine crest of a/L0 layers)
    crest = max(z for z in cols.values()) + 0.5 * L0 - d
    trough = min(z for z in cols.values()) + 0.5 * L0 - d
    ok = cc.check(ok1, "initial surface is the first mode d + a cos(pi x/L) to the lattice's resolution",
                  "max |z_top + L0/2 - z_s| = %.3f L0 over %d columns (<= 0.5 L0); crest %+.2f L0, trough %+.2f L0, "
                  "a = %.2f L0; worst at x = %.4g" % (worst / L0, len(cols), crest / L0, trough / L0, a / L0,
                                                      worstAt[0] if worstAt else float("nan")))
    ok &= cc.check(ok2, "the perturbed fill keeps the liquid volume of the flat one",
                   "%d fluid particles, flat fill %d" % (nFluid, nFlat))
    return ok


def readLiquidX(case, fo="liquid"):
    """(times, xG_tank_x) of a cpmLiquidState output (all start-time folders, in order)."""
    base = os.path.join(case, "postProcessing", fo)
    if not os.path.isdir(base):
        raise RuntimeError("no %s output (missing cpmLiquidState function object?)" % base)
    rows = []
    for _, tname in cc.timeDirs(base):
        rows += cc.readTable(os.path.join(base, tname, "liquidState.dat"))
    rows.sort(key=lambda r: r[0])
    return [r[0] for r in rows], [r[1] for r in rows]


def checkPeriod(case, L, d, a, gauge, g):
    k = math.pi / L
    omega1 = math.sqrt(g * k * math.tanh(k * d))
    T1 = 2 * math.pi / omega1

    tx, xG = readLiquidX(case)
    T, Td, Tu, cr, level, nPer = periodFromCrossings(tx, xG)
    err = (T - T1) / T1 if T == T else float("nan")
    Tfit, relRes = periodFromSineFit(tx, xG, omega1)
    cc.figure("periodError", 100 * err)
    cc.figure("fitPeriodError", 100 * (Tfit - T1) / T1)
    ok = cc.check(nPer >= 3 and abs(err) <= TOL,
                  "first-mode period within 3 % of linear theory (liquid centre of gravity, zero crossings)",
                  "T = %.5f s (down-crossings %.5f, up-crossings %.5f, %d whole periods), theory T1 = %.5f s "
                  "(L = %g, d = %g, omega1 = %.4f rad/s): error %+.2f %%"
                  % (T, Td, Tu, nPer, T1, L, d, omega1, 100 * err))
    ok &= cc.check(relRes < 0.2, "the centre of gravity oscillates cleanly (relative residual of a sine fit < 0.2)",
                   "%.3f; fitted period %.5f s, error %+.2f %%" % (relRes, Tfit, 100 * (Tfit - T1) / T1))
    e0 = [x - level for x in xG]
    ex0 = extrema(tx, e0, cr)
    amps = ["%.3f" % (1000 * abs(v)) for t, v, true in ex0 if true]
    print("info: half-cycle amplitudes of xG - mean [mm]: %s" % ", ".join(amps))

    ts, hs = readGauge(case, "gauges", gauge)
    Tg, Tgd, Tgu, crg, levelg, nPerg = periodFromCrossings(ts, hs)
    es = [h - levelg for h in hs]
    firstAmp = max([abs(e) for t, e in zip(ts, es) if t <= ts[0] + T1] or [0])
    ok &= cc.check(firstAmp >= 0.5 * a, "gauge %s: the first mode oscillates (max |h - mean| over the first period >= a/2)"
                   % gauge, "%.3g m = %.2f a" % (firstAmp, firstAmp / a))
    TgFit, relResG = periodFromSineFit(ts, hs, omega1)
    print("info: gauge %s: period by sine fit %.5f s (error %+.2f %%, relative residual %.2f), by zero crossings "
          "%.5f s (error %+.2f %%, %d whole periods)"
          % (gauge, TgFit, 100 * (TgFit - T1) / T1, relResG, Tg, 100 * (Tg - T1) / T1, nPerg))
    level, cr = levelg, crg
    ex = extrema(ts, es, cr)
    peaks = [(t, v) for t, v, true in ex if true]
    if len(peaks) >= 3:
        Tp = 2 * (peaks[-1][0] - peaks[0][0]) / (len(peaks) - 1)
        print("info: period from %d peak times: %.5f s (error %+.2f %%)" % (len(peaks), Tp, 100 * (Tp - T1) / T1))
    allx = [(t, v) for t, v, _ in ex]
    print("info: half-cycle extrema of h - mean (mean level %.5f m = d %+.3f mm): %s"
          % (level, 1000 * (level - d), ", ".join("t=%.3f %+.2f mm" % (t, 1000 * v) for t, v in allx)))
    pos = [abs(v) for t, v in allx if v > 0]
    neg = [abs(v) for t, v in allx if v < 0]
    ratios = [pos[j + 1] / pos[j] for j in range(len(pos) - 1) if pos[j] > 0] + \
             [neg[j + 1] / neg[j] for j in range(len(neg) - 1) if neg[j] > 0]
    if ratios:
        print("info: amplitude ratio per period (successive extrema of the same sign): %s; mean %.3f"
              % (", ".join("%.3f" % r for r in ratios), mean(ratios)))
    return ok


def checkWalls(case, L, B, nDims):
    tankFile = os.path.join(case, "constant", "tankProperties")
    tMin = cc.dictVector(tankFile, "tank/min")
    tMax = cc.dictVector(tankFile, "tank/max")
    comps = (0, 1, 2) if nDims == 3 else (0, 2)
    times = cc.cloudTimes(case)
    nOut = 0
    worst = 0.0
    for (_, name) in times:
        xs = cc.readPositions(case, name)
        ks = cc.readField(case, name, "kind")
        for x, kk in zip(xs, ks):
            if kk != 0:
                continue
            pen = max(max(tMin[c] - x[c], x[c] - tMax[c]) for c in comps)
            if pen > 0:
                nOut += 1
                worst = max(worst, pen)
    return cc.check(nOut == 0, "no fluid particle outside the tank at %d write times" % len(times),
                    "%d found, deepest %.3g m" % (nOut, worst))


def main(argv):
    case = argv[1]
    L, d, a, B = (float(v) for v in argv[2:6])
    gauge = argv[6] if len(argv) > 6 else "left"
    const = os.path.join(case, "constant")
    L0 = cc.dictScalar(os.path.join(const, "cpmProperties"), "spacing")
    nDims = int(cc.dictScalar(os.path.join(const, "cpmProperties"), "dimensions"))
    g = math.sqrt(sum(v * v for v in cc.gravity(case)))
    print("case %s: %dD, L = %g m, B = %g m, d = %g m, a = %g m (%.1f %% of d), L0 = %g m (d = %.0f L0)"
          % (case, nDims, L, B, d, a, 100 * a / d, L0, d / L0))
    ok = checkInitialSurface(case, L, d, a, L0, nDims)
    ok &= checkPeriod(case, L, d, a, gauge, g)
    ok &= checkWalls(case, L, B, nDims)
    return ok


if __name__ == "__main__":
    try:
        sys.exit(0 if main(sys.argv) else 1)
    except (RuntimeError, ValueError, OSError) as e:
        cc.check(False, "free sloshing: reading the results", str(e))
        sys.exit(1)
