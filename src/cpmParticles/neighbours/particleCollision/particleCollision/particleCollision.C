/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "particleCollision.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
    defineTypeNameAndDebug(particleCollision, 0);
    defineRunTimeSelectionTable(particleCollision, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::particleCollision::particleCollision
(
    const spaceInfo& space,
    const dictionary& dict
)
:
    space_(space)
{}


// ************************************************************************* //
