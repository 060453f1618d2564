#!/usr/bin/env pvpython
#------------------------------------------------------------------------------
# This file is part of cpmSloshFoam.
#
# Description
#     Checks the snapshot mode of bin/cpmSnapshot by the pixels of its PNGs:
#     a snapshot of a tank at rest seen from the front (parallel projection)
#     against the same snapshot with the fluid hidden (-hideFluid):
#       - both PNGs of the size asked for;
#       - the liquid is visible: the pixels that showing the fluid changes
#         (in the picture without the legend strip and the text bands), most
#         of them strongly coloured (the colour map; background, outline and
#         text are grey);
#       - it is where the liquid is: the coloured pixels lie inside the
#         tank's outline (found in the fluid-hidden picture) and fill it up
#         to the expected fraction of its height (depth / tank height);
#       - it is coloured by pressure: the bottom rows of the liquid are
#         redder than bluer, the top rows bluer than redder (the colour map
#         runs from blue, low p, to red, high p; hydrostatic p grows with
#         depth);
#       - the state file (figures/view.pvsm) loads in a fresh ParaView
#         session with the fluid particles as Point Gaussians coloured by p,
#         the tank as a wireframe and a legend titled with the unit.
#     Prints one PASS:/FAIL: line per check; exit status 1 if any failed.
#
# Usage
#     xvfb-run -a pvpython tests/paraview/checkSnapshot.py WITH.png EMPTY.png \
#         W H FILL STATE.pvsm
#         WITH.png   cpmSnapshot -view front ... (fluid shown)
#         EMPTY.png  the same with -hideFluid
#         W H        the expected size in pixels
#         FILL       the liquid's expected share of the tank's height (d/H)
#         STATE.pvsm the state file written with WITH.png
#------------------------------------------------------------------------------
import os
import sys

from vtkmodules.vtkIOImage import vtkPNGReader

failures = 0


def report(ok, what, figs):
    global failures
    print("%s: %s (%s)" % ("PASS" if ok else "FAIL", what, figs))
    sys.stdout.flush()
    if not ok:
        failures += 1


def readPng(path):
    """(width, height, rows) with rows[y][x] = (r, g, b), y = 0 the top row."""
    r = vtkPNGReader()
    r.SetFileName(path)
    r.Update()
    img = r.GetOutput()
    w, h, _ = img.GetDimensions()
    sc = img.GetPointData().GetScalars()
    nc = sc.GetNumberOfComponents()
    try:
        from vtkmodules.util.numpy_support import vtk_to_numpy
        a = vtk_to_numpy(sc).reshape(h, w, nc)[::-1, :, :3].astype(int)
        rows = a.tolist()
    except ImportError:
        rows = [[tuple(int(sc.GetComponent((h - 1 - y) * w + x, c)) for c in range(3))
                 for x in range(w)] for y in range(h)]
    return w, h, rows


args = sys.argv[1:]
if len(args) != 6:
    sys.stderr.write("Usage: checkSnapshot.py WITH.png EMPTY.png W H FILL STATE.pvsm\n")
    sys.exit(2)
withPng, emptyPng, W, H, fill, statePath = args[0], args[1], int(args[2]), int(args[3]), \
    float(args[4]), args[5]

for p in (withPng, emptyPng):
    if not os.path.isfile(p):
        report(False, "snapshot written", p)
        sys.exit(1)

wA, hA, A = readPng(withPng)
wB, hB, B = readPng(emptyPng)
report((wA, hA) == (W, H) and (wB, hB) == (W, H), "snapshots of the size asked for",
       "%dx%d and %dx%d, expected %dx%d" % (wA, hA, wB, hB, W, H))
if (wA, hA) != (wB, hB):
    sys.exit(1)

# The picture without the legend strip (cpmSnapshot puts the legend within 110 px of the
# right edge) and the text bands (top and bottom 8 %)
x1 = W - 120
y0, y1 = int(0.08 * H), int(0.92 * H)


def coloured(px):
    return max(px) - min(px) > 60


def dark(px):
    return max(px) < 110 and max(px) - min(px) < 30


nArea = x1 * (y1 - y0)
# The liquid: the pixels that showing the fluid changes (sphere rims and the dark low end of
# the colour map included)
colA = [(x, y) for y in range(y0, y1) for x in range(x1)
        if max(abs(A[y][x][c] - B[y][x][c]) for c in range(3)) > 40]
nColoured = sum(1 for (x, y) in colA if coloured(A[y][x]))
nDecor = sum(1 for y in range(y0, y1) for x in range(x1) if coloured(B[y][x]))
fA = len(colA) / float(nArea)
fCol = nColoured / float(max(len(colA), 1))
report(fA >= 0.03 and fCol >= 0.5,
       "the liquid is visible: pixels that the fluid changes, mostly colour-mapped",
       "%.2f %% of the picture (without legend and text) changed by showing the fluid, %.0f %% "
       "of them strongly coloured; coloured pixels with the fluid hidden: %d (orientation axes)"
       % (100 * fA, 100 * fCol, nDecor))

# The tank outline in the fluid-hidden picture: the columns and rows that are dark over a
# good part of the picture (the edges of the box seen from the front); small decorations
# (orientation axes, text) are not
darkB = [[dark(B[y][x]) for x in range(x1)] for y in range(y0, y1)]
cols = [x for x in range(x1) if sum(darkB[y][x] for y in range(y1 - y0)) > 0.3 * (y1 - y0)]
rows = [y0 + y for y in range(y1 - y0) if sum(darkB[y]) > 0.15 * x1]
if not cols or not rows or not colA:
    report(False, "the liquid lies in the tank's outline", "outline columns %d, rows %d, liquid "
           "pixels %d" % (len(cols), len(rows), len(colA)))
    sys.exit(1)
ox0, ox1, oy0, oy1 = min(cols), max(cols), min(rows), max(rows)
lx0, lx1 = min(p[0] for p in colA), max(p[0] for p in colA)
ly0, ly1 = min(p[1] for p in colA), max(p[1] for p in colA)
tol = 3
inside = lx0 >= ox0 - tol and lx1 <= ox1 + tol and ly0 >= oy0 - tol and ly1 <= oy1 + tol
share = (ly1 - ly0 + 1) / float(oy1 - oy0 + 1)
report(inside and abs(share - fill) <= 0.06,
       "the liquid lies in the tank's outline and fills it to d/H",
       "outline x %d-%d y %d-%d px, liquid x %d-%d y %d-%d px: %.3f of the height, expected %.3f"
       % (ox0, ox1, oy0, oy1, lx0, lx1, ly0, ly1, share, fill))

# Coloured by pressure: red at the bottom, blue at the top
band = max(2, (ly1 - ly0) // 10)


def meanRB(ya, yb):
    pts = [A[y][x] for (x, y) in colA if ya <= y <= yb]
    if not pts:
        return float("nan"), float("nan")
    return (sum(p[0] for p in pts) / float(len(pts)), sum(p[2] for p in pts) / float(len(pts)))


rTop, bTop = meanRB(ly0, ly0 + band)
rBot, bBot = meanRB(ly1 - band, ly1)
report(rBot > bBot and bTop > rTop,
       "coloured by p: the deep liquid red (high p), the surface blue (low p)",
       "mean (R, B) top rows (%.0f, %.0f), bottom rows (%.0f, %.0f)" % (rTop, bTop, rBot, bBot))

# The state file in a fresh session
from paraview.simple import LoadState, GetSources, GetRenderViews  # noqa: E402
from paraview.simple import GetScalarBar, GetColorTransferFunction  # noqa: E402

LoadState(statePath)
views = GetRenderViews()
names = dict((src.GetGlobalIDAsString(), name) for (name, _), src in GetSources().items())
reps = {}
for v in views:
    # the representations the state holds (GetDisplayProperties would make new ones)
    for rep in v.Representations:
        if not rep.Visibility or "Representation" not in rep.ListProperties() \
                or not rep.Input:
            continue    # (text sources and the scalar bar have no Representation)
        src = rep.Input[0] if isinstance(rep.Input, list) else rep.Input
        reps[names.get(src.GetGlobalIDAsString(), "?")] = (
            rep.Representation, rep.ColorArrayName[1] if rep.ColorArrayName else "")
gauss = [n for n, (r, c) in reps.items() if r == "Point Gaussian" and c == "p"]
wire = [n for n, (r, c) in reps.items() if r == "Wireframe"]
title = GetScalarBar(GetColorTransferFunction("p"), views[0]).Title if views else ""
report(len(views) == 1 and len(gauss) == 1 and len(wire) == 1 and "Pa" in title,
       "the state file loads: particles as Point Gaussians coloured by p, tank wireframe, legend",
       "%d view(s); shown: %s; legend '%s'"
       % (len(views), ", ".join("%s %s%s" % (n, r, " by " + c if c else "")
                                for n, (r, c) in sorted(reps.items())), title))
sys.stdout.flush()
sys.exit(1 if failures else 0)
