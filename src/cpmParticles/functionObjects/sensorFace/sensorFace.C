/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "sensorFace.H"
#include "tankShape.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
namespace
{

//- Gauss-Legendre points and weights on [-1, 1] (Newton on the Legendre
//  recurrence; n is small, set up once per probe)
void gaussLegendre(const label n, scalarList& x, scalarList& w)
{
    x.setSize(n);
    w.setSize(n);
    for (label i = 0; i < n; ++i)
    {
        scalar z = std::cos(constant::mathematical::pi*(i + 0.75)/(n + 0.5));
        scalar dp = 1;
        for (label iter = 0; iter < 100; ++iter)
        {
            scalar p1 = 1, p2 = 0;
            for (label j = 1; j <= n; ++j)
            {
                const scalar p3 = p2;
                p2 = p1;
                p1 = ((2*j - 1)*z*p2 - (j - 1)*p3)/j;
            }
            dp = n*(z*p1 - p2)/(z*z - 1);
            const scalar dz = p1/dp;
            z -= dz;
            if (mag(dz) < 1e-15)
            {
                break;
            }
        }
        x[n - 1 - i] = z;
        w[n - 1 - i] = 2/((1 - z*z)*dp*dp);
    }
}

} // End anonymous namespace
} // End namespace Foam


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

void Foam::cpm::sensorFace::rule
(
    const spaceInfo& space,
    const vector& n,
    const scalar D,
    const scalar L0,
    DynamicList<vector>& offsets,
    DynamicList<scalar>& weights
)
{
    const scalar R = 0.5*D;
    const label nD = label(std::ceil(D/L0 - 1e-9));
    scalarList xg, wg;

    if (space.twoD())
    {
        vector t(Zero);
        t[space.c0] = -n[space.c1];
        t[space.c1] = n[space.c0];
        t /= mag(t);

        gaussLegendre(max(label(4), 2*nD), xg, wg);
        forAll(xg, i)
        {
            offsets.append(R*xg[i]*t);
            weights.append(0.5*wg[i]);
        }
        return;
    }

    // Tangents: the axis least aligned with n, made normal to it
    direction a = 0;
    for (direction c = 1; c < 3; ++c)
    {
        if (mag(n[c]) < mag(n[a])) a = c;
    }
    vector e(Zero);
    e[a] = 1;
    vector t1(e ^ n);
    t1 /= mag(t1);
    const vector t2(n ^ t1);

    // Rings at the Gauss points of s = (r/R)^2 in [0, 1], where dA is
    // pi R^2 ds dtheta/(2 pi): the Gauss weights are the area weights
    const label nR = max(label(2), nD);
    const label nS = 4*nR;
    gaussLegendre(nR, xg, wg);
    forAll(xg, i)
    {
        const scalar r = R*std::sqrt(0.5*(1 + xg[i]));
        const scalar wi = 0.5*wg[i]/nS;
        for (label k = 0; k < nS; ++k)
        {
            const scalar th = constant::mathematical::twoPi*(k + 0.5)/nS;
            offsets.append(r*(std::cos(th)*t1 + std::sin(th)*t2));
            weights.append(wi);
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::sensorFace::sensorFace
(
    const spaceInfo& space,
    const tankShape& tank,
    const point& centre,
    const scalar D,
    const scalar L0
)
:
    onWall_(false),
    normal_(Zero),
    points_(),
    weights_(),
    nOffWall_(0),
    maxOffWall_(0)
{
    // Is there a wall within L0? wallNormal sampled at L0; with no wall
    // the samples cancel, but only to round-off, which wallNormal may
    // return normalised: hence the test along n.
    const vector n1(tank.wallNormal(centre, L0));
    if
    (
        magSqr(n1) < 0.25
     || tank.inside(centre + L0*n1)
     || !tank.inside(centre - L0*n1)
    )
    {
        return;
    }
    onWall_ = true;

    // The face's own normal: n1 is the mean over a sphere of radius L0,
    // tilted towards any other wall within L0 (a sensor near the bottom
    // or a corner). Sample again at 0.2 L0 around the point 0.1 L0 behind
    // the face (found along n1 by bisection of the inside test), which
    // sees only that face unless another one is within 0.3 L0 (a true
    // edge: the bisector), and is off the face plane, where the inside
    // test of a direction along the face is decided by round-off.
    scalar sIn = -L0, sOut = L0;
    for (label iter = 0; iter < 50; ++iter)
    {
        const scalar sm = 0.5*(sIn + sOut);
        (tank.inside(centre + sm*n1) ? sIn : sOut) = sm;
    }
    vector n(tank.wallNormal(centre + (sOut + 0.1*L0)*n1, 0.2*L0));
    if (magSqr(n) < 0.25)
    {
        n = n1;
    }
    normal_ = n;

    DynamicList<vector> offsets;
    DynamicList<scalar> weights;
    rule(space, n, D, L0, offsets, weights);

    points_.setSize(offsets.size());
    forAll(offsets, k)
    {
        const point q(centre + offsets[k]);
        points_[k] = q;
        if (tank.inside(q + L0*n) || !tank.inside(q - L0*n))
        {
            ++nOffWall_;
            maxOffWall_ = max(maxOffWall_, mag(offsets[k]));
        }
    }
    weights_.transfer(weights);
}


// ************************************************************************* //
