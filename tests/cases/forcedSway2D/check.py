"""Checks of the forced-sway case test (tests/cases/forcedSway2D/run).

Usage: check.py <caseDir> <L> <d> <A> <sigma> <endTime> [<restCase>]

Tank [0, L] x [0, H] (2D, x-z), still depth d, swayed X(t) = A sin(sigma t) along x; the liquid starts moving
rigidly with the tank (velocity A sigma), the surface flat. Linear solution (analytical-oracles item 2, walls
at x' = -L/2, +L/2, x' = x - L/2 in tank coordinates, still surface z' = 0):
    eta(x', t) = (A sigma^2 / g) x' sin(sigma t)
               + (1/g) sum_{n odd} [4 L A sigma^3 / (n^2 pi^2 (omega_n^2 - sigma^2))]
                       (omega_n sin(omega_n t) - sigma sin(sigma t)) cos(k_n (x' + L/2)),
    k_n = n pi / L, omega_n^2 = g k_n tanh(k_n d), the first 50 odd n.

Still level h0 of each gauge: with <restCase> (the same liquid settled at rest, same gauges), the mean of
its reading over the last 0.05 s of that run, as a tank experiment zeroes its gauges on the still liquid;
without it, the nominal depth d.

1. Initial condition: every fluid particle of the cloud at t = 0 moves with the tank,
   U = (A sigma, 0, 0) within 1e-6 A sigma (the oracle's "fluid initially moving rigidly with the tank").
2. For the wall gauges 'left' and 'right' (cpmWaveGauges 'gauges', lines fixed to the tank 1 L0 from the
   walls), over the whole run (3 forcing periods): max_t |eta_sim - eta_lin| <= 10 % of max_t |eta_lin|,
   eta_sim = h - h0. The run must reach endTime (within one sample) for a PASS.
   Information: the same error over each forcing period; the other gauges of 'gauges' the same way (the
   centre, a node of the odd modes, against 10 % of the wall gauges' amplitude).
3. No fluid particle outside the tank at any write time (tank frame).
"""
import math
import os
import sys

import cpmCase as cc

TOL = 0.10
NMODES = 50


def info(ok, what, figures=""):
    print("info: %s (%s)%s" % (what, figures, "" if ok else " [above 10 %]"))
    return True


def etaLinear(xp, t, L, d, A, sigma, g, nModes=NMODES):
    e = A * sigma * sigma / g * xp * math.sin(sigma * t)
    for j in range(nModes):
        n = 2 * j + 1
        k = n * math.pi / L
        w = math.sqrt(g * k * math.tanh(k * d))
        c = 4 * L * A * sigma ** 3 / (n * n * math.pi ** 2 * (w * w - sigma * sigma))
        e += c * (w * math.sin(w * t) - sigma * math.sin(sigma * t)) * math.cos(k * (xp + L / 2)) / g
    return e


def readGauges(case, fo="gauges"):
    """({name: x_tank}, times, {name: h list}) of a cpmWaveGauges output."""
    base = os.path.join(case, "postProcessing", fo)
    if not os.path.isdir(base):
        raise RuntimeError("no %s output (missing function object?)" % base)
    names, xs, rows = [], [], []
    for _, tname in cc.timeDirs(base):
        path = os.path.join(base, tname, "height.dat")
        with open(path) as f:
            for line in f:
                if line.startswith("# Location ") and ":" in line:
                    body = line.split(":", 1)[1]
                    first = body.split(")")[0].strip(" (")
                    names.append(body.split()[-1])
                    xs.append(float(first.split()[0]))
        rows += cc.readTable(path)
    rows.sort(key=lambda r: r[0])
    return dict(zip(names, xs)), [r[0] for r in rows], {n: [r[1 + i] for r in rows] for i, n in enumerate(names)}


def stillLevels(rest, names):
    """{name: mean reading over the last 0.05 s} of the rest run's gauges."""
    gx, ts, hs = readGauges(rest)
    if not ts:
        raise RuntimeError("no gauge record in the rest run " + rest)
    sel = [i for i, t in enumerate(ts) if t >= ts[-1] - 0.05]
    return {n: sum(hs[n][i] for i in sel) / len(sel) for n in names if n in hs}


def main(argv):
    case = argv[1]
    L, d, A, sigma, endTime = (float(v) for v in argv[2:7])
    rest = argv[7] if len(argv) > 7 else None
    g = math.sqrt(sum(v * v for v in cc.gravity(case)))
    L0 = cc.dictScalar(os.path.join(case, "constant", "cpmProperties"), "spacing")
    k1 = math.pi / L
    w1 = math.sqrt(g * k1 * math.tanh(k1 * d))
    Ts = 2 * math.pi / sigma
    print("case %s: L = %g m, d = %g m (%.0f L0), A = %g m (A k1 = %.3f), sigma = %.4f rad/s = %.3f omega_1 "
          "(omega_1 = %.4f), forcing period %.4f s, endTime %g s"
          % (case, L, d, d / L0, A, A * k1, sigma, sigma / w1, w1, Ts, endTime))
    ok = True

    # 1. initial velocity
    times = cc.cloudTimes(case)
    if not times or times[0][0] > 1e-12:
        ok &= cc.check(False, "initial cloud written at time 0", "write times %s" % [n for _, n in times[:3]])
    else:
        c = cc.readCloud(case, times[0][1], ("U", "kind"))
        U0 = A * sigma
        dev = max(math.sqrt((u[0] - U0) ** 2 + u[1] ** 2 + u[2] ** 2)
                  for u, kk in zip(c["U"], c["kind"]) if kk == 0)
        ok &= cc.check(dev <= 1e-6 * U0, "liquid starts moving rigidly with the tank, U = (A sigma, 0, 0)",
                       "A sigma = %.6g m/s, max |U - (A sigma, 0, 0)| = %.3g m/s over the fluid particles" % (U0, dev))

    # 2. gauges
    gx, ts, hs = readGauges(case)
    reached = bool(ts) and ts[-1] >= endTime - 2e-3
    h0 = {n: d for n in gx}
    if rest:
        h0.update(stillLevels(rest, gx))
        print("info: still level of the settled liquid, h0 - d: %s (mm)"
              % ", ".join("%s %+.3f" % (n, 1000 * (h0[n] - d)) for n in sorted(gx, key=lambda n: gx[n])))
    checked = [n for n in ("left", "right") if n in gx]
    if not checked:
        raise RuntimeError("no gauges 'left' and 'right' in " + case)
    wallAmp = max(max(abs(etaLinear(gx[n] - L / 2, t, L, d, A, sigma, g)) for t in ts) for n in checked) if ts else 0
    for name in sorted(gx, key=lambda n: gx[n]):
        xp = gx[name] - L / 2
        lin = [etaLinear(xp, t, L, d, A, sigma, g) for t in ts]
        sim = [h - h0[name] for h in hs[name]]
        errs = [abs(s - e) for s, e in zip(sim, lin)]
        amp = max(abs(e) for e in lin) if lin else float("nan")
        if amp < 0.05 * wallAmp:
            amp = wallAmp   # a node: the error against the wall gauges' amplitude
        kMax = max(range(len(errs)), key=lambda i: errs[i]) if errs else 0
        emax = errs[kMax] if errs else float("nan")
        simAmp = max(abs(s) for s in sim) if sim else float("nan")
        report = cc.check if name in checked else info
        if name in checked:
            cc.figure("gaugeError." + name, 100 * emax / amp if amp else float("nan"))
        ok &= report(
            reached and emax <= TOL * amp,
            "gauge %s (x = %g m, %g L0 from the wall): max |eta - eta_lin| <= 10 %% of max |eta_lin| over %.2f s"
            % (name, gx[name], min(gx[name], L - gx[name]) / L0, endTime),
            "max |eta_lin| = %.3f mm, max |eta_sim| = %.3f mm, max error %.3f mm = %.1f %% at t = %.3f s "
            "(eta_sim %.3f, eta_lin %.3f mm)%s"
            % (1000 * amp, 1000 * simAmp, 1000 * emax, 100 * emax / amp if amp else float("nan"),
               ts[kMax] if ts else float("nan"), 1000 * sim[kMax] if sim else float("nan"),
               1000 * lin[kMax] if lin else float("nan"),
               "" if reached else "; the record ends at t = %.4f s, before endTime" % (ts[-1] if ts else 0)))
        per = []
        j = 0
        while j * Ts < (ts[-1] if ts else 0):
            sel = [i for i, t in enumerate(ts) if j * Ts <= t < (j + 1) * Ts]
            if sel:
                per.append("%.1f %%" % (100 * max(errs[i] for i in sel) / amp))
            j += 1
        print("info: gauge %s: max error per forcing period (of max |eta_lin|): %s" % (name, ", ".join(per)))

    # 3. walls (tank frame: the cloud positions are global; the tank is at X(t))
    tankFile = os.path.join(case, "constant", "tankProperties")
    tMin = cc.dictVector(tankFile, "tank/min")
    tMax = cc.dictVector(tankFile, "tank/max")
    nOut, worst = 0, 0.0
    for (t, name) in times:
        X = A * math.sin(sigma * t)
        xs = cc.readPositions(case, name)
        ks = cc.readField(case, name, "kind")
        for x, kk in zip(xs, ks):
            if kk != 0:
                continue
            pen = max(tMin[0] - (x[0] - X), (x[0] - X) - tMax[0], tMin[2] - x[2], x[2] - tMax[2])
            if pen > 0:
                nOut += 1
                worst = max(worst, pen)
    ok &= cc.check(nOut == 0, "no fluid particle outside the tank (tank frame) at %d write times" % len(times),
                   "%d found, deepest %.3g m" % (nOut, worst))
    return ok


if __name__ == "__main__":
    try:
        sys.exit(0 if main(sys.argv) else 1)
    except (RuntimeError, ValueError, OSError) as e:
        cc.check(False, "forced sway: reading the results", str(e))
        sys.exit(1)
