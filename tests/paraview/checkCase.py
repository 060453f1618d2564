#!/usr/bin/env pvpython
#------------------------------------------------------------------------------
# This file is part of cpmSloshFoam.
#
# Description
#     Checks that ParaView's OpenFOAM reader opens a cpmSloshFoam case the way
#     a user will see it: case.foam with the lagrangian/cpmCloud region,
#     the particle count, the arrays p and U (and rho, kind, freeSurface),
#     a tank (internalMesh) with cells, particles inside the tank. Saves a
#     PNG of the tank outline and the particles coloured by p.
#     Prints one PASS:/FAIL: line per check; exit status 1 if any failed.
#
# Usage
#     xvfb-run -a pvpython tests/paraview/checkCase.py CASE TIME N PNG \
#         [--wall NWALL] [--tank-bounds XMIN XMAX YMIN YMAX ZMIN ZMAX] \
#         [--no-inside]
#
#     CASE   case folder (holding case.foam, constant/polyMesh)
#     TIME   the write time to load, e.g. 0.1
#     N      expected number of particles
#     PNG    screenshot path
#     --wall NWALL        also expect NWALL particles of kind 1 (wall)
#     --tank-bounds ...   also expect this bounding box of the tank
#     --margin M          particles may lie up to M outside the tank's box
#                         (wall particles behind the inner faces)
#                         (e.g. of a moved tank, from <TIME>/polyMesh/points)
#     --no-inside         skip the particles-inside-the-tank check
#------------------------------------------------------------------------------
import math
import os
import sys

from paraview.simple import (OpenFOAMReader, ExtractBlock, CreateView, Show,
                             ColorBy, GetColorTransferFunction, GetScalarBar,
                             ExtractSurface, Render, SaveScreenshot, Delete)
from paraview import servermanager as sm
from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet

failures = 0


def report(ok, what, figs):
    global failures
    print("%s: %s (%s)" % ("PASS" if ok else "FAIL", what, figs))
    sys.stdout.flush()
    if not ok:
        failures += 1


def usage():
    sys.stderr.write(__doc__ if __doc__ else "")
    sys.stderr.write("Usage: checkCase.py CASE TIME N PNG [--wall NWALL] "
                     "[--tank-bounds XMIN XMAX YMIN YMAX ZMIN ZMAX] "
                     "[--no-inside] [--margin M] [--decomposed]\n")
    sys.exit(2)


args = sys.argv[1:]
if len(args) < 4:
    usage()
caseDir, timeArg, nArg, pngPath = args[:4]
opts = args[4:]
expectWall = None
tankBounds = None
checkInside = True
margin = 0.0
decomposed = False
while opts:
    o = opts.pop(0)
    if o == "--wall" and opts:
        expectWall = int(opts.pop(0))
    elif o == "--tank-bounds" and len(opts) >= 6:
        tankBounds = [float(opts.pop(0)) for _ in range(6)]
    elif o == "--no-inside":
        checkInside = False
    elif o == "--margin" and opts:
        margin = float(opts.pop(0))
    elif o == "--decomposed":
        decomposed = True
    else:
        usage()

time = float(timeArg)
nExpected = int(nArg)
cloudRegion = "lagrangian/cpmCloud"
foamFile = os.path.join(caseDir, "case.foam")
tag = "[%s t=%s] " % (os.path.basename(os.path.normpath(caseDir)), timeArg)

if not os.path.isfile(foamFile):
    report(False, tag + "case.foam exists", foamFile)
    sys.exit(1)

reader = OpenFOAMReader(FileName=foamFile)
if decomposed:
    # A parallel run: processorN/<time>/lagrangian/cpmCloud and
    # processorN/constant/polyMesh, appended by the reader
    reader.CaseType = "Decomposed Case"
    reader.UpdatePipelineInformation()
# positions hold only "(x y z) celli" (the legacy format cpmSloshFoam writes)
reader.Lagrangianpositionswithoutextradata = 1
available = list(reader.GetProperty("MeshRegions").Available)
times = list(reader.TimestepValues) if reader.TimestepValues else []
hasTime = any(abs(t - time) <= 1e-9 * max(1.0, abs(time)) for t in times)
report(cloudRegion in available and "internalMesh" in available and hasTime,
       tag + "reader lists internalMesh, %s and the time" % cloudRegion,
       "regions %s, times %s" % (available, times))
if cloudRegion not in available or not hasTime:
    sys.exit(1)

reader.MeshRegions = ["internalMesh", cloudRegion]
reader.UpdatePipeline(time)
data = sm.Fetch(reader)

# Leaves of the multiblock by name: internalMesh, cpmCloud
blocks = {}
it = data.NewTreeIterator()
it.InitTraversal()
while not it.IsDoneWithTraversal():
    blocks[it.GetCurrentMetaData().Get(vtkCompositeDataSet.NAME())] = \
        it.GetCurrentDataObject()
    it.GoToNextItem()

mesh = blocks.get("internalMesh")
cloud = blocks.get("cpmCloud")

nCells = mesh.GetNumberOfCells() if mesh else 0
mb = mesh.GetBounds() if mesh else None
report(nCells > 0, tag + "internal mesh (tank) has cells",
       "cells %d, points %d, bounds %s"
       % (nCells, mesh.GetNumberOfPoints() if mesh else 0,
          tuple(round(b, 6) for b in mb) if mb else None))

if tankBounds is not None and mb is not None:
    size = max(mb[1] - mb[0], mb[3] - mb[2], mb[5] - mb[4])
    err = max(abs(a - b) for a, b in zip(mb, tankBounds))
    report(err <= 1e-6 * size, tag + "tank bounds as expected",
           "max diff %.3g, expected %s" % (err, tankBounds))

nParticles = cloud.GetNumberOfPoints() if cloud else 0
report(nParticles == nExpected, tag + "particle count",
       "%d, expected %d" % (nParticles, nExpected))
if cloud is None:
    sys.exit(1)

pd = cloud.GetPointData()
names = [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())]


def arrayInfo(name, nComp):
    a = pd.GetArray(name)
    if a is None:
        return False, "missing"
    finite = all(math.isfinite(a.GetComponent(i, c))
                 for i in range(a.GetNumberOfTuples()) for c in range(nComp))
    lo, hi = a.GetRange(-1 if nComp > 1 else 0)
    ok = (a.GetNumberOfComponents() == nComp
          and a.GetNumberOfTuples() == nParticles and finite)
    return ok, "%d x %d, %s range [%.6g, %.6g]%s" % (
        a.GetNumberOfTuples(), a.GetNumberOfComponents(),
        "|.|" if nComp > 1 else "", lo, hi, "" if finite else ", NOT finite")


for name, nComp in (("p", 1), ("U", 3)):
    ok, figs = arrayInfo(name, nComp)
    report(ok, tag + "array %s on the particles" % name, figs)

others = [n for n in ("rho", "kind", "freeSurface") if n in names]
report(len(others) == 3, tag + "arrays rho, kind, freeSurface present",
       "arrays %s" % names)

kind = pd.GetArray("kind")
if kind is not None:
    values = [int(kind.GetComponent(i, 0)) for i in range(kind.GetNumberOfTuples())]
    nWall = sum(1 for v in values if v == 1)
    bad = sum(1 for v in values if v not in (0, 1))
    ok = bad == 0 and (expectWall is None or nWall == expectWall)
    report(ok, tag + "kind is 0 (fluid) or 1 (wall)",
           "wall %d%s, fluid %d, other %d"
           % (nWall, "" if expectWall is None else " (expected %d)" % expectWall,
              len(values) - nWall - bad, bad))

cb = cloud.GetBounds()
if checkInside and mb is not None:
    size = max(mb[1] - mb[0], mb[3] - mb[2], mb[5] - mb[4])
    tol = 1e-6 * size + margin
    inside = (nParticles > 0 and cb[0] >= mb[0] - tol and cb[1] <= mb[1] + tol
              and cb[2] >= mb[2] - tol and cb[3] <= mb[3] + tol
              and cb[4] >= mb[4] - tol and cb[5] <= mb[5] + tol)
    report(inside, tag + "particles lie inside the tank's bounding box"
           + ("" if margin == 0 else " grown by %g (wall layers)" % margin),
           "particles %s, tank %s"
           % (tuple(round(b, 6) for b in cb), tuple(round(b, 6) for b in mb)))

# Screenshot: tank as a translucent surface and its edges, particles by p
view = CreateView("RenderView")
view.ViewSize = [1200, 800]
view.ViewTime = time
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
view.OrientationAxesVisibility = 1

tankSrc = ExtractBlock(Input=reader, Selectors=["/Root/internalMesh"])
cloudSrc = ExtractBlock(Input=reader, Selectors=["/Root/lagrangian/cpmCloud"])

tankRep = Show(tankSrc, view)
tankRep.Representation = "Surface"
tankRep.Opacity = 0.15
tankRep.AmbientColor = [0.2, 0.2, 0.2]
tankRep.DiffuseColor = [0.6, 0.7, 0.8]
tankRep.EdgeColor = [0.1, 0.1, 0.1]
tankRep.ColorArrayName = ["POINTS", ""]

# The outline's edges, opaque (the translucent surface dims its own edges)
edgeRep = Show(ExtractSurface(Input=tankSrc), view)
edgeRep.Representation = "Wireframe"
edgeRep.ColorArrayName = ["POINTS", ""]
edgeRep.AmbientColor = [0.15, 0.15, 0.15]
edgeRep.DiffuseColor = [0.15, 0.15, 0.15]
edgeRep.LineWidth = 2

cloudRep = Show(cloudSrc, view)
cloudRep.Representation = "Points"
cloudRep.PointSize = 6
try:
    cloudRep.RenderPointsAsSpheres = 1
except AttributeError:
    pass
ColorBy(cloudRep, ("POINTS", "p"))
lut = GetColorTransferFunction("p")
pa = pd.GetArray("p")
if pa is not None:
    lo, hi = pa.GetRange(0)
    lut.RescaleTransferFunction(lo, hi if hi > lo else lo + 1)
cloudRep.SetScalarBarVisibility(view, True)
bar = GetScalarBar(lut, view)
bar.Title = "p [Pa]"
bar.ComponentTitle = ""
bar.TitleColor = [0, 0, 0]
bar.LabelColor = [0, 0, 0]

# Oblique view from the front-left, z up
bb = mb if mb is not None else cb
centre = [0.5 * (bb[0] + bb[1]), 0.5 * (bb[2] + bb[3]), 0.5 * (bb[4] + bb[5])]
diag = math.sqrt((bb[1] - bb[0]) ** 2 + (bb[3] - bb[2]) ** 2
                 + (bb[5] - bb[4]) ** 2)
# (the first render resets the camera: render once before placing it)
Render(view)
view.CameraFocalPoint = centre
view.CameraPosition = [centre[0] + 0.9 * diag, centre[1] - 1.8 * diag,
                       centre[2] + 1.0 * diag]
view.CameraViewUp = [0, 0, 1]
view.CameraParallelProjection = 0
Render(view)

pngDir = os.path.dirname(os.path.abspath(pngPath))
if not os.path.isdir(pngDir):
    os.makedirs(pngDir)
SaveScreenshot(pngPath, view, ImageResolution=[1200, 800])
size = os.path.getsize(pngPath) if os.path.isfile(pngPath) else 0
report(size > 1000, tag + "screenshot saved", "%s, %d bytes" % (pngPath, size))

# Leaving the view to the interpreter's exit provokes an X error
# (GLXBadContext) under xvfb-run: release it explicitly
Delete(view)
del view
sys.stdout.flush()
sys.exit(1 if failures else 0)
