/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "densityWeight.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::densityWeight::densityWeight
(
    const scalar re,
    const label nDims,
    const dictionary& dict
)
:
    re_(re),
    rc_(0),
    alphaD_(nDims == 3 ? 78.1336 : 55.7215),
    sigma_(nDims == 3 ? 5.34e-4 : 1.25660e-3),
    cIn_(0),
    cOut_(0),
    expFactor_(0)
{
    scalar rcByRe = 0.02;

    const dictionary* dPtr = findSubDict(dict, "densityWeight");
    if (dPtr)
    {
        checkKeywords(*dPtr, {"alphaD", "sigma", "rcByRe"});
        dPtr->readIfPresent("alphaD", alphaD_);
        dPtr->readIfPresent("sigma", sigma_);
        dPtr->readIfPresent("rcByRe", rcByRe);

        if (alphaD_ <= 0 || sigma_ <= 0 || rcByRe <= 0 || rcByRe >= 1)
        {
            FatalIOErrorInFunction(*dPtr)
                << "densityWeight: expected alphaD > 0, sigma > 0 and"
                << " 0 < rcByRe < 1, got alphaD " << alphaD_
                << ", sigma " << sigma_ << ", rcByRe " << rcByRe
                << exit(FatalIOError);
        }
    }

    rc_ = rcByRe*re_;
    expFactor_ = 4.0/(sigma_*re_*re_);

    const scalar pi = constant::mathematical::pi;
    if (nDims == 3)
    {
        cIn_ = 6*alphaD_/(re_*re_*re_);
        cOut_ = 3.0/(2*pi*re_*re_*re_);
    }
    else
    {
        cIn_ = alphaD_/(re_*re_);
        cOut_ = 1.0/(pi*re_*re_);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::cpm::densityWeight::latticeSum
(
    const scalar L0,
    const label nDims
) const
{
    const label n = label(re_/L0) + 1;
    const label nz = (nDims == 3 ? n : 0);
    scalar s = 0;
    for (label i = -n; i <= n; ++i)
    {
        for (label j = -n; j <= n; ++j)
        {
            for (label k = -nz; k <= nz; ++k)
            {
                s += operator()(L0*std::sqrt(scalar(i*i + j*j + k*k)));
            }
        }
    }
    return s;
}


void Foam::cpm::densityWeight::density
(
    const vectorField& x,
    const neighbourList& nbr,
    const scalar mass,
    scalarField& rho
) const
{
    const label n = x.size();
    rho.resize(n);
    const scalar w0 = operator()(0);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        scalar s = w0;
        for (label k = nbr.begin(i); k < nbr.end(i); ++k)
        {
            s += operator()(mag(x[nbr[k]] - x[i]));
        }
        rho[i] = mass*s;
    }
}


// ************************************************************************* //
