#!/usr/bin/python3
"""Error against wall time (log-log) of the speed-against-error report (tests/benchmarks/speedVsError).

This file is part of cpmSloshFoam.

Usage: speedVsErrorPlot.py docs/speedVsError.json docs/figures/speedVsError.png
One line per case over its default-settings spacings (labelled with L0 in mm), the other pressure-solver
settings at the middle spacing as open markers.
"""
import json
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

rows = json.load(open(sys.argv[1]))
fig, ax = plt.subplots(figsize=(8, 6))
marks = {"tol1e-5": "s", "hypre": "^"}
for k, name in enumerate(sorted({r["case"] for r in rows})):
    color = "C%d" % k
    rs = sorted((r for r in rows if r["case"] == name and r["setting"] == "default"
                 and r["error"] == r["error"] and r["error"] > 0 and r["clock"] > 0), key=lambda r: r["clock"])
    if rs:
        ax.loglog([r["clock"] for r in rs], [r["error"] for r in rs], "o-", color=color, label=name)
        for r in rs:
            ax.annotate("%.3g" % (1000 * r["L0"]), (r["clock"], r["error"]), textcoords="offset points",
                        xytext=(4, 4), fontsize=7, color=color)
    for r in rows:
        if r["case"] == name and r["setting"] in marks and r["error"] == r["error"] and r["error"] > 0 \
                and r["clock"] > 0:
            ax.loglog([r["clock"]], [r["error"]], marks[r["setting"]], mfc="none", color=color)
for s, m in marks.items():
    ax.plot([], [], m, mfc="none", color="k", label="middle L0, " + s)
ax.set_xlabel("wall time of the run [s] (2 cores)")
ax.set_ylabel("error [%]")
ax.set_title("cpmSloshFoam: error against wall time (labels: L0 in mm)")
ax.grid(True, which="both", alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=100)
