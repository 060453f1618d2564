#!/usr/bin/env python3
#------------------------------------------------------------------------------
# This file is part of cpmSloshFoam.
#
# Description
#     Checks of tests/cases/parallel/run (see there): particle counts, liquid
#     state against the serial runs, the serial accuracy checks on the
#     gathered parallel runs, and the restarts.
#
# Usage
#     check.py <tests/run/parallel>
#------------------------------------------------------------------------------
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import cpmCase as cc  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
ok = True


def check(cond, what, figures=""):
    global ok
    if figures.startswith("(") and figures.endswith(")"):
        figures = figures[1:-1]
    ok = cc.check(cond, what, figures) and ok


def liquidRows(case, start=None):
    """Rows (t, xG, F, nFluid) of postProcessing/liquid/<start>/liquidState.dat"""
    base = os.path.join(case, "postProcessing", "liquid")
    dirs = sorted(os.listdir(base), key=float)
    d = dirs[0] if start is None else start
    rows = []
    with open(os.path.join(base, d, "liquidState.dat")) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = [float(s) for s in line.split()]
            rows.append((v[0], v[4:7], v[7:10], int(v[-2])))
    return rows


def compareRows(name, ref, got, n, lengthTol, forceTol, skipForce=0):
    """First n rows of got against the rows of ref at the same times (the
    force from row skipForce on)"""
    refAt = {round(r[0], 9): r for r in ref}
    dx = dF = 0.0
    nCompared = 0
    missing = 0
    for k, r in enumerate(got[:n]):
        q = refAt.get(round(r[0], 9))
        if q is None:
            missing += 1
            continue
        dx = max(dx, max(abs(a - b) for a, b in zip(r[1], q[1])))
        w = math.sqrt(sum(c * c for c in q[2])) or 1.0
        if k >= skipForce:
            dF = max(dF, math.sqrt(sum((a - b) ** 2 for a, b in zip(r[2], q[2]))) / w)
        nCompared += 1
    check(
        missing == 0 and nCompared == min(n, len(got)) and dx <= lengthTol and dF <= forceTol,
        f"parallel: {name}: liquid state of the first {n} steps as the reference's",
        f"({nCompared} steps at the same times, {missing} missing; centre of gravity "
        f"differs by at most {dx:.2e} m (tolerance {lengthTol:g}), force by {dF:.2e} of "
        f"its size (tolerance {forceTol:g}))".replace(" (tolerance 1e+09)", ", not checked"),
    )
    return dx, dF


def wholeRun(name, ref, got):
    refAt = {round(r[0], 9): r for r in ref}
    dx = 0.0
    for r in got:
        q = refAt.get(round(r[0], 9))
        if q is not None:
            dx = max(dx, max(abs(a - b) for a, b in zip(r[1], q[1])))
    print(f"INFO: parallel: {name}: largest centre-of-gravity difference over the run {dx:.3e} m "
          f"({len(got)} steps)")


def counts(name, serial, parallel, nProcs=2):
    times = cc.cloudTimes(serial)
    bad = []
    for _, t in times:
        ns = len(cc.readField(serial, t, "kind"))
        np_ = 0
        for p in range(nProcs):
            pdir = os.path.join(parallel, f"processor{p}")
            np_ += len(cc.readField(pdir, t, "kind"))
        if ns != np_:
            bad.append((t, ns, np_))
    check(
        len(times) > 1 and not bad,
        f"parallel: {name}: particle count of every write time as the serial run's",
        f"({len(times)} write times; mismatches {bad[:3]})",
    )


def serialCheck(name, script, *args):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.path.join(here, "..") + os.pathsep + env.get("PYTHONPATH", "")
    out = subprocess.run(
        [sys.executable, script] + list(args), capture_output=True, text=True, env=env
    )
    nChecks = 0
    for line in out.stdout.splitlines():
        nChecks += line.startswith(("PASS:", "FAIL:"))
        if line.startswith(("PASS:", "FAIL:", "INFO:")):
            kind, rest = line.split(":", 1)
            print(f"{kind}: parallel ({name}):{rest}")
    if nChecks == 0:
        check(False, f"parallel: {name}: the serial test's checks ran on the parallel run",
              out.stderr.strip()[-300:])
    global ok
    ok = (out.returncode == 0) and ok


def table(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            rows.append([float(v) for v in line.split()])
    return rows


def compareTables(name, ref, got, n, tol):
    bad = 0
    d = 0.0
    for a, b in zip(ref[:n], got[:n]):
        if abs(a[0] - b[0]) > 1e-9 or len(a) != len(b):
            bad += 1
            continue
        d = max(d, max(abs(x - y) for x, y in zip(a[1:], b[1:])))
    check(
        len(got) >= n and len(ref) >= n and bad == 0 and d <= tol,
        f"parallel: {name} of the first {n} steps as the serial run's",
        f"largest difference {d:.2e} (tolerance {tol:.2e}), {bad} rows at other times",
    )


def main():
    root = sys.argv[1]
    cases = {
        "damBreak2D": 0.584,
        "hydrostatic": 0.4,
        "prismatic": 0.55,
    }
    for name, size in cases.items():
        s = os.path.join(root, name, "serial")
        p = os.path.join(root, name, "parallel")
        counts(name, s, p)
        ref, got = liquidRows(s), liquidRows(p)
        # (the step count of a chaotic flow follows the solver tolerance
        # through the adjustable time step: information only)
        check(
            got[-1][3] == ref[-1][3] and abs(got[-1][0] - ref[-1][0]) < 1e-9,
            f"parallel: {name}: reaches the end time with the serial run's fluid particles",
            f"({got[-1][3]} / {ref[-1][3]} fluid at t = {got[-1][0]:g} / {ref[-1][0]:g}; "
            f"{len(got)} / {len(ref)} steps)",
        )
        compareRows(name, ref, got, 20, 1e-6 * size, 1e-4)
        wholeRun(name, ref, got)

    # The moving tank's sensors and gauges
    s = os.path.join(root, "prismatic", "serial", "postProcessing")
    p = os.path.join(root, "prismatic", "parallel", "postProcessing")
    ref = table(os.path.join(s, "pressureSensors", "0", "p"))
    got = table(os.path.join(p, "pressureSensors", "0", "p"))
    pMax = max(abs(v) for r in ref for v in r[1:])
    compareTables("prismatic: sensor pressures (cpmProbes)", ref, got, 20, 1e-6 * pMax)
    ref = table(os.path.join(s, "waveGauges", "0", "height.dat"))
    got = table(os.path.join(p, "waveGauges", "0", "height.dat"))
    compareTables("prismatic: wave gauges (cpmWaveGauges)", ref, got, 20, 1e-6 * 0.55)

    serialCheck(
        "damBreak2D",
        os.path.join(here, "..", "damBreak2D", "check.py"),
        os.path.join(root, "damBreak2D", "parallel"),
        os.path.join(os.environ["CPM_PROJECT_DIR"], "tests", "data", "dambreak2d_martin_moyce_1952"),
    )
    serialCheck(
        "hydrostatic",
        os.path.join(here, "..", "hydrostatic", "check.py"),
        os.path.join(root, "hydrostatic", "parallel"),
        "1",
    )

    cont = liquidRows(os.path.join(root, "damBreak2D", "parallel"))
    for v, what in (("restarted", "2-process restart of a 2-process run"),
                    ("restartedSerial", "1-process restart of a 2-process run")):
        c = os.path.join(root, "damBreak2D", v)
        rows = liquidRows(c, "0.1")
        # A restart, serial or parallel, starts from the written state: its
        # first step's rho^n and viscous term come from the neighbours at x^n
        # where the continuous run has those of the last step's x*, which
        # moves the accelerations (the force) at once and the positions by
        # about 1e-7 of the tank size (tests/cases/restart: the same
        # tolerance); the force is printed, not checked
        dx, dF = compareRows(what, cont, rows, 10, 1e-6 * 0.584, 1e9, skipForce=0)
        wholeRun(what, cont, rows)

    # The two restarts of the same state: one process or two, the same run
    r2 = liquidRows(os.path.join(root, "damBreak2D", "restarted"), "0.1")
    r1 = liquidRows(os.path.join(root, "damBreak2D", "restartedSerial"), "0.1")
    compareRows("1-process restart against the 2-process restart", r2, r1, 20,
                1e-8 * 0.584, 1e-4)
    rg = liquidRows(os.path.join(root, "damBreak2D", "restartedGathered"), "0.1")
    compareRows("2-process restart of the gathered state against the 2-process restart",
                r2, rg, 20, 1e-8 * 0.584, 1e-4)

    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
