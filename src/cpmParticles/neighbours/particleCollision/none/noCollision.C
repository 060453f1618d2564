/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "noCollision.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace collisionModels
{
    defineTypeNameAndDebug(noCollision, 0);
    addToRunTimeSelectionTable(particleCollision, noCollision, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::collisionModels::noCollision::noCollision
(
    const spaceInfo& space,
    const dictionary& dict
)
:
    particleCollision(space, dict)
{
    // No check of the keywords: switching the model off with 'type none'
    // may leave the other model's coefficients in place
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::cpm::collisionModels::noCollision::apply
(
    vectorField& x,
    vectorField& U,
    const UList<label>& kind,
    const neighbourList& nbr,
    const label nFluid,
    const scalar dt
)
{
    return 0;
}


void Foam::cpm::collisionModels::noCollision::writeInfo(Ostream& os) const
{
    os  << "collision: off (none)" << nl;
}


// ************************************************************************* //
