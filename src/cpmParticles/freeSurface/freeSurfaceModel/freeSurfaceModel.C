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
    coeffs_(dict),
    minNeighbourFraction_
    (
        dict.getOrDefault<scalar>("minNeighbourFraction", 0.5)
    )
{
    if (!(minNeighbourFraction_ >= 0 && minNeighbourFraction_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'minNeighbourFraction' is " << minNeighbourFraction_
            << ": expected a value in [0, 1) (share of the full lattice's"
            << " neighbour count)" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cpm::freeSurfaceModel::markSparse
(
    const UList<label>& kind,
    const neighbourList& nbr,
    const label nLattice,
    boolList& isFree
) const
{
    const label minN = label(minNeighbourFraction_*nLattice);
    const label n = kind.size();

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        if (kind[i] == FLUID && nbr.end(i) - nbr.begin(i) < minN)
        {
            isFree[i] = true;
        }
    }
}


// ************************************************************************* //
