/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "pointPressure.H"

#include <Eigen/Dense>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Value c0 of the least-squares fit from the leading m x m block of the
//  normal matrix; Shepard mean when the block is singular (too few or
//  collinear particles for a gradient)
template<int m>
double fitValue(const Eigen::Matrix4d& M, const Eigen::Vector4d& b)
{
    const Eigen::Matrix<double, m, m> A(M.topLeftCorner<m, m>());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, m, m>> eig
    (
        A, Eigen::EigenvaluesOnly
    );
    if (eig.eigenvalues()(0) > 1e-8*eig.eigenvalues()(m - 1))
    {
        const Eigen::Matrix<double, m, 1> c(A.ldlt().solve(b.head<m>()));
        return c(0);
    }
    return b(0)/M(0, 0);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::pointPressure::pointPressure(const cpmCaseInfo& info)
:
    info_(info)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::cpm::pointPressure::estimate
(
    const particleSearch& search,
    const point& x,
    DynamicList<label>& near,
    label& nUsed
) const
{
    const spaceInfo& space = info_.space();
    const cpmCloudFields& cloud = search.cloud();
    const vectorField& xp = cloud.positions();
    const scalarField& p = cloud.p();
    const labelField& kind = cloud.kind();
    const scalar invL0 = 1/info_.L0();

    // Components of the fit: all three in 3D, the two in-plane ones in 2D
    const label nc = space.nDims;
    const direction comp[3] =
    {
        space.twoD() ? space.c0 : direction(0),
        space.twoD() ? space.c1 : direction(1),
        direction(2)
    };

    Eigen::Matrix4d M(Eigen::Matrix4d::Zero());
    Eigen::Vector4d b(Eigen::Vector4d::Zero());
    scalar nf = 0, nw = 0;
    label count = 0;

    // The particles within r_e, in index order (the sums below do not
    // depend on the binning)
    search.query(x, info_.re(), near);

    // Wet or dry first, so that a dry point costs no wet-wall tests
    for (const label j : near)
    {
        const scalar w = info_.kernel(magSqr(space.project(xp[j] - x)));
        if (kind[j] == FLUID)
        {
            nf += w;
        }
        else
        {
            nw += w;
        }
    }
    if (nf <= 0 || info_.alpha(nf, nw) < 0.5)
    {
        nUsed = 0;
        return 0;
    }

    for (const label j : near)
    {
        // A wall particle without fluid within r_e has no wall condition
        // (no pressure equation; the solver leaves 0)
        if (kind[j] != FLUID && !search.wetWall(j)) continue;

        const vector d(space.project(xp[j] - x));
        const scalar w = info_.kernel(magSqr(d));

        Eigen::Vector4d e;
        e(0) = 1;
        for (label c = 0; c < nc; ++c)
        {
            e(c + 1) = d[comp[c]]*invL0;
        }
        for (label c = nc + 1; c < 4; ++c)
        {
            e(c) = 0;
        }
        M.noalias() += w*e*e.transpose();
        b += (w*p[j])*e;
        ++count;
    }
    nUsed = count;

    return nc == 3 ? fitValue<4>(M, b) : fitValue<3>(M, b);
}


// ************************************************************************* //
