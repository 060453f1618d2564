/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "numberDensity.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace freeSurfaceModels
{
    defineTypeNameAndDebug(numberDensity, 0);
    addToRunTimeSelectionTable(freeSurfaceModel, numberDensity, dictionary);
}
}
}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::label Foam::cpm::freeSurfaceModels::numberDensity::latticeCount
(
    const label nDims,
    const scalar radiusOverL0
)
{
    const label m = label(std::floor(radiusOverL0));
    const label mz = (nDims == 3) ? m : 0;
    const scalar r2 = sqr(radiusOverL0);

    label count = 0;
    for (label a = -m; a <= m; ++a)
    {
        for (label b = -m; b <= m; ++b)
        {
            for (label c = -mz; c <= mz; ++c)
            {
                const label d2 = a*a + b*b + c*c;
                if (d2 > 0 && d2 < r2)
                {
                    ++count;
                }
            }
        }
    }
    return count;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::cpm::freeSurfaceModels::numberDensity::setLatticeCount
(
    const scalar radius
) const
{
    listRadius_ = radius;
    n0_ = latticeCount(space_.nDims, radius/space_.L0);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::freeSurfaceModels::numberDensity::numberDensity
(
    const dictionary& dict,
    const spaceInfo& space
)
:
    freeSurfaceModel(dict, space),
    beta_(coeffs_.getOrDefault<scalar>("beta", 0.8)),
    listRadius_(0),
    n0_(0)
{
    checkKeywords(coeffs_, {"beta"}, {"type", "minNeighbourFraction"});
    if (!(beta_ > 0 && beta_ <= 1))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry 'beta' is " << beta_
            << ": expected 0 < beta <= 1 (fraction of the full-lattice"
            << " neighbour count)" << exit(FatalIOError);
    }
    if (!(space_.L0 > 0))
    {
        FatalErrorInFunction
            << "The particle spacing L0 is " << space_.L0
            << ": it must be set (> 0) before the free-surface model"
            << " is constructed" << exit(FatalError);
    }

    setLatticeCount(2.1*space_.L0);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cpm::freeSurfaceModels::numberDensity::detect
(
    const vectorField& x,
    const UList<label>& kind,
    const neighbourList& nbr,
    boolList& isFree,
    const tankSolid*
) const
{
    const label n = x.size();

    if (nbr.size() != n || kind.size() != n)
    {
        FatalErrorInFunction
            << "Sizes differ: " << n << " positions, " << kind.size()
            << " kinds, " << nbr.size() << " particles in the neighbour list"
            << exit(FatalError);
    }

    if (mag(nbr.radius() - listRadius_) > 1e-9*listRadius_)
    {
        setLatticeCount(nbr.radius());
    }

    isFree.setSize(n);

    const scalar threshold = beta_*n0_;

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        isFree[i] = (kind[i] == FLUID && nbr.count(i) < threshold);
    }
}


void Foam::cpm::freeSurfaceModels::numberDensity::writeInfo(Ostream& os) const
{
    os  << "freeSurface: numberDensity (beta = " << beta_
        << ", n0 = " << n0_ << " neighbours within "
        << listRadius_/space_.L0 << " L0)" << endl;
}


// ************************************************************************* //
