/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "MPS.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace collisionModels
{
    defineTypeNameAndDebug(MPS, 0);
    addToRunTimeSelectionTable(particleCollision, MPS, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::collisionModels::MPS::MPS
(
    const spaceInfo& space,
    const dictionary& dict
)
:
    particleCollision(space, dict),
    distance_(0),
    restitution_(dict.getOrDefault<scalar>("restitution", 0.2))
{
    checkKeywords(dict, {"type", "distance", "restitution"});
    const scalar d = dict.getOrDefault<scalar>("distance", 0.5);

    if (d <= 0 || d >= 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'distance' is " << d
            << ": expected 0 < distance < 1 (units of spacing)"
            << exit(FatalIOError);
    }
    if (restitution_ < 0 || restitution_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'restitution' is " << restitution_
            << ": expected 0 <= restitution <= 1" << exit(FatalIOError);
    }
    distance_ = d*space.L0;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::cpm::collisionModels::MPS::apply
(
    vectorField& x,
    vectorField& U,
    const UList<label>& kind,
    const neighbourList& nbr,
    const label nFluid,
    const scalar dt
)
{
    dU_.resize(nFluid);
    const scalar d2 = distance_*distance_;
    const scalar e = restitution_;
    label nHit = 0;

    // Jacobi sweep: every change from the velocities before the sweep, so
    // that each pair is treated the same from both sides
    #pragma omp parallel for schedule(static) reduction(+:nHit)
    for (label i = 0; i < nFluid; ++i)
    {
        vector dUi(Zero);
        for (label k = nbr.begin(i); k < nbr.end(i); ++k)
        {
            const label j = nbr[k];
            const vector r(x[j] - x[i]);
            const scalar r2 = magSqr(r);
            if (r2 >= d2 || r2 < VSMALL) continue;

            const vector n(r/std::sqrt(r2));
            const scalar vn = (U[i] - U[j]) & n;
            if (vn <= 0) continue;

            // Equal masses share the impulse; a wall takes all of it
            const scalar share = (kind[j] == WALL) ? 1.0 : 0.5;
            dUi -= share*(1 + e)*vn*n;
        }
        dU_[i] = dUi;
        if (magSqr(dUi) > 0) ++nHit;
    }

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid; ++i)
    {
        const vector dUi(space_.project(dU_[i]));
        U[i] += dUi;
        x[i] += dt*dUi;
    }

    return nHit;
}


void Foam::cpm::collisionModels::MPS::writeInfo(Ostream& os) const
{
    os  << "collision: MPS (distance " << distance_/space_.L0
        << " L0, restitution " << restitution_ << ")" << nl;
}


// ************************************************************************* //
