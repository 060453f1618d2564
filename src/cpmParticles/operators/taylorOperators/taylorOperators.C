/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "taylorOperators.H"
#include <Eigen/Dense>

// * * * * * * * * * * * * * * * Static Member Data  * * * * * * * * * * * * //

const Foam::Enum<Foam::cpm::taylorOperators::shiftType>
Foam::cpm::taylorOperators::shiftTypeNames
({
    { shiftType::minNeighbourEverywhere, "minNeighbourEverywhere" },
    { shiftType::none, "none" },
});



// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

namespace
{

//- Taylor basis of one offset (h, k, l scaled by r_e). 3D order: h k l,
//  h^2/2 k^2/2 l^2/2, hk hl kl; 2D: h k, h^2/2 k^2/2, hk. The first nDims
//  terms are the gradient, the next nDims the second derivatives whose sum
//  is the Laplacian; cross terms come last so that dropping them is a
//  truncation of the same vector.
template<int N>
inline void basis
(
    const Foam::scalar* d,      // offsets, nDims of them
    const int nDims,
    Eigen::Matrix<double, N, 1>& P
)
{
    if (nDims == 3)
    {
        const double h = d[0], k = d[1], l = d[2];
        double full[9] =
            {h, k, l, 0.5*h*h, 0.5*k*k, 0.5*l*l, h*k, h*l, k*l};
        for (int s = 0; s < N; ++s) P(s) = full[s];
    }
    else
    {
        const double h = d[0], k = d[1];
        double full[5] = {h, k, 0.5*h*h, 0.5*k*k, h*k};
        // N is at most 5 in 2D (the 3D instantiations never get here)
        for (int s = 0; s < N && s < 5; ++s) P(s) = full[s];
    }
}

} // End anonymous namespace


template<int N>
bool Foam::cpm::taylorOperators::fit
(
    const label i,
    const vectorField& x,
    const neighbourList& nbr,
    const level lev
)
{
    typedef Eigen::Matrix<double, N, N> MatN;
    typedef Eigen::Matrix<double, N, 1> VecN;

    const int nD = space_.nDims;
    const label b = nbr.begin(i), e = nbr.end(i);
    if (e - b < N)
    {
        return false;
    }

    const scalar invRe = 1.0/re_;
    const vector& xi = x[i];

    auto offsets = [&](const label j, scalar d[3], scalar& w2)
    {
        const vector r((x[j] - xi)*invRe);
        if (nD == 3)
        {
            d[0] = r.x(); d[1] = r.y(); d[2] = r.z();
        }
        else
        {
            d[0] = r[space_.c0]; d[1] = r[space_.c1];
        }
        // Inverse-distance weight, squared (Eq. 9-11)
        const scalar r2 = d[0]*d[0] + d[1]*d[1] + (nD == 3 ? d[2]*d[2] : 0);
        w2 = 1.0/max(r2, 1e-12);
    };

    MatN M(MatN::Zero());
    VecN P;
    scalar d[3];
    scalar w2;

    for (label k = b; k < e; ++k)
    {
        offsets(nbr[k], d, w2);
        basis<N>(d, nD, P);
        M.noalias() += w2*P*P.transpose();
    }

    Eigen::LLT<MatN> llt(M);
    if (llt.info() != Eigen::Success || !(llt.rcond() >= minRcond_))
    {
        return false;
    }

    const MatN Minv(llt.solve(MatN::Identity()));
    const bool lap = (lev >= REDUCED);
    const scalar invRe2 = invRe*invRe;

    for (label k = b; k < e; ++k)
    {
        offsets(nbr[k], d, w2);
        basis<N>(d, nD, P);
        const VecN c(w2*(Minv*P));

        vector g(Zero);
        if (nD == 3)
        {
            g = vector(c(0), c(1), c(2))*invRe;
        }
        else
        {
            g[space_.c0] = c(0)*invRe;
            g[space_.c1] = c(1)*invRe;
        }
        gradCoeff_[k] = g;

        scalar l = 0;
        if (lap)
        {
            for (int s = nD; s < 2*nD; ++s)
            {
                l += c(s);
            }
        }
        lapCoeff_[k] = l*invRe2;
    }

    // The pressure matrix needs a clearly negative diagonal -sum_j d_ij:
    // a stencil whose Laplacian weights nearly cancel gives a row that is
    // close to singular, and a pressure solve that "converges" to 1e16 Pa
    // (after a wall impact in the 2D dam break: docs/taylorOperators.md).
    // Such a stencil is rejected here and the next level is tried.
    if (lap)
    {
        scalar sumL = 0;
        for (label k = b; k < e; ++k)
        {
            sumL += lapCoeff_[k];
        }
        if (!(sumL >= minLapDiag_))
        {
            return false;
        }
    }

    return true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::taylorOperators::taylorOperators
(
    const spaceInfo& space,
    const scalar re,
    const dictionary& dict
)
:
    space_(space),
    re_(re),
    minRcond_(1e-6),
    minLinearNbr_(2*space.nDims),
    minLapDiag_(0),
    minLapDiagFactor_(0.1),
    shift_(shiftType::none),
    count_{0, 0, 0, 0},
    nSurfaceFirst_(0)
{
    const dictionary* dPtr = findSubDict(dict, "operators");
    if (dPtr)
    {
        checkKeywords
        (
            *dPtr,
            {
                "gradientShift", "minRcond",
                "minLinearFitNeighbours", "minLaplacianDiagonal"
            }
        );
        shift_ = readChoice
        (
            shiftTypeNames, *dPtr, "gradientShift", shiftType::none
        );
        minRcond_ = dPtr->getOrDefault<scalar>("minRcond", minRcond_);
        minLinearNbr_ = dPtr->getOrDefault<label>
        (
            "minLinearFitNeighbours", minLinearNbr_
        );
        if (minLinearNbr_ < space_.nDims)
        {
            FatalIOErrorInFunction(*dPtr)
                << "Entry 'minLinearFitNeighbours' is " << minLinearNbr_
                << ": expected >= " << space_.nDims << " (the unknowns of"
                << " the linear fit in " << space_.nDims << "D)"
                << exit(FatalIOError);
        }

        minLapDiagFactor_ =
            dPtr->getOrDefault<scalar>("minLaplacianDiagonal", 0.1);
        if (minLapDiagFactor_ < 0)
        {
            FatalIOErrorInFunction(*dPtr)
                << "Entry 'minLaplacianDiagonal' is " << minLapDiagFactor_
                << ": expected >= 0" << exit(FatalIOError);
        }

        if (minRcond_ <= 0 || minRcond_ >= 1)
        {
            FatalIOErrorInFunction(*dPtr)
                << "Entry 'minRcond' is " << minRcond_
                << ": expected 0 < minRcond < 1" << exit(FatalIOError);
        }
    }

    // In units of the 2 nDims/L0^2 of the compact lattice Laplacian
    minLapDiag_ = minLapDiagFactor_*2*space_.nDims/sqr(space_.L0);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cpm::taylorOperators::update
(
    const vectorField& x,
    const UList<label>& kind,
    const neighbourList& nbr,
    const boolList* isFree
)
{
    const label n = x.size();
    resizeWork(gradCoeff_, nbr.nPairs());
    resizeWork(lapCoeff_, nbr.nPairs());
    level_.resize(n);

    const bool threeD = (space_.nDims == 3);

    label c0 = 0, c1 = 0, c2 = 0, c3 = 0, cs = 0;

    #pragma omp parallel for schedule(dynamic, 256) reduction(+:c0,c1,c2,c3,cs)
    for (label i = 0; i < n; ++i)
    {
        level lev = NONE;
        const bool linearOk = (nbr.count(i) >= minLinearNbr_);
        if (kind[i] == FLUID && isFree && (*isFree)[i])
        {
            // Dirichlet particles need no Laplacian; a linear fit of their
            // one-sided stencil is the robust gradient (see header)
            if
            (
                linearOk
             && (threeD ? fit<3>(i, x, nbr, FIRST) : fit<2>(i, x, nbr, FIRST))
            )
            {
                lev = FIRST;
                ++cs;
            }
            else
            {
                ++c0;
            }
        }
        else if (kind[i] == FLUID)
        {
            if (threeD)
            {
                if (fit<9>(i, x, nbr, FULL)) lev = FULL;
                else if (fit<6>(i, x, nbr, REDUCED)) lev = REDUCED;
                else if (linearOk && fit<3>(i, x, nbr, FIRST)) lev = FIRST;
            }
            else
            {
                if (fit<5>(i, x, nbr, FULL)) lev = FULL;
                else if (fit<4>(i, x, nbr, REDUCED)) lev = REDUCED;
                else if (linearOk && fit<2>(i, x, nbr, FIRST)) lev = FIRST;
            }

            switch (lev)
            {
                case NONE: ++c0; break;
                case FIRST: ++c1; break;
                case REDUCED: ++c2; break;
                case FULL: ++c3; break;
            }
        }

        if (lev == NONE)
        {
            for (label k = nbr.begin(i); k < nbr.end(i); ++k)
            {
                gradCoeff_[k] = Zero;
                lapCoeff_[k] = 0;
            }
        }
        level_[i] = lev;
    }

    count_[NONE] = c0;
    count_[FIRST] = c1;
    count_[REDUCED] = c2;
    count_[FULL] = c3;
    nSurfaceFirst_ = cs;
}


void Foam::cpm::taylorOperators::writeInfo(Ostream& os) const
{
    os  << "operators: Taylor least squares, "
        << (space_.nDims == 3 ? "9x9" : "5x5") << " normal matrix (Cholesky),"
        << " r_e = " << re_/space_.L0 << " L0, gradientShift "
        << shiftTypeNames[shift_] << ", minRcond " << minRcond_
        << ", minLinearFitNeighbours " << minLinearNbr_
        << ", minLaplacianDiagonal " << minLapDiagFactor_ << nl;
}


// ************************************************************************* //
