/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Application
    testCloudIO

Description
    Output that ParaView opens: cpmCloudFields (positions in the legacy
    Cloud<passiveParticle> format, U, p, rho, kind, freeSurface) and
    tankOutlineMesh (constant/polyMesh, case.foam, moved points).

    For each write format (ascii, binary) a case is made under a temporary
    folder with a minimal system/controlDict; a cloud of 1000 particles
    with known fields is written by runTime.write() at two times, read back
    with MUST_READ and compared (binary: exactly; ascii: to the write
    precision). The positions format is cross-checked against OpenFOAM's
    own lagrangian library in both directions (OpenFOAM's
    passiveParticleCloud reads our file; we read the positions file that
    OpenFOAM writes), the binary layout byte by byte. The tank mesh is
    read back as a polyMesh (1 cell, volume, patch "walls", checkMesh),
    also with moved points at the second time. Checks of the error paths:
    inside-out faces, an open surface, inconsistent field sizes.

Usage
    testCloudIO [-keep DIR]
        -keep DIR   write the cases to DIR/ascii and DIR/binary and leave
                    them there (for tests/paraview/Alltest-paraview);
                    cloud at times 0.1 and 0.2, N = 1000

\*---------------------------------------------------------------------------*/

#include "Time.H"
#include "polyMesh.H"
#include "pointIOField.H"
#include "OFstream.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "passiveParticleCloud.H"
#include "cpmCloudFields.H"
#include "tankOutlineMesh.H"
#include "cpmTestHarness.H"

#include <fstream>
#include <sstream>
#include <cmath>
#include <unistd.h>

using namespace Foam;
using namespace Foam::cpm::test;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

static const label N = 1000;
static const point tankMin(0, 0, 0);
static const point tankMax(1, 0.5, 0.6);
static const scalar rho0 = 1000;
static const scalar g = 9.81;

// Known fields: a 10x10x10 lattice inside the tank, perturbed so that the
// coordinates need all digits; hydrostatic p. The second write time moves
// the particles with the tank (xShift)
static void fill
(
    cpm::cpmCloudFields& c,
    const scalar pShift,
    const vector& xShift = Zero
)
{
    c.setSize(N);
    vectorField& x = c.positions();
    for (label i = 0; i < N; ++i)
    {
        const label a = i % 10, b = (i/10) % 10, k = i/100;
        x[i] = point
        (
            (a + 0.5)*0.1 + 1e-3*std::sin(1.0 + i),
            (b + 0.5)*0.05 + 1e-3*std::cos(2.0 + i),
            (k + 0.5)*0.05 + M_PI*1e-5*(i % 7)
        ) + xShift;
        c.U()[i] = vector(std::sin(x[i].x()), std::cos(x[i].y()), -x[i].z()/3);
        c.rho()[i] = rho0 + 1e-3*i/7.0;
        c.p()[i] = c.rho()[i]*g*(0.3 - x[i].z()) + pShift;
        c.kind()[i] = (i % 7 == 0) ? cpm::WALL : cpm::FLUID;
        c.freeSurface()[i] = (i % 5 == 0) ? 1 : 0;
    }
}


static scalar maxRelDiff(const vectorField& a, const vectorField& b)
{
    if (a.size() != b.size()) return GREAT;
    scalar d = 0;
    forAll(a, i) d = max(d, mag(a[i] - b[i])/max(1.0, mag(a[i])));
    return d;
}

static scalar maxRelDiff(const scalarField& a, const scalarField& b)
{
    if (a.size() != b.size()) return GREAT;
    scalar d = 0;
    forAll(a, i) d = max(d, mag(a[i] - b[i])/max(1.0, mag(a[i])));
    return d;
}

static label nDiff(const labelField& a, const labelField& b)
{
    if (a.size() != b.size()) return labelMax;
    label n = 0;
    forAll(a, i) n += (a[i] != b[i]);
    return n;
}


static void makeCase(const fileName& dir, const word& format, label prec)
{
    if (isDir(dir)) rmDir(dir);
    mkDir(dir/"system");
    OFstream os(dir/"system"/"controlDict");
    os  << "FoamFile { version 2.0; format ascii; class dictionary;"
        << " object controlDict; }\n"
        << "application cpmSloshFoam;\nstartFrom startTime;\nstartTime 0;\n"
        << "stopAt endTime;\nendTime 1;\ndeltaT 0.1;\n"
        << "writeControl timeStep;\nwriteInterval 1;\n"
        << "writeFormat " << format << ";\nwritePrecision " << prec << ";\n"
        << "writeCompression off;\ntimeFormat general;\ntimePrecision 6;\n"
        << "runTimeModifiable false;\n";
}


// Whether the action stops with a FatalError / FatalIOError
template<class F>
static bool fails(F&& f)
{
    const bool prevThrow = FatalError.throwExceptions();
    const bool prevIOThrow = FatalIOError.throwExceptions();
    bool failed = false;
    try
    {
        f();
    }
    catch (const Foam::error&)
    {
        failed = true;
    }
    FatalError.throwExceptions(prevThrow);
    FatalIOError.throwExceptions(prevIOThrow);
    return failed;
}


// The binary v1706 layout independent of our reader: after "N\n(\n" each
// particle is '(' 3 doubles + int32 ')' '\n'
static bool checkBinaryLayout
(
    const fileName& file,
    const vectorField& x,
    label expectedCell,
    std::string& why
)
{
    std::ifstream is(file, std::ios::binary);
    std::string s((std::istreambuf_iterator<char>(is)), {});
    const std::string start = "\n" + std::to_string(x.size()) + "\n(\n";
    const auto pos = s.find(start, s.find("FoamFile"));
    if (pos == std::string::npos) { why = "no 'N (' start"; return false; }
    std::size_t at = pos + start.size();
    const std::size_t blk = 3*sizeof(double) + sizeof(int32_t);
    forAll(x, i)
    {
        if (at + blk + 3 > s.size() || s[at] != '(' || s[at + 1 + blk] != ')'
         || s[at + 2 + blk] != '\n')
        {
            why = "bad block delimiters at particle " + std::to_string(i);
            return false;
        }
        double d[3];
        int32_t c;
        std::memcpy(d, &s[at + 1], sizeof(d));
        std::memcpy(&c, &s[at + 1 + sizeof(d)], sizeof(c));
        if (d[0] != x[i].x() || d[1] != x[i].y() || d[2] != x[i].z()
         || (expectedCell != labelMin && c != expectedCell))
        {
            why = "wrong content at particle " + std::to_string(i);
            return false;
        }
        at += blk + 3;
    }
    if (s[at] != ')') { why = "no closing ')'"; return false; }
    why = "blocks of " + std::to_string(blk) + " bytes";
    return true;
}


static void testFormat(const fileName& dir, const word& format)
{
    const bool binary = (format == "binary");
    const label prec = 10;
    const scalar tol = binary ? 0 : std::pow(10.0, 1 - prec);
    const std::string tag = "[" + format + "] ";

    makeCase(dir, format, prec);

    const cpm::tankOutlineMesh tank(cpm::tankOutlineMesh::box(tankMin, tankMax));
    const vector shift(0.05, -0.02, 0.01);

    // Write: tank at start, cloud at 0.1 and (p + 1, moved tank) at 0.2
    {
        Time runTime(Time::controlDictName, dir.path(), fileName(dir.name()));
        tank.write(runTime);

        cpm::cpmCloudFields cloud(runTime, IOobject::READ_IF_PRESENT);
        check
        (
            !cloud.wasRead() && cloud.size() == 0,
            tag + "READ_IF_PRESENT without files gives an empty cloud",
            figs("size ", cloud.size())
        );

        fill(cloud, 0);
        ++runTime;
        runTime.write();
        ++runTime;
        fill(cloud, 1, shift);
        runTime.write();
        tank.writeMoved(runTime, septernion(-shift));

        // Error path: inconsistent sizes must not be written
        cloud.U().setSize(N - 1);
        const bool stopped = fails([&]{ runTime.writeNow(); });
        check
        (
            stopped && !isDir(dir/"0.3"),
            tag + "write with a field of wrong size stops with FatalError",
            figs("U ", N - 1, " vs positions ", N)
        );
    }

    const fileName cloudDir1 = dir/"0.1"/"lagrangian"/"cpmCloud";
    const fileName cloudDir2 = dir/"0.2"/"lagrangian"/"cpmCloud";
    {
        label nFound = 0;
        for (const word f : {"positions", "U", "p", "rho", "kind", "freeSurface"})
        {
            nFound += isFile(cloudDir1/f) + isFile(cloudDir2/f);
        }
        check
        (
            nFound == 12 && !isFile(dir/"0"/"lagrangian"/"cpmCloud"/"positions")
         && !isFile(cloudDir1/"cpmCloudFields"),
            tag + "runTime.write() puts the 6 files in <time>/lagrangian/cpmCloud"
                + " of the current time",
            figs(nFound, " of 12 files in 0.1 and 0.2")
        );
    }

    // Read back with a fresh Time
    {
        Time runTime(Time::controlDictName, dir.path(), fileName(dir.name()));

        // Reference values
        Time refTime(Time::controlDictName, dir.path(), fileName(dir.name()));
        cpm::cpmCloudFields ref(refTime, IOobject::NO_READ, "reference");

        // Header as ParaView needs it
        {
            runTime.setTime(0.1, 1);
            IOobject io
            (
                "positions", runTime.timeName(), "lagrangian/cpmCloud",
                runTime, IOobject::MUST_READ, IOobject::NO_WRITE, false
            );
            IFstream is(io.objectPath());
            const bool ok = io.readHeader(is);
            const word cls = io.headerClassName();
            const word fmt = word(IOstreamOption::formatNames[is.format()]);
            check
            (
                ok && cls == "Cloud<passiveParticle>" && io.name() == "positions"
             && fmt == format,
                tag + "positions header",
                figs("class ", cls, ", object ", io.name(), ", format ", fmt)
            );
        }

        for (const label ti : {1, 2})
        {
            runTime.setTime(0.1*ti, ti);
            fill(ref, ti - 1, ti == 2 ? shift : vector::zero);
            cpm::cpmCloudFields c(runTime, IOobject::MUST_READ);

            const scalar dx = maxRelDiff(ref.positions(), c.positions());
            const scalar dU = maxRelDiff(ref.U(), c.U());
            const scalar dp = maxRelDiff(ref.p(), c.p());
            const scalar dr = maxRelDiff(ref.rho(), c.rho());
            const label dk = nDiff(ref.kind(), c.kind());
            const label df = nDiff(ref.freeSurface(), c.freeSurface());
            check
            (
                c.wasRead() && c.size() == N && dx <= tol && dU <= tol
             && dp <= tol && dr <= tol && dk == 0 && df == 0,
                tag + "read back at time " + runTime.timeName()
              + (binary ? " equals exactly" : " equals to write precision"),
                figs("N ", c.size(), ", max rel diff x ", dx, " U ", dU,
                    " p ", dp, " rho ", dr, " (tol ", tol, "), label diffs ",
                    dk + df)
            );
        }
    }

    // Cross-check with OpenFOAM's lagrangian library, and the mesh
    {
        Time runTime(Time::controlDictName, dir.path(), fileName(dir.name()));
        runTime.setTime(0.1, 1);

        polyMesh mesh
        (
            IOobject
            (
                polyMesh::defaultRegion,
                runTime.timeName(),
                runTime,
                IOobject::MUST_READ
            )
        );

        const scalar Vbox = cmptProduct(tankMax - tankMin);
        const polyBoundaryMesh& pbm = mesh.boundaryMesh();
        const bool meshBad = mesh.checkMesh(false);
        check
        (
            mesh.nCells() == 1 && mesh.nFaces() == 6 && mesh.nPoints() == 8
         && mesh.nInternalFaces() == 0 && pbm.size() == 1
         && pbm[0].name() == "walls" && pbm[0].type() == "wall"
         && pbm[0].size() == 6
         && mag(mesh.cellVolumes()[0] - Vbox) < 1e-12 && !meshBad
         && isFile(dir/"case.foam") && mesh.pointsInstance() == "constant",
            tag + "constant/polyMesh reads back as the 1-cell box tank",
            figs("cells ", mesh.nCells(), ", faces ", mesh.nFaces(),
                ", patch ", pbm[0].name(), " (", pbm[0].type(), ") ",
                pbm[0].size(), ", V ", mesh.cellVolumes()[0], " vs ", Vbox,
                ", checkMesh ", (meshBad ? "errors" : "ok"),
                ", case.foam ", isFile(dir/"case.foam"))
        );

        Time refTime(Time::controlDictName, dir.path(), fileName(dir.name()));
        cpm::cpmCloudFields ref(refTime, IOobject::NO_READ, "reference");
        fill(ref, 0);

        // OpenFOAM reads our positions (it locates every particle in the
        // one-cell mesh). A v1912 Cloud reads "coordinates" unless
        // uniform/lagrangian/<cloud>/cloudProperties says "geometry
        // positions", which is written here only for this check.
        {
            const fileName propsDir =
                dir/runTime.timeName()/"uniform"/"lagrangian"/"cpmCloud";
            mkDir(propsDir);
            {
                OFstream os(propsDir/"cloudProperties");
                os  << "FoamFile { version 2.0; format ascii;"
                    << " class dictionary; object cloudProperties; }\n"
                    << "geometry positions;\n";
            }
            passiveParticleCloud foamReads(mesh, "cpmCloud", false);
            vectorField x(foamReads.size());
            label i = 0, nIn = 0;
            for (const passiveParticle& p : foamReads)
            {
                x[i++] = p.position();
                nIn += (p.cell() == 0);
            }
            const scalar d = maxRelDiff(ref.positions(), x);
            const scalar tolFoam = max(tol, 1e-12);
            check
            (
                foamReads.size() == N && nIn == N && d <= tolFoam,
                tag + "OpenFOAM's passiveParticleCloud reads our positions",
                figs("N ", foamReads.size(), ", in cell 0: ", nIn,
                    ", max rel diff ", d, " (tol ", tolFoam, ")")
            );
        }

        // We read the positions that OpenFOAM writes (writeLagrangianPositions)
        {
            IDLList<passiveParticle> particles;
            for (const vector& x : ref.positions())
            {
                particles.append(new passiveParticle(mesh, x, 0));
            }
            passiveParticleCloud foamWrites(mesh, "foamCloud", particles);
            foamWrites.write();

            const fileName foamFile =
                dir/runTime.timeName()/"lagrangian"/"foamCloud"/"positions";

            cpm::cpmPositions ours
            (
                IOobject
                (
                    "positions",
                    runTime.timeName(),
                    "lagrangian/foamCloud",
                    runTime,
                    IOobject::MUST_READ,
                    IOobject::NO_WRITE,
                    false
                )
            );
            const scalar d = maxRelDiff(ref.positions(), ours.positions());
            const scalar tolFoam = max(tol, 1e-12);
            check
            (
                isFile(foamFile) && ours.size() == N && d <= tolFoam,
                tag + "cpmPositions reads the positions OpenFOAM writes",
                figs("N ", ours.size(), ", max rel diff ", d,
                    " (tol ", tolFoam, ")")
            );

            if (binary)
            {
                std::string why, whyFoam;
                const bool okOurs =
                    checkBinaryLayout(cloudDir1/"positions", ref.positions(),
                        -1, why);
                const bool okFoam =
                    checkBinaryLayout(foamFile, ours.positions(), 0, whyFoam);
                check
                (
                    okOurs && okFoam,
                    tag + "binary layout '(' 3 doubles + int32 ')' per"
                        + " particle, as OpenFOAM writes it",
                    figs("ours: ", why, "; OpenFOAM's: ", whyFoam)
                );
            }

            // Keep the case as the solver will leave it (one cloud)
            rmDir(foamFile.path());
            rmDir(dir/runTime.timeName()/"uniform"/"lagrangian");
        }
    }

    // Moved tank: polyMesh at 0.2 picks up 0.2/polyMesh/points
    {
        Time runTime(Time::controlDictName, dir.path(), fileName(dir.name()));
        runTime.setTime(0.2, 2);
        polyMesh mesh
        (
            IOobject
            (
                polyMesh::defaultRegion,
                runTime.timeName(),
                runTime,
                IOobject::MUST_READ
            )
        );
        const vectorField expected(tank.points() + shift);
        const scalar d = maxRelDiff(expected, mesh.points());
        check
        (
            mesh.pointsInstance() == "0.2" && d < 1e-15
         && mag(mesh.cellVolumes()[0] - tank.volume()) < 1e-12,
            tag + "moved tank: 0.2/polyMesh/points = points + shift",
            figs("points instance ", mesh.pointsInstance(), ", max diff ", d)
        );
    }
}


static void testShapes()
{
    const scalar thickness = 0.01;
    cpm::spaceInfo space;
    space.nDims = 2;
    space.normal = 1;
    const cpm::tankOutlineMesh t2 =
        cpm::tankOutlineMesh::box2D(space, tankMin, tankMax, thickness);
    const boundBox bb(t2.points(), false);
    const scalar V = (tankMax.x() - tankMin.x())*(tankMax.z() - tankMin.z())
        *thickness;
    check
    (
        mag(t2.volume() - V) < 1e-15 && bb.min().y() == -0.5*thickness
     && bb.max().y() == 0.5*thickness && bb.min().x() == tankMin.x()
     && bb.max().z() == tankMax.z(),
        "2D box tank: thickness centred on the plane y = 0",
        figs("V ", t2.volume(), " vs ", V, ", y in [", bb.min().y(), ", ",
            bb.max().y(), "]")
    );

    // A prism with chamfered bottom edges (convex, 8 faces)
    {
        const scalar c = 0.1;
        pointField p(12);
        const scalar xs[6] = {c, 1 - c, 1, 1, 0, 0};
        const scalar zs[6] = {0, 0, c, 0.6, 0.6, c};
        for (label i = 0; i < 6; ++i)
        {
            p[i] = point(xs[i], 0, zs[i]);
            p[i + 6] = point(xs[i], 0.5, zs[i]);
        }
        faceList f;
        f.append(face(labelList({0, 1, 2, 3, 4, 5})));           // y = 0
        f.append(face(labelList({6, 11, 10, 9, 8, 7})));         // y = 0.5
        for (label i = 0; i < 6; ++i)
        {
            const label j = (i + 1) % 6;
            f.append(face(labelList({i, i + 6, j + 6, j})));
        }
        // Orientation of the y = 0 face: outward is -y
        const bool out = (f[0].areaNormal(p).y() < 0);
        if (!out)
        {
            for (face& fi : f) fi.flip();
        }
        const cpm::tankOutlineMesh prism(p, f);
        const scalar V = (1*0.6 - c*c)*0.5;
        check
        (
            mag(prism.volume() - V) < 1e-12,
            "chamfered prismatic tank accepted, volume",
            figs("V ", prism.volume(), " vs ", V)
        );
    }

    // Error paths
    const cpm::tankOutlineMesh b = cpm::tankOutlineMesh::box(tankMin, tankMax);
    faceList inside(b.faces());
    for (face& f : inside) f.flip();
    faceList open(SubList<face>(b.faces(), 5));
    faceList mixed(b.faces());
    mixed[2].flip();
    const bool f1 = fails([&]{ cpm::tankOutlineMesh t(b.points(), inside); });
    const bool f2 = fails([&]{ cpm::tankOutlineMesh t(b.points(), open); });
    const bool f3 = fails([&]{ cpm::tankOutlineMesh t(b.points(), mixed); });
    check
    (
        f1 && f2 && f3,
        "tank outline rejects inside-out, open and mixed-orientation faces",
        figs("inside-out ", f1, ", open ", f2, ", mixed ", f3)
    );
}


int main(int argc, char* argv[])
{
    fileName root;
    bool keep = false;
    if (argc == 3 && std::string(argv[1]) == "-keep")
    {
        root = fileName(argv[2]);
        if (!root.isAbsolute()) root = cwd()/root;
        keep = true;
    }
    else if (argc != 1)
    {
        std::cerr << "Usage: testCloudIO [-keep DIR]" << std::endl;
        return 2;
    }
    else
    {
        root = fileName("/tmp/testCloudIO." + std::to_string(::getpid()));
    }
    mkDir(root);

    testFormat(root/"ascii", "ascii");
    testFormat(root/"binary", "binary");
    testShapes();

    if (!keep)
    {
        rmDir(root);
    }
    else
    {
        Info<< "cases left in " << root << "/{ascii,binary}" << endl;
    }

    return exitStatus();
}


// ************************************************************************* //
