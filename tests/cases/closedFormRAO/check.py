"""Checks of bin/cpmClosedFormRAO (tests/cases/closedFormRAO/run).

Usage: check.py <projectDir> <runDir>

Oracles (docs/tankMotion.md, "The closed-form RAOs"):
  - the long-wave limits of a free-floating ship: heave -> 1, pitch -> k |cos chi|, surge -> |cos chi|,
    sway -> |sin chi| (the hull follows the wave), with the phases of the wave elevation, slope and
    orbital displacement;
  - heave and pitch of the MSS toolbox's example ship (L 82.8 m, B 19.2 m, T 6 m, C_B 0.65, 5 m/s)
    as DTU NetSSE's heaveCF / pitchCF give them (their code formulas evaluated by hand for the
    project, 2026-12-22; the paper's own values are not available, see docs/tankMotion.md);
  - the MSS form of the same oscillator (omega_n = sqrt(g / 2T), zeta, Z) = the eta form;
  - roll: the largest beam-sea response at the natural roll period, 180 deg behind the slope there;
  - Froude scaling: the 1:80 model's RAOs at sqrt(80) x the frequency = the ship's (rotations per
    metre x 80);
  - bad input stops with an error naming the file and the entry.
"""
import cmath
import importlib.machinery
import math
import os
import shutil
import subprocess
import sys

project, runDir = sys.argv[1], sys.argv[2]
script = os.path.join(project, "bin", "cpmClosedFormRAO")
cf = importlib.machinery.SourceFileLoader("cpmClosedFormRAO", script).load_module()
failed = 0


def check(ok, what, figs):
    global failed
    print("%s: closedFormRAO: %s (%s)" % ("PASS" if ok else "FAIL", what, figs))
    failed += 0 if ok else 1


deg = math.degrees
lng = cf.Ship(L=275, B=43, T=11, CB=0.75, CWP=0.85, GM=3, U=0.0, mu=0.05, delta=0.7)

# 1. long waves, no speed
w = 0.02
k = w*w/cf.g
errs = []
for chi in (180, 135, 90):
    R = lng.rao(w, chi)
    c, s = math.cos(math.radians(chi)), math.sin(math.radians(chi))
    errs.append(abs(abs(R[2]) - 1))
    errs.append(abs(deg(cmath.phase(R[2]))) / 90)
    if abs(c) > 1e-9:
        errs.append(abs(abs(R[4])/(k*abs(c)) - 1))
        errs.append(abs(deg(cmath.phase(R[4])) - (90 if c > 0 else -90)) / 90)
        errs.append(abs(abs(R[0])/abs(c) - 1))
        errs.append(abs(deg(cmath.phase(R[0])) - (-90 if c > 0 else 90)) / 90)
    if abs(s) > 1e-9:
        errs.append(abs(abs(R[1])/abs(s) - 1))
        errs.append(abs(deg(cmath.phase(R[1])) + 90) / 90)
        errs.append(abs(deg(cmath.phase(R[3])) + 90) / 90)
check(max(errs) < 0.01,
      "long waves (0.02 rad/s, U = 0, heading 180/135/90): heave -> 1, pitch -> k|cos chi|, surge -> |cos chi|,"
      " sway -> |sin chi|, phases of the elevation / slope / orbital motion",
      "largest relative deviation %.2e" % max(errs))

# 2. the other implementations' figures: MSS's example ship, head and bow seas, 5 m/s
mss = cf.Ship(L=82.8, B=19.2, T=6.0, CB=0.65, CWP=0.75, GM=1.0, U=5.0, TN=6.0, mu=0.2, delta=0.5)
ref = [(8, 180, 0.1585, 0.02364), (10, 180, 0.9742, 0.04912), (12, 180, 1.0374, 0.03196),
       (16, 180, 1.0301, 0.01667), (10, 135, 1.1264, 0.03547), (12, 135, 1.0830, 0.02242)]
worst = 0.0
rows = []
for T0, chi, h, p in ref:
    R = mss.rao(2*math.pi/T0, chi)
    e = max(abs(abs(R[2])/h - 1), abs(abs(R[4])/p - 1))
    worst = max(worst, e)
    rows.append("T0 %g s %d deg: %.4f/%.5f" % (T0, chi, abs(R[2]), abs(R[4])))
check(worst < 1.5e-3, "heave / pitch of MSS's example ship = NetSSE heaveCF / pitchCF (head and bow seas)",
      "; ".join(rows) + "; worst %.2e" % worst)

# 3. the MSS form of the oscillator equals the eta form
worst = 0.0
for w in (0.3, 0.5, 0.62, 0.8, 1.1, 1.6):
    for chi in (180, 150, 120):
        R = mss.rao(w, chi)
        kk = w*w/cf.g
        alpha = 1 - mss.U*w*math.cos(math.radians(chi))/cf.g
        we = alpha*w
        Bb = mss.CB*mss.B0
        A = 2*math.sin(kk*Bb*alpha**2/2)*math.exp(-kk*mss.T*alpha**2)
        f = math.sqrt((1 - kk*mss.T)**2 + (A*A/(kk*Bb*alpha**3))**2)
        F = math.exp(-kk*mss.T)*f*cf.sinc(abs(kk*math.cos(math.radians(chi)))*mss.L/2)
        wn = math.sqrt(cf.g/(2*mss.T))
        zeta = (A*A/(Bb*alpha**3))*math.sqrt(1/(8*kk**3*mss.T))
        Z3 = math.sqrt((2*wn*zeta)**2 + (wn*wn - we*we)**2/we**2)
        eps = math.atan2(2*we*wn*zeta, wn*wn - we*we)
        mssAmp = abs(F)*wn*wn/(Z3*we)
        worst = max(worst, abs(abs(R[2]) - mssAmp)/mssAmp)
        lag = -deg(cmath.phase(R[2]*(1 if F > 0 else -1)))
        worst = max(worst, abs(lag - deg(eps))/180)
check(worst < 1e-9, "heave amplitude and lag = MSS's oscillator form (omega_n = sqrt(g/2T), zeta, Z3, eps)",
      "largest relative difference %.1e" % worst)

# 4. roll: resonance at the natural period in beam seas
grid = [0.2 + 0.002*i for i in range(301)]
amps = [abs(lng.rao(w, 90)[3]) for w in grid]
i = max(range(len(amps)), key=lambda j: amps[j])
wN = 2*math.pi/lng.TN
phaseAtN = deg(cmath.phase(lng.rao(wN, 90)[3]))
check(abs(grid[i] - wN) < 0.01*wN and abs(abs(phaseAtN) - 180) < 5,
      "beam-sea roll of the LNG carrier peaks at its natural period, 180 deg behind the elevation there",
      "peak %.3f deg/m at %.3f rad/s, 2 pi/T_N = %.3f rad/s (T_N %.2f s, IMO); phase at T_N %.1f deg"
      % (deg(amps[i]), grid[i], wN, lng.TN, phaseAtN))
short = abs(lng.rao(2.0, 90)[2])
check(short < 0.01, "beam-sea heave dies out in short waves (Smith factor exp(-kT))",
      "heave RAO at 2.0 rad/s %.2e" % short)

# 5. Froude scaling
s = 1/80.0
full = cf.Ship(L=275, B=43, T=11, CB=0.75, CWP=0.85, GM=3, U=10.366, mu=0.05, delta=0.7)
model = cf.Ship(L=275*s, B=43*s, T=11*s, CB=0.75, CWP=0.85, GM=3*s, U=10.366*math.sqrt(s),
                TN=full.TN*math.sqrt(s), mu=0.05, delta=0.7)
worst = 0.0
for w in (0.25, 0.37, 0.6, 1.0):
    for chi in (90, 135, 180):
        a, b = full.rao(w, chi), model.rao(w/math.sqrt(s), chi)
        for q in range(6):
            fac = s if q >= 3 else 1.0
            if abs(a[q]) > 1e-12:
                worst = max(worst, abs(b[q]*fac - a[q])/abs(a[q]))
check(worst < 1e-9, "1:80 model at sqrt(80) x the frequency = the ship (rotations per metre x 80)",
      "largest relative difference %.1e" % worst)

# 6. bad input, 7. the tutorials' tables
if os.path.isdir(runDir):
    shutil.rmtree(runDir)
os.makedirs(runDir)


def runCase(name, text):
    d = os.path.join(runDir, name)
    os.makedirs(os.path.join(d, "constant"))
    open(os.path.join(d, "constant", "shipProperties"), "w").write(text)
    p = subprocess.run([script, "-case", d], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)
    return p.returncode, p.stdout


good = open(os.path.join(project, "tutorials", "lngTankHeadSea", "constant", "shipProperties")).read()
for name, text, words in [
        ("noGM", good.replace("GM                      3;", ""), ["shipProperties", "'GM'"]),
        ("following", good.replace("(90 105 120 135 150 165 180)", "(0 90 180)"),
         ["shipProperties", "following seas"]),
        ("badGrid", good.replace("deltaOmega              0.02;", "deltaOmega              0.07;"),
         ["shipProperties", "deltaOmega"]),
        ("badDofs", good.replace("file                    \"constant/RAO.dat\";", "dofs (roll heel);"), ["shipProperties", "'dofs'"])]:
    rc, out = runCase(name, text)
    check(rc != 0 and all(wd in out for wd in words), "bad input (%s): stops with an error naming %s"
          % (name, " and ".join(words)), "exit %d: %s" % (rc, out.strip().splitlines()[-1] if out.strip() else ""))

for tut in ("lngTankHeadSea", "lngTankBeamSea", "lngTankBow135", "prismaticTankRandom"):
    src = os.path.join(project, "tutorials", tut)
    d = os.path.join(runDir, tut)
    os.makedirs(os.path.join(d, "constant"))
    shutil.copy(os.path.join(src, "constant", "shipProperties"), os.path.join(d, "constant"))
    p = subprocess.run([script, "-case", d], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True)

    def data(path):
        return [l for l in open(path) if not l.startswith("#")] if os.path.isfile(path) else None
    a, b = data(os.path.join(src, "constant", "RAO.dat")), data(os.path.join(d, "constant", "RAO.dat"))
    check(p.returncode == 0 and a is not None and a == b,
          "tutorials/%s/constant/RAO.dat = the table cpmClosedFormRAO writes from its shipProperties" % tut,
          "%s rows" % (len(a) if a else 0))

print("closedFormRAO: %d check(s) failed" % failed if failed else "closedFormRAO: all checks passed")
sys.exit(1 if failed else 0)
