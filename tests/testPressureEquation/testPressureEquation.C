/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Application
    testPressureEquation

Description
    Manufactured solution of the pressure Poisson equation: in a jittered
    particle box whose outer layer is Dirichlet (the particles sit on the
    zero set of p_exact = sin(pi x) sin(pi y) sin(pi z), like free-surface
    particles with p = 0), the assembled Taylor-Laplacian system with the
    source lap p_exact is solved by GMRES + ILU0; the error must fall as L0
    falls (3D and 2D). Also: the hydrostatic field is reproduced exactly
    by the wall rows (generalised wall pressure) in a box of fluid
    over a wall. And the two pressure sources on a compressed lattice:
    pressureSource density is the paper's Eq. (3), b = rho* dt^-2 (rho0 -
    rho*)/rho0, exactly; the incremental source with densityRelaxation 1
    equals it to first order in the compression; for an error the step
    did not make (rho* = rho^n != rho0) the default asks densityRelaxation
    (0.1) of what Eq. (3) asks, which Eq. (3) asks again every step (the
    ringing at impacts, docs/impacts.md).

\*---------------------------------------------------------------------------*/

#include "pressureEquation.H"
#include "cellLinkedList.H"
#include "mathematicalConstants.H"
#include "Random.H"
#include "IOstreams.H"
#include "cpmTestHarness.H"
#include "pressureSource.H"
#include "IStringStream.H"

using namespace Foam;
using namespace Foam::cpm;
using namespace Foam::cpm::test;

static autoPtr<cpmLinearSolver> gmres()
{
    dictionary d;
    d.add("solver", word("GMRES"));
    d.add("preconditioner", word("ILU0"));
    d.add("tolerance", 1e-12);
    d.add("maxIter", 2000);
    return cpmLinearSolver::New("p", d);
}

//- Max error of the manufactured solution on an (n+1)^D box of side 1
static scalar manufactured(const spaceInfo& sp0, const label n, label& nRows)
{
    const scalar pi = constant::mathematical::pi;
    spaceInfo s(sp0);
    s.L0 = 1.0/n;
    const scalar re = 2.1*s.L0;
    Random rnd(5);

    DynamicList<vector> xs;
    DynamicList<bool> dir;
    const label nz = s.twoD() ? 0 : n;
    for (label k = 0; k <= nz; ++k)
    for (label j = 0; j <= n; ++j)
    for (label i = 0; i <= n; ++i)
    {
        const bool boundary = i == 0 || i == n || j == 0 || j == n
            || (!s.twoD() && (k == 0 || k == n));
        vector p(Zero);
        p[s.twoD() ? s.c0 : 0] = i*s.L0;
        p[s.twoD() ? s.c1 : 1] = j*s.L0;
        if (!s.twoD()) p[2] = k*s.L0;
        if (!boundary)
        {
            vector d(rnd.sample01<scalar>(), rnd.sample01<scalar>(), rnd.sample01<scalar>());
            p += 0.2*s.L0*s.project(2*d - vector::one)/std::sqrt(3.0);
        }
        xs.append(p);
        dir.append(boundary);
    }
    vectorField x(xs);
    const label N = x.size();
    labelList kind(N, label(FLUID));
    boolList isFree(N);
    forAll(dir, i) isFree[i] = dir[i];

    auto pEx = [&](const vector& p)
    {
        scalar v = std::sin(pi*p[s.twoD() ? s.c0 : 0])*std::sin(pi*p[s.twoD() ? s.c1 : 1]);
        if (!s.twoD()) v *= std::sin(pi*p[2]);
        return v;
    };
    const scalar lapFactor = -(s.twoD() ? 2 : 3)*pi*pi;

    cellLinkedList cll(s);
    neighbourList nbr;
    cll.build(x, re, nbr);
    dictionary d;
    taylorOperators ops(s, re, d);
    ops.update(x, kind, nbr);
    densityWeight w(re, s.nDims, d);

    scalarField source(N);
    forAll(x, i) source[i] = lapFactor*pEx(x[i]);

    pressureEquation ppe(s, pressureEquation::wallExtrapolation::wallAcceleration);
    ppe.assemble(x, kind, isFree, nbr, ops, w, source, 1000, Zero, vectorField(N, Zero), vectorField());
    nRows = ppe.nRows();

    scalarField p(N, Zero);
    autoPtr<cpmLinearSolver> solver(gmres());
    ppe.solve(solver(), p);

    scalar err = 0;
    forAll(x, i) err = max(err, mag(p[i] - pEx(x[i])));
    return err;
}

static void manufacturedTest(const spaceInfo& s, const word& tag, const labelList& ns)
{
    scalarList e(ns.size());
    label rows = 0;
    forAll(ns, k) e[k] = manufactured(s, ns[k], rows);
    const label k = ns.size() - 1;
    const scalar order = std::log(e[k-1]/e[k])/std::log(scalar(ns[k])/ns[k-1]);
    check
    (
        e[k] < e[0] && order > 0.8 && e[k] < 0.02,
        tag + ": PPE manufactured solution converges as L0 falls",
        fmt("max err %.2e (L0 = 1/%g) -> %.2e (L0 = 1/%g)", e[0], ns[0], e[k], ns[k])
        + fmt(", order %.2f, %g rows", order, rows)
    );
}

//- Fluid block over 2 wall layers at rest: the wall rows must reproduce
//  the hydrostatic pressure, and the fluid rows with a zero source too
static void hydrostaticWallTest()
{
    spaceInfo s; s.nDims = 3; s.L0 = 0.01;
    const scalar re = 2.1*s.L0, rho0 = 1000, gz = 9.81;
    const label n = 10, h = 12;
    DynamicList<vector> xs; DynamicList<label> ks; DynamicList<bool> fr;
    // fluid first
    for (label k = 0; k < h; ++k)
    for (label j = 0; j < n; ++j)
    for (label i = 0; i < n; ++i)
    {
        xs.append(vector((i + 0.5)*s.L0, (j + 0.5)*s.L0, (k + 0.5)*s.L0));
        ks.append(FLUID);
        // lateral faces and top are free (Dirichlet p exact via source=0?)
        fr.append(k == h - 1);
    }
    // Two wall layers under and around the block (a tank), up to 2 layers
    // above the liquid
    for (label k = -2; k < h + 2; ++k)
    for (label j = -2; j < n + 2; ++j)
    for (label i = -2; i < n + 2; ++i)
    {
        const bool inside = i >= 0 && i < n && j >= 0 && j < n && k >= 0;
        if (inside) continue;
        xs.append(vector((i + 0.5)*s.L0, (j + 0.5)*s.L0, (k + 0.5)*s.L0));
        ks.append(WALL);
        fr.append(false);
    }
    vectorField x(xs); labelList kind(ks); boolList isFree(fr.size());
    forAll(fr, i) isFree[i] = fr[i];
    const label N = x.size();
    const scalar zTop = (h - 0.5)*s.L0;

    cellLinkedList cll(s); neighbourList nbr; cll.build(x, re, nbr);
    dictionary d;
    taylorOperators ops(s, re, d); ops.update(x, kind, nbr);
    densityWeight w(re, 3, d);

    // The hydrostatic field has zero Laplacian: zero source
    scalarField source(N, Zero);
    pressureEquation ppe(s, pressureEquation::wallExtrapolation::wallAcceleration);
    ppe.assemble(x, kind, isFree, nbr, ops, w, source, rho0, vector(0, 0, -gz), vectorField(N, Zero), vectorField());
    scalarField p(N, Zero);
    autoPtr<cpmLinearSolver> solver(gmres());
    solverPerformance perf = ppe.solve(solver(), p);

    scalar err = 0; scalar pMax = rho0*gz*zTop;
    forAll(x, i)
    {
        if (kind[i] != FLUID) continue;
        err = max(err, mag(p[i] - rho0*gz*(zTop - x[i].z())));
    }
    check
    (
        perf.converged() && err/pMax < 1e-6,
        "3D: a tank at rest (wall rows implicit) gives the hydrostatic"
        " pressure at every fluid particle",
        fmt("max err %.2e Pa of %.1f Pa (rel %.1e)", err, pMax, err/pMax)
    );
}

//- A tank filled to the ceiling: no free surface particle, so the block is
//  pinned at its highest fluid particle against gravity (g along -ax); the
//  pressure is then hydrostatic from there and the solve converges
static void shutInTest(const direction ax)
{
    spaceInfo s; s.nDims = 3; s.L0 = 0.01;
    const scalar re = 2.1*s.L0, rho0 = 1000, gz = 9.81;
    const label n = 6, h = 8;
    const direction a1 = (ax + 1) % 3, a2 = (ax + 2) % 3;
    auto at = [&](label i, label j, label k)
    {
        vector v;
        v[a1] = (i + 0.5)*s.L0; v[a2] = (j + 0.5)*s.L0; v[ax] = (k + 0.5)*s.L0;
        return v;
    };
    DynamicList<vector> xs; DynamicList<label> ks;
    for (label k = 0; k < h; ++k)
    for (label j = 0; j < n; ++j)
    for (label i = 0; i < n; ++i)
    {
        xs.append(at(i, j, k));
        ks.append(FLUID);
    }
    for (label k = -2; k < h + 2; ++k)
    for (label j = -2; j < n + 2; ++j)
    for (label i = -2; i < n + 2; ++i)
    {
        if (i >= 0 && i < n && j >= 0 && j < n && k >= 0 && k < h) continue;
        xs.append(at(i, j, k));
        ks.append(WALL);
    }
    vectorField x(xs); labelList kind(ks);
    const label N = x.size();
    boolList isFree(N, false);
    cellLinkedList cll(s); neighbourList nbr; cll.build(x, re, nbr);
    dictionary d;
    taylorOperators ops(s, re, d); ops.update(x, kind, nbr);
    densityWeight w(re, 3, d);
    pressureEquation ppe(s, pressureEquation::wallExtrapolation::wallAcceleration);
    vector g(Zero);
    g[ax] = -gz;
    ppe.assemble(x, kind, isFree, nbr, ops, w, scalarField(N, Zero), rho0,
        g, vectorField(N, Zero), vectorField());
    scalarField p(N, Zero);
    autoPtr<cpmLinearSolver> solver(gmres());
    solverPerformance perf = ppe.solve(solver(), p);
    const scalar zTop = (h - 0.5)*s.L0;
    scalar err = 0;
    forAll(x, i)
    {
        if (kind[i] == FLUID) err = max(err, mag(p[i] - rho0*gz*(zTop - x[i][ax])));
    }
    check
    (
        ppe.nPinned() == 1 && perf.converged() && err < 1e-6*rho0*gz*zTop,
        std::string("3D: a tank filled to the ceiling (no free surface) is pinned and solves, gravity along -")
      + vector::componentNames[ax],
        fmt("%g block pinned, converged %g, max err vs hydrostatic from the top %.1e Pa", ppe.nPinned(), perf.converged(), err)
    );
}

static void sourcesTest()
{
    spaceInfo s; s.nDims = 3; s.L0 = 0.01;
    const scalar re = 2.1*s.L0, rho0 = 1000, dt = 1e-3;
    const label m = 9;
    vectorField x0(m*m*m);
    label k = 0;
    for (label i = 0; i < m; ++i)
    for (label j = 0; j < m; ++j)
    for (label l = 0; l < m; ++l)
    {
        x0[k++] = s.L0*point(i, j, l);
    }
    const label centre = (m*m*m)/2;
    const point c(x0[centre]);
    auto scaled = [&](const scalar f)
    {
        vectorField y(x0);
        for (point& p : y) p = c + f*(p - c);
        return y;
    };

    // The lattice mass that makes the undisturbed interior rho0
    const dictionary empty;
    densityWeight w(re, 3, empty);
    cellLinkedList cll(s);
    neighbourList nbr;
    cll.build(x0, re, nbr);
    scalarField rho;
    w.density(x0, nbr, 1, rho);
    const scalar mass = rho0/rho[centre];

    // x^n compressed by 1 %, x* by 0.5 % more (neighbours of x*)
    const vectorField xN(scaled(0.99)), xStar(scaled(0.99*0.995));
    cll.build(xStar, re, nbr);
    scalarField rhoStar;
    w.density(xStar, nbr, mass, rhoStar);

    auto source = [&](const std::string& text, const vectorField& xOld)
    {
        IStringStream is(text);
        const dictionary d(is);
        autoPtr<pressureSource> src(pressureSource::New(d));
        src->storeOldDensity(xOld, nbr, w, mass);
        scalarField b;
        src->source(rhoStar, rho0, dt, b);
        return b;
    };
    const scalarField bEq3(source("pressureSource density;", xN));
    const scalarField bInc1
    (
        source("pressureSource incremental; densityRelaxation 1;", xN)
    );
    const scalarField bPersist
    (
        source("pressureSource incremental;", xStar)
    );

    scalar dEq3 = 0, dInc = 0, dRatio = 0;
    const scalar rs = rhoStar[centre];
    const scalar eq3 = rs/(dt*dt)*(rho0 - rs)/rho0;
    dEq3 = mag(bEq3[centre] - eq3)/mag(eq3);
    dInc = mag(bInc1[centre] - bEq3[centre])/mag(bEq3[centre]);
    dRatio = mag(bPersist[centre]/bEq3[centre] - 0.1);
    const scalar compression = (rs - rho0)/rho0;
    check(dEq3 < 1e-14,
        "pressureSource density is Eq. (3), rho*/dt^2 (rho0 - rho*)/rho0",
        fmt("relative difference %.1e at the centre, rho*/rho0 - 1 = ", dEq3)
      + fmt("%.4f", compression));
    check(dInc < 2*mag(compression),
        "pressureSource incremental, densityRelaxation 1, = Eq. (3) to first"
        " order in the compression",
        fmt("relative difference %.4f (compression %.4f)", dInc, compression));
    check(dRatio < 1e-12 && bEq3[centre] < 0,
        "an error the step did not make (rho* = rho^n): the default source"
        " asks densityRelaxation 0.1 of Eq. (3)'s",
        fmt("ratio %.12f", bPersist[centre]/bEq3[centre]));
}


int main(int argc, char* argv[])
{
    spaceInfo s3; s3.nDims = 3;
    spaceInfo s2; s2.nDims = 2; s2.normal = 1; s2.c0 = 0; s2.c1 = 2;
    manufacturedTest(s3, "3D", labelList({8, 12, 16}));
    manufacturedTest(s2, "2D", labelList({16, 32, 64}));
    hydrostaticWallTest();
    shutInTest(2);
    shutInTest(0);
    sourcesTest();
    return summary("testPressureEquation");
}
