"""Checks of the sloshingTank3D case test (tests/cases/sloshingTank3D/run).

Usage: check.py <caseDir> [wallSeconds]

The tutorial as shipped, its whole 40 s (interFoam's endTime). From the function objects it writes
every time step:
  - postProcessing/liquid/0/liquidState.dat: the run reached 40 s, no NaN, nOutside = 0 (no fluid
    particle outside the tank) in every row and nFluid constant;
    the fluid volume sum m_i/rho_i within 0.5 % of its first value in every row (measured
    2026-12-15: 0.09 %): a blow-up or a pile-up in the walls compresses the liquid long before a
    particle leaves the tank;
    the mean density error of the interior (|rho_i - rho0|/rho0, off the free surface) below 1 % in
    every row (measured: at most 0.14 %);
  - postProcessing/waveGauges/0/height.dat and postProcessing/probes/0/p: one row per step.
From the log (information): steps, fastest fluid particle, largest non-gravitational acceleration
(max |a - g|, median and maximum over the steps), ballistic spray particles (isolated).
"""
import math
import os
import re
import statistics
import sys

import cpmCase as cc

END = 40.0
VOLUME_TOL = 0.005
DENSITY_TOL = 0.01


def main():
    case = sys.argv[1]
    wall = float(sys.argv[2]) if len(sys.argv) > 2 else float("nan")
    ok = True

    names, rows = cc.readColumns(os.path.join(case, "postProcessing", "liquid", "0", "liquidState.dat"))
    iOut, iN = names.index("nOutside"), names.index("nFluid")
    iV, iRho = names.index("volume"), names.index("densityError")
    tEnd = rows[-1][0] if rows else float("nan")
    nanRows = sum(1 for r in rows if any(math.isnan(v) for v in r))
    maxOut = max(r[iOut] for r in rows) if rows else float("nan")
    nFluid = sorted(set(int(r[iN]) for r in rows))
    ok &= cc.check(tEnd >= END - 1e-9, "sloshingTank3D: run reached %g s" % END,
                   "last step at t = %.4f s, %d steps" % (tEnd, len(rows)))
    ok &= cc.check(nanRows == 0, "sloshingTank3D: no NaN in liquidState",
                   "%d rows with NaN of %d" % (nanRows, len(rows)))
    ok &= cc.check(maxOut == 0 and len(nFluid) == 1,
                   "sloshingTank3D: no fluid particle outside the tank, none lost",
                   "max nOutside %g, nFluid %s" % (maxOut, nFluid))

    V0 = rows[0][iV] if rows else float("nan")
    dV = [abs(r[iV] / V0 - 1) for r in rows]
    k = max(range(len(dV)), key=lambda j: dV[j]) if dV else 0
    ok &= cc.check(bool(dV) and dV[k] <= VOLUME_TOL,
                   "sloshingTank3D: fluid volume within %g %% of its first value over the run" % (100 * VOLUME_TOL),
                   "V0 %.1f m^3, largest change %.3f %% at t = %.3f s" % (V0, 100 * dV[k], rows[k][0] if rows else 0))
    rho = [r[iRho] for r in rows]
    j = max(range(len(rho)), key=lambda q: rho[q]) if rho else 0
    ok &= cc.check(bool(rho) and rho[j] < DENSITY_TOL,
                   "sloshingTank3D: mean density error of the interior below %g %% over the run" % (100 * DENSITY_TOL),
                   "largest %.3f %% at t = %.3f s; median %.3f %%"
                   % (100 * rho[j], rows[j][0] if rows else 0, 100 * statistics.median(rho) if rho else 0))

    for sub, name in (("waveGauges", "height.dat"), ("probes", "p")):
        path = os.path.join(case, "postProcessing", sub, "0", name)
        n = len(cc.readTable(path)) if os.path.isfile(path) else 0
        ok &= cc.check(n == len(rows), "sloshingTank3D: %s/0/%s written every step" % (sub, name),
                       "%d rows, %d steps" % (n, len(rows)))

    # Information from the log
    logFile = os.path.join(case, "log.cpmSloshFoam")
    uMax, acc, iso, nWall = 0.0, [], [], None
    for line in (open(logFile, errors="replace") if os.path.isfile(logFile) else []):
        m = re.search(r"U max (\S+) m/s", line)
        if m:
            uMax = max(uMax, float(m.group(1)))
        m = re.search(r"isolated (\d+).*max \|a - g\| (\S+) g", line)
        if m:
            iso.append(int(m.group(1)))
            acc.append(float(m.group(2)))
        m = re.match(r"\s*particles: (\d+) fluid, (\d+) wall", line)
        if m:
            nWall = int(m.group(2))
    print("info: %s fluid + %s wall particles, %d steps to t = %.3f s, wall time %.0f s (%.3f s/step)"
          % (nFluid[0] if nFluid else "?", nWall, len(rows), tEnd, wall, wall / max(len(rows), 1)))
    if acc:
        print("info: fastest fluid particle %.1f m/s; max |a - g| median %.1f g, largest %.1f g;"
              " ballistic (isolated) particles mean %.1f, at most %d"
              % (uMax, statistics.median(acc), max(acc), statistics.mean(iso), max(iso)))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
