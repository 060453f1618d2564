/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "freeSurfaceModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
    defineTypeNameAndDebug(freeSurfaceModel, 0);
    defineRunTimeSelectionTable(freeSurfaceModel, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::freeSurfaceModel::freeSurfaceModel
(
    const dictionary& dict,
    const spaceInfo& space
)
:
    space_(space),
    coeffs_(dict)
{}


// ************************************************************************* //
