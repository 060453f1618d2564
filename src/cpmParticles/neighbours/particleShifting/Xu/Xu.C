/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "Xu.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace shiftingModels
{
    defineTypeNameAndDebug(Xu, 0);
    addToRunTimeSelectionTable(particleShifting, Xu, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::shiftingModels::Xu::Xu
(
    const spaceInfo& space,
    const dictionary& dict
)
:
    particleShifting(space, dict),
    coeff_(dict.getOrDefault<scalar>("coefficient", 0.04)),
    maxShift_(dict.getOrDefault<scalar>("maxShift", 0.1))
{
    checkKeywords
    (
        dict, {"type", "coefficient", "maxShift"}
    );
    if (!(maxShift_ > 0 && maxShift_ <= 0.5))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'maxShift' is " << maxShift_
            << ": expected a value in (0, 0.5] (units of spacing)"
            << exit(FatalIOError);
    }
    if (coeff_ < 0 || coeff_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'coefficient' is " << coeff_
            << ": expected 0 <= coefficient <= 1" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::cpm::shiftingModels::Xu::apply
(
    vectorField& x,
    const UList<label>& kind,
    const boolList& isFree,
    const neighbourList& nbr,
    const label nFluid,
    const scalar Umax,
    const scalar dt
)
{
    if (coeff_ == 0 || Umax*dt <= 0)
    {
        return 0;
    }

    dr_.resize(nFluid);
    const scalar ca = coeff_*Umax*dt;
    const scalar dMax = maxShift_*space_.L0;
    scalar maxShift = 0;

    #pragma omp parallel for schedule(static) reduction(max:maxShift)
    for (label i = 0; i < nFluid; ++i)
    {
        vector d(Zero);
        const label b = nbr.begin(i), e = nbr.end(i);
        if (e > b)
        {
            scalar rbar = 0;
            bool nearSurface = isFree[i];
            vector toNeighbours(Zero);
            for (label k = b; k < e; ++k)
            {
                const label j = nbr[k];
                const vector r(x[i] - x[j]);
                rbar += mag(r);
                toNeighbours -= r;
                if (kind[j] == FLUID && isFree[j]) nearSurface = true;
            }
            rbar /= (e - b);
            const scalar rbar2 = rbar*rbar;

            for (label k = b; k < e; ++k)
            {
                const vector r(x[i] - x[nbr[k]]);
                const scalar r2 = magSqr(r);
                if (r2 > VSMALL)
                {
                    d += (rbar2/r2)*r/std::sqrt(r2);
                }
            }
            d *= ca;

            if (nearSurface)
            {
                // Keep the surface: no shift along its normal (the side of
                // the missing neighbours)
                const scalar m = mag(toNeighbours);
                if (m > VSMALL)
                {
                    const vector n(-toNeighbours/m);
                    d -= (d & n)*n;
                }
            }
            d = space_.project(d);

            // The pair term has no bound when two particles nearly
            // coincide: cap the shift, keeping its direction
            const scalar md = mag(d);
            if (md > dMax)
            {
                d *= dMax/md;
            }
        }
        dr_[i] = d;
        maxShift = max(maxShift, mag(d));
    }

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid; ++i)
    {
        x[i] += dr_[i];
    }

    return maxShift;
}


void Foam::cpm::shiftingModels::Xu::writeInfo(Ostream& os) const
{
    os  << "shifting: Xu (Xu et al. 2009, coefficient " << coeff_
        << ", at most " << maxShift_ << " L0 per step"
        << ", free-surface particles along the surface)" << nl;
}


// ************************************************************************* //
