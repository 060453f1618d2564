"""Checks of tests/cases/figures/run (see there). Runs under /usr/bin/python3 (Debian's PIL, numpy).

This file is part of cpmSloshFoam.

Usage
    /usr/bin/python3 check.py ROOT t1 t2 rcPlot plotSecs rcRunning running rcPair rcBadPair rcPartial rcEmpty
"""
import importlib.machinery
import importlib.util
import os
import re
import sys

import numpy as np
from PIL import Image

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from cpmCase import check  # noqa: E402

root = sys.argv[1]
t1, t2 = float(sys.argv[2]), float(sys.argv[3])
rcPlot, plotSecs, rcRunning, running, rcPair, rcBadPair, rcPartial, rcEmpty = sys.argv[4:12]
case = os.path.join(root, "prismaticTank")
top = os.environ.get("CPM_PROJECT_DIR", os.path.join(os.path.dirname(__file__), "..", "..", ".."))

loader = importlib.machinery.SourceFileLoader("cpmPlot", os.path.join(top, "bin", "cpmPlot"))
spec = importlib.util.spec_from_loader("cpmPlot", loader)
cpmPlot = importlib.util.module_from_spec(spec)
loader.exec_module(cpmPlot)

ok = True
expected = ["pressure_pressureSensors.png", "waveElevation_waveGauges.png", "E1E2plot_E1_E2.png",
            "centreOfGravity_liquid.png", "forceMoment_liquid.png", "liquidDiagnostics_liquid.png"]


def log(name):
    p = os.path.join(root, name)
    return open(p, errors="replace").read() if os.path.isfile(p) else ""


def checkPng(path, size, what):
    """Valid PNG (signature, chunks and CRCs, decodes) of the size, not blank."""
    if not os.path.isfile(path):
        return check(False, what + ": exists", path)
    with open(path, "rb") as f:
        sig = f.read(8)
    try:
        with Image.open(path) as im:
            im.verify()                     # chunk structure and CRCs
        with Image.open(path) as im:
            fmt, got = im.format, im.size
            px = np.asarray(im.convert("RGB")).reshape(-1, 3)
    except Exception as e:  # noqa: BLE001
        return check(False, what + ": a valid PNG", "%s: %s" % (path, e))
    colours, counts = np.unique(px, axis=0, return_counts=True)
    top = counts.max() / float(len(px))
    nonBackground = 1.0 - top
    good = (sig == b"\x89PNG\r\n\x1a\n" and fmt == "PNG" and tuple(got) == tuple(size)
            and len(colours) >= 20 and nonBackground >= 0.02)
    return check(good, what + ": valid PNG of the expected size, not blank",
                 "%s: %s %dx%d (expected %dx%d), %d colours, %.1f %% of the pixels not the "
                 "background colour, %d bytes" % (os.path.basename(path), fmt, got[0], got[1],
                                                  size[0], size[1], len(colours),
                                                  100 * nonBackground, os.path.getsize(path)))


# 1. Allrun made the figures at its end
allrun = log("log.Allrun")
m = re.search(r"cpmFigures: cpmPlot wrote (\d+) figures in ([\d.]+) s", allrun)
ok &= check(m is not None and int(m.group(1)) == len(expected),
            "prismaticTank/Allrun ends by making its figures (cpmFigures -> cpmPlot)",
            "%s figures in %s s" % (m.group(1), m.group(2)) if m else "no 'cpmPlot wrote' line in "
            + os.path.join(root, "log.Allrun"))
ms = re.search(r"cpmFigures: cpmSnapshot wrote (\d+) snapshots and view.pvsm in ([\d.]+) s", allrun)
mskip = re.search(r"cpmFigures: no snapshots: .*", allrun)
ok &= check(ms is not None or mskip is not None,
            "Allrun's snapshot step ran or said why not",
            ("%s snapshot(s) and figures/view.pvsm in %s s" % (ms.group(1), ms.group(2))) if ms
            else (mskip.group(0) if mskip else "neither line in log.Allrun"))
if ms:
    snaps = [f for f in os.listdir(os.path.join(case, "figures")) if f.startswith("snapshot_t")]
    ok &= check(len(snaps) >= 1 and os.path.isfile(os.path.join(case, "figures", "view.pvsm")),
                "Allrun's snapshot of a run shorter than the tutorial's times: the latest time",
                " ".join(sorted(snaps)))

# 2. cpmPlot while the restarted run was going
ok &= check(rcRunning == "0", "cpmPlot on a case whose solver is still writing",
            "exit status %s, solver running when cpmPlot started: %s; %s"
            % (rcRunning, running, ", ".join(l for l in log("log.cpmPlot.running").splitlines()
                                            if l.startswith("pressureSensors/p"))))

# 3. The finished case
ok &= check(rcPlot == "0", "cpmPlot on the finished case", "exit status %s, %s s" % (rcPlot, plotSecs))
for name in expected:
    ok &= checkPng(os.path.join(case, "figures", name), (1200, 800), name)

# The joined series
groups, _ = cpmPlot.findPieces(os.path.join(case, "postProcessing"))
for key in sorted(groups):
    if key[1] == "nParticles":
        continue
    s, why = cpmPlot.readGroup(key[0], key[1], groups[key])
    if s is None:
        ok &= check(False, "postProcessing/%s/*/%s read" % key, why)
        continue
    t = np.asarray(s.t)
    starts = sorted(os.path.basename(os.path.dirname(p)) for p, n, _ in s.pieces if n > 0)
    dt = np.diff(t)
    i = int(np.searchsorted(t, t1 - 1e-9))
    # the steps into and out of t1 against the largest step of the first run
    across = max(dt[i - 1], dt[i]) if 2 < i < len(dt) else float("nan")
    ref = np.max(dt[:i - 1]) if i > 2 else float("nan")
    good = (starts == ["0", "%g" % t1] and np.all(dt > 0) and abs(t[-1] - t2) < 1e-9
            and t[0] < 0.005 and across <= 1.5 * ref)
    ok &= check(good, "postProcessing/%s/*/%s: the restart's two pieces joined in time" % key,
                "start-time folders %s, %d samples, t = %.6g to %.6g s, increasing: %s, step "
                "at %g s %.3g s (largest before %.3g s)"
                % (" ".join(starts), len(t), t[0], t[-1], bool(np.all(dt > 0)), t1, across,
                   ref))

# The list of peaks: on a record with known peaks (the run's own pressure may rise without a
# local maximum in its 0.3 s), written in the probes' format: p = 1 kPa sin(2 pi t / 0.1 s) for
# t in [0, 0.35] s with a 5 kPa sample at t = 0.2 s in probe 0 and 3 kPa at t = 0.3 s in probe 1
import subprocess
syn = os.path.join(root, "peaksSynthetic")
pdir = os.path.join(syn, "postProcessing", "sensors", "0")
os.makedirs(pdir, exist_ok=True)
with open(os.path.join(pdir, "p"), "w") as f:
    f.write("# Probe 0 (0 0 0)  # A\n# Probe 1 (0 0 0.1)  # B\n#         Probe   0   1\n#          Time\n")
    for k in range(1, 351):
        t = 0.001 * k
        a = b = 1000.0 * np.sin(2 * np.pi * t / 0.1)
        if k == 200:
            a = 5000.0
        if k == 300:
            b = 3000.0
        f.write("%.6g %.9g %.9g\n" % (t, a, b))
r = subprocess.run([os.path.join(top, "bin", "cpmPlot"), "-case", syn, "-peaks", "2"],
                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
peaks = [l for l in r.stdout.splitlines() if l.startswith("peak ")]
want = ["peak 1 of sensors/A: p = 5000 Pa at t = 0.2 s", "peak 1 of sensors/B: p = 3000 Pa at t = 0.3 s"]
ok &= check(r.returncode == 0 and all(w in peaks for w in want),
            "the largest pressure peaks are listed (a record with known peaks)",
            "status %d; %s" % (r.returncode, "; ".join(peaks[:4])))
runPeaks = [l for l in log("log.cpmPlot").splitlines() if l.startswith("peak ")]
print("INFO: peaks listed for the run: %d (%s)" % (len(runPeaks), "; ".join(runPeaks[:2])))

# -gauges: the pair chosen, other size
ok &= check(rcPair == "0", "cpmPlot -gauges E2 E1 -size 800x500", "exit status %s" % rcPair)
ok &= checkPng(os.path.join(root, "figuresPair", "E1E2plot_E2_E1.png"), (800, 500),
               "E1E2plot_E2_E1.png (-gauges E2 E1)")
bad = log("log.cpmPlot.badPair")
ok &= check(rcBadPair == "2" and "no such gauge" in bad, "cpmPlot -gauges E1 E9: an error naming the gauges",
            "exit status %s: %s" % (rcBadPair, bad.strip().splitlines()[-1] if bad.strip() else ""))

# Half-written last lines
partialLog = log("log.cpmPlot.partial")
ends = re.findall(r"^(\S+) \((\w+)\): \d+ samples, t = \S+ to (\S+) s", partialLog, flags=re.M)
good = rcPartial == "0" and ends and all(abs(float(e) - t2) < 1e-9 for _, _, e in ends)
ok &= check(bool(good), "half-written last lines are left out",
            "exit status %s; last times %s" % (rcPartial, ", ".join("%s %s" % (n, e) for n, _, e in ends)))

# No postProcessing/
notRun = log("log.cpmPlot.notRun")
ok &= check(rcEmpty == "1" and "no postProcessing/" in notRun,
            "cpmPlot on a case with no postProcessing/: says so, exit status 1",
            "exit status %s: %s" % (rcEmpty, notRun.strip()))

sys.exit(0 if ok else 1)
