#!/usr/bin/env python3
#------------------------------------------------------------------------------
# This file is part of cpmSloshFoam.
#
# Description
#     The communication and cost model of parallel runs (docs/parallel.md),
#     checked against the runs of tests/benchmarks/parallelEfficiency, then
#     extrapolated to 10^8 particles on 1,000 processes.
#
#     Model, per step and process (n owned fluid particles, G ghost fluid
#     particles, h = 4 r_e + L0 the halo depth):
#       G        the particles within h of the box in the neighbour boxes:
#                a slab cut: 2 x (lattice columns within h) x (particles of
#                the liquid's cross-section at the cut); a cube of side s
#                (in L0) inside the liquid: (s + 2 h)^3 - s^3
#       bytes    164 per ghost (the ghost copy: 152 B of 10 fields; the two
#                ghost updates of a step, global row number and pressure,
#                4 + 8 B), and 152 per migrating particle
#       messages our exchanges: one per neighbour box for the ghosts and two
#                for the updates (three, plus one where particles migrate),
#                each exchange preceded by PstreamBuffers' all-to-all of
#                sizes (P values); hypre: per GMRES iteration one product
#                with the matrix (the rows within r_e across each face: a
#                slab cut sends 2 lattice columns of the cross-section) and
#                a V-cycle (per level two relaxation sweeps with A_l's halo,
#                restriction and interpolation with P_l's), and i + 1 global
#                reductions at iteration i
#       time     T(P) = c_local (n + G) + c_solve n / e_solve(P)
#                       + bytes / beta + (messages) alpha
#                c_local, c_solve: the measured serial cost per fluid
#                particle and step of everything but the solve, and of the
#                solve (the local work is done on the ghosts too)
#     Assumptions for the extrapolation (not measured here): beta = 1 GB/s
#     per process, alpha = 2 us a message, e_solve = 0.6 (hypre BoomerAMG's
#     weak-scaling efficiency at 1,000 processes, the order reported for
#     it), 26 neighbour boxes, the liquid filling the boxes.
#
# Usage
#     tests/benchmarks/parallelModel.py [tests/run/benchmarks/parallelEfficiency]
#------------------------------------------------------------------------------
import math
import os
import re
import statistics
import sys

here = os.path.dirname(os.path.abspath(__file__))
run = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "run", "benchmarks",
                                                          "parallelEfficiency")

# tutorials/prismaticTank: breadth, fill depth, lower chamfer (45 deg), tank length
B, d, c, Lx = 0.4018, 0.2, 0.4 / 6, 0.5546
reByL0 = 2.1
hByL0 = 4 * reByL0 + 1


def perStep(L0, mode):
    for line in open(os.path.join(run, "results.txt")):
        head = line.split("|")[0].split()
        if head[0] == L0 and head[1] == mode:
            n1, w1, n2, w2 = int(head[2]), float(head[3]), int(head[4]), float(head[5])
            return (w2 - w1) / (n2 - n1), n2
    return None, None


def logOf(L0, mode, n):
    return open(os.path.join(run, "%s-%s-%d" % (L0, mode, n), "log")).read()


def phases(text):
    rows = []
    for m in re.finditer(r"^Timing \[s\]: neighbours (\S+) operators (\S+) freeSurface (\S+) "
                         r"pressure (\S+) \(assembly (\S+)\) update (\S+)", text, re.M):
        v = [float(x) for x in m.groups()]
        rows.append({"solve": v[3] - v[4], "phases": v[0] + v[1] + v[2] + v[3] + v[5]})
    return {k: statistics.median(r[k] for r in rows[1:]) for k in rows[0]}


def main():
    print("Checks against the runs of %s" % run)
    out = {}
    for L0 in ("0.008", "0.004"):
        ts, ns = perStep(L0, "serial-1")
        tp, np_ = perStep(L0, "mpi-2")
        if ts is None or tp is None:
            continue
        s_log, p_log = logOf(L0, "serial-1", ns), logOf(L0, "mpi-2", np_)
        nF = int(re.search(r"particles: (\d+) fluid, (\d+) wall", s_log).group(1))
        ghosts = [int(g) for g in re.findall(r"ghost fluid (\d+)", p_log)]
        traffic = re.findall(r"sent (\d+) messages: (\d+) particles \+ (\d+) values = (\S+) MB", p_log)
        ppe = re.findall(r"pressure by hypre: (\d+) iterations, (\d+) multigrid levels; a product with the "
                         r"matrix sends (\d+) messages of (\d+) values \(finest level\), (\d+) / (\d+)", p_log)
        sp, pp = phases(s_log), phases(p_log)
        h = float(L0) * hByL0
        columns = math.floor(hByL0 + 0.5)
        area = B * d - c * c              # two 45-degree chamfers of leg c
        gModel = 2 * columns * area / float(L0) ** 2
        cLocal = (ts - sp["solve"]) / nF
        cSolve = sp["solve"] / nF
        n = nF / 2
        tModel = cLocal * (n + gModel / 2) + pp["solve"]
        print("L0 %s m: %d fluid particles; halo %.4f m = %.1f L0 (%d lattice columns)" %
              (L0, nF, h, hByL0, columns))
        print("  ghost fluid, both processes: measured %d, model %d (%+.1f %%)" %
              (statistics.median(ghosts), gModel, 100 * (gModel / statistics.median(ghosts) - 1)))
        if traffic:
            msgs = statistics.median(int(t[0]) for t in traffic)
            parts = statistics.median(int(t[1]) for t in traffic)
            mb = statistics.median(float(t[3]) for t in traffic)
            print("  per step, both processes: measured %d messages, %d particles, %.3f MB; model "
                  "%d messages (2 x 3), %.3f MB at 164 B per ghost particle (fluid and walls)" %
                  (msgs, parts, mb, 6, 164 * parts / 1e6))
        if ppe:
            it = statistics.median(int(q[0]) for q in ppe)
            lev = statistics.median(int(q[1]) for q in ppe)
            m0 = statistics.median(int(q[2]) for q in ppe)
            v0 = statistics.median(int(q[3]) for q in ppe)
            mL = statistics.median(int(q[4]) for q in ppe)
            vModel = 2 * 2 * area / float(L0) ** 2
            print("  pressure solve: %d iterations, %d levels; a product sends %d messages of %d values "
                  "(model: %d fluid rows within r_e across the cut, + the wall rows there); %d messages "
                  "over the levels; model per step %d iterations x (1 + 2 x %d) = %d messages" %
                  (it, lev, m0, v0, vModel, mL, it, mL, it * (1 + 2 * mL)))
        print("  serial: %.3f s/step, of which solve %.3f; c_local %.2f us, c_solve %.2f us per fluid "
              "particle" % (ts, sp["solve"], 1e6 * cLocal, 1e6 * cSolve))
        print("  2 processes: measured %.3f s/step; model c_local (n + G/2) + solve(measured %.3f) = %.3f "
              "(%+.1f %%)" % (tp, pp["solve"], tModel, 100 * (tModel / tp - 1)))
        out[L0] = (cLocal, cSolve)

    if "0.004" not in out:
        return 0
    cLocal, cSolve = out["0.004"]
    N, P = 1e8, 1000
    n = N / P
    beta, alpha, eSolve, nb = 1e9, 2e-6, 0.6, 26
    print()
    print("Extrapolation: %.0e particles on %d processes (n = %.0e per process), assumptions in the "
          "header" % (N, P, n))
    for name, hh in (("this design, halo 4 r_e + L0", hByL0), ("a halo of r_e, one exchange per stage",
                                                            reByL0)):
        s = n ** (1 / 3)
        G = (s + 2 * hh) ** 3 - s ** 3
        exchanges = 3 if hh == hByL0 else 6
        tLocal = cLocal * (n + G)
        tSolve = cSolve * n / eSolve
        tBytes = 164 * G / beta
        tMsgs = exchanges * (nb + P) * alpha
        T = tLocal + tSolve + tBytes + tMsgs
        ideal = (cLocal + cSolve) * n
        print("  %s: G/n = %.2f; local %.3f s, solve %.3f s, bytes %.3f s, messages %.4f s per step; "
              "efficiency %.0f %%" % (name, G / n, tLocal, tSolve, tBytes, tMsgs, 100 * ideal / T))
    # The pressure solve's latency, which e_solve stands for: 20 iterations,
    # 10 levels, 26 neighbours at every level (an upper bound: coarse levels
    # have fewer), i + 1 reductions of log2(P) steps at iteration i
    it, lev = 20, 10
    msgs = it * (1 + 4 * lev) * nb
    reds = it * (it + 3) / 2
    tLat = msgs * alpha + reds * math.log2(P) * alpha
    print("  the solve's latency (inside e_solve): %d iterations x (1 + 4 x %d levels) x %d neighbours = "
          "%d messages and %d reductions per step: %.3f s against its %.3f s of work" %
          (it, lev, nb, msgs, reds, tLat, cSolve * n))
    return 0


if __name__ == "__main__":
    sys.exit(main())
