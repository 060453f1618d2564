/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "particleShifting.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
    defineTypeNameAndDebug(particleShifting, 0);
    defineRunTimeSelectionTable(particleShifting, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::particleShifting::particleShifting
(
    const spaceInfo& space,
    const dictionary& dict
)
:
    space_(space)
{}


// ************************************************************************* //
