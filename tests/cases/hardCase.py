"""Checks shared by the hard-case stability tests tests/cases/hard*/run (issue 10).

Usage: hardCase.py <caseDir> <name> <endTime> [wallSeconds] [--periods T N]
                   [--impacts <probes> <pMin> <nMin>]

Every hard case runs with the shipped numerics defaults (no numerics entry set) and a cpmLiquidState
function object named 'liquid' executed every step. It passes when
  - the run reached endTime (the last liquidState row), exit status 0 (checked by the run script);
  - no NaN in any row of liquidState.dat, nor in the last written cloud;
  - nOutside = 0 in every row (no fluid particle outside the tank at any step) and nFluid constant;
  - the fluid volume (sum m/rho_i, see cpmLiquidState) within 0.5 % of its first value in every row;
  - the interior's mean density error below 1 % in every row.
Printed for information: the volume drift (last row against the first), the kinetic energy (maximum,
and with --periods T N its maximum in each tenth of the run, to show whether it stays bounded), the
particle order of the last written cloud (smallest fluid pair distance in L0, share of fluid particles
with fewer than half the lattice's neighbours within 1.5 L0), steps and wall time.
With --impacts, the case's hard event is checked to happen: the sensors of the cpmProbes function
object <probes> (postProcessing/<probes>/0/p) read above pMin [Pa] in at least nMin separate events
in all (counted per sensor; an event ends when its sensor reads below pMin/2, or is dry, for 0.1 s),
so that the case cannot pass by never reaching its impacts (nMin 0: the events are only printed), and
the function object's impacts.dat, if any, is checked against a recount of its p record.
"""
import math
import re
import os
import statistics
import sys

import cpmCase as cc

VOLUME_TOL = 0.005
DENSITY_TOL = 0.01


def particleOrder(case, L0, twoD):
    """(smallest fluid-fluid distance / L0, share of interior-looking fluid particles that are sparse) of the last cloud."""
    times = cc.cloudTimes(case)
    if not times:
        return None
    t = times[-1][1]
    x = cc.readPositions(case, t)
    kind = cc.readField(case, t, "kind")
    fs = cc.readField(case, t, "freeSurface")
    fluid = [k == 0 for k in kind]
    h = 1.5 * L0
    pts = [p for p, f in zip(x, fluid) if f]
    # Smallest pair distance with a grid of cell size L0
    grid = {}
    for i, p in enumerate(pts):
        grid.setdefault(tuple(int(math.floor(c / L0)) for c in p), []).append(i)
    dmin = float("inf")
    for i, p in enumerate(pts):
        c = tuple(int(math.floor(v / L0)) for v in p)
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for j in grid.get((c[0] + dx, c[1] + dy, c[2] + dz), ()):
                        if j > i:
                            q = pts[j]
                            dmin = min(dmin, math.sqrt(sum((a - b) ** 2 for a, b in zip(p, q))))
    counts = cc.neighbourCounts(x, h)
    full = 8 if twoD else 18  # lattice points within 1.5 L0 (2D: 4 + 4, 3D: 6 + 12)
    interior = [i for i in range(len(x)) if fluid[i] and not fs[i]]
    sparse = sum(1 for i in interior if counts[i] < full / 2)
    return t, dmin / L0, sparse / max(len(interior), 1), len(interior)


def recountImpacts(table, c, threshold, separation):
    """The impacts of column c as cpmProbes' impacts counts them: clusters of samples above threshold,
    samples less than separation apart in one cluster; (count, [(peak, time)] descending)."""
    count, isOpen, last, cur, peaks = 0, False, -1e30, None, []
    for r in table:
        t, v = r[0], r[c]
        if isOpen and t - last > separation:
            peaks.append(cur)
            isOpen = False
        if not math.isnan(v) and v > threshold:
            if not isOpen:
                isOpen, cur = True, (v, t)
                count += 1
            elif v > cur[0]:
                cur = (v, t)
            last = t
    if isOpen:
        peaks.append(cur)
    return count, sorted(peaks, reverse=True)


def checkImpactTable(name, path, table):
    """cpmProbes' impacts.dat against a recount of the p record it was made from."""
    lines = open(path).read().splitlines()
    m = re.search(r"above ([0-9.eE+-]+) Pa, samples less than ([0-9.eE+-]+) s apart", lines[0])
    rows = [l.split() for l in lines if l.strip() and not l.startswith("#")]
    good, figs = m is not None and len(rows) == len(table[0]) - 1, []
    if good:
        thr, sep = float(m.group(1)), float(m.group(2))
        for i, row in enumerate(rows):
            n, peaks = recountImpacts(table, i + 1, thr, sep)
            foCount = int(row[2])
            foPeak = float(row[4]) if n and row[4] != "-" else None
            same = foCount == n and (n == 0 or (abs(foPeak - peaks[0][0]) <= 1e-5 * abs(peaks[0][0])
                                                and abs(float(row[5]) - peaks[0][1]) <= 1e-5 * max(1, peaks[0][1])))
            good &= same
            figs.append("%s: %d impacts (recount %d), largest %s Pa (recount %s)"
                        % (row[1], foCount, n, row[4], "%.6g" % peaks[0][0] if n else "-"))
    return cc.check(good, "%s: cpmProbes' impacts.dat = a recount of its p record (impacts, largest peak and its time)" % name,
                    "; ".join(figs) if figs else "unreadable " + path)


def main():
    args = sys.argv[1:]
    periods = None
    impacts = None
    if "--impacts" in args:
        k = args.index("--impacts")
        impacts = (args[k + 1], float(args[k + 2]), int(args[k + 3]))
        del args[k:k + 4]
    if "--periods" in args:
        k = args.index("--periods")
        periods = (float(args[k + 1]), int(args[k + 2]))
        del args[k:k + 3]
    case, name, endTime = args[0], args[1], float(args[2])
    wall = float(args[3]) if len(args) > 3 else float("nan")
    ok = True

    names, rows = cc.readColumns(os.path.join(case, "postProcessing", "liquid", "0", "liquidState.dat"))
    if not rows:
        return 0 if cc.check(False, "%s: liquidState.dat has rows" % name, "none") else 1
    iOut, iN = names.index("nOutside"), names.index("nFluid")
    iV, iRho, iKE = names.index("volume"), names.index("densityError"), names.index("kineticEnergy")
    tEnd = rows[-1][0]
    # OpenFOAM's Time stops once t is within half a step of endTime (Time::run), so a run whose endTime
    # is not a write time ends up to dt/2 before it
    dtLast = rows[-1][0] - rows[-2][0] if len(rows) > 1 else 0.0
    ok &= cc.check(tEnd >= endTime - 0.5*dtLast - 1e-9,
                   "%s: run reached its end time %g s (within half a step, as OpenFOAM's Time stops)"
                   % (name, endTime),
                   "last step at t = %.4f s (dt %.2e s), %d steps" % (tEnd, dtLast, len(rows)))
    nanRows = sum(1 for r in rows if any(math.isnan(v) for v in r))
    ok &= cc.check(nanRows == 0, "%s: no NaN in any step" % name, "%d rows with NaN of %d" % (nanRows, len(rows)))
    maxOut = max(r[iOut] for r in rows)
    kOut = max(range(len(rows)), key=lambda j: rows[j][iOut])
    nFluid = sorted(set(int(r[iN]) for r in rows))
    ok &= cc.check(maxOut == 0 and len(nFluid) == 1,
                   "%s: no fluid particle outside the tank at any step, none lost" % name,
                   "max nOutside %g (t = %.4f s), nFluid %s" % (maxOut, rows[kOut][0], nFluid))

    V0 = rows[0][iV]
    dV = [abs(r[iV] / V0 - 1) for r in rows]
    k = max(range(len(dV)), key=lambda j: dV[j])
    ok &= cc.check(dV[k] <= VOLUME_TOL,
                   "%s: fluid volume within %g %% of its start in every step" % (name, 100 * VOLUME_TOL),
                   "largest change %.3f %% at t = %.3f s; drift at the end %+.3f %%"
                   % (100 * dV[k], rows[k][0], 100 * (rows[-1][iV] / V0 - 1)))
    rho = [r[iRho] for r in rows]
    j = max(range(len(rho)), key=lambda q: rho[q])
    ok &= cc.check(rho[j] < DENSITY_TOL,
                   "%s: interior mean density error below %g %% in every step" % (name, 100 * DENSITY_TOL),
                   "largest %.3f %% at t = %.3f s; median %.3f %%" % (100 * rho[j], rows[j][0], 100 * statistics.median(rho)))

    ke = [r[iKE] for r in rows]
    print("info: %s: kinetic energy max %.4g at t = %.3f s, at the end %.4g"
          % (name, max(ke), rows[max(range(len(ke)), key=lambda q: ke[q])][0], ke[-1]))
    if periods:
        T, n = periods
        t0 = rows[0][0]
        span = n * T / 10
        tenths = []
        for d in range(10):
            seg = [r[iKE] for r in rows if t0 + d * span <= r[0] < t0 + (d + 1) * span]
            tenths.append(max(seg) if seg else float("nan"))
        print("info: %s: kinetic energy maximum in each tenth of the %d periods (T = %.4g s): %s"
              % (name, n, T, " ".join("%.3g" % v for v in tenths)))

    if impacts:
        probes, pMin, nMin = impacts
        table = cc.readTable(os.path.join(case, "postProcessing", probes, "0", "p"))
        nProbes = len(table[0]) - 1 if table else 0
        perProbe = []
        for c in range(1, nProbes + 1):
            events, inEvent, lastHigh, peak, peaks = 0, False, -1e30, 0.0, []
            for r in table:
                v = r[c]
                if not math.isnan(v) and v > pMin:
                    if not inEvent:
                        events += 1
                        inEvent, peak = True, 0.0
                    lastHigh = r[0]
                    peak = max(peak, v)
                elif inEvent and (math.isnan(v) or v < 0.5 * pMin) and r[0] - lastHigh > 0.1:
                    inEvent = False
                    peaks.append(peak)
            if inEvent:
                peaks.append(peak)
            perProbe.append((events, peaks))
        total = sum(e for e, _ in perProbe)
        fo = os.path.join(case, "postProcessing", probes, "0", "impacts.dat")
        if os.path.isfile(fo):
            ok &= checkImpactTable(name, fo, table)
        events = "%d events; per sensor: %s" % (total, "; ".join(
            "%d (peaks %s Pa)" % (e, " ".join("%.0f" % v for v in pk[:12])) for e, pk in perProbe))
        if nMin > 0:
            ok &= cc.check(total >= nMin,
                           "%s: the impacts happen: the sensors of %s above %g Pa in at least %d events"
                           % (name, probes, pMin, nMin), events)
        else:
            print("info: %s: the sensors of %s above %g Pa: %s" % (name, probes, pMin, events))

    L0 = cc.dictScalar(os.path.join(case, "constant", "cpmProperties"), "spacing")
    twoD = int(cc.dictScalar(os.path.join(case, "constant", "cpmProperties"), "dimensions")) == 2
    order = particleOrder(case, L0, twoD)
    if order:
        t, dmin, sparse, nInt = order
        print("info: %s: particle order at t = %s: smallest fluid pair distance %.3f L0, %.2f %% of %d interior"
              " fluid particles with fewer than half the lattice's neighbours within 1.5 L0"
              % (name, t, dmin, 100 * sparse, nInt))
        ok &= cc.check(dmin > 0.05, "%s: no two fluid particles on top of each other in the last cloud" % name,
                       "smallest pair distance %.3f L0 (must exceed 0.05 L0)" % dmin)
    print("info: %s: %d fluid particles, %d steps to t = %.3f s, wall time %.0f s (%.4f s/step)"
          % (name, nFluid[0], len(rows), tEnd, wall, wall / max(len(rows), 1)))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
