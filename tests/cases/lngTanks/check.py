"""Checks of one LNG tutorial's short run (tests/cases/lngTanks/run).

Usage: check.py <case> <tutorial>
"""
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import cpmCase as cc  # noqa: E402

case, tut = sys.argv[1], sys.argv[2]
ok = True
name = "lngTanks: " + tut

# The generated motion: the degrees of freedom of the heading, and no others
m = cc.readTable(os.path.join(case, "seaMotion600", "motion.dat"))
dofs = ["surge", "sway", "heave", "roll", "pitch", "yaw"]
rows = [r for r in m if r[0] > 20]
std = [statistics.pstdev([r[2 + q] for r in rows]) for q in range(6)]
expected = {"lngTankHeadSea": ("surge", "heave", "pitch"),
            "lngTankBeamSea": ("sway", "heave", "roll"),
            "lngTankBow135": tuple(dofs)}[tut]
good = all((std[q] > (1e-3 if q < 3 else 1e-2)) == (dofs[q] in expected) for q in range(6)) and \
    all(std[q] == 0.0 for q in range(6) if dofs[q] not in expected)
ok &= cc.check(good, "%s: the motion has %s and no other degree of freedom" % (name, ", ".join(expected)),
               "standard deviations over 20-600 s: " + ", ".join(
                   "%s %.3g %s" % (dofs[q], std[q], "m" if q < 3 else "deg") for q in range(6)))

# Sensors written to the end, no NaN; the lower knuckles near their hydrostatic pressure
names, liq = cc.readColumns(os.path.join(case, "postProcessing", "liquid", "0", "liquidState.dat"))
tEnd = liq[-1][0]
for probes in ("membraneSensors", "lowerKnuckles"):
    p = cc.readTable(os.path.join(case, "postProcessing", probes, "0", "p"))
    nan = sum(1 for r in p if any(math.isnan(v) for v in r[1:]))
    ok &= cc.check(bool(p) and abs(p[-1][0] - tEnd) < 1e-6 and len(p) == len(liq) and nan == 0,
                   "%s: %s/0/p has a row every step to the end, no NaN" % (name, probes),
                   "%d rows (liquidState %d), last t = %.3f s, %d with NaN" % (len(p), len(liq), p[-1][0] if p else -1, nan))
    ok &= cc.check(os.path.isfile(os.path.join(case, "postProcessing", probes, "0", "impacts.dat")),
                   "%s: %s/0/impacts.dat written" % (name, probes), "")
low = cc.readTable(os.path.join(case, "postProcessing", "lowerKnuckles", "0", "p"))
rho, g, depth = 425.0, 9.81, 16.0 - 5.3333333
pHyd = rho * g * depth
means = [statistics.mean(r[c] for r in low) for c in (1, 2)]
ok &= cc.check(all(abs(v / pHyd - 1) < 0.15 for v in means),
               "%s: the lower knuckles' mean pressure within 15 %% of the hydrostatic %.1f kPa" % (name, pHyd / 1e3),
               "port %.1f kPa, starboard %.1f kPa; largest %.1f / %.1f kPa"
               % (means[0] / 1e3, means[1] / 1e3, max(r[1] for r in low) / 1e3, max(r[2] for r in low) / 1e3))

# Centre of gravity and force at the start: the half-filled chamfered section's centroid, the weight
iz, iFz, iN = names.index("xG_tank_z"), names.index("F_z"), names.index("nFluid")
B, d, c = 32.144, 16.0, 5.3333333
area = B * d - c * c
zc = (B * d * d / 2 - c * c * c / 3) / area
mass = None
for line in open(os.path.join(case, "postProcessing", "liquid", "0", "liquidState.dat")):
    if line.startswith("# Particle mass"):
        mass = float(line.split(":")[1])
W = mass * liq[0][iN] * g
ok &= cc.check(abs(liq[0][iz] / zc - 1) < 0.02 and abs(-liq[0][iFz] / W - 1) < 0.02,
               "%s: at the start the centre of gravity is the section's centroid, the force the cargo's weight" % name,
               "z_G %.3f m (centroid %.3f m), F_z %.4g N (weight %.4g N)" % (liq[0][iz], zc, liq[0][iFz], W))
ix, iy = names.index("xG_tank_x"), names.index("xG_tank_y")
print("info: %s: centre of gravity shift over the run: x %.3f, y %.3f, z %.3f m (largest |shift| from the start)"
      % (name, max(abs(r[ix] - liq[0][ix]) for r in liq), max(abs(r[iy] - liq[0][iy]) for r in liq),
         max(abs(r[iz] - liq[0][iz]) for r in liq)))
sys.exit(0 if ok else 1)
