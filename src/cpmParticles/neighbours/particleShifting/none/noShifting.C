/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "noShifting.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace shiftingModels
{
    defineTypeNameAndDebug(noShifting, 0);
    addToRunTimeSelectionTable(particleShifting, noShifting, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::shiftingModels::noShifting::noShifting
(
    const spaceInfo& space,
    const dictionary& dict
)
:
    particleShifting(space, dict)
{
    // No check of the keywords: switching the model off with 'type none'
    // may leave the other model's coefficients in place
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::cpm::shiftingModels::noShifting::apply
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
    return 0;
}


void Foam::cpm::shiftingModels::noShifting::writeInfo(Ostream& os) const
{
    os  << "shifting: off (none)" << nl;
}


// ************************************************************************* //
