/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "densitySource.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace pressureSources
{
    defineTypeNameAndDebug(density, 0);
    addToRunTimeSelectionTable(pressureSource, density, dictionary);
}
}
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cpm::pressureSources::density::source
(
    const scalarField& rhoStar,
    const scalar rho0,
    const scalar dt,
    scalarField& b
) const
{
    const label n = rhoStar.size();
    b.resize(n);
    const scalar invDt2 = 1.0/(dt*dt);

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        b[i] = rhoStar[i]*invDt2*(rho0 - rhoStar[i])/rho0;
    }
}


// ************************************************************************* //
