/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Application
    testTankGeometry

Description
    Checks the tanks of general shape (prismatic, triSurface) and the
    filling of the fluid region:
      - prismatic tanks (a scaled LNG tank 0.555 x 0.407 x 0.37 m with
        chamfers, the sloshingTank3D tank scaled 1/50), filled by depth or
        fill ratio at d/H = 0.3 and 0.5 on two spacings: fluid volume
        (count x L0^3) within 1 % of the analytic one; no fluid particle
        outside the walls (by a test-side half-space description of the
        tank); every lattice site within r_e = 2.1 L0 of a fluid particle
        that is outside the tank is a wall particle (no gaps); no two
        particles closer than 0.99 L0 (no overlaps); also a 2D section;
      - triSurface tanks from STL files written here: a box (against the
        box tank: same fluid particles, the wall particles a subset, the
        difference only sites farther than r_e from every fluid particle),
        the prismatic tank exported from its outline (the same particles as
        the prismatic type), a 256-sided cylinder and a non-convex L-shaped
        tank (volume, gaps, overlaps, outside);
      - reflect(): particles pushed up to 0.45 L0 through the walls come
        back inside, without outward normal velocity, the others untouched;
      - outline(): the tankOutlineMesh of each tank encloses its volume;
      - bad input stops with a FatalIOError naming the entry.
    Prints the measured volume errors and the generation times.

\*---------------------------------------------------------------------------*/

#include "prismaticTank.H"
#include "triSurfaceTank.H"
#include "boxTank.H"
#include "fluidRegion.H"
#include "tankOutlineMesh.H"
#include "cellLinkedList.H"
#include "IStringStream.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "Random.H"
#include "mathematicalConstants.H"
#include "cpmTestHarness.H"

#include <chrono>
#include <functional>
#include <unordered_set>
#include <cstdio>
#include <unistd.h>
#ifdef _OPENMP
#include <omp.h>
#endif

using namespace Foam;
using namespace Foam::cpm;
using namespace Foam::cpm::test;

static std::chrono::steady_clock::time_point tSection;

static std::string sectionName;

//- Time of the section ended, start of the next
static void section(const char* next)
{
    const auto t = std::chrono::steady_clock::now();
    if (!sectionName.empty())
    {
        std::printf
        (
            "INFO: %s took %.2f s\n", sectionName.c_str(),
            std::chrono::duration<double>(t - tSection).count()
        );
    }
    sectionName = next;
    tSection = t;
}

static dictionary makeDict(const std::string& s)
{
    IStringStream is(s);
    return dictionary(is);
}

static const scalar re = 2.1;       // influence radius / L0
static const label nLayers = 2;     // ceil(re - 1/2)
typedef std::function<bool(const point&, scalar)> insideFn;   // grown by t


// * * * * * * * * * * * * * * * Reference shapes  * * * * * * * * * * * * * //

//- The prismatic tank, independently of prismaticTank: the box less the
//  four chamfer half-planes (y-z), symmetric about y = origin.y
struct prismSpec
{
    scalar L, B, H, hl, al, hu, au;
    point o;

    scalar bl() const { return hl > 0 ? hl/std::tan(al*M_PI/180) : 0; }
    scalar bu() const { return hu > 0 ? hu/std::tan(au*M_PI/180) : 0; }

    bool inside(const point& p, const scalar t, const bool ignoreX = false) const
    {
        const vector q(p - o);
        const scalar y = mag(q.y());
        if (!ignoreX && mag(q.x()) > 0.5*L + t) return false;
        if (y > 0.5*B + t || q.z() < -t || q.z() > H + t) return false;
        if (hl > 0)
        {
            // From (B/2 - bl, 0) to (B/2, hl), outward normal (hl, -bl)
            const scalar n = std::hypot(hl, bl());
            if (((y - (0.5*B - bl()))*hl - q.z()*bl())/n > t) return false;
        }
        if (hu > 0)
        {
            // From (B/2, H - hu) to (B/2 - bu, H), outward normal (hu, bu)
            const scalar n = std::hypot(hu, bu());
            if (((y - 0.5*B)*hu + (q.z() - (H - hu))*bu())/n > t) return false;
        }
        return true;
    }

    //- Width at height z above the bottom
    scalar width(const scalar z) const
    {
        scalar w = B;
        if (hl > 0 && z < hl) w -= 2*bl()*(1 - z/hl);
        if (hu > 0 && z > H - hu) w -= 2*bu()*(z - (H - hu))/hu;
        return w;
    }

    //- Section area up to depth d, by the midpoint rule
    scalar area(const scalar d) const
    {
        const label n = 200000;
        scalar A = 0;
        for (label i = 0; i < n; ++i) A += width((i + 0.5)*d/n);
        return A*d/n;
    }

    std::string dict() const
    {
        OStringStream os;
        os.precision(12);
        os  << "type prismatic; length " << L << "; breadth " << B
            << "; height " << H << "; lowerHeight " << hl << "; lowerAngle "
            << al << "; upperHeight " << hu << "; upperAngle " << au
            << "; origin (" << o.x() << " " << o.y() << " " << o.z() << ");";
        return os.str();
    }
};


// * * * * * * * * * * * * * * * * * * Files * * * * * * * * * * * * * * * * //

//- ASCII STL of a closed polyhedron, each (star-shaped) face fanned from
//  its first point
static void writeSTL(const fileName& f, const pointField& pts, const faceList& faces)
{
    OFstream os(f);
    os.precision(12);
    os  << "solid tank\n";
    for (const face& fc : faces)
    {
        for (label i = 1; i + 1 < fc.size(); ++i)
        {
            const point& a = pts[fc[0]];
            const point& b = pts[fc[i]];
            const point& c = pts[fc[i + 1]];
            vector n((b - a) ^ (c - a));
            n /= mag(n);
            os  << " facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n"
                << "  outer loop\n"
                << "   vertex " << a.x() << " " << a.y() << " " << a.z() << "\n"
                << "   vertex " << b.x() << " " << b.y() << " " << b.z() << "\n"
                << "   vertex " << c.x() << " " << c.y() << " " << c.z() << "\n"
                << "  endloop\n endfacet\n";
        }
    }
    os  << "endsolid tank\n";
}


//- OBJ of a closed polyhedron, each (star-shaped) face fanned from its
//  first point
static void writeOBJ(const fileName& f, const pointField& pts, const faceList& faces)
{
    OFstream os(f);
    os.precision(15);
    for (const point& p : pts)
    {
        os  << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
    }
    for (const face& fc : faces)
    {
        for (label i = 1; i + 1 < fc.size(); ++i)
        {
            os  << "f " << fc[0] + 1 << " " << fc[i] + 1 << " " << fc[i + 1] + 1 << "\n";
        }
    }
}


//- The prism of a polygon (u v) extruded along w from w0 to w1, with
//  (eu, ev, ew) right-handed; polygon counter-clockwise and star-shaped
//  from its first point
static void extrude
(
    const List<vector2D>& poly,
    const vector& eu, const vector& ev, const vector& ew,
    const scalar w0, const scalar w1,
    pointField& pts, faceList& faces
)
{
    const label n = poly.size();
    pts.setSize(2*n);
    forAll(poly, i)
    {
        pts[i] = poly[i].x()*eu + poly[i].y()*ev + w0*ew;
        pts[n + i] = poly[i].x()*eu + poly[i].y()*ev + w1*ew;
    }
    faces.setSize(n + 2);
    labelList bottom(n), top(n);
    forAll(poly, i)
    {
        bottom[i] = (n - i) % n;        // reversed, from point 0
        top[i] = n + i;
    }
    faces[0] = face(bottom);
    faces[1] = face(top);
    forAll(poly, i)
    {
        const label j = (i + 1) % n;
        faces[2 + i] = face(labelList({i, j, n + j, n + i}));
    }
}


// * * * * * * * * * * * * * * * * Particles * * * * * * * * * * * * * * * * //

struct particles
{
    DynamicList<point> fluid, wall;
    double seconds = 0;
};

static particles generate(const tankShape& tank, const fluidRegion& fluid)
{
    particles P;
    const auto t0 = std::chrono::steady_clock::now();
    tank.generate(fluid, nLayers, P.fluid, P.wall);
    P.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return P;
}

//- Lattice index of a point as one integer
struct latticeKey
{
    point o;
    scalar L0;

    long long operator()(const point& p) const
    {
        const long long M = 8192, off = 4096;
        const long long i = std::llround((p.x() - o.x())/L0) + off;
        const long long j = std::llround((p.y() - o.y())/L0) + off;
        const long long k = std::llround((p.z() - o.z())/L0) + off;
        return (k*M + j)*M + i;
    }
};

static std::unordered_set<long long> keys(const UList<point>& pts, const latticeKey& key)
{
    std::unordered_set<long long> s;
    s.reserve(2*pts.size());
    for (const point& p : pts) s.insert(key(p));
    return s;
}


//- Outside, gaps, overlaps, lattice; returns the number of gaps
static void checkParticles
(
    const std::string& name,
    const spaceInfo& sp,
    const particles& P,
    const point& origin,
    const insideFn& inside
)
{
    const scalar L0 = sp.L0;
    const scalar tol = 1e-4*L0;
    const latticeKey key{origin, L0};
    const auto fluidKeys = keys(P.fluid, key);
    const auto wallKeys = keys(P.wall, key);

    // Outside / on the lattice
    label nOut = 0, nWallIn = 0;
    scalar offLattice = 0;
    for (const point& p : P.fluid)
    {
        if (!inside(p, 2*tol)) ++nOut;
    }
    for (const point& p : P.wall)
    {
        if (inside(p, 0.5*tol)) ++nWallIn;
    }
    for (const DynamicList<point>* l : {&P.fluid, &P.wall})
    {
        for (const point& p : *l)
        {
            const vector r((p - origin)/L0);
            for (direction d = 0; d < 3; ++d)
            {
                if (sp.twoD() && d == sp.normal) continue;
                offLattice = max(offLattice, mag(r[d] - std::round(r[d])));
            }
        }
    }
    check
    (
        nOut == 0 && nWallIn == 0 && offLattice < 1e-6,
        name + ": fluid particles inside the walls, wall particles outside,"
        " all on the lattice",
        fmt("%g fluid, %g wall; %g fluid outside, %g wall inside",
            P.fluid.size(), P.wall.size(), nOut, nWallIn)
      + fmt("; off the lattice by %.1e L0 at most", offLattice)
    );

    // Gaps: every site outside the tank within r_e of a fluid particle
    // is a wall particle
    DynamicList<vector> offsets;
    const label m = label(std::ceil(re));
    for (label k = -m; k <= m; ++k)
    for (label j = -m; j <= m; ++j)
    for (label i = -m; i <= m; ++i)
    {
        vector v(i, j, k);
        if (sp.twoD())
        {
            if (i != 0) continue;       // offsets in the plane (normal x)
        }
        if (mag(v) <= re + 1e-9 && mag(v) > 0) offsets.append(L0*v);
    }
    if (sp.twoD() && sp.normal != vector::X)
    {
        FatalErrorInFunction << "2D check for planeNormal x only" << exit(FatalError);
    }

    label nGaps = 0, nNear = 0, nChecked = 0;
    for (const point& p : P.fluid)
    {
        bool near = false;
        for (const vector& v : offsets)
        {
            const point q(p + v);
            if (inside(q, 0.5*tol)) continue;
            near = true;
            ++nChecked;
            const long long kq = key(q);
            if (!wallKeys.count(kq) && !fluidKeys.count(kq)) ++nGaps;
        }
        if (near) ++nNear;
    }
    check
    (
        nGaps == 0 && nNear > 0,
        name + ": no gaps, every site outside within r_e = 2.1 L0 of a fluid"
        " particle is a wall particle",
        fmt("%g fluid particles near the wall, %g outside sites checked, %g missing",
            nNear, nChecked, nGaps)
    );

    // Overlaps
    vectorField x(P.fluid.size() + P.wall.size());
    forAll(P.fluid, i) x[i] = P.fluid[i];
    forAll(P.wall, i) x[P.fluid.size() + i] = P.wall[i];
    cellLinkedList cll(sp);
    neighbourList nbr;
    cll.build(x, 0.99*L0, nbr);
    const label nDup = x.size() - label(fluidKeys.size() + wallKeys.size());
    check
    (
        nbr.nPairs() == 0 && nDup == 0,
        name + ": no two particles closer than 0.99 L0",
        fmt("%g pairs closer, %g duplicates", nbr.nPairs(), nDup)
    );
}


static void checkVolume
(
    const std::string& name,
    const scalar V,
    const scalar Vexact,
    const double seconds,
    const bool isCheck = true
)
{
    const scalar err = (V - Vexact)/Vexact;
    const std::string figures =
        fmt("count x L0^3 = %.6g, analytic %.6g, error %+.3f %%", V, Vexact, 100*err)
      + fmt(", generated in %.3f s", seconds);
    if (isCheck)
    {
        check
        (
            mag(err) < 0.01,
            name + ": fluid volume within 1 % of the analytic volume",
            figures
        );
    }
    else
    {
        std::printf("INFO: %s: fluid volume (%s)\n", name.c_str(), figures.c_str());
    }
}


//- Error message of a FatalIOError thrown by f, empty if none
template<class F>
static std::string ioError(F&& f)
{
    FatalError.throwExceptions();
    FatalIOError.throwExceptions();
    std::string msg;
    try
    {
        f();
    }
    catch (const Foam::IOerror& e)
    {
        msg = e.message();
        if (msg.empty()) msg = "(empty message)";
    }
    catch (const Foam::error& e)
    {
        msg = "NOT AN IO ERROR: " + e.message();
    }
    return msg;
}

static void checkBadInput(const std::string& what, const std::string& entry, const std::string& msg)
{
    const bool ok =
        !msg.empty() && msg.find("NOT AN IO ERROR") == std::string::npos
     && msg.find("'" + entry + "'") != std::string::npos;
    std::string first(msg.substr(0, msg.find('\n')));
    if (first.size() > 110) first = first.substr(0, 110) + "...";
    check(ok, "bad input, " + what + ": FatalIOError naming '" + entry + "'",
          msg.empty() ? std::string("no error") : first);
}


//- Reflect particles pushed up to 0.45 L0 through the walls
static void checkReflect
(
    const std::string& name,
    const tankShapes::latticeTank& tank,
    const particles& P,
    const insideFn& inside,
    const scalar L0
)
{
    // Fluid particles near the walls (a wall particle within 2 L0), each
    // moved along a random direction until it is 0.05 to 0.45 L0 outside
    const latticeKey key{tank.latticeOrigin(), L0};
    const auto wallKeys = keys(P.wall, key);
    DynamicList<vector> near;
    for (label k = -2; k <= 2; ++k)
    for (label j = -2; j <= 2; ++j)
    for (label i = -2; i <= 2; ++i)
    {
        const vector v(i, j, k);
        if (mag(v) <= 2 && mag(v) > 0) near.append(L0*v);
    }

    Random rnd(1234);
    DynamicList<point> x0;
    DynamicList<vector> dir;
    forAll(P.fluid, pi)
    {
        const point& p = P.fluid[pi];
        bool isNear = false;
        for (const vector& v : near)
        {
            if (wallKeys.count(key(p + v))) { isNear = true; break; }
        }
        if (!isNear || pi % 2) continue;

        vector u(rnd.sample01<vector>() - 0.5*vector::one);
        u /= mag(u);
        const scalar target = (0.05 + 0.4*rnd.sample01<scalar>())*L0;
        for (scalar s = 0.02*L0; s < 3*L0; s += 0.02*L0)
        {
            const point x(p + s*u);
            if (!tank.inside(x) && tank.distanceOutside(x, L0) >= target)
            {
                if (tank.distanceOutside(x, L0) < 0.45*L0)
                {
                    x0.append(x);
                    dir.append(u);
                }
                break;
            }
        }
    }
    const label nOut = x0.size();
    for (label i = 0; i < P.fluid.size(); i += 7)
    {
        x0.append(P.fluid[i]);
        dir.append(Zero);
    }

    const point c(tank.bounds().centre());
    vectorField x(x0), U(x0.size());
    forAll(U, i)
    {
        // Mostly the way the particle went, partly random
        U[i] = dir[i] + (x0[i] - c)/mag(x0[i] - c) + 0.5*(rnd.sample01<vector>() - 0.5*vector::one);
    }
    const vectorField U0(U);

    label deepest = -1;
    scalar depth = 0;
    const label nMoved = tank.reflect(x, U, x.size(), deepest, depth);

    label nStillOut = 0, nOutward = 0, nTouched = 0;
    scalar maxPen = 0;
    for (label i = 0; i < nOut; ++i)
    {
        maxPen = max(maxPen, tank.distanceOutside(x0[i], L0));
        if (!tank.inside(x[i]) || !inside(x[i], 2e-4*L0)) ++nStillOut;
        // (x0 - x) is along the outward normals of the walls crossed
        const vector d(x0[i] - x[i]);
        if ((U[i] & d) > 1e-12*mag(d)*mag(U[i])) ++nOutward;
    }
    for (label i = nOut; i < x.size(); ++i)
    {
        if (x[i] != x0[i] || U[i] != U0[i]) ++nTouched;
    }
    check
    (
        nOut > 0 && nMoved == nOut && nStillOut == 0 && nOutward == 0
     && nTouched == 0 && depth > 0 && depth <= maxPen + 1e-12
     && deepest >= 0 && deepest < nOut,
        name + ": reflect() puts displaced particles back inside",
        fmt("%g pushed out up to %.3f L0, %g moved, %g still outside", nOut, maxPen/L0, nMoved, nStillOut)
      + fmt(", %g moving outwards, %g inside ones touched, depth %.3f L0", nOutward, nTouched, depth/L0)
    );
}


//- Outline volume against the tank's
static void checkOutline
(
    const std::string& name,
    const tankShape& tank,
    const scalar Vexact,
    const scalar relTol     // 1e-12, or 1e-6 for a surface from float STL
)
{
    const tankOutlineMesh m(tank.outline());
    const scalar V = m.volume();
    check
    (
        mag(V - Vexact) < relTol*Vexact && mag(tank.volume() - Vexact) < relTol*Vexact,
        name + ": outline (one closed cell, faces outward) encloses the tank volume",
        fmt("%g points, %g faces, outline %.9g, volume() %.9g", m.points().size(), m.faces().size(), V, tank.volume())
      + fmt(", exact %.9g m^3", Vexact)
    );
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main()
{
    const auto tStart = std::chrono::steady_clock::now();
    tSection = tStart;
    FatalError.throwExceptions();
    FatalIOError.throwExceptions();

    int nThreads = 1;
    #ifdef _OPENMP
    nThreads = omp_get_max_threads();
    #endif
    std::printf("testTankGeometry: %d OpenMP thread(s)\n", nThreads);

    // A case directory for the surface files
    fileName caseDir(getEnv("CPM_PROJECT_DIR"));
    caseDir =
        caseDir.empty()
      ? fileName("/tmp/testTankGeometry." + Foam::name(label(::getpid())))
      : caseDir/"tests/run/testTankGeometry";
    const fileName surfDir(caseDir/"constant"/"triSurface");
    mkDir(surfDir);
    const fileName tankFile(caseDir/"constant"/"tankProperties");

    auto surfaceDict = [&](const std::string& file)
    {
        dictionary d(makeDict("type triSurface; file \"" + file + "\";"));
        d.name() = tankFile;
        return d;
    };

    // The scaled LNG tank: L B H multiples of H/10, so that the lattice
    // fits the flat walls and the levels at d/H = 0.3, 0.5 for L0 = H/30,
    // H/40 and the chamfers alone decide the volume error
    const prismSpec lng{0.555, 0.407, 0.37, 0.06, 45, 0.12, 45, point(0.1, -0.2, 0.05)};

    // sloshingTank3D (blockMeshDict.m4: l 20, b 40, h 30, hlc 5, huc 10,
    // 45 deg, bottom at z = -10) scaled 1/50; its 45 deg chamfers of whole
    // spacings put lattice sites on the chamfer planes
    const prismSpec slosh{0.4, 0.8, 0.6, 0.1, 45, 0.2, 45, point(0, 0, -0.2)};

    section("prismatic tanks");
    // 1. Prismatic tanks: volume, outside, gaps, overlaps. The spacings
    //    H/40 = 9.25 mm and H/50 = 7.4 mm (the paper's 8 mm) are checked;
    //    H/30 = 12.3 mm is shown: there the 45 deg chamfers, parallel to
    //    lattice planes L0/sqrt(2) apart, put the staircase of the lattice
    //    up to half such a plane off the chamfer along its whole length
    //    (bound: chamfer area x L0/(2 sqrt 2) / volume)
    {
        const dictionary tankDict(makeDict(lng.dict()));
        for (const label nH : {30, 40, 50})
        {
            spaceInfo sp;
            sp.L0 = lng.H/nH;
            const tankShapes::prismaticTank tank(tankDict, sp);

            for (const scalar ratio : {0.3, 0.5})
            {
                const std::string name =
                    fmt("prismatic 0.555 x 0.407 x 0.37, L0 = H/%g = %.2f mm, d/H = %g", nH, 1000*sp.L0, ratio);
                const dictionary fd(makeDict(fmt("type fillRatio; fillRatio %g;", ratio)));
                const fluidRegion fluid(fd, tank.bounds());
                const particles P(generate(tank, fluid));

                const scalar d = ratio*lng.H;
                const scalar Vexact = lng.L*lng.area(d);
                if (nH == 40)
                {
                    check
                    (
                        mag(tank.filledVolume(d) - Vexact) < 1e-8*Vexact,
                        fmt("prismatic, d/H = %g: analytic filled volume", ratio),
                        fmt("prismaticTank %.9g, numerical integration %.9g m^3", tank.filledVolume(d), Vexact)
                    );
                }
                checkVolume(name, P.fluid.size()*pow3(sp.L0), Vexact, P.seconds, nH != 30);

                // Chamfer area below the level, for the bound
                const scalar slantL = min(d, lng.hl)/std::sin(lng.al*M_PI/180);
                const scalar slantU = max(d - (lng.H - lng.hu), scalar(0))/std::sin(lng.au*M_PI/180);
                const scalar bound = 2*lng.L*(slantL + slantU)*sp.L0/(2*std::sqrt(2.0))/Vexact;

                // The rule "at least L0/2 from the walls", for comparison
                label nHalf = 0;
                for (const point& p : P.fluid)
                {
                    if (lng.inside(p, -0.5*sp.L0 + 1e-9)) ++nHalf;
                }
                std::printf
                (
                    "INFO: %s: chamfer staircase bound %.2f %%; the rule 'fluid at least L0/2 from the walls' would give %+.2f %%\n",
                    name.c_str(), 100*bound, 100*(nHalf*pow3(sp.L0) - Vexact)/Vexact
                );

                if (ratio == 0.5 && nH == 40)
                {
                    auto in = [&](const point& p, scalar t) { return lng.inside(p, t); };
                    checkParticles(name, sp, P, tank.latticeOrigin(), in);
                    checkReflect(name, tank, P, in, sp.L0);
                    checkOutline("prismatic 0.555 x 0.407 x 0.37", tank, lng.L*lng.area(lng.H), 1e-9);
                }
                if (ratio == 0.5 && nH == 50)
                {
                    std::printf("INFO: %s: %d fluid + %d wall particles\n", name.c_str(), int(P.fluid.size()), int(P.wall.size()));
                }
            }
        }

        // The same tank in the spacings of the round numbers
        // (L 0.55 B 0.40 H 0.37): the lattice does not fit the walls and
        // the level; for information
        const prismSpec round{0.55, 0.40, 0.37, 0.06, 45, 0.12, 45, point(0, 0, 0)};
        const dictionary roundDict(makeDict(round.dict()));
        for (const scalar L0 : {0.01, 0.005})
        {
            spaceInfo sp;
            sp.L0 = L0;
            const tankShapes::prismaticTank tank(roundDict, sp);
            for (const scalar ratio : {0.3, 0.5})
            {
                const dictionary fd(makeDict(fmt("type fillRatio; fillRatio %g;", ratio)));
                const fluidRegion fluid(fd, tank.bounds());
                DynamicList<point> f, w;
                tank.generate(fluid, nLayers, f, w);
                const scalar Vexact = round.L*round.area(ratio*round.H);
                const label nLevels = label(std::floor(ratio*round.H/L0 + 0.5 - 1e-6));
                const scalar Vlevel = round.L*round.area(nLevels*L0);
                std::printf
                (
                    "INFO: prismatic 0.55 x 0.40 x 0.37, L0 = %g mm, d/H = %g: volume error %+.2f %% (%+.2f %% against the volume up to the lattice level %g L0)\n",
                    1000*L0, ratio, 100*(f.size()*pow3(L0) - Vexact)/Vexact,
                    100*(f.size()*pow3(L0) - Vlevel)/Vlevel, scalar(nLevels)
                );
            }
        }
    }

    section("sloshingTank3D scaled");
    // 2. sloshingTank3D scaled, by fill ratio and by depth
    {
        const dictionary tankDict(makeDict(slosh.dict()));
        for (const scalar L0 : {0.02, 0.01, 0.02/3})
        {
            spaceInfo sp;
            sp.L0 = L0;
            const tankShapes::prismaticTank tank(tankDict, sp);
            for (const scalar ratio : {0.3, 0.5})
            {
                const std::string name =
                    fmt("sloshingTank3D / 50, L0 = %g mm, d/H = %g", 1000*L0, ratio);
                const dictionary fd(makeDict(fmt("type fillRatio; fillRatio %g;", ratio)));
                const fluidRegion fluid(fd, tank.bounds());
                const particles P(generate(tank, fluid));
                const scalar Vexact = slosh.L*slosh.area(ratio*slosh.H);
                checkVolume(name, P.fluid.size()*pow3(L0), Vexact, P.seconds, L0 < 0.015);

                if (ratio == 0.5 && L0 == 0.02)
                {
                    auto in = [&](const point& p, scalar t) { return slosh.inside(p, t); };
                    checkParticles(name, sp, P, tank.latticeOrigin(), in);

                    const dictionary dd(makeDict(fmt("type depth; depth %.12g;", ratio*slosh.H)));
                    const fluidRegion byDepth(dd, tank.bounds());
                    const particles Q(generate(tank, byDepth));
                    check
                    (
                        Q.fluid.size() == P.fluid.size() && Q.wall.size() == P.wall.size()
                     && mag(byDepth.surfaceHeight() - fluid.surfaceHeight()) < 1e-12,
                        name + ": 'depth 0.3' fills like 'fillRatio 0.5'",
                        fmt("level %.6g and %.6g m, %g and %g fluid particles",
                            byDepth.surfaceHeight(), fluid.surfaceHeight(), Q.fluid.size(), P.fluid.size())
                    );
                }
            }
        }
    }

    section("2D section");
    // 3. 2D: the chamfered section (planeNormal x)
    {
        spaceInfo sp;
        sp.nDims = 2;
        sp.normal = vector::X;
        sp.c0 = vector::Y;
        sp.c1 = vector::Z;
        sp.L0 = lng.H/40;
        const dictionary tankDict(makeDict(lng.dict()));
        const tankShapes::prismaticTank tank(tankDict, sp);
        const dictionary fd(makeDict("type fillRatio; fillRatio 0.5;"));
        const fluidRegion fluid(fd, tank.bounds());
        const particles P(generate(tank, fluid));
        const std::string name = "2D prismatic section (planeNormal x), L0 = H/40, d/H = 0.5";
        checkVolume(name, P.fluid.size()*sqr(sp.L0), lng.area(0.5*lng.H), P.seconds);
        label offPlane = 0;
        for (const DynamicList<point>* l : {&P.fluid, &P.wall})
        {
            for (const point& p : *l)
            {
                if (p.x() != P.fluid[0].x() || mag(p.x() - lng.o.x()) > 1e-12) ++offPlane;
            }
        }
        check(offPlane == 0, name + ": all particles in the plane x = origin.x", fmt("%g off the plane", offPlane));
        checkParticles(name, sp, P, tank.latticeOrigin(), [&](const point& p, scalar t) { return lng.inside(p, t, true); });
    }

    section("STL box");
    // 4. STL box against the box tank
    {
        spaceInfo sp;
        sp.L0 = 0.01;
        const point lo(0.02, -0.1, 0), hi(0.32, 0.1, 0.25);
        const tankOutlineMesh boxMesh(tankOutlineMesh::box(lo, hi));
        writeSTL(surfDir/"box.stl", boxMesh.points(), boxMesh.faces());

        const dictionary boxDict(makeDict("type box; min (0.02 -0.1 0); max (0.32 0.1 0.25);"));
        const tankShapes::boxTank box(boxDict, sp);
        const dictionary stlDict(surfaceDict("box.stl"));
        const tankShapes::triSurfaceTank stl(stlDict, sp);

        const dictionary fd(makeDict("type depth; depth 0.15;"));
        const fluidRegion fluidBox(fd, box.bounds());
        const fluidRegion fluidStl(fd, stl.bounds());
        const particles A(generate(box, fluidBox));
        const particles B(generate(stl, fluidStl));

        const latticeKey key{stl.latticeOrigin(), sp.L0};
        const auto fa = keys(A.fluid, key), fb = keys(B.fluid, key);
        const auto wa = keys(A.wall, key), wb = keys(B.wall, key);
        label nExtra = 0;
        for (const long long k : wb) if (!wa.count(k)) ++nExtra;

        DynamicList<point> missing;
        for (const point& p : A.wall) if (!wb.count(key(p))) missing.append(p);
        scalar minToFluid = GREAT, minToBox = GREAT;
        for (const point& q : missing)
        {
            for (const point& p : A.fluid) minToFluid = min(minToFluid, mag(p - q));
            const point c(min(max(q, lo), hi));
            minToBox = min(minToBox, mag(q - c));
        }
        check
        (
            fa == fb && nExtra == 0 && missing.size() == 8
         && minToFluid > re*sp.L0 && minToBox > (nLayers + 0.5)*sp.L0,
            "STL box = box tank: same fluid particles, the walls but the 8"
            " outer corner sites (beyond r_e of every fluid particle)",
            fmt("fluid %g / %g, wall %g / %g", A.fluid.size(), B.fluid.size(), A.wall.size(), B.wall.size())
          + fmt(", %g box-only wall sites at >= %.3f L0 from the box and %.3f L0 from the fluid, %g STL-only",
                missing.size(), minToBox/sp.L0, minToFluid/sp.L0, nExtra)
          + fmt("; box %.3f s, STL %.3f s", A.seconds, B.seconds)
        );
        checkOutline("STL box", stl, cmptProduct(hi - lo), 1e-6);
    }

    section("prismatic as STL");
    // 5. The prismatic tank exported as STL
    {
        spaceInfo sp;
        sp.L0 = lng.H/30;
        const dictionary tankDict(makeDict(lng.dict()));
        const tankShapes::prismaticTank prism(tankDict, sp);
        const tankOutlineMesh m(prism.outline());
        writeSTL(surfDir/"lng.stl", m.points(), m.faces());

        const dictionary stlDict(surfaceDict("lng.stl"));
        const tankShapes::triSurfaceTank stl(stlDict, sp);
        const dictionary fd(makeDict("type fillRatio; fillRatio 0.5;"));
        const fluidRegion fluidP(fd, prism.bounds());
        const fluidRegion fluidS(fd, stl.bounds());
        const particles A(generate(prism, fluidP));
        const particles B(generate(stl, fluidS));

        const latticeKey key{prism.latticeOrigin(), sp.L0};
        const bool sameOrigin = mag(prism.latticeOrigin() - stl.latticeOrigin()) < 1e-6*sp.L0;
        check
        (
            sameOrigin && keys(A.fluid, key) == keys(B.fluid, key)
         && keys(A.wall, key) == keys(B.wall, key),
            "prismatic tank exported as STL = prismatic type: the same particles",
            fmt("fluid %g / %g, wall %g / %g", A.fluid.size(), B.fluid.size(), A.wall.size(), B.wall.size())
          + fmt("; prismatic %.3f s, triSurface %.3f s (%g triangles)", A.seconds, B.seconds, stl.surface().size())
        );
    }

    section("cylinder and L-shape");
    // 6. A cylinder (256-gon) and a non-convex L-shaped tank as STL
    {
        const label N = 256;
        const scalar R = 0.15, Hc = 0.15;
        List<vector2D> poly(N);
        forAll(poly, i)
        {
            const scalar a = 2*M_PI*i/N;
            poly[i] = vector2D(R*std::cos(a), R*std::sin(a));
        }
        pointField pts;
        faceList faces;
        extrude(poly, vector(1, 0, 0), vector(0, 1, 0), vector(0, 0, 1), 0, Hc, pts, faces);
        writeSTL(surfDir/"cylinder.stl", pts, faces);

        const scalar Apoly = 0.5*N*R*R*std::sin(2*M_PI/N);
        auto inCyl = [&](const point& p, scalar t)
        {
            if (p.z() < -t || p.z() > Hc + t) return false;
            const scalar a = R*std::cos(M_PI/N);
            for (label k = 0; k < N; ++k)
            {
                const scalar th = 2*M_PI*(k + 0.5)/N;
                if (p.x()*std::cos(th) + p.y()*std::sin(th) > a + t) return false;
            }
            return true;
        };

        for (const scalar L0 : {0.0075, 0.005})
        {
            spaceInfo sp;
            sp.L0 = L0;
            const dictionary stlDict(surfaceDict("cylinder.stl"));
            const tankShapes::triSurfaceTank tank(stlDict, sp);
            const dictionary fd(makeDict("type fillRatio; fillRatio 0.5;"));
            const fluidRegion fluid(fd, tank.bounds());
            const particles P(generate(tank, fluid));
            const std::string name = fmt("STL cylinder R 0.15 m, L0 = %g mm, d/H = 0.5", 1000*L0);
            checkVolume(name, P.fluid.size()*pow3(L0), Apoly*0.5*Hc, P.seconds);
            if (L0 == 0.0075)
            {
                checkParticles(name, sp, P, tank.latticeOrigin(), inCyl);
                checkReflect(name, tank, P, inCyl, L0);
                checkOutline("STL cylinder", tank, Apoly*Hc, 1e-6);
            }
        }

        // L-shape in x-z (a step up in the bottom), extruded along y:
        // (u v) = (z x), w = y; counter-clockwise from the reflex corner,
        // from which the end faces are star-shaped
        const List<vector2D> lpoly
        ({
            vector2D(0.1, 0.12), vector2D(0, 0.12), vector2D(0, 0),
            vector2D(0.25, 0), vector2D(0.25, 0.3), vector2D(0.1, 0.3)
        });
        extrude(lpoly, vector(0, 0, 1), vector(1, 0, 0), vector(0, 1, 0), 0, 0.2, pts, faces);
        const tankOutlineMesh lm(pts, faces);       // checks it outward
        writeOBJ(surfDir/"step.obj", lm.points(), lm.faces());

        auto inL = [&](const point& p, scalar t)
        {
            if (p.y() < -t || p.y() > 0.2 + t || p.z() < -t || p.z() > 0.25 + t) return false;
            if (p.x() < -t || p.x() > 0.3 + t) return false;
            // the step: x < 0.12, z < 0.1 only
            return !(p.x() > 0.12 + t && p.z() < 0.1 - t);
        };

        spaceInfo sp;
        sp.L0 = 0.01;
        const dictionary stlDict(surfaceDict("step.obj"));
        const tankShapes::triSurfaceTank tank(stlDict, sp);
        const dictionary fd(makeDict("type depth; depth 0.2;"));
        const fluidRegion fluid(fd, tank.bounds());
        const particles P(generate(tank, fluid));
        const std::string name = "OBJ L-shaped (non-convex) tank, L0 = 10 mm, d = 0.2 m";
        const scalar Vl = 0.2*(0.3*0.2 - 0.18*0.1);
        checkVolume(name, P.fluid.size()*pow3(sp.L0), Vl, P.seconds);
        checkParticles(name, sp, P, tank.latticeOrigin(), inL);
        checkReflect(name, tank, P, inL, sp.L0);
        checkOutline("OBJ L-shaped tank", tank, 0.2*(0.3*0.25 - 0.18*0.1), 1e-12);
    }

    section("bad input");
    // 7. Bad input
    {
        spaceInfo sp;
        sp.L0 = 0.01;
        auto prism = [&](const std::string& s)
        {
            return ioError([&]() { const dictionary d(makeDict(s)); tankShapes::prismaticTank t(d, sp); });
        };
        const std::string ok = "type prismatic; length 0.55; breadth 0.4; height 0.37; ";
        checkBadInput("lowerAngle 95", "lowerAngle", prism(ok + "lowerHeight 0.05; lowerAngle 95; upperHeight 0.1; upperAngle 45;"));
        checkBadInput("upperAngle 0", "upperAngle", prism(ok + "lowerHeight 0.05; lowerAngle 45; upperHeight 0.1; upperAngle 0;"));
        checkBadInput("length -0.55", "length", prism("type prismatic; length -0.55; breadth 0.4; height 0.37; lowerHeight 0; upperHeight 0;"));
        checkBadInput("breadth 0", "breadth", prism("type prismatic; length 0.55; breadth 0; height 0.37; lowerHeight 0; upperHeight 0;"));
        checkBadInput("lowerHeight -0.05", "lowerHeight", prism(ok + "lowerHeight -0.05; lowerAngle 45; upperHeight 0.1; upperAngle 45;"));
        checkBadInput("chamfers wider than the tank", "lowerHeight", prism(ok + "lowerHeight 0.2; lowerAngle 30; upperHeight 0.1; upperAngle 45;"));
        checkBadInput("chamfers higher than the tank", "upperHeight", prism(ok + "lowerHeight 0.2; lowerAngle 60; upperHeight 0.2; upperAngle 60;"));

        checkBadInput
        (
            "missing triSurface file", "file",
            ioError([&]() { const dictionary d(surfaceDict("noSuchTank.stl")); tankShapes::triSurfaceTank t(d, sp); })
        );

        // An open surface: the box less one triangle
        {
            const tankOutlineMesh b(tankOutlineMesh::box(point(0, 0, 0), point(0.2, 0.2, 0.2)));
            faceList f(b.faces());
            f[5] = face(labelList({f[5][0], f[5][1], f[5][2]}));
            writeSTL(surfDir/"open.stl", b.points(), f);
        }
        checkBadInput
        (
            "open triSurface", "file",
            ioError([&]() { const dictionary d(surfaceDict("open.stl")); tankShapes::triSurfaceTank t(d, sp); })
        );

        // An inside-out surface (every face reversed) is detected and turned
        // outwards: the same tank as the outward one
        {
            const tankOutlineMesh b(tankOutlineMesh::box(point(0, 0, 0), point(0.2, 0.2, 0.2)));
            faceList f(b.faces());
            for (face& fc : f) fc.flip();
            writeSTL(surfDir/"insideOut.stl", b.points(), f);
            const dictionary d(surfaceDict("insideOut.stl"));
            const tankShapes::triSurfaceTank t(d, sp);
            const scalar V = t.volume();
            check
            (
                mag(V - 0.008) < 1e-6*0.008 && t.inside(point(0.1, 0.1, 0.1))
             && !t.inside(point(0.3, 0.1, 0.1)),
                "triSurface inside out (every face reversed): turned outwards,"
                " volume and inside test as the outward surface",
                fmt("volume %.12g m^3 (0.008; STL is single precision)", V)
            );
        }

        const boundBox bb(point(0, 0, 0), point(0.5, 0.4, 0.37));
        auto fluid = [&](const std::string& s)
        {
            return ioError([&]() { const dictionary d(makeDict(s)); fluidRegion f(d, bb); });
        };
        checkBadInput("fillRatio 1.2", "fillRatio", fluid("type fillRatio; fillRatio 1.2;"));
        checkBadInput("fillRatio 0", "fillRatio", fluid("type fillRatio; fillRatio 0;"));
        checkBadInput("depth 0.5 > H", "depth", fluid("type depth; depth 0.5;"));
    }

    section("full scale");
    // 8. The sloshingTank3D tank at full scale (the tutorial's numbers)
    {
        const prismSpec full{20, 40, 30, 5, 45, 10, 45, point(0, 0, -10)};
        spaceInfo sp;
        sp.L0 = 0.5;
        const dictionary tankDict(makeDict(full.dict()));
        const tankShapes::prismaticTank tank(tankDict, sp);
        const dictionary fd(makeDict("type fillRatio; fillRatio 0.5;"));
        const fluidRegion fluid(fd, tank.bounds());
        const particles P(generate(tank, fluid));
        checkVolume("sloshingTank3D full scale (20 x 40 x 30 m), L0 = 0.5 m, d/H = 0.5",
                    P.fluid.size()*pow3(sp.L0), full.L*full.area(15), P.seconds);

        // blockMesh of the tutorial's blockMeshDict.m4, then checkMesh:
        // "Overall domain bounding box (-10 -20 -10) (10 20 20)",
        // "Total volume = 21500"
        const boundBox bb(tank.bounds());
        check
        (
            mag(bb.min() - point(-10, -20, -10)) < 1e-12 && mag(bb.max() - point(10, 20, 20)) < 1e-12
         && mag(tank.volume() - 21500) < 1e-9 && mag(fluid.surfaceHeight() - 5) < 1e-12,
            "sloshingTank3D full scale: bounding box and volume of the tutorial's blockMesh, level at z = 5",
            fmt("bounds (%g %g %g)", bb.min().x(), bb.min().y(), bb.min().z())
          + fmt(" (%g %g %g), volume %.9g m^3 (checkMesh: 21500)", bb.max().x(), bb.max().y(), bb.max().z(), tank.volume())
          + fmt(", level %g m", fluid.surfaceHeight())
        );
    }

    section("wall normals");
    // 7. tankShape::wallNormal at every wall particle (R = (layers + 1/2)
    //    L0, as the solver uses it): unit, pointing into the wall (a step
    //    of L0 along it stays outside the liquid, 3 L0 back along it is
    //    inside); on the faces of a box exactly the face normal
    {
        auto normals = [&](const std::string& name, const tankShape& tank, const dictionary& fd,
                           const spaceInfo& sp, const bool isBox, const boundBox& box)
        {
            const fluidRegion fluid(fd, tank.bounds());
            const particles P(generate(tank, fluid));
            const scalar R = (nLayers + 0.5)*sp.L0;
            label nBad = 0, nFace = 0, nFaceBad = 0, nUsed = 0;
            scalar worstFace = 0;
            // Only wall particles with a fluid particle within r_e (the
            // ones with a pressure row); deeper corner particles have no
            // defined normal and are never used
            const latticeKey key{P.fluid.size() ? P.fluid[0] : point::zero, sp.L0};
            const std::unordered_set<long long> fluidKeys(keys(P.fluid, key));
            const label m = label(re);
            for (const point& w : P.wall)
            {
                bool wet = false;
                for (label i = -m; i <= m && !wet; ++i)
                for (label j = -m; j <= m && !wet; ++j)
                for (label k = -m; k <= m && !wet; ++k)
                {
                    vector o(i, j, k);
                    if (sp.twoD() && o[sp.normal] != 0) continue;
                    if (mag(o) <= re && fluidKeys.count(key(w + sp.L0*o))) wet = true;
                }
                if (!wet) continue;
                ++nUsed;
                const vector n(tank.wallNormal(w, R));
                const bool ok =
                    mag(mag(n) - 1) < 1e-9
                 && !tank.inside(w + sp.L0*n) && tank.inside(w - 3*sp.L0*n);
                if (!ok) ++nBad;
                if (isBox)
                {
                    // outside the box in exactly one in-plane direction
                    label nOut = 0; direction axis = 0; scalar sign = 0;
                    for (direction c = 0; c < 3; ++c)
                    {
                        if (sp.twoD() && c == sp.normal) continue;
                        if (w[c] < box.min()[c]) { ++nOut; axis = c; sign = -1; }
                        if (w[c] > box.max()[c]) { ++nOut; axis = c; sign = 1; }
                    }
                    // ... and at least R from the other faces' planes
                    bool clear = true;
                    for (direction c = 0; c < 3; ++c)
                    {
                        if (c == axis || (sp.twoD() && c == sp.normal)) continue;
                        clear = clear && w[c] > box.min()[c] + R && w[c] < box.max()[c] - R;
                    }
                    if (nOut == 1 && clear)
                    {
                        ++nFace;
                        vector e(Zero);
                        e[axis] = sign;
                        worstFace = max(worstFace, mag(n - e));
                        if (mag(n - e) > 1e-12) ++nFaceBad;
                    }
                }
            }
            check
            (
                nBad == 0 && nFaceBad == 0 && nUsed > 0 && (!isBox || nFace > 0),
                name + ": wall normals unit and into the wall" + (isBox ? ", face normal on the faces" : ""),
                fmt("%g wall particles, %g next to fluid, %g wrong", P.wall.size(), nUsed, nBad)
              + (isBox ? fmt("; %g on a face, %g off the face normal (max %.1e)", nFace, nFaceBad, worstFace) : "")
            );
        };
        {
            spaceInfo sp; sp.L0 = 0.01;
            const dictionary bd(makeDict("type box; min (0.02 -0.1 0); max (0.32 0.1 0.25);"));
            const tankShapes::boxTank box(bd, sp);
            normals("box 3D", box, makeDict("type depth; depth 0.1;"), sp, true, box.bounds());
        }
        {
            spaceInfo sp; sp.L0 = 0.01; sp.nDims = 2; sp.normal = 1; sp.c0 = 0; sp.c1 = 2;
            const dictionary bd(makeDict("type box; min (0 0 0); max (0.5 0 0.3);"));
            const tankShapes::boxTank box(bd, sp);
            normals("box 2D", box, makeDict("type depth; depth 0.15;"), sp, true, box.bounds());
        }
        {
            spaceInfo sp; sp.L0 = lng.H/30;
            const tankShapes::prismaticTank tank(makeDict(lng.dict()), sp);
            normals("prismatic (chamfers)", tank, makeDict("type fillRatio; fillRatio 0.5;"), sp, false,
                    tank.bounds());
        }
    }

    section("done");
    std::printf
    (
        "INFO: total %.1f s\n",
        std::chrono::duration<double>(std::chrono::steady_clock::now() - tStart).count()
    );
    std::printf("%s\n", nFailed() ? "testTankGeometry: FAILED" : "testTankGeometry: all checks passed");
    return exitStatus();
}


// ************************************************************************* //
