"""Writes the random 6-DoF motion table of tests/cases/hardRandom6DoF (tabulatedMotionFile columns).

Usage: motion.py <file> <endTime> <seed>

Each degree of freedom is a sum of 8 harmonics with random phases (Python's random with the given seed)
at frequencies spread over 0.6-1.4 times the tank's first length (7.53 rad/s, surge, pitch) or breadth
(12.2 rad/s, sway, roll) mode, heave and yaw over 0.6-1.4 times 10 rad/s; a 0.5 s cosine ramp starts
it from rest. Standard deviations: surge and sway 8 mm, heave 4 mm, roll and pitch 3 deg, yaw 2 deg.
Rows every 5 ms: t x y z [m] roll pitch yaw [deg].
"""
import math
import random
import sys

path, endTime, seed = sys.argv[1], float(sys.argv[2]), int(sys.argv[3])
rng = random.Random(seed)
# (first-mode frequency [rad/s], standard deviation) per column x y z roll pitch yaw
dofs = [(7.53, 0.008), (12.2, 0.008), (10.0, 0.004), (12.2, 3.0), (7.53, 3.0), (10.0, 2.0)]
nHarm = 8
harmonics = []
for w0, sd in dofs:
    a = sd * math.sqrt(2.0 / nHarm)
    harmonics.append([(a, w0 * rng.uniform(0.6, 1.4), rng.uniform(0, 2 * math.pi)) for _ in range(nHarm)])
dt, ramp = 0.005, 0.5
with open(path, "w") as f:
    f.write("# random 6-DoF motion, seed %d: t [s] x y z [m] roll pitch yaw [deg]\n" % seed)
    n = int(round((endTime + 0.1) / dt)) + 1
    for i in range(n):
        t = i * dt
        r = 0.5 * (1 - math.cos(math.pi * min(t / ramp, 1.0)))
        vals = [r * sum(a * (math.sin(w * t + ph) - math.sin(ph)) for a, w, ph in h) for h in harmonics]
        f.write("%.6f %s\n" % (t, " ".join("%.9g" % v for v in vals)))
