"""Checks of the Lobovsky et al. (2014) dam-break impact test (tests/pending/lobovsky2014/run).

Usage: check.py <caseDir>

Data (tests/data/lobovsky2014_dambreak_H300, copied from shared/data with its SOURCE.txt): H = 0.3 m,
t* = t sqrt(g/H), p* = p/(rho g H).
1. The run reached t* = 7 (the caller checks the exit status).
2. Sensor 2 (z = 15 mm on the downstream wall): its first peak - the largest p* over t* in
   [2.4, 2.8] - within the 2.5-97.5 % band of the repeated experiments at the band's median peak
   (t* = 2.60, band 1.76-1.97), and reached within +-0.1 of that time.
3. At least 80 % of sensor 2's record (every solver step) over t* = 2-6 inside the band, as it is
   (not widened).
Printed: sensors 1, 3, 4 against the single-run records (pressure_peak_event5), the water levels
H2-H4 against the measured ones (mean absolute difference over t* = 0-7 in units of H).
"""
import math
import os
import sys

import cpmCase as cc

here = os.path.dirname(os.path.abspath(__file__))
data = os.path.join(here, "..", "..", "data", "lobovsky2014_dambreak_H300")
H = 0.3
g = 9.81


def readTable(path, sep=None, skip=1):
    rows = []
    with open(path) as f:
        for k, line in enumerate(f):
            if k < skip or not line.strip() or line.startswith("#"):
                continue
            parts = line.replace(",", " ").split() if sep is None else line.split(sep)
            try:
                rows.append([float(v) for v in parts])
            except ValueError:
                continue
    return rows


def readSeries(case, name, fileName):
    """time, list of per-column values, from postProcessing/<name>/<t0>/<fileName> (restarts concatenated)."""
    base = os.path.join(case, "postProcessing", name)
    out = {}
    for t0 in sorted(os.listdir(base), key=float):
        for line in open(os.path.join(base, t0, fileName)):
            if line.startswith("#") or not line.strip():
                continue
            v = line.split()
            try:
                out[float(v[0])] = [float(x) for x in v[1:]]
            except ValueError:
                pass
    ts = sorted(out)
    return ts, [out[t] for t in ts]


def interp(ts, vs, t):
    """Linear interpolation of vs(ts) at t (ts ascending)."""
    lo, hi = 0, len(ts) - 1
    if t <= ts[0]:
        return vs[0]
    if t >= ts[-1]:
        return vs[-1]
    while hi - lo > 1:
        m = (lo + hi) // 2
        if ts[m] <= t:
            lo = m
        else:
            hi = m
    w = (t - ts[lo]) / (ts[hi] - ts[lo])
    return vs[lo] * (1 - w) + vs[hi] * w


def main():
    case = sys.argv[1]
    rho = cc.dictScalar(os.path.join(case, "constant", "transportProperties"), "rho")
    L0 = cc.dictScalar(os.path.join(case, "constant", "cpmProperties"), "spacing")
    tScale = math.sqrt(g / H)
    pScale = rho * g * H

    ts, ps = readSeries(case, "sensors", "p")
    tstar = [t * tScale for t in ts]
    p2 = [v[1] / pScale for v in ps]
    print("case %s: L0 = %g m (H/L0 = %.0f), %d samples of the sensors, t* up to %.3f"
          % (case, L0, H / L0, len(ts), tstar[-1] if tstar else 0))

    band = readTable(os.path.join(data, "Fig31_sensor2_percentiles_AQUAgpusph.csv"))
    bt = [r[0] for r in band]
    blo = [r[1] for r in band]
    bmed = [r[2] for r in band]
    bhi = [r[3] for r in band]
    iPeak = max((i for i in range(len(bt)) if 2.4 <= bt[i] <= 2.8), key=lambda i: bmed[i])
    tBand, medPeak, loPeak, hiPeak = bt[iPeak], bmed[iPeak], blo[iPeak], bhi[iPeak]

    ok = True
    ok &= cc.check(tstar and tstar[-1] >= 7.0 - 1e-3, "Lobovsky: the run reaches t* = 7",
                   "last sample t* = %.3f" % (tstar[-1] if tstar else float("nan")))

    win = [i for i in range(len(tstar)) if tBand - 0.2 <= tstar[i] <= tBand + 0.2]
    if not win:
        return cc.check(False, "Lobovsky: sensor 2 recorded at the impact", "no sample near t* = %.2f" % tBand)
    iMax = max(win, key=lambda i: p2[i])
    pk, tpk = p2[iMax], tstar[iMax]
    ok &= cc.check(loPeak <= pk <= hiPeak and abs(tpk - tBand) <= 0.1,
                   "Lobovsky: sensor 2 first peak within the 2.5-97.5 %% band (%.2f-%.2f at t* = %.2f) "
                   "within +-0.1 in t*" % (loPeak, hiPeak, tBand),
                   "peak %.3f rho g H at t* = %.3f (median %.2f)" % (pk, tpk, medPeak))

    sel = [i for i in range(len(tstar)) if 2.0 <= tstar[i] <= 6.0]
    inside = 0
    for i in sel:
        lo = interp(bt, blo, tstar[i])
        hi = interp(bt, bhi, tstar[i])
        if lo <= p2[i] <= hi:
            inside += 1
    frac = inside / len(sel) if sel else 0.0
    cc.figure("sensor2Peak", pk)
    cc.figure("sensor2PeakTime", tpk)
    cc.figure("sensor2BandMedian", medPeak)
    cc.figure("bandFraction", 100 * frac)
    ok &= cc.check(frac >= 0.8, "Lobovsky: at least 80 % of sensor 2's record over t* = 2-6 inside the band",
                   "%.1f %% of %d samples" % (100 * frac, len(sel)))

    # Sensors 1, 3, 4 against the single run (information)
    files = {0: "Fig18_peak_event_5_sensors_5.dat", 2: "Fig18_peak_event_5_sensors_2.dat",
             3: "Fig18_peak_event_5_sensors_1.dat", 1: "Fig18_peak_event_5_sensors_4.dat"}
    for k in (0, 1, 2, 3):
        rec = readTable(os.path.join(data, "pressure_peak_event5", files[k]))
        et = [r[0] for r in rec]
        ep = [r[1] for r in rec]
        sim = [v[k] / pScale for v in ps]
        iE = max(range(len(et)), key=lambda i: ep[i])
        iS = max(range(len(tstar)), key=lambda i: sim[i])
        # mean over t* = 3.5-5.5 (run-up phase)
        mS = [sim[i] for i in range(len(tstar)) if 3.5 <= tstar[i] <= 5.5]
        mE = [ep[i] for i in range(len(et)) if 3.5 <= et[i] <= 5.5]
        cc.figure("sensor%dPeak" % (k + 1), sim[iS])
        cc.figure("sensor%dPeakRun5" % (k + 1), ep[iE])
        print("INFO: sensor %d (z = %s mm): peak %.2f at t* = %.2f (run 5: %.2f at %.2f); mean over t* = 3.5-5.5 "
              "%.3f (run 5: %.3f)" % (k + 1, (3, 15, 30, 80)[k], sim[iS], tstar[iS], ep[iE], et[iE],
                                      sum(mS) / max(len(mS), 1), sum(mE) / max(len(mE), 1)))

    gt, gh = readSeries(case, "levels", "height.dat")
    gts = [t * tScale for t in gt]
    for k, fname in ((1, "H2_3"), (2, "H3_3"), (3, "H4_4")):
        rec = readTable(os.path.join(data, "water_level", "Fig16_WaterLevels_%s.dat" % fname))
        diffs = []
        for r in rec:
            if r[0] <= 7.0 and r[0] >= gts[0]:
                diffs.append(abs(interp(gts, [v[k] / H for v in gh], r[0]) - r[1]))
        cc.figure("levelError.H%d" % (k + 1), sum(diffs) / max(len(diffs), 1))
        print("INFO: water level H%d: mean |h_sim - h_exp|/H over t* <= 7 = %.3f (%s, %d points)"
              % (k + 1, sum(diffs) / max(len(diffs), 1), fname, len(diffs)))
    return ok


if __name__ == "__main__":
    sys.exit(0 if main() else 1)
