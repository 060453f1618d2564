"""Checks of the rolling-tank lateral-impact test (tests/pending/rollingTankImpact/run).

Usage: check.py <caseDir> <L> <d> <omega> <rampTime> <endTime> <solverExitStatus> [<wallTime s>]

Record: postProcessing/sensors/0/{p,pPoint,nParticles} of cpmProbes, one sample per solver step: p the
mean over the sensor's face (diameter 5 mm), pPoint the raw point value at its centre, nParticles that of
the point estimate (0: dry). Sensors P1 (left wall, z = d) and P2 (right wall, z = d) are checked; P3, P4
(z = d/2) and pPoint are printed for information. rho from constant/transportProperties, g = 9.81.

Definitions (per sensor, on the sample times t_i of the record):
  weight        w_i = (t_{i+1} - t_{i-1}) / 2 (half of that at the ends): a time integral of the samples.
  running mean  M_i = sum w_j p_j / sum w_j over the samples j with |t_j - t_i| <= 10 ms (a centred 20 ms
                window); "full" when the window lies inside the record.
  wet           nParticles > 0.
  pRef          the median of p over the wet samples with t >= rampTime: the sensor's ordinary level.
  impact        a cluster of samples with p > 3 pRef, samples less than T/2 = pi/omega apart belonging to the
                same cluster (a wall is hit once a period); its time and peak are those of its largest p, its
                window [first sample above 3 pRef - 10 ms, last sample above 3 pRef + 20 ms].
  calm sample   t_i >= rampTime, a full running-mean window all of whose samples are wet, outside every
                impact window, M_i >= 0.1 rho g d (the sensor on average at least 0.1 d under water, not in
                the flicker of a passing surface) and p_i < 1.5 M_i.
  calm std      sqrt(sum w_i (p_i - M_i)^2 / sum w_i) over the calm samples; calm mean sum w_i p_i / sum w_i.
  overshoots    at each impact, the sign changes of e_j = p_j - M_j over the samples 0 < t_j - t_peak <= 10 ms,
                starting from + at the peak, a change counted when e crosses the band |e| <= 0.1 pRef to the
                other side (noise inside the band, which the calm check bounds, is not an oscillation). A
                smooth impact falls below its running mean once (1); one overshoot back above it makes 2.
                The raw count (band 0) is printed too.

Checks:
  1. The run reaches endTime (last sample within 1 ms) with solver exit status 0.
  2. At least 4 impacts on P1 and P2 together.
  3. Calm std / calm mean < 10 % for P1 and for P2 (each with at least 0.1 s of calm samples).
  4. At most 2 overshoot sign changes after every impact of P1 and P2.
"""
import math
import os
import sys

import cpmCase as cc

G = 9.81
WINDOW = 0.02           # running-mean window [s]
IMPACT_FACTOR = 3.0     # impact: p > 3 pRef
CALM_FACTOR = 1.5       # calm: p < 1.5 M
CALM_MIN = 0.1          # calm: M >= 0.1 rho g d
CALM_TOL = 0.10         # calm std / mean
AFTER_PEAK = 0.01       # overshoot window after the peak [s]
BAND = 0.1              # overshoot hysteresis band, in pRef
MAX_CHANGES = 2


def readProbeFile(path):
    """(times, columns): the rows of a probes-format file, columns[k][i] = value of probe k at times[i]."""
    rows = {}
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = line.split()
            try:
                rows[float(v[0])] = [float(x) for x in v[1:]]
            except ValueError:
                continue
    ts = sorted(rows)
    n = min((len(rows[t]) for t in ts), default=0)
    return ts, [[rows[t][k] for t in ts] for k in range(n)]


class Signal:
    """One sensor's record with its weights, running mean and wet flags."""

    def __init__(self, ts, p, n):
        self.t, self.p = ts, p
        N = len(ts)
        self.wet = [n[i] > 0 for i in range(N)]
        self.w = [0.0] * N
        for i in range(N):
            a = ts[i - 1] if i > 0 else ts[i]
            b = ts[i + 1] if i + 1 < N else ts[i]
            self.w[i] = 0.5 * (b - a)
        # prefix sums: sum w p, sum w, number of dry samples
        sp, sw, sd = [0.0], [0.0], [0]
        for i in range(N):
            sp.append(sp[-1] + self.w[i] * p[i])
            sw.append(sw[-1] + self.w[i])
            sd.append(sd[-1] + (0 if self.wet[i] else 1))
        self.M = [0.0] * N
        self.fullWet = [False] * N
        lo = hi = 0
        h = 0.5 * WINDOW
        for i in range(N):
            while ts[lo] < ts[i] - h:
                lo += 1
            while hi + 1 < N and ts[hi + 1] <= ts[i] + h:
                hi += 1
            W = sw[hi + 1] - sw[lo]
            self.M[i] = (sp[hi + 1] - sp[lo]) / W if W > 0 else p[i]
            full = ts[i] - h >= ts[0] and ts[i] + h <= ts[-1]
            self.fullWet[i] = full and sd[hi + 1] - sd[lo] == 0


def median(v):
    v = sorted(v)
    if not v:
        return float("nan")
    m = len(v) // 2
    return v[m] if len(v) % 2 else 0.5 * (v[m - 1] + v[m])


def analyse(sig, rampTime, halfPeriod, pMin):
    """pRef, impacts [(iPeak, tFirst, tLast)], calm (std, mean, duration, p5, p95 of p - M), overshoots."""
    t, p = sig.t, sig.p
    N = len(t)
    pRef = median([p[i] for i in range(N) if t[i] >= rampTime and sig.wet[i]])
    impacts = []
    if pRef == pRef and pRef > 0:
        thr = IMPACT_FACTOR * pRef
        cur = None
        for i in range(N):
            if p[i] > thr:
                if cur is not None and t[i] - t[cur[2]] < halfPeriod:
                    if p[i] > p[cur[0]]:
                        cur[0] = i
                    cur[2] = i
                else:
                    if cur is not None:
                        impacts.append(cur)
                    cur = [i, i, i]
        if cur is not None:
            impacts.append(cur)
    impacts = [(a, t[b], t[c]) for a, b, c in impacts]

    def inImpact(ti):
        return any(t0 - 0.01 <= ti <= t1 + 0.02 for _, t0, t1 in impacts)

    sw = swe = swp = 0.0
    devs = []
    for i in range(N):
        if (t[i] >= rampTime and sig.fullWet[i] and sig.M[i] >= pMin and p[i] < CALM_FACTOR * sig.M[i]
                and not inImpact(t[i])):
            e = p[i] - sig.M[i]
            sw += sig.w[i]
            swe += sig.w[i] * e * e
            swp += sig.w[i] * p[i]
            devs.append(e)
    devs.sort()
    if sw > 0:
        calm = (math.sqrt(swe / sw), swp / sw, sw, devs[int(0.05 * (len(devs) - 1))],
                devs[int(0.95 * (len(devs) - 1))])
    else:
        calm = (float("nan"), float("nan"), 0.0, float("nan"), float("nan"))

    band = BAND * pRef if pRef == pRef else 0.0
    shoots = []
    for iPk, _, _ in impacts:
        s, sRaw, n, nRaw = 1, 1, 0, 0
        pMinAfter = p[iPk]
        j = iPk + 1
        while j < N and t[j] - t[iPk] <= AFTER_PEAK:
            e = p[j] - sig.M[j]
            if s > 0 and e < -band or s < 0 and e > band:
                s, n = -s, n + 1
            if sRaw > 0 and e < 0 or sRaw < 0 and e > 0:
                sRaw, nRaw = -sRaw, nRaw + 1
            pMinAfter = min(pMinAfter, p[j])
            j += 1
        shoots.append((n, nRaw, pMinAfter, j - iPk - 1))
    return pRef, impacts, calm, shoots


def main():
    case = sys.argv[1]
    L, d, omega, rampTime, endTime = (float(v) for v in sys.argv[2:7])
    rc = int(sys.argv[7])
    wall = sys.argv[8] if len(sys.argv) > 8 else "?"
    rho = cc.dictScalar(os.path.join(case, "constant", "transportProperties"), "rho")
    L0 = cc.dictScalar(os.path.join(case, "constant", "cpmProperties"), "spacing")
    T = 2 * math.pi / omega
    pMin = CALM_MIN * rho * G * d
    base = os.path.join(case, "postProcessing", "sensors", "0")
    ok = True

    if not os.path.isfile(os.path.join(base, "p")):
        cc.check(False, "rollingTankImpact: the run reaches endTime %.4f s with exit status 0" % endTime,
                 "status %d, no sensor record %s" % (rc, os.path.join(base, "p")))
        return False
    recs = [readProbeFile(os.path.join(base, f)) for f in ("p", "pPoint", "nParticles")]
    # the samples all three files hold (a run stopped while writing leaves one a line short)
    common = set(recs[0][0]) & set(recs[1][0]) & set(recs[2][0])
    if not common or min(len(r[1]) for r in recs) < 4:
        cc.check(False, "rollingTankImpact: the sensor record is complete",
                 "%d samples of p, %d of pPoint, %d of nParticles" % tuple(len(r[0]) for r in recs))
        return False
    cut = []
    for tr, cols in recs:
        keep = [i for i, t in enumerate(tr) if t in common]
        cut.append([[c[i] for i in keep] for c in cols])
    ts = sorted(common)
    P, PPt, NP = cut
    dts = sorted(ts[i + 1] - ts[i] for i in range(len(ts) - 1))
    print("case %s: L = %g m, d = %g m, L0 = %g m (d = %.0f L0), omega = %.4f rad/s (T = %.4f s), "
          "%d samples up to t = %.4f s (%.2f T), dt median %.3g ms, min %.3g ms; wall time %s s"
          % (case, L, d, L0, d / L0, omega, T, len(ts), ts[-1], ts[-1] / T,
             1e3 * dts[len(dts) // 2] if dts else 0, 1e3 * dts[0] if dts else 0, wall))

    ok &= cc.check(rc == 0 and ts[-1] >= endTime - 1e-3,
                   "rollingTankImpact: the run reaches endTime %.4f s with exit status 0" % endTime,
                   "status %d, last sample t = %.4f s = %.2f T" % (rc, ts[-1], ts[-1] / T))

    names = ("P1", "P2", "P3", "P4")
    where = ("left wall z = d", "right wall z = d", "left wall z = d/2", "right wall z = d/2")
    res = {}
    for k in range(4):
        for kind, cols in (("p", P), ("pPoint", PPt)):
            res[k, kind] = analyse(Signal(ts, cols[k], NP[k]), rampTime, 0.5 * T, pMin)

    for k in range(4):
        for kind in ("p", "pPoint"):
            pRef, impacts, calm, shoots = res[k, kind]
            print("%s %s (%s): pRef %.1f Pa (rho g d = %.1f Pa), %d impacts (p > %.0f Pa); calm: std %.1f Pa, "
                  "mean %.1f Pa, std/mean %.3f, %.3f s of calm samples, p - M 5-95 %% %.1f to %.1f Pa"
                  % (names[k], kind, where[k], pRef, rho * G * d, len(impacts), IMPACT_FACTOR * pRef,
                     calm[0], calm[1], calm[0] / calm[1] if calm[1] else float("nan"), calm[2], calm[3], calm[4]))
            sig = None
            for (iPk, t0, t1), (n, nRaw, pLow, nS) in zip(impacts, shoots):
                tp = ts[iPk]
                val = (P if kind == "p" else PPt)[k][iPk]
                other = (PPt if kind == "p" else P)[k][iPk]
                print("    impact at t = %.4f s (t/T = %.3f): peak %.0f Pa = %.1f rho g d (%s there %.0f Pa), "
                      "above 3 pRef %.4f-%.4f s; 10 ms after the peak (%d samples): min %.0f Pa, "
                      "sign changes %d (raw %d)"
                      % (tp, tp / T, val, val / (rho * G * d), "pPoint" if kind == "p" else "p", other,
                         t0, t1, nS, pLow, n, nRaw))

    impactsAll = res[0, "p"][1] + res[1, "p"][1]
    nImp = len(impactsAll)
    ok &= cc.check(nImp >= 4, "rollingTankImpact: at least 4 lateral impacts on P1 and P2 (p > 3 pRef)",
                   "%d: P1 at t = %s s, P2 at t = %s s"
                   % (nImp, ", ".join("%.3f" % ts[i] for i, _, _ in res[0, "p"][1]) or "-",
                      ", ".join("%.3f" % ts[i] for i, _, _ in res[1, "p"][1]) or "-"))

    for k in (0, 1):
        std, mean, dur = res[k, "p"][2][:3]
        ratio = std / mean if mean == mean and mean > 0 else float("nan")
        ok &= cc.check(dur >= 0.1 and ratio < CALM_TOL,
                       "rollingTankImpact: %s calm-phase std about the 20 ms running mean below 10 %% of the mean"
                       % names[k],
                       "std %.1f Pa, mean %.1f Pa, std/mean %.3f over %.3f s; pPoint: std/mean %.3f"
                       % (std, mean, ratio, dur, res[k, "pPoint"][2][0] / res[k, "pPoint"][2][1]
                          if res[k, "pPoint"][2][1] else float("nan")))

    for k in (0, 1):
        pRef, impacts, calm, shoots = res[k, "p"]
        counts = [s[0] for s in shoots]
        ok &= cc.check(bool(impacts) and max(counts) <= MAX_CHANGES,
                       "rollingTankImpact: %s at most one overshoot after each impact peak (<= %d sign changes of "
                       "p - M within 10 ms, band %.0f Pa)" % (names[k], MAX_CHANGES, BAND * pRef),
                       "counts %s (raw %s) at t = %s s" % (counts, [s[1] for s in shoots],
                                                           ", ".join("%.3f" % ts[i] for i, _, _ in impacts) or "-"))
    return ok


if __name__ == "__main__":
    sys.exit(0 if main() else 1)
