/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "pressureSource.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
    defineTypeNameAndDebug(pressureSource, 0);
    defineRunTimeSelectionTable(pressureSource, dictionary);
}
}


// ************************************************************************* //
