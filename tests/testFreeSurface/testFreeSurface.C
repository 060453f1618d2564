/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Application
    testFreeSurface

Description
    Checks of the free-surface models (spoke, numberDensity) on lattice
    particle sets whose surface is known: 3D block and sphere, 2D square and
    disc, a block standing on wall particles, jittered blocks; for
    L0 = 1 and L0 = 0.01 (with an offset origin); the contact line at a
    dry side wall (spoke wallCover solid against spheres, tank at rest and
    moved). Also the selector and entry validation errors.

    "Outer layer" = fluid particles with at least one empty lattice site
    (neither fluid nor wall) among their 2*nDims face neighbours. "depth" =
    distance of the lattice site from the free surface of the shape in
    units of L0 (block: layers below the nearest free face; sphere/disc:
    R_shape - |x|). Required: every outer particle flagged, no particle
    with depth >= 2 L0 flagged (the brief asks > 2; >= 2 is stricter).

\*---------------------------------------------------------------------------*/

#include "freeSurfaceModel.H"
#include "spoke.H"
#include "numberDensity.H"
#include "cellLinkedList.H"
#include "tankShape.H"
#include "tankSolid.H"
#include "IOstreams.H"
#include "OStringStream.H"
#include "cpmTestHarness.H"

#include <chrono>
#include <random>
#include <functional>
#include <cstdio>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace Foam;
using namespace Foam::cpm;
using namespace Foam::cpm::test;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

// A particle set on an integer lattice with the known surface data
struct particleSet
{
    vectorField x;
    labelList kind;
    boolList outer;         // fluid with an empty face-neighbour site
    scalarList depth;       // free-surface depth [L0], fluid only
    boolList bottomSide;    // wall case: fluid touching wall and on a side
    boolList touchWall;     // wall case: fluid with a wall face neighbour
};

typedef std::function<bool(label, label, label)> sitePred;
typedef std::function<scalar(label, label, label)> siteDepth;


// Sites (a,b,c) in [lo, hi]^3 (c = 0 only in 2D). Lattice coordinates map
// to space components (0,1,2) in 3D, (c0,c1) in 2D with the normal
// component fixed at 0.3 m.
static particleSet makeSet
(
    const spaceInfo& space,
    const label lo,
    const label hi,
    const sitePred& isFluid,
    const sitePred& isWall,
    const siteDepth& depth,
    const scalar jitter,        // max displacement [L0]
    const unsigned seed,
    const vector& origin
)
{
    const bool twoD = space.twoD();
    const label clo = twoD ? 0 : lo;
    const label chi = twoD ? 0 : hi;

    auto occupied = [&](label a, label b, label c)
    {
        return isFluid(a, b, c) || isWall(a, b, c);
    };

    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> U(-1, 1);

    DynamicList<vector> x;
    DynamicList<label> kind;
    DynamicList<bool> outer, bottomSide, touchWall;
    DynamicList<scalar> dep;

    for (label a = lo; a <= hi; ++a)
    for (label b = lo; b <= hi; ++b)
    for (label c = clo; c <= chi; ++c)
    {
        const bool f = isFluid(a, b, c);
        const bool w = !f && isWall(a, b, c);
        if (!f && !w) continue;

        vector p(Zero);
        if (twoD)
        {
            p[space.c0] = a*space.L0;
            p[space.c1] = b*space.L0;
            p[space.normal] = 0.3;
        }
        else
        {
            p = vector(a, b, c)*space.L0;
        }

        if (jitter > 0)
        {
            // Uniform in the ball (disc in 2D) of radius jitter
            vector d;
            do
            {
                d = vector(U(gen), U(gen), U(gen));
                if (twoD) d[2] = 0;
            } while (magSqr(d) > 1);
            vector dd(Zero);
            if (twoD)
            {
                dd[space.c0] = d[0];
                dd[space.c1] = d[1];
            }
            else
            {
                dd = d;
            }
            p += jitter*space.L0*dd;
        }

        bool out = false, tw = false;
        if (f)
        {
            const label nb[6][3] =
                {{1,0,0},{-1,0,0},{0,1,0},{0,-1,0},{0,0,1},{0,0,-1}};
            for (label k = 0; k < (twoD ? 4 : 6); ++k)
            {
                const label aa = a + nb[k][0];
                const label bb = b + nb[k][1];
                const label cc = c + nb[k][2];
                if (!occupied(aa, bb, cc)) out = true;
                if (isWall(aa, bb, cc) && !isFluid(aa, bb, cc)) tw = true;
            }
        }

        x.append(p + origin);
        kind.append(f ? FLUID : WALL);
        outer.append(out);
        touchWall.append(tw);
        bottomSide.append(tw && out);
        dep.append(f ? depth(a, b, c) : -1);
    }

    particleSet s;
    s.x.transfer(x);
    s.kind.transfer(kind);
    s.outer.transfer(outer);
    s.depth.transfer(dep);
    s.bottomSide.transfer(bottomSide);
    s.touchWall.transfer(touchWall);
    return s;
}


struct outcome
{
    boolList isFree;
    label nFluid = 0, nWall = 0, nFlagged = 0;
    label nOuter = 0, nOuterFlagged = 0;
    label nDeep = 0, nDeepFlagged = 0;      // depth >= 2
    label nSecond = 0, nSecondFlagged = 0;  // 1 <= depth < 2
    label nWallFlagged = 0;
    scalar usPerParticle = 0;
};


static outcome run
(
    const particleSet& s,
    const spaceInfo& space,
    const freeSurfaceModel& model
)
{
    cellLinkedList cll(space);
    neighbourList nbr;
    if (cll.build(s.x, 2.1*space.L0, nbr) != -1)
    {
        check(false, "neighbour search", "far particle");
    }

    outcome o;

    model.detect(s.x, s.kind, nbr, o.isFree);

    // Timing: repeat for at least 0.1 s
    label reps = 0;
    auto t0 = std::chrono::steady_clock::now();
    double el = 0;
    boolList tmp;
    do
    {
        model.detect(s.x, s.kind, nbr, tmp);
        ++reps;
        el = std::chrono::duration<double>
            (std::chrono::steady_clock::now() - t0).count();
    } while (el < 0.1 && reps < 1000);
    o.usPerParticle = 1e6*el/reps/s.x.size();

    forAll(s.x, i)
    {
        const bool fl = o.isFree[i];
        if (s.kind[i] == WALL)
        {
            ++o.nWall;
            if (fl) ++o.nWallFlagged;
            continue;
        }
        ++o.nFluid;
        if (fl) ++o.nFlagged;
        if (s.outer[i])
        {
            ++o.nOuter;
            if (fl) ++o.nOuterFlagged;
        }
        if (s.depth[i] >= 2 - 1e-9)
        {
            ++o.nDeep;
            if (fl) ++o.nDeepFlagged;
        }
        else if (s.depth[i] >= 1 - 1e-9)
        {
            ++o.nSecond;
            if (fl) ++o.nSecondFlagged;
        }
    }
    return o;
}


static std::string figures(const outcome& o)
{
    char buf[512];
    std::snprintf(buf, sizeof(buf),
        "%d fluid, flagged %d; outer %d/%d flagged; depth 1..2: %d/%d flagged;"
        " depth >= 2: %d/%d flagged; %.3g us/particle",
        o.nFluid, o.nFlagged, o.nOuterFlagged, o.nOuter,
        o.nSecondFlagged, o.nSecond, o.nDeepFlagged, o.nDeep,
        o.usPerParticle);
    return buf;
}


static bool surfaceOk(const outcome& o)
{
    return o.nOuter > 0 && o.nOuterFlagged == o.nOuter
        && o.nDeep > 0 && o.nDeepFlagged == 0 && o.nWallFlagged == 0;
}


static spaceInfo make3D(scalar L0)
{
    spaceInfo s;
    s.nDims = 3;
    s.L0 = L0;
    return s;
}

static spaceInfo make2D(scalar L0)
{
    spaceInfo s;
    s.nDims = 2;
    s.normal = 1;
    s.c0 = 0;
    s.c1 = 2;
    s.L0 = L0;
    return s;
}


static autoPtr<freeSurfaceModel> select
(
    const word& type,
    const spaceInfo& space,
    const dictionary& extra = dictionary()
)
{
    dictionary d(extra);
    d.add("type", type);
    return freeSurfaceModel::New(d, space);
}


static std::string infoLine(const freeSurfaceModel& m)
{
    OStringStream os;
    m.writeInfo(os);
    std::string s(os.str());
    while (!s.empty() && s.back() == '\n') s.pop_back();
    return s;
}


// * * * * * * * * * * * * * * * * Shapes  * * * * * * * * * * * * * * * * * //

static const sitePred noWall = [](label, label, label) { return false; };

static void shapeChecks
(
    const word& type,
    const scalar L0,
    const vector& origin,
    const bool requireAll    // false: comparison figures only (INFO)
)
{
    char tag[64];
    std::snprintf(tag, sizeof(tag), "%s L0=%g", type.c_str(), L0);
    const std::string T(tag);

    auto check = [&](bool ok, const std::string& what, const std::string& f)
    {
        if (requireAll)
        {
            test::check(ok, T + ": " + what, f);
        }
        else
        {
            std::printf("INFO: %s: %s (%s)%s\n", T.c_str(), what.c_str(),
                f.c_str(), ok ? "" : " [would fail]");
        }
    };

    // 3D block 12^3
    {
        const spaceInfo sp(make3D(L0));
        auto m = select(type, sp);
        const label N = 12;
        auto in = [=](label a, label b, label c)
        {
            return a >= 0 && a < N && b >= 0 && b < N && c >= 0 && c < N;
        };
        auto dep = [=](label a, label b, label c)
        {
            return scalar(min(min(min(a, N-1-a), min(b, N-1-b)),
                min(c, N-1-c)));
        };
        particleSet s = makeSet(sp, -1, N, in, noWall, dep, 0, 0, origin);
        outcome o = run(s, sp, *m);
        check(surfaceOk(o), "3D block 12^3", figures(o));

        for (unsigned seed = 1; seed <= 3; ++seed)
        {
            particleSet sj = makeSet(sp, -1, N, in, noWall, dep, 0.1, seed,
                origin);
            outcome oj = run(sj, sp, *m);
            check(surfaceOk(oj),
                "3D block 12^3 jittered 0.1 L0 seed " + std::to_string(seed),
                figures(oj));
        }
    }

    // 3D sphere |n| <= 8
    {
        const spaceInfo sp(make3D(L0));
        auto m = select(type, sp);
        const scalar Rs = 8;
        auto in = [=](label a, label b, label c)
        {
            return a*a + b*b + c*c <= Rs*Rs + 1e-9;
        };
        auto dep = [=](label a, label b, label c)
        {
            return Rs - std::sqrt(scalar(a*a + b*b + c*c));
        };
        particleSet s = makeSet(sp, -9, 9, in, noWall, dep, 0, 0, origin);
        outcome o = run(s, sp, *m);
        check(surfaceOk(o), "3D sphere R = 8 L0", figures(o));
    }

    // 2D square 20x20 and its jittered version
    {
        const spaceInfo sp(make2D(L0));
        auto m = select(type, sp);
        const label N = 20;
        auto in = [=](label a, label b, label)
        {
            return a >= 0 && a < N && b >= 0 && b < N;
        };
        auto dep = [=](label a, label b, label)
        {
            return scalar(min(min(a, N-1-a), min(b, N-1-b)));
        };
        particleSet s = makeSet(sp, -1, N, in, noWall, dep, 0, 0, origin);
        outcome o = run(s, sp, *m);
        check(surfaceOk(o), "2D square 20x20", figures(o));

        particleSet sj = makeSet(sp, -1, N, in, noWall, dep, 0.1, 7, origin);
        outcome oj = run(sj, sp, *m);
        check(surfaceOk(oj), "2D square 20x20 jittered 0.1 L0", figures(oj));
    }

    // 2D disc |n| <= 10
    {
        const spaceInfo sp(make2D(L0));
        auto m = select(type, sp);
        const scalar Rs = 10;
        auto in = [=](label a, label b, label)
        {
            return a*a + b*b <= Rs*Rs + 1e-9;
        };
        auto dep = [=](label a, label b, label)
        {
            return Rs - std::sqrt(scalar(a*a + b*b));
        };
        particleSet s = makeSet(sp, -11, 11, in, noWall, dep, 0, 0, origin);
        outcome o = run(s, sp, *m);
        check(surfaceOk(o), "2D disc R = 10 L0", figures(o));
    }

    // 3D block 12x12x8 on a floor of 2 wall layers reaching 2 L0 beyond it
    {
        const spaceInfo sp(make3D(L0));
        auto m = select(type, sp);
        const label N = 12, H = 8;
        auto in = [=](label a, label b, label c)
        {
            return a >= 0 && a < N && b >= 0 && b < N && c >= 0 && c < H;
        };
        auto wall = [=](label a, label b, label c)
        {
            return a >= -2 && a < N + 2 && b >= -2 && b < N + 2
                && (c == -1 || c == -2);
        };
        // The floor is not a free surface
        auto dep = [=](label a, label b, label c)
        {
            return scalar(min(min(min(a, N-1-a), min(b, N-1-b)), H-1-c));
        };
        particleSet s = makeSet(sp, -3, N + 2, in, wall, dep, 0, 0, origin);
        outcome o = run(s, sp, *m);

        label nBottom = 0, nBottomFlagged = 0;
        label nBS = 0, nBSFlagged = 0;
        label nTop = 0, nTopFlagged = 0;
        forAll(s.x, i)
        {
            if (s.kind[i] != FLUID) continue;
            if (s.touchWall[i] && !s.bottomSide[i])
            {
                ++nBottom;
                if (o.isFree[i]) ++nBottomFlagged;
            }
            if (s.bottomSide[i])
            {
                ++nBS;
                if (o.isFree[i]) ++nBSFlagged;
            }
            const scalar z = (s.x[i].z() - origin.z())/L0;
            if (mag(z - (H - 1)) < 1e-6)
            {
                ++nTop;
                if (o.isFree[i]) ++nTopFlagged;
            }
        }

        // Outer layer without the bottom-side particles, whose status
        // (contact line) is not prescribed
        label nOut = 0, nOutFlagged = 0;
        forAll(s.x, i)
        {
            if (s.kind[i] == FLUID && s.outer[i] && !s.bottomSide[i])
            {
                ++nOut;
                if (o.isFree[i]) ++nOutFlagged;
            }
        }

        char buf[512];
        std::snprintf(buf, sizeof(buf),
            "touching wall, not on a side: %d/%d flagged; top layer %d/%d;"
            " other outer %d/%d; bottom side-face particles %d/%d flagged;"
            " depth >= 2: %d/%d; wall flagged %d/%d; %.3g us/particle",
            nBottomFlagged, nBottom, nTopFlagged, nTop, nOutFlagged, nOut,
            nBSFlagged, nBS, o.nDeepFlagged, o.nDeep, o.nWallFlagged,
            o.nWall, o.usPerParticle);
        check
        (
            nBottom > 0 && nBottomFlagged == 0 && nTopFlagged == nTop
         && nOutFlagged == nOut && o.nDeepFlagged == 0
         && o.nWallFlagged == 0,
            "3D block on 2 wall layers", buf
        );
    }
}



// * * * * * * * * * * * * * * * Contact line  * * * * * * * * * * * * * * * //

// 2D liquid block against a side wall that rises above the liquid (the dry
// wall of a tank), in a box tank whose faces are half a spacing from the
// outer particle layers. The fluid particle at the contact line, pressed
// against the wall, must stay on the free surface with wallCover solid;
// the wall particles' spheres (the paper's rule) hide it. Particles
// against the wall below the surface are interior either way. Checked in
// the tank frame and with the tank (and every particle) moved.
static void contactLineChecks()
{
    const scalar L0 = 0.01;
    const spaceInfo sp(make2D(L0));
    const label N = 10, H = 8;

    dictionary tankDict;
    tankDict.add("type", "box");
    tankDict.add("min", vector(-0.5*L0, 0, -0.5*L0));
    tankDict.add("max", vector((N + 5)*L0, 0, (H + 6)*L0));
    autoPtr<tankShape> tank(tankShape::New(tankDict, sp));

    for (const scalar push : {0.0, 0.3, 0.45})
    for (const bool moved : {false, true})
    {
        // Fluid a in [0, N), c in [0, H); walls: 2 layers left of it up to
        // 5 L0 above the liquid, 2 layers under it
        DynamicList<vector> x;
        DynamicList<label> kind;
        label contact = -1;
        DynamicList<label> besideWall;
        for (label a = -2; a < N + 2; ++a)
        for (label c = -2; c < H + 5; ++c)
        {
            const bool fluid = a >= 0 && a < N && c >= 0 && c < H;
            const bool wall = (a < 0 && c >= -2) || (c < 0 && a < N + 2);
            if (!fluid && !wall) continue;
            vector p(a*L0, 0.3, c*L0);
            if (fluid && a == 0 && c == H - 1)
            {
                p.x() -= push*L0;
                contact = x.size();
            }
            else if (fluid && a == 0)
            {
                besideWall.append(x.size());
            }
            x.append(p);
            kind.append(fluid ? FLUID : WALL);
        }
        vectorField xs(x);
        tankSolid walls(tank());
        if (moved)
        {
            // Tank translated by d: tank-frame points go to x + d
            const vector d(0.137, 0, -0.021);
            walls.setPose(septernion(-d));
            xs += d;
        }

        cellLinkedList cll(sp);
        neighbourList nbr;
        cll.build(xs, 2.1*L0, nbr);

        boolList solidFree, sphereFree, noWallsFree;
        dictionary sph;
        sph.add("wallCover", "spheres");
        auto mSolid = select("spoke", sp);
        auto mSpheres = select("spoke", sp, sph);
        mSolid->detect(xs, kind, nbr, solidFree, &walls);
        mSpheres->detect(xs, kind, nbr, sphereFree, &walls);
        mSolid->detect(xs, kind, nbr, noWallsFree);

        label nBesideFlagged = 0;
        for (const label i : besideWall)
        {
            if (solidFree[i]) ++nBesideFlagged;
        }
        label nWallFlagged = 0;
        forAll(xs, i)
        {
            if (kind[i] == WALL && solidFree[i]) ++nWallFlagged;
        }
        label nDiff = 0;
        forAll(xs, i)
        {
            if (i != contact && solidFree[i] != sphereFree[i]) ++nDiff;
        }

        char what[160], buf[320];
        std::snprintf(what, sizeof(what),
            "spoke wallCover solid: 2D contact line pressed %.2f L0 towards"
            " the wall%s", push, moved ? ", tank moved" : "");
        std::snprintf(buf, sizeof(buf),
            "contact particle free: solid %d, spheres %d, no walls given %d;"
            " particles against the wall below it flagged %d/%d; wall"
            " particles flagged %d; other particles that differ from"
            " spheres %d", int(solidFree[contact]),
            int(sphereFree[contact]), int(noWallsFree[contact]),
            nBesideFlagged, besideWall.size(), nWallFlagged, nDiff);
        check
        (
            solidFree[contact] && nBesideFlagged == 0 && nWallFlagged == 0
         && nDiff == 0 && noWallsFree[contact] == sphereFree[contact]
         && (push < 0.4 || !sphereFree[contact]),
            what, buf
        );
    }
}

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- markSparse: a tight cluster of fluid particles away from everything (a
//  splash) is free surface even where the spoke test calls it interior;
//  the interior of a full block is not touched
static void sparseChecks(const spaceInfo& sp, const std::string& tag)
{
    const scalar L0 = sp.L0, re = 2.1*L0;
    const label nLattice = sp.twoD() ? 12 : 32;
    auto m = select("spoke", sp);

    // A block of n^d lattice points and, far from it, a tight cluster (a
    // splash): a centre particle and a shell around it at 0.6 L0 (2D: 5 on
    // a ring, as in the splash that stopped the Lobovsky run, docs/
    // impacts.md; 3D: 6 on the axes and 8 on the diagonals), so close that
    // the shell's spheres cover all the centre's spoke points
    const label n = 9;
    DynamicList<vector> xs;
    for (label k = 0; k < (sp.twoD() ? 1 : n); ++k)
    for (label j = 0; j < n; ++j)
    for (label i = 0; i < n; ++i)
    {
        vector p(Zero);
        p[sp.c0] = i*L0;
        p[sp.c1] = j*L0;
        if (!sp.twoD()) p[sp.normal] = k*L0;
        xs.append(p);
    }
    const label nBlock = xs.size();
    vector c(Zero);
    c[sp.c0] = 50*L0;
    xs.append(c);
    if (sp.twoD())
    {
        for (label q = 0; q < 5; ++q)
        {
            vector p(c);
            p[sp.c0] += 0.6*L0*std::cos(2*M_PI*q/5);
            p[sp.c1] += 0.6*L0*std::sin(2*M_PI*q/5);
            xs.append(p);
        }
    }
    else
    {
        for (direction a = 0; a < 3; ++a)
        for (const scalar s : {-1.0, 1.0})
        {
            vector p(c);
            p[a] += s*0.6*L0;
            xs.append(p);
        }
        for (const scalar sx : {-1.0, 1.0})
        for (const scalar sy : {-1.0, 1.0})
        for (const scalar sz : {-1.0, 1.0})
        {
            xs.append(c + 0.6*L0/std::sqrt(3.0)*vector(sx, sy, sz));
        }
    }
    const label nCluster = xs.size() - nBlock;
    vectorField x(xs);
    labelList kind(x.size(), label(FLUID));
    cellLinkedList cll(sp);
    neighbourList nbr;
    cll.build(x, re, nbr);
    boolList isFree;
    m->detect(x, kind, nbr, isFree);
    // The spoke test's view of the cluster, then markSparse's
    label spokeFree = 0;
    for (label i = nBlock; i < x.size(); ++i) spokeFree += isFree[i];
    boolList before(isFree);
    m->markSparse(kind, nbr, nLattice, isFree);
    label clusterFree = 0, blockChanged = 0;
    for (label i = nBlock; i < x.size(); ++i) clusterFree += isFree[i];
    for (label i = 0; i < nBlock; ++i)
    {
        if (isFree[i] != before[i] && nbr.end(i) - nbr.begin(i) >= nLattice/2)
        {
            ++blockChanged;
        }
    }
    check(!before[nBlock] && clusterFree == nCluster && blockChanged == 0,
        tag + ": a tight splash the spoke test calls interior at its centre is free"
        " surface after markSparse (fewer than half the "
        + std::to_string(nLattice) + " lattice neighbours); no particle with more changed",
        fmt("cluster of %g: %g flagged by the spoke test, %g after markSparse; ",
            nCluster, spokeFree, clusterFree)
      + std::string(before[nBlock] ? "centre free by spoke; " : "centre interior by spoke; ")
      + fmt("block particles with >= half the neighbours changed: %g", blockChanged));
}


int main()
{
    FatalError.throwExceptions();
    FatalIOError.throwExceptions();

    int nThreads = 1;
    #ifdef _OPENMP
    nThreads = omp_get_max_threads();
    #endif
    std::printf("testFreeSurface: %d OpenMP thread(s)\n", nThreads);

    // Spoke directions
    {
        const spaceInfo sp3(make3D(1));
        auto m = select("spoke", sp3);
        const auto& sm = dynamic_cast<const freeSurfaceModels::spoke&>(*m);
        const List<vector>& d = sm.directions();

        scalar maxUnitErr = 0, minSep = GREAT;
        forAll(d, i)
        {
            maxUnitErr = max(maxUnitErr, mag(mag(d[i]) - 1));
            for (label j = 0; j < i; ++j)
            {
                minSep = min(minSep, mag(d[i] - d[j]));
            }
        }
        // 16 meridians x 7 inner points + 2 poles
        char buf[256];
        std::snprintf(buf, sizeof(buf),
            "%d points (expected 114), max |d|-1 = %.2g, min separation %.4f"
            " (expected 2 sin(11.25 deg)*sin(22.5 deg) = %.4f)",
            sm.nPoints(), maxUnitErr, minSep,
            2*std::sin(11.25*M_PI/180)*std::sin(22.5*M_PI/180));
        const scalar expSep =
            2*std::sin(11.25*M_PI/180)*std::sin(22.5*M_PI/180);
        check(sm.nPoints() == 114 && maxUnitErr < 1e-12
            && mag(minSep - expSep) < 1e-9,
            "3D spoke directions", buf);
        std::printf("      %s\n", infoLine(*m).c_str());

        const spaceInfo sp2(make2D(1));
        auto m2 = select("spoke", sp2);
        const auto& sm2 =
            dynamic_cast<const freeSurfaceModels::spoke&>(*m2);
        scalar maxNormal = 0;
        for (const vector& v : sm2.directions())
        {
            maxNormal = max(maxNormal, mag(v[sp2.normal]));
        }
        std::snprintf(buf, sizeof(buf),
            "%d points (expected 16), max |normal component| = %.2g",
            sm2.nPoints(), maxNormal);
        check(sm2.nPoints() == 16 && maxNormal == 0, "2D spoke directions",
            buf);
        std::printf("      %s\n", infoLine(*m2).c_str());

        auto nd3 = select("numberDensity", sp3);
        auto nd2 = select("numberDensity", sp2);
        const auto& n3 =
            dynamic_cast<const freeSurfaceModels::numberDensity&>(*nd3);
        const auto& n2 =
            dynamic_cast<const freeSurfaceModels::numberDensity&>(*nd2);
        std::snprintf(buf, sizeof(buf),
            "n0 = %d in 3D (expected 6+12+8+6 = 32), %d in 2D (expected"
            " 4+4+4 = 12)", n3.n0(), n2.n0());
        check(n3.n0() == 32 && n2.n0() == 12,
            "numberDensity lattice count at 2.1 L0", buf);
        std::printf("      %s\n", infoLine(*nd3).c_str());
    }

    const vector origin0(Zero);
    const vector origin1(1.37, -0.52, 0.21);

    shapeChecks("spoke", 1, origin0, true);
    shapeChecks("spoke", 0.01, origin1, true);
    shapeChecks("numberDensity", 1, origin0, false);

    contactLineChecks();

    // Errors
    {
        const spaceInfo sp(make3D(1));
        std::string msg;
        try
        {
            select("noSuchModel", sp);
        }
        catch (const Foam::IOerror& e)
        {
            msg = e.message();
        }
        const bool ok = msg.find("spoke") != std::string::npos
            && msg.find("numberDensity") != std::string::npos;
        std::string m1(msg);
        for (char& c : m1) if (c == '\n') c = ' ';
        check(ok, "unknown type: FatalIOError listing the valid types",
            "message: " + m1);

        msg.clear();
        try
        {
            dictionary d;
            d.add("alpha", 0.0);
            select("spoke", sp, d);
        }
        catch (const Foam::IOerror& e)
        {
            msg = e.message();
        }
        check(msg.find("'alpha'") != std::string::npos,
            "spoke alpha = 0: FatalIOError naming 'alpha'",
            "message: " + msg);

        // Other entries, so that each validation can be seen to fire
        const char* bad[][2] =
            {{"beta", "95"}, {"radius", "-1"}, {"alpha", "91"}};
        for (auto& b : bad)
        {
            msg.clear();
            try
            {
                dictionary d;
                d.add(word(b[0]), std::stod(b[1]));
                select("spoke", sp, d);
            }
            catch (const Foam::IOerror& e)
            {
                msg = e.message();
            }
            check(msg.find(std::string("'") + b[0] + "'")
                != std::string::npos,
                std::string("spoke ") + b[0] + " = " + b[1]
              + ": FatalIOError naming it", "message: " + msg);
        }

        msg.clear();
        try
        {
            dictionary d;
            d.add("wallCover", "sometimes");
            select("spoke", sp, d);
        }
        catch (const Foam::IOerror& e)
        {
            msg = e.message();
        }
        check(msg.find("'wallCover'") != std::string::npos
            && msg.find("solid") != std::string::npos
            && msg.find("spheres") != std::string::npos,
            "spoke wallCover sometimes: FatalIOError naming it and the"
            " valid choices", "message: " + msg);

        msg.clear();
        try
        {
            dictionary d;
            d.add("beta", 1.5);
            select("numberDensity", sp, d);
        }
        catch (const Foam::IOerror& e)
        {
            msg = e.message();
        }
        check(msg.find("'beta'") != std::string::npos,
            "numberDensity beta = 1.5: FatalIOError naming 'beta'",
            "message: " + msg);
    }

    sparseChecks(make3D(0.01), "3D");
    sparseChecks(make2D(0.01), "2D");

    std::printf("%s: %d check(s) failed\n",
        nFailed() ? "FAILED" : "ALL PASSED", nFailed());
    return exitStatus();
}


// ************************************************************************* //
