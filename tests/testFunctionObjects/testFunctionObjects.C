/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Application
    testFunctionObjects

Description
    The mesh-free function objects cpmProbes, cpmWaveGauges and
    cpmLiquidState, selected from the functions dictionary of a temporary
    case's controlDict and run by runTime.run() every time step.

    The cloud is made by hand: a hydrostatic block of fluid (depth
    d = 0.2 m, 20 x 10 x 10 particles, L0 = 0.02 m) in a box tank
    0.4 x 0.2 x 0.4 m with two layers of wall particles on every face,
    p = rho0 g (d - z) in the fluid and in the wall particles within r_e of
    fluid (the generalised wall condition extrapolates the hydrostatic
    field into the wall, negative above the surface), 0 in the others.

    1. Fixed tank, 5 steps of 1 ms: at rest for two steps, then the whole
       liquid translates at U0 = 0.1 m/s along x; at the last step one
       fluid particle is put outside the tank. Checks: interior probe
       (1 %), wall-mounted probes on a side wall and on the bottom (2 %),
       a probe in the air and one just above the surface (0), wave gauges
       in the open, next to a wall and as line ends (d within L0/2, also
       relative to the still level), centre of gravity, volume (1 %),
       density error, kinetic energy (0 at rest, M U0^2/2 translating),
       force M g at rest (1e-10), -M U0/dt when the liquid starts, moment
       about CofG, nOutside; file headers in the format of OpenFOAM's
       probes (v1912 probes.C) and the interfaceHeight-like gauge file.
    2. Moving tank (constant/dynamicMeshDict: rotatingMotion, 50 rad/s
       about y, plus the cloud moved rigidly with cpm::tankMotion): tank
       fixed probes and gauges read the tank-frame hydrostatic values,
       a global probe (fixedToTank no) reads the value at its tank-frame
       position, the tank-frame CofG stays put.

\*---------------------------------------------------------------------------*/

#include "Time.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "cpmCloudFields.H"
#include "cpmTypes.H"
#include "boundBox.H"
#include "tankMotion.H"

#include <fstream>
#include <sstream>
#include <iomanip>
#include <cmath>
#include <map>
#include <unistd.h>

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

static int nFail = 0;

static void report(bool ok, const std::string& what, const std::string& figs)
{
    std::cout << (ok ? "PASS: " : "FAIL: ") << what << " (" << figs << ")"
        << std::endl;
    if (!ok) ++nFail;
}

static std::ostream& operator<<(std::ostream& os, const Foam::vector& v)
{
    return os << '(' << v.x() << ' ' << v.y() << ' ' << v.z() << ')';
}

template<class... Args>
static std::string figs(Args&&... args)
{
    std::ostringstream os;
    os.precision(4);
    using expand = int[];
    (void)expand{0, (os << args, 0)...};
    return os.str();
}


static const scalar L0 = 0.02;
static const scalar rho0 = 1000;
static const scalar gMag = 9.81;
static const scalar depth = 0.2;
static const label nx = 20, ny = 10, nz = 20, nzFluid = 10;
static const scalar re = 2.1*L0;
static const scalar U0 = 0.1;
static const scalar dt = 1e-3;

// 2D: one particle layer at y = 0.1 (planeNormal y), walls in x and z
static bool twoD = false;

// Probes in tank coordinates
static const List<point> probes
({
    point(0.213, 0.097, 0.083),     // 0 interior
    point(0, 0.1, 0.1),             // 1 left wall face, on a lattice row
    point(0.2, 0.1, 0),             // 2 bottom face
    point(0, 0.033, 0.151),         // 3 left wall face, off the lattice
    point(0.2, 0.1, 0.3),           // 4 air, far
    point(0.2, 0.1, depth + L0),    // 5 air, within r_e of the surface
    point(0.4, 0.2, 0.05)           // 6 corner edge of two walls
});
static const label nProbes = 7;

static scalar hydro(const scalar z)
{
    return rho0*gMag*(depth - z);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

static void writeFile(const fileName& f, const std::string& body)
{
    std::ofstream os(f.c_str());
    os << body;
}

static std::string header(const std::string& cls, const std::string& obj)
{
    return "FoamFile { version 2.0; format ascii; class " + cls
        + "; object " + obj + "; }\n";
}

static std::string pointList(const List<point>& pts)
{
    std::ostringstream os;
    os.precision(10);
    os << "(";
    for (const point& p : pts)
    {
        os << " (" << p.x() << ' ' << p.y() << ' ' << p.z() << ")";
    }
    os << " )";
    return os.str();
}

static void makeCase(const fileName& dir, const bool moving)
{
    if (isDir(dir)) rmDir(dir);
    mkDir(dir/"system");
    mkDir(dir/"constant");

    writeFile
    (
        dir/"system"/"controlDict",
        header("dictionary", "controlDict")
      + "application cpmSloshFoam;\nstartFrom startTime;\nstartTime 0;\n"
        "stopAt endTime;\nendTime 0.005;\ndeltaT 0.001;\n"
        "writeControl timeStep;\nwriteInterval 1000;\n"
        "writeFormat ascii;\nwritePrecision 6;\ntimeFormat general;\n"
        "timePrecision 6;\nrunTimeModifiable false;\n"
        "functions\n{\n"
        "    sensors { type cpmProbes; probeLocations "
      + pointList(probes) + ";\n"
        "        names (interior wallLeft wallBottom wallLeft2 air"
        " nearSurface corner); }\n"
        "    sensorsGlobal { type cpmProbes; fixedToTank no;"
        " probeLocations ((0.213 0.097 0.083) (0.3 0.1 0.05)); }\n"
        "    gauges { type cpmWaveGauges; gauges ((0.2 0.1) (0.005 0.1)"
        " (0.31 0.05)); names (middle wall offLattice); }\n"
        "    gaugeLine { type cpmWaveGauges; relative yes;"
        " gauges (((0.3 0.1 0) (0.3 0.1 0.4)) ((0.1 0.15 0.05)"
        " (0.1 0.15 0.35))); }\n"
        "    liquid { type cpmLiquidState; CofG (0.1 0.1 0.3);"
        " writePrecision 15; }\n"
        "}\n"
    );
    writeFile
    (
        dir/"constant"/"g",
        header("uniformDimensionedVectorField", "g")
      + "dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 -9.81);\n"
    );
    writeFile
    (
        dir/"constant"/"transportProperties",
        header("dictionary", "transportProperties")
      + "rho [1 -3 0 0 0 0 0] 1000;\nnu 1e-06;\n"
    );
    writeFile
    (
        dir/"constant"/"cpmProperties",
        header("dictionary", "cpmProperties")
      + std::string
        (twoD ? "dimensions 2;\nplaneNormal y;\n" : "dimensions 3;\n")
      + "spacing 0.02;\ninfluenceRadius 2.1;\n"
    );
    writeFile
    (
        dir/"constant"/"tankProperties",
        header("dictionary", "tankProperties")
      + "tank { type box; min (0 0 0); max (0.4 0.2 0.4); }\n"
        "fluid { type box; min (0 0 0); max (0.4 0.2 0.2); }\n"
    );
    if (moving)
    {
        writeFile
        (
            dir/"constant"/"dynamicMeshDict",
            header("dictionary", "dynamicMeshDict")
          + "dynamicFvMesh dynamicMotionSolverFvMesh;\n"
            "motionSolver solidBody;\n"
            "solidBodyMotionFunction rotatingMotion;\n"
            "origin (0.2 0.1 -0.05);\naxis (0 1 0);\nomega 50;\n"
        );
    }
}


// The hand-made cloud, in tank coordinates: fluid first
struct lattice
{
    DynamicList<point> x0;
    DynamicList<label> kind;
    DynamicList<scalar> p;
    DynamicList<label> fs;
    label nFluid = 0;
};

static lattice makeLattice()
{
    lattice L;
    DynamicList<point> wall;
    auto at = [](label i, label j, label k)
    {
        return point((i + 0.5)*L0, twoD ? 0.1 : (j + 0.5)*L0, (k + 0.5)*L0);
    };
    for (label k = -2; k < nz + 2; ++k)
    for (label j = (twoD ? 0 : -2); j < (twoD ? 1 : ny + 2); ++j)
    for (label i = -2; i < nx + 2; ++i)
    {
        const bool inside =
            i >= 0 && i < nx && k >= 0 && k < nz
         && (twoD || (j >= 0 && j < ny));
        if (inside && k < nzFluid)
        {
            L.x0.append(at(i, j, k));
        }
        else if (!inside)
        {
            wall.append(at(i, j, k));
        }
    }
    L.nFluid = L.x0.size();
    for (label i = 0; i < L.nFluid; ++i)
    {
        L.kind.append(cpm::FLUID);
        L.p.append(hydro(L.x0[i].z()));
        L.fs.append(L.x0[i].z() > depth - L0 ? 1 : 0);
    }

    // Wall particles within r_e of the fluid block carry the extrapolated
    // hydrostatic pressure, the others 0 (no fluid neighbour: no PPE row)
    const boundBox fluidBox
    (
        point(0.5*L0, 0.5*L0, 0.5*L0),
        point(0.4 - 0.5*L0, 0.2 - 0.5*L0, depth - 0.5*L0)
    );
    for (const point& w : wall)
    {
        point c(w);
        for (direction d = 0; d < 3; ++d)
        {
            c[d] = min(max(c[d], fluidBox.min()[d]), fluidBox.max()[d]);
        }
        L.x0.append(w);
        L.kind.append(cpm::WALL);
        L.p.append(mag(c - w) <= re ? hydro(w.z()) : 0);
        L.fs.append(0);
    }
    return L;
}


// Rows of a postProcessing file: time -> values (comment lines skipped)
typedef std::map<double, std::vector<double>> rowMap;

static rowMap readRows(const fileName& f, label& nRows)
{
    rowMap rows;
    nRows = 0;
    std::ifstream is(f.c_str());
    std::string line;
    while (std::getline(is, line))
    {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream ls(line);
        double t;
        ls >> t;
        std::vector<double> v;
        double a;
        while (ls >> a) v.push_back(a);
        rows[t] = v;
        ++nRows;
    }
    return rows;
}

static std::vector<std::string> readLines(const fileName& f)
{
    std::vector<std::string> lines;
    std::ifstream is(f.c_str());
    std::string line;
    while (std::getline(is, line)) lines.push_back(line);
    return lines;
}

static const std::vector<double>& rowAt
(
    const rowMap& rows,
    const double t
)
{
    static const std::vector<double> none;
    for (const auto& r : rows)
    {
        if (std::abs(r.first - t) < 1e-9) return r.second;
    }
    return none;
}

static double at(const std::vector<double>& v, const size_t i)
{
    return i < v.size() ? v[i] : std::nan("");
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Header of OpenFOAM's probes (v1912 probes.C, prepare()), precision 6:
//  "# Probe i (x y z)" lines, '#' setw(12) "Probe" then ' ' setw(13) i
//  per probe, '#' setw(12) "Time"
static void checkProbesHeader(const fileName& f, const label n)
{
    const std::vector<std::string> lines(readLines(f));

    bool locOk = lines.size() > size_t(n + 2);
    for (label i = 0; locOk && i < n; ++i)
    {
        const std::string pre = "# Probe " + std::to_string(i) + " (";
        locOk = lines[i].compare(0, pre.size(), pre) == 0;
    }

    std::ostringstream probeLine, timeLine;
    probeLine << '#' << std::setw(12) << "Probe";
    for (label i = 0; i < n; ++i) probeLine << ' ' << std::setw(13) << i;
    timeLine << '#' << std::setw(12) << "Time";

    const bool hdrOk =
        locOk && lines[n] == probeLine.str() && lines[n + 1] == timeLine.str();

    // First row: setw(13) time, then ' ' setw(13) value per probe
    bool rowOk = lines.size() > size_t(n + 2);
    if (rowOk)
    {
        const std::string& r = lines[n + 2];
        rowOk = r.size() == size_t(13 + 14*n) && r.substr(0, 13) ==
            std::string(8, ' ') + "0.001";
    }

    report
    (
        locOk && hdrOk && rowOk,
        "probes file " + f.name() + " has the header of OpenFOAM's probes",
        figs
        (
            "'", lines.size() > size_t(n) ? lines[0] : "", "' / '",
            lines.size() > size_t(n) ? lines[n] : "", "' / '",
            lines.size() > size_t(n + 1) ? lines[n + 1] : "", "'"
        )
    );
}


static void runCase(const fileName& root, const bool moving)
{
    const word caseName(moving ? "moving" : twoD ? "fixed2D" : "fixed");
    const fileName dir(root/caseName);
    makeCase(dir, moving);

    const lattice L(makeLattice());
    const label n = L.x0.size();
    const label nF = L.nFluid;
    const scalar m = twoD ? rho0*L0*L0 : rho0*L0*L0*L0;
    const scalar M = nF*m;

    Time runTime(Time::controlDictName, root, fileName(caseName));

    const cpm::tankMotion* motion =
        moving ? &cpm::tankMotion::New(runTime) : nullptr;

    cpm::cpmCloudFields cloud(runTime);
    cloud.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        cloud.positions()[i] = L.x0[i];
        cloud.kind()[i] = L.kind[i];
        cloud.p()[i] = L.p[i];
        cloud.freeSurface()[i] = L.fs[i];
        cloud.rho()[i] = rho0;
        cloud.U()[i] = Zero;
    }

    // Per step: pose, and the value expected at the global probes
    std::map<label, septernion> poses;
    vector shift(Zero);

    while (runTime.run())
    {
        ++runTime;
        const label step = runTime.timeIndex();
        const scalar t = runTime.value();

        if (moving)
        {
            // Rigid rotation with the tank; velocity of the rigid motion
            const septernion T(motion->transformation(t));
            poses[step] = T;
            const vector omega(0, 50, 0);
            const point o(0.2, 0.1, -0.05);
            for (label i = 0; i < n; ++i)
            {
                const point x(T.transformPoint(L.x0[i]));
                cloud.positions()[i] = x;
                cloud.U()[i] = (i < nF) ? vector(omega ^ (x - o)) : Zero;
            }
        }
        else
        {
            if (step >= 3)
            {
                shift += vector(U0*dt, 0, 0);
                for (label i = 0; i < nF; ++i)
                {
                    cloud.positions()[i] = L.x0[i] + shift;
                    cloud.U()[i] = vector(U0, 0, 0);
                }
            }
            if (step == 5)
            {
                cloud.positions()[0] = point(-0.015, 0.01, 0.01);
            }
        }
    }

    const fileName pp(dir/"postProcessing");

    // Probes
    label nRows = 0;
    const rowMap pRows(readRows(pp/"sensors"/"0"/"p", nRows));
    label nRowsN = 0;
    const rowMap nRowsMap(readRows(pp/"sensors"/"0"/"nParticles", nRowsN));
    report
    (
        nRows == 5 && nRowsN == 5
     && rowAt(pRows, 0.001).size() == size_t(nProbes),
        caseName + ": probe rows every time step",
        figs(nRows, " rows of p, ", nRowsN, " of nParticles, ",
            rowAt(pRows, 0.001).size(), " values per row")
    );

    const double t1 = moving ? 0.005 : 0.001;
    const std::vector<double>& p1 = rowAt(pRows, t1);
    const std::vector<double>& n1 = rowAt(nRowsMap, t1);
    const std::string when = " at t = " + std::to_string(t1).substr(0, 5);

    {
        const scalar pe = hydro(probes[0].z());
        const scalar err = std::abs(at(p1, 0) - pe)/pe;
        report
        (
            err < 0.01,
            caseName + ": interior probe reads rho g (d - z)" + when,
            figs(at(p1, 0), " Pa vs ", pe, ", rel. error ", err,
                ", ", at(n1, 0), " particles")
        );
    }
    for (label i : {1, 2, 3, 6})
    {
        const scalar pe = hydro(probes[i].z());
        const scalar err = std::abs(at(p1, i) - pe)/pe;
        report
        (
            err < 0.02,
            caseName + ": wall-mounted probe " + std::to_string(i)
          + " reads the hydrostatic wall pressure" + when,
            figs("at ", probes[i], ": ", at(p1, i), " Pa vs ", pe,
                ", rel. error ", err, ", ", at(n1, i), " particles")
        );
    }
    for (label i : {4, 5})
    {
        report
        (
            at(p1, i) == 0 && at(n1, i) == 0,
            caseName + ": probe " + std::to_string(i)
          + " above the liquid reads 0" + when,
            figs("at ", probes[i], ": ", at(p1, i), " Pa, ", at(n1, i),
                " particles")
        );
    }
    checkProbesHeader(pp/"sensors"/"0"/"p", nProbes);
    checkProbesHeader(pp/"sensors"/"0"/"nParticles", nProbes);

    // Global probes: the field at the tank-frame image of the point
    {
        const rowMap gRows(readRows(pp/"sensorsGlobal"/"0"/"p", nRows));
        const std::vector<double>& g1 = rowAt(gRows, t1);
        const septernion T(moving ? poses[5] : septernion::I);
        scalar worst = 0;
        std::ostringstream os;
        os.precision(5);
        const point gp[2] = {point(0.213, 0.097, 0.083), point(0.3, 0.1, 0.05)};
        for (label i = 0; i < 2; ++i)
        {
            const scalar pe = hydro(T.invTransformPoint(gp[i]).z());
            worst = max(worst, std::abs(at(g1, i) - pe)/pe);
            os << at(g1, i) << " vs " << pe << " Pa; ";
        }
        report
        (
            worst < 0.01,
            caseName + ": fixedToTank no probes read the field at their"
            " global position" + when,
            os.str() + figs("max rel. error ", worst)
        );
    }

    // Wave gauges
    {
        const rowMap hRows(readRows(pp/"gauges"/"0"/"height.dat", nRows));
        const std::vector<double>& h1 = rowAt(hRows, t1);
        scalar worst = 0;
        std::ostringstream os;
        os.precision(6);
        for (label i = 0; i < 3; ++i)
        {
            worst = max(worst, std::abs(at(h1, i) - depth));
            os << at(h1, i) << ' ';
        }
        report
        (
            nRows == 5 && worst < 0.5*L0,
            caseName + ": wave gauges (x y) read the depth d within L0/2"
          + when,
            figs("h = ", os.str(), "m (middle, next to wall, off lattice)"
                ", d = ", depth, ", max error ", worst/L0, " L0, ", nRows,
                " rows")
        );

        const rowMap lRows(readRows(pp/"gaugeLine"/"0"/"height.dat", nRows));
        const std::vector<double>& l1 = rowAt(lRows, t1);
        // Relative to the still level measured at construction: 0
        const scalar worstRel =
            max(std::abs(at(l1, 0)), std::abs(at(l1, 1)));
        report
        (
            worstRel < 1e-3*L0,
            caseName + ": line gauges relative to the still level read 0"
          + when,
            figs("h - h0 = ", at(l1, 0), ", ", at(l1, 1), " m")
        );

        const std::vector<std::string> lines
        (
            readLines(pp/"gauges"/"0"/"height.dat")
        );
        bool ok = lines.size() > 6;
        for (label i = 0; ok && i < 3; ++i)
        {
            ok = lines[i].compare(0, 10, "# Location") == 0;
        }
        bool timeLine = false;
        for (const std::string& l : lines)
        {
            if (l.compare(0, 6, "# Time") == 0) timeLine = true;
        }
        report
        (
            ok && timeLine,
            caseName + ": height.dat has interfaceHeight's header lines",
            figs("'", lines.size() ? lines[0] : "", "'")
        );
    }

    // Liquid state
    {
        const rowMap sRows
        (
            readRows(pp/"liquid"/"0"/"liquidState.dat", nRows)
        );
        const std::vector<std::string> lines
        (
            readLines(pp/"liquid"/"0"/"liquidState.dat")
        );
        std::string colLine;
        for (const std::string& l : lines)
        {
            if (l.compare(0, 6, "# Time") == 0) colLine = l;
        }
        const std::vector<double>& s1 = rowAt(sRows, t1);
        report
        (
            nRows == 5 && s1.size() == 23
         && colLine.find(twoD ? "kineticEnergy [J/m]" : "kineticEnergy [J]")
         != std::string::npos
         && colLine.find(twoD ? "F_tank_z [N/m]" : "F_tank_z [N]")
         != std::string::npos,
            caseName + ": liquidState.dat, one row per step, named columns",
            figs(nRows, " rows, ", s1.size() + 1, " columns")
        );

        // Columns: 0-2 xG_tank, 3-5 xG, 6-8 F, 9-11 M, 12-14 F_tank,
        // 15-17 M_tank, 18 volume, 19 densityError, 20 KE, 21 nFluid,
        // 22 nOutside
        const point xGe(0.2, 0.1, 0.5*depth);
        const scalar eG = mag(point(at(s1, 0), at(s1, 1), at(s1, 2)) - xGe);
        report
        (
            eG < 1e-10,
            caseName + ": centre of gravity in the tank frame" + when,
            figs("(", at(s1, 0), " ", at(s1, 1), " ", at(s1, 2),
                ") vs ", xGe, ", error ", eG, " m")
        );
        if (moving)
        {
            const point xGg(poses[5].transformPoint(xGe));
            const scalar e =
                mag(point(at(s1, 3), at(s1, 4), at(s1, 5)) - xGg);
            report
            (
                e < 1e-12,
                caseName + ": global centre of gravity moves with the tank",
                figs("(", at(s1, 3), " ", at(s1, 4), " ", at(s1, 5),
                    ") vs ", xGg, ", error ", e, " m")
            );

            // U = omega ^ (x - o) per particle, so the differenced
            // accelerations sum to M omega ^ (xG_5 - xG_4)/dt
            const vector omega(0, 50, 0);
            const point xG4(poses[4].transformPoint(xGe));
            const vector Fe
            (
                M*vector(0, 0, -gMag) - M*(omega ^ (xGg - xG4))/dt
            );
            const vector F(at(s1, 6), at(s1, 7), at(s1, 8));
            const vector Ft(at(s1, 12), at(s1, 13), at(s1, 14));
            const vector FtE(poses[5].r().invTransform(F));
            const scalar eF = mag(F - Fe)/mag(Fe);
            const scalar eFt = mag(Ft - FtE)/mag(Fe);
            // Exact centripetal acceleration, for the size of the O(dt)
            // error of the differenced one
            const vector aC(omega ^ (omega ^ (xGg - point(0.2, 0.1, -0.05))));
            const vector Fc(M*(vector(0, 0, -gMag) - aC));
            report
            (
                eF < 1e-10 && eFt < 1e-12,
                caseName + ": force M (g - a) from differenced velocities,"
                " in global and tank axes",
                figs("F = ", F, " N vs ", Fe, ", rel. error ", eF,
                    "; F_tank error ", eFt, "; vs exact centripetal ", Fc,
                    ": ", mag(F - Fc)/mag(Fc), " (O(omega dt))")
            );
            return;
        }

        const scalar V =
            twoD ? nx*nzFluid*L0*L0 : nx*ny*nzFluid*L0*L0*L0;
        const scalar eV = std::abs(at(s1, 18) - V)/V;
        report
        (
            eV < 0.01 && at(s1, 19) == 0 && at(s1, 21) == nF,
            caseName + ": fluid volume of the block and density error",
            figs(at(s1, 18), " m^3 vs ", V, ", rel. error ", eV,
                ", density error ", at(s1, 19), ", nFluid ", at(s1, 21))
        );

        const vector Fe(0, 0, -M*gMag);
        for (const double t : {0.001, 0.002, 0.004})
        {
            const std::vector<double>& s = rowAt(sRows, t);
            const vector F(at(s, 6), at(s, 7), at(s, 8));
            const scalar eF = mag(F - Fe)/mag(Fe);
            report
            (
                eF < 1e-10,
                caseName + ": force on the tank M g at t = "
              + std::to_string(t).substr(0, 5)
              + (t > 0.0035 ? " (uniform translation)" : " (rest)"),
                figs("F = ", F, " N vs ", Fe, ", rel. error ", eF)
            );
        }
        {
            const std::vector<double>& s = rowAt(sRows, 0.003);
            const vector Fe3(-M*U0/dt, 0, -M*gMag);
            const vector F(at(s, 6), at(s, 7), at(s, 8));
            const scalar eF = mag(F - Fe3)/mag(Fe3);
            report
            (
                eF < 1e-9,
                caseName + ": force M (g - a) when the liquid starts moving"
                " (a = U0/dt)",
                figs("F = ", F, " N vs ", Fe3, ", rel. error ", eF)
            );
        }
        {
            // About CofG (0.1 0.1 0.3): (xG - c) ^ M g
            const vector Me(vector(0.1, 0, -0.2) ^ Fe);
            const vector Mo(at(s1, 9), at(s1, 10), at(s1, 11));
            const scalar eM = mag(Mo - Me)/mag(Me);
            const vector Mt(at(s1, 15), at(s1, 16), at(s1, 17));
            report
            (
                eM < 1e-10 && mag(Mt - Mo) < 1e-12*mag(Me),
                caseName + ": moment about CofG at rest",
                figs("M = ", Mo, " N m vs ", Me, ", rel. error ", eM)
            );
        }
        {
            const std::vector<double>& s2 = rowAt(sRows, 0.002);
            const std::vector<double>& s4 = rowAt(sRows, 0.004);
            const scalar KEe = 0.5*M*U0*U0;
            const scalar eK = std::abs(at(s4, 20) - KEe)/KEe;
            report
            (
                at(s1, 20) == 0 && at(s2, 20) == 0 && eK < 1e-10,
                caseName + ": kinetic energy 0 at rest, M U0^2/2 translating",
                figs("KE ", at(s1, 20), " J at rest, ", at(s4, 20),
                    " J vs ", KEe, " translating, rel. error ", eK)
            );
        }
        {
            const std::vector<double>& s4 = rowAt(sRows, 0.004);
            const std::vector<double>& s5 = rowAt(sRows, 0.005);
            report
            (
                at(s1, 22) == 0 && at(s4, 22) == 0 && at(s5, 22) == 1,
                caseName + ": fluid particles outside the tank counted",
                figs("nOutside ", at(s1, 22), ", ", at(s4, 22), ", ",
                    at(s5, 22), " (one moved out at the last step)")
            );
        }
    }
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char* argv[])
{
    const fileName root
    (
        "/tmp/cpmTestFunctionObjects." + std::to_string(::getpid())
    );
    mkDir(root);

    runCase(root, false);
    runCase(root, true);
    twoD = true;
    runCase(root, false);

    if (nFail == 0)
    {
        rmDir(root);
    }
    else
    {
        std::cout << "cases left in " << root << std::endl;
    }

    return nFail ? 1 : 0;
}


// ************************************************************************* //
