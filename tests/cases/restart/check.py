"""Checks of the restart case test (tests/cases/restart/run).

Usage: check.py <restartedCase> <continuousCase> <t1> <t2> <deltaT>

1. The second run of <restartedCase> (log.cpmSloshFoam.restart) started from t1: it prints
   "Starting time loop", its first "Time = " is t1 + deltaT, and no time step is at or before t1.
2. Write times continue: the restarted case has writes after t1 up to t2, and the same set of write
   times as the continuous case.
3. Same result: at every common write time after t1, max |x_restarted - x_continuous| over all particles
   <= 1e-6 * (largest tank dimension); the particle count and order must agree. (Velocity difference is
   printed, relative to the largest |U|.)
"""
import math
import os
import sys

import cpmCase as cc


def main():
    restarted, continuous = sys.argv[1], sys.argv[2]
    t1, t2, dt = float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
    ok = True

    # 1. the restart log
    log = os.path.join(restarted, "log.cpmSloshFoam.restart")
    text = open(log, errors="replace").read()
    steps = cc.logTimes(log)
    hasLoop = "Starting time loop" in text
    loopBeforeSteps = hasLoop and (not steps or text.index("Starting time loop") < text.index("\nTime = "))
    firstOk = bool(steps) and abs(steps[0] - (t1 + dt)) < 0.01 * dt and min(steps) > t1 + 0.5 * dt
    ok &= cc.check(
        loopBeforeSteps and firstOk,
        "restart: second run starts its time loop from t1 = %g" % t1,
        "'Starting time loop' %s; first step Time = %s (expected %g), %d steps, last %s"
        % ("found" if hasLoop else "NOT found", steps[0] if steps else None, t1 + dt, len(steps),
           steps[-1] if steps else None),
    )

    # 2. write times
    tr = cc.cloudTimes(restarted)
    tc = cc.cloudTimes(continuous)
    after = [n for (t, n) in tr if t > t1 + 0.5 * dt]
    namesR = [n for (_, n) in tr]
    namesC = [n for (_, n) in tc]
    reachesEnd = bool(tr) and abs(tr[-1][0] - t2) < 0.5 * dt
    ok &= cc.check(
        bool(after) and reachesEnd and namesR == namesC,
        "restart: output times continue after t1 up to t2 = %g, the same as the continuous run's" % t2,
        "restarted %s; continuous %s" % (" ".join(namesR), " ".join(namesC)),
    )

    # 3. same state
    tankFile = os.path.join(continuous, "constant", "tankProperties")
    tMin, tMax = cc.dictVector(tankFile, "tank/min"), cc.dictVector(tankFile, "tank/max")
    size = max(tMax[k] - tMin[k] for k in range(3))
    common = [n for (t, n) in tc if t > t1 + 0.5 * dt and n in namesR]
    worstX = worstU = 0.0
    where = None
    sameCount = True
    for name in common:
        a = cc.readCloud(restarted, name, ("U",))
        b = cc.readCloud(continuous, name, ("U",))
        if len(a["positions"]) != len(b["positions"]):
            sameCount = False
            where = "%s: %d vs %d particles" % (name, len(a["positions"]), len(b["positions"]))
            break
        uMax = max(math.sqrt(sum(v * v for v in u)) for u in b["U"]) or 1.0
        for xa, xb in zip(a["positions"], b["positions"]):
            e = max(abs(xa[k] - xb[k]) for k in range(3)) / size
            if e > worstX:
                worstX, where = e, name
        for ua, ub in zip(a["U"], b["U"]):
            worstU = max(worstU, max(abs(ua[k] - ub[k]) for k in range(3)) / uMax)
    ok &= cc.check(
        bool(common) and sameCount and worstX <= 1e-6,
        "restart: positions equal to the continuous run's at %d write times after t1 (<= 1e-6 of the tank size)"
        % len(common),
        "max %.3g at %s; velocity max %.3g of |U|max" % (worstX, where, worstU) if sameCount else where,
    )
    return ok


if __name__ == "__main__":
    sys.exit(0 if main() else 1)
