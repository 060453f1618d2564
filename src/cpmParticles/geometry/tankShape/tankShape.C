/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "tankShape.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
    defineTypeNameAndDebug(tankShape, 0);
    defineRunTimeSelectionTable(tankShape, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::tankShape::tankShape
(
    const dictionary& dict,
    const spaceInfo& space
)
:
    space_(space),
    dict_(dict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::cpm::tankShape::wallNormal
(
    const point& p,
    const scalar R
) const
{
    // Directions from p to points at distance R that lie outside the
    // liquid domain, less those inside: for a point behind a flat face
    // (R beyond the face on the liquid side) the sum points into the wall,
    // at an edge or corner it takes the bisector. Sampling the inside test
    // works for every shape, curved triangulated ones included.
    vector n(Zero);
    auto add = [&](const vector& d)
    {
        n += inside(p + R*d) ? -d : d;
    };
    if (space_.twoD())
    {
        const label nDir = 32;
        for (label k = 0; k < nDir; ++k)
        {
            const scalar a = constant::mathematical::twoPi*k/nDir;
            vector d(Zero);
            d[space_.c0] = std::cos(a);
            d[space_.c1] = std::sin(a);
            add(d);
        }
    }
    else
    {
        for (label i = -2; i <= 2; ++i)
        for (label j = -2; j <= 2; ++j)
        for (label k = -2; k <= 2; ++k)
        {
            if (i || j || k)
            {
                const vector d(i, j, k);
                add(d/mag(d));
            }
        }
    }
    const scalar m = mag(n);
    return m > SMALL ? n/m : vector(Zero);
}


// ************************************************************************* //
