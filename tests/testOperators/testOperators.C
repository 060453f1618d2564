/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Application
    testOperators

Description
    Checks the Taylor least-squares operators (paper Eqs. 7-11) and the
    particle density (Eqs. 4-6):
      - on jittered particle sets (jitter up to 0.2 L0), gradient and
        Laplacian of quadratic fields are exact to round-off at interior
        particles, 3D and 2D;
      - for a smooth non-polynomial field the error falls with L0 at the
        expected order (gradient 2, Laplacian 1 on irregular sets);
      - on the undisturbed lattice the interior density equals rho0 to 1e-10.

\*---------------------------------------------------------------------------*/

#include "taylorOperators.H"
#include "densityWeight.H"
#include "cellLinkedList.H"
#include "Random.H"
#include "IOstreams.H"
#include "clock.H"
#include "cpmTestHarness.H"

using namespace Foam;
using namespace Foam::cpm;
using namespace Foam::cpm::test;

struct particleSet
{
    vectorField x;
    labelList kind;
    boolList interior;
};

//- Lattice block of n points per side, spacing L0, jitter up to jit*L0;
//  interior = at least r_e + L0 away from the block boundary
static particleSet makeSet(const spaceInfo& sp, label n, scalar L0, scalar jit, scalar re, label seed)
{
    Random rnd(seed);
    particleSet s;
    const label nz = sp.twoD() ? 1 : n;
    DynamicList<vector> x;
    DynamicList<bool> in;
    const scalar ext = (n - 1)*L0;
    const scalar margin = re + L0;
    for (label k = 0; k < nz; ++k)
    for (label j = 0; j < n; ++j)
    for (label i = 0; i < n; ++i)
    {
        vector p(Zero);
        if (sp.twoD())
        {
            p[sp.c0] = i*L0;
            p[sp.c1] = j*L0;
        }
        else
        {
            p = vector(i*L0, j*L0, k*L0);
        }
        vector d;
        do
        {
            d = vector(rnd.sample01<scalar>(), rnd.sample01<scalar>(), rnd.sample01<scalar>());
            d = 2*d - vector::one;
            d = sp.project(d);
        } while (mag(d) > 1);
        p += jit*L0*d;
        bool inner = true;
        for (direction c = 0; c < 3; ++c)
        {
            if (sp.twoD() && c == sp.normal) continue;
            if (p[c] < margin || p[c] > ext - margin) inner = false;
        }
        x.append(p);
        in.append(inner);
    }
    s.x.transfer(x);
    s.kind.setSize(s.x.size(), label(FLUID));
    s.interior.setSize(s.x.size());
    forAll(in, i) s.interior[i] = in[i];
    return s;
}

// Quadratic f = a + b.x + x.C.x (C symmetric)
struct quadratic
{
    scalar a; vector b; symmTensor C;
    scalar operator()(const vector& x) const { return a + (b & x) + (x & (C & x)); }
    vector grad(const vector& x) const { return b + 2*(C & x); }
    scalar lap(const spaceInfo& sp) const
    {
        if (sp.twoD()) return 2*(C.component(sp.c0 == 0 ? symmTensor::XX : symmTensor::YY)
            + C.component(sp.c1 == 2 ? symmTensor::ZZ : symmTensor::YY));
        return 2*tr(C);
    }
};

static void quadraticTest(const spaceInfo& sp, const word& tag)
{
    const scalar L0 = 0.01;
    const scalar re = 2.1*L0;
    spaceInfo s(sp); s.L0 = L0;
    particleSet ps = makeSet(s, s.twoD() ? 24 : 12, L0, 0.2, re, 7);

    cellLinkedList cll(s);
    neighbourList nbr;
    cll.build(ps.x, re, nbr);

    dictionary d; dictionary od; od.add("gradientShift", word("none")); d.add("operators", od);
    taylorOperators ops(s, re, d);
    ops.update(ps.x, ps.kind, nbr);

    quadratic q{1.3, vector(0.7, -1.1, 2.3), symmTensor(3.1, -0.4, 0.9, -1.7, 0.25, 2.2)};
    if (s.twoD())
    {
        // In-plane field only
        q.b[s.normal] = 0;
        q.C = symmTensor(3.1, 0, 0.9, 0, 0, 2.2);
        if (s.normal != 1) FatalErrorInFunction << "test assumes normal y" << exit(FatalError);
    }

    scalarField f(ps.x.size());
    forAll(f, i) f[i] = q(ps.x[i]);

    scalar gErr = 0, lErr = 0, gScale = 0;
    label nInt = 0, nFull = 0;
    forAll(f, i)
    {
        if (!ps.interior[i]) continue;
        ++nInt;
        if (ops.stencil(i) == taylorOperators::FULL) ++nFull;
        const vector g = ops.grad(i, nbr, f);
        const scalar l = ops.laplacian(i, nbr, f);
        gErr = max(gErr, mag(g - q.grad(ps.x[i])));
        gScale = max(gScale, mag(q.grad(ps.x[i])));
        lErr = max(lErr, mag(l - q.lap(s)));
    }
    const scalar relG = gErr/gScale, relL = lErr/mag(q.lap(s));
    scalar sumL = 0;
    forAll(f, i)
    {
        if (!ps.interior[i]) continue;
        scalar s1 = 0;
        for (label k = nbr.begin(i); k < nbr.end(i); ++k) s1 += ops.lapCoeff()[k];
        sumL += s1;
    }
    Info<< "INFO: " << tag << " mean sum_j d_ij x L0^2/(2 nDims) = "
        << sumL/max(nInt, 1)*L0*L0/(2*s.nDims) << nl;
    check(nInt > 0 && nFull == nInt, tag + ": full second-order stencil at all interior particles",
        fmt("%g interior, %g full", nInt, nFull));
    check(relG < 1e-9, tag + ": gradient of a quadratic exact (jitter 0.2 L0)", fmt("max rel err %.2e", relG));
    check(relL < 1e-9, tag + ": Laplacian of a quadratic exact (jitter 0.2 L0)", fmt("max rel err %.2e", relL));
}

// Smooth field f = sin(2x) cos(3y) exp(z) (2D: sin(2x) exp(z)... in plane)
static scalar fSmooth(const spaceInfo& s, const vector& x)
{
    if (s.twoD()) return std::sin(2*x[s.c0])*std::cos(3*x[s.c1]);
    return std::sin(2*x.x())*std::cos(3*x.y())*std::exp(x.z());
}
static vector gSmooth(const spaceInfo& s, const vector& x)
{
    if (s.twoD())
    {
        vector g(Zero);
        g[s.c0] = 2*std::cos(2*x[s.c0])*std::cos(3*x[s.c1]);
        g[s.c1] = -3*std::sin(2*x[s.c0])*std::sin(3*x[s.c1]);
        return g;
    }
    const scalar e = std::exp(x.z());
    return vector
    (
        2*std::cos(2*x.x())*std::cos(3*x.y())*e,
        -3*std::sin(2*x.x())*std::sin(3*x.y())*e,
        std::sin(2*x.x())*std::cos(3*x.y())*e
    );
}
static scalar lSmooth(const spaceInfo& s, const vector& x)
{
    if (s.twoD()) return -13*fSmooth(s, x);
    return (-4 - 9 + 1)*fSmooth(s, x);
}

static void convergenceTest(const spaceInfo& sp, const word& tag)
{
    const scalar side = 1.0;
    scalarList gE, lE, hs;
    for (const label n : {11, 21, 41})
    {
        const scalar L0 = side/(n - 1);
        const scalar re = 2.1*L0;
        spaceInfo s(sp); s.L0 = L0;
        particleSet ps = makeSet(s, (s.twoD() ? 4*n : n), L0, 0.2, re, 11);
        cellLinkedList cll(s);
        neighbourList nbr;
        cll.build(ps.x, re, nbr);
        dictionary d; dictionary od; od.add("gradientShift", word("none")); d.add("operators", od);
        taylorOperators ops(s, re, d);
        ops.update(ps.x, ps.kind, nbr);

        scalarField f(ps.x.size());
        forAll(f, i) f[i] = fSmooth(s, ps.x[i]);
        scalar g2 = 0, l2 = 0; label m = 0;
        forAll(f, i)
        {
            if (!ps.interior[i]) continue;
            g2 += magSqr(ops.grad(i, nbr, f) - gSmooth(s, ps.x[i]));
            l2 += sqr(ops.laplacian(i, nbr, f) - lSmooth(s, ps.x[i]));
            ++m;
        }
        gE.append(std::sqrt(g2/m));
        lE.append(std::sqrt(l2/m));
        hs.append(L0);
    }
    const label k = gE.size() - 1;
    const scalar og = std::log(gE[k-1]/gE[k])/std::log(hs[k-1]/hs[k]);
    const scalar ol = std::log(lE[k-1]/lE[k])/std::log(hs[k-1]/hs[k]);
    check(og > 1.7, tag + ": gradient error of a smooth field falls at second order",
        fmt("rms err %.2e -> %.2e, order %.2f", gE[0], gE[k], og));
    check(ol > 0.8 && lE[k] < lE[0], tag + ": Laplacian error of a smooth field falls at (at least) first order",
        fmt("rms err %.2e -> %.2e, order %.2f", lE[0], lE[k], ol));
}

static void densityTest(const spaceInfo& sp, const word& tag)
{
    const scalar L0 = 0.02, re = 2.1*L0, rho0 = 998.2;
    spaceInfo s(sp); s.L0 = L0;
    particleSet ps = makeSet(s, s.twoD() ? 20 : 10, L0, 0.0, re, 3);
    cellLinkedList cll(s);
    neighbourList nbr;
    cll.build(ps.x, re, nbr);
    densityWeight w(re, s.nDims, dictionary());
    const scalar m = rho0/w.latticeSum(L0, s.nDims);
    scalarField rho;
    w.density(ps.x, nbr, m, rho);
    scalar err = 0; label nInt = 0;
    forAll(rho, i)
    {
        if (!ps.interior[i]) continue;
        err = max(err, mag(rho[i] - rho0)/rho0);
        ++nInt;
    }
    check(nInt > 0 && err < 1e-10, tag + ": interior density on the undisturbed lattice equals rho0",
        fmt("%g interior, max rel err %.2e", nInt, err));

    // Continuity of Eq. (5) at r_c
    const scalar a = w(w.rc()*(1 - 1e-9)), b = w(w.rc());
    check(mag(a - b)/b < 2e-3, tag + ": weight function continuous at r_c",
        fmt("jump %.2e", mag(a - b)/b));
}


//- Spray: a surface particle of a lattice block gets the linear fit, a
//  droplet of nDims + 1 particles (fewer neighbours than
//  minLinearFitNeighbours) none, unless the threshold is lowered to the
//  fit's unknowns
static void sprayTest(const spaceInfo& sp, const word& tag)
{
    const scalar L0 = 0.01;
    const scalar re = 2.1*L0;
    spaceInfo s(sp); s.L0 = L0;
    const label nSide = s.twoD() ? 10 : 6;
    particleSet ps = makeSet(s, nSide, L0, 0.0, re, 3);
    const label nBlock = ps.x.size();

    // Droplet far from the block: a corner of nDims + 1 particles, each
    // with nDims neighbours (the linear fit determined, nothing to spare)
    const vector o(1, 1, 1);
    ps.x.append(o);
    for (direction c = 0; c < 3; ++c)
    {
        if (s.twoD() && c == s.normal) continue;
        vector e(Zero); e[c] = L0;
        ps.x.append(o + e);
    }
    ps.kind.setSize(ps.x.size(), label(FLUID));

    cellLinkedList cll(s);
    neighbourList nbr;
    cll.build(ps.x, re, nbr);

    // Block surface particle: on the top face (c1 = z largest), 2 L0 in
    // from the side faces
    label iSurf = -1;
    for (label i = 0; i < nBlock; ++i)
    {
        const vector& p = ps.x[i];
        bool ok = mag(p.z() - (nSide - 1)*L0) < 1e-12 && mag(p.x() - 2*L0) < 1e-12;
        if (!s.twoD()) ok = ok && mag(p.y() - 2*L0) < 1e-12;
        if (ok) iSurf = i;
    }
    boolList isFree(ps.x.size(), false);
    for (label i = nBlock; i < ps.x.size(); ++i) isFree[i] = true;
    if (iSurf >= 0) isFree[iSurf] = true;

    // A linear field with every in-space component: the fit reproduces it
    // exactly where it is made
    vector b(2.0, -3.0, 5.0);
    if (s.twoD()) b[s.normal] = 0;
    scalarField f(ps.x.size());
    forAll(f, i) f[i] = b & ps.x[i];

    for (const label minN : {-1, s.nDims})
    {
        dictionary d; dictionary od;
        od.add("gradientShift", word("none"));
        if (minN > 0) od.add("minLinearFitNeighbours", minN);
        d.add("operators", od);
        taylorOperators ops(s, re, d);
        ops.update(ps.x, ps.kind, nbr, &isFree);

        const word how(minN > 0 ? "minLinearFitNeighbours " + Foam::name(minN) : word("default"));
        label nDropNone = 0, nDropFirst = 0;
        scalar dropErr = 0;
        for (label i = nBlock; i < ps.x.size(); ++i)
        {
            if (ops.stencil(i) == taylorOperators::NONE) ++nDropNone;
            if (ops.stencil(i) == taylorOperators::FIRST) ++nDropFirst;
            dropErr = max(dropErr, mag(ops.grad(i, nbr, f) - (ops.stencil(i) == taylorOperators::NONE ? vector::zero : b)));
        }
        const label nDrop = ps.x.size() - nBlock;
        const vector gS = iSurf >= 0 ? ops.grad(iSurf, nbr, f) : vector(GREAT, 0, 0);
        check(iSurf >= 0 && ops.stencil(iSurf) == taylorOperators::FIRST && mag(gS - b) < 1e-9*mag(b),
            tag + ", " + how + ": block surface particle gets the exact linear gradient",
            fmt("%g neighbours, error %.2e", iSurf >= 0 ? nbr.count(iSurf) : -1, mag(gS - b)));
        if (minN < 0)
        {
            check(nDropNone == nDrop && dropErr == 0,
                tag + ", default: droplet particles get no gradient (ballistic)",
                fmt("%g of %g none, largest gradient %.2e", nDropNone, nDrop, dropErr));
        }
        else
        {
            check(nDropFirst == nDrop && dropErr < 1e-9*mag(b),
                tag + ", " + how + ": droplet particles get the linear fit",
                fmt("%g of %g first-order, error %.2e", nDropFirst, nDrop, dropErr));
        }
    }
}

// gradientShift minNeighbourEverywhere is the paper's Eq. (9), kept to
// compare with the paper: on a hydrostatic field (linear, so every fit is
// exact) it is exact where the stencil is symmetric (sum_j a_ij = 0) and
// adds (p_i - min p_j) sum_j a_ij where it is one-sided, next to the free
// surface: why the default is none
static void gradientShiftTest()
{
    spaceInfo s; s.nDims = 3;
    const scalar L0 = 0.01, re = 2.1*L0, rhoG = 9810;
    s.L0 = L0;
    const particleSet ps = makeSet(s, 10, L0, 0, re, 1);
    cellLinkedList cll(s);
    neighbourList nbr;
    cll.build(ps.x, re, nbr);
    scalar zTop = -GREAT;
    for (const vector& p : ps.x) zTop = max(zTop, p.z());
    scalarField p(ps.x.size());
    forAll(p, i) p[i] = rhoG*(zTop - ps.x[i].z());
    const vector exact(0, 0, -rhoG);

    for (const word shift : {"none", "minNeighbourEverywhere"})
    {
        dictionary d; dictionary od;
        od.add("gradientShift", shift);
        d.add("operators", od);
        taylorOperators ops(s, re, d);
        ops.update(ps.x, ps.kind, nbr);

        scalar errInt = 0, errTop = 0;
        forAll(p, i)
        {
            const scalar e = mag(ops.grad(i, nbr, p) - exact)/rhoG;
            if (ps.interior[i]) errInt = max(errInt, e);
            // one spacing below the top (the surface layer's p_i is its
            // minimum: no shift there), away from the side faces
            const point& x = ps.x[i];
            if
            (
                mag(x.z() - (zTop - L0)) < 1e-9 && x.x() > 3*L0
             && x.x() < 6*L0 && x.y() > 3*L0 && x.y() < 6*L0
            )
            {
                errTop = max(errTop, e);
            }
        }
        if (shift == "none")
        {
            check(errInt < 1e-9 && errTop < 1e-9,
                "gradientShift none: hydrostatic gradient exact in the interior"
                " and one spacing below the surface",
                fmt("max error %.1e / %.1e rho g", errInt, errTop));
        }
        else
        {
            check(errInt < 1e-9 && errTop > 0.01,
                "gradientShift minNeighbourEverywhere (the paper's Eq. 9): exact"
                " in the interior, a spurious force one spacing below the"
                " surface (one-sided stencil)",
                fmt("max error %.1e / %.3f rho g", errInt, errTop));
        }
    }
}


int main(int argc, char* argv[])
{
    spaceInfo s3; s3.nDims = 3;
    spaceInfo s2; s2.nDims = 2; s2.normal = 1; s2.c0 = 0; s2.c1 = 2;

    quadraticTest(s3, "3D");
    quadraticTest(s2, "2D");
    convergenceTest(s3, "3D");
    convergenceTest(s2, "2D");
    densityTest(s3, "3D");
    densityTest(s2, "2D");
    sprayTest(s3, "3D");
    sprayTest(s2, "2D");
    gradientShiftTest();

    return summary("testOperators");
}
