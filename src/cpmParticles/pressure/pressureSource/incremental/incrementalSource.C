/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "incrementalSource.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace pressureSources
{
    defineTypeNameAndDebug(incremental, 0);
    addToRunTimeSelectionTable(pressureSource, incremental, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::pressureSources::incremental::incremental
(
    const dictionary& cpmDict
)
:
    gamma_(cpmDict.getOrDefault<scalar>("densityRelaxation", 0.1)),
    rhoN_()
{
    if (!(gamma_ > 0 && gamma_ <= 1))
    {
        FatalIOErrorInFunction(cpmDict)
            << "Entry 'densityRelaxation' is " << gamma_
            << ": expected a value in (0, 1] (the share of the"
            << " accumulated density error corrected per step)"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cpm::pressureSources::incremental::storeOldDensity
(
    const vectorField& x,
    const neighbourList& nbr,
    const densityWeight& weight,
    const scalar mass
)
{
    weight.density(x, nbr, mass, rhoN_);
}


void Foam::cpm::pressureSources::incremental::source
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
    const scalar gamma = gamma_;
    const scalarField& rhoN = rhoN_;

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        b[i] = rhoStar[i]*invDt2*
        (
            (rhoN[i] - rhoStar[i])/rhoN[i]
          + gamma*(rho0 - rhoN[i])/rho0
        );
    }
}


Foam::string
Foam::cpm::pressureSources::incremental::description() const
{
    return
        "incremental (rho^n -> rho*, + " + Foam::name(gamma_)
      + " x (rho0 - rho^n))";
}


// ************************************************************************* //
