/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "latticeTank.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace tankShapes
{
    defineTypeNameAndDebug(latticeTank, 0);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::tankShapes::latticeTank::latticeTank
(
    const dictionary& dict,
    const spaceInfo& space
)
:
    tankShape(dict, space),
    tol_(1e-4*space.L0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::point Foam::cpm::tankShapes::latticeTank::latticeOrigin() const
{
    const boundBox bb(bounds());
    point o(bb.min() + 0.5*space_.L0*vector::one);
    if (space_.twoD())
    {
        o[space_.normal] = bb.centre()[space_.normal];
    }
    return o;
}


void Foam::cpm::tankShapes::latticeTank::generate
(
    const fluidRegion& fluid,
    const label nLayers,
    DynamicList<point>& fluidPoints,
    DynamicList<point>& wallPoints
) const
{
    const scalar L0 = space_.L0;
    const boundBox bb(bounds());
    const point o(latticeOrigin());
    const scalar T = wallThickness(nLayers);

    // Index ranges: the bounding box and the wall layer around it
    label first[3], n[3];
    for (direction d = 0; d < 3; ++d)
    {
        if (space_.twoD() && d == space_.normal)
        {
            first[d] = 0;
            n[d] = 1;
            continue;
        }
        const label m = nLayers + 1;
        first[d] = -m;
        n[d] = label(std::ceil(bb.span()[d]/L0)) + 2*m;
    }

    // 2D: the fluid region is tested in its own mid-plane
    const scalar zNormal = fluid.box().centre()[space_.normal];

    const label nSites = n[0]*n[1]*n[2];
    List<char> kind(nSites, char(0));

    #pragma omp parallel for schedule(dynamic, 256)
    for (label s = 0; s < nSites; ++s)
    {
        const label i = s % n[0];
        const label j = (s/n[0]) % n[1];
        const label k = s/(n[0]*n[1]);
        point p
        (
            o.x() + (first[0] + i)*L0,
            o.y() + (first[1] + j)*L0,
            o.z() + (first[2] + k)*L0
        );
        if (space_.twoD())
        {
            p[space_.normal] = o[space_.normal];
        }

        if (inside(p))
        {
            point q(p);
            if (space_.twoD())
            {
                q[space_.normal] = zNormal;
            }
            if (fluid.contains(q))
            {
                kind[s] = 1;
            }
        }
        else if (distanceOutside(p, T) < T)
        {
            kind[s] = 2;
        }
    }

    for (label s = 0; s < nSites; ++s)
    {
        if (!kind[s]) continue;

        const label i = s % n[0];
        const label j = (s/n[0]) % n[1];
        const label k = s/(n[0]*n[1]);
        point p
        (
            o.x() + (first[0] + i)*L0,
            o.y() + (first[1] + j)*L0,
            o.z() + (first[2] + k)*L0
        );
        if (space_.twoD())
        {
            p[space_.normal] = o[space_.normal];
        }
        (kind[s] == 1 ? fluidPoints : wallPoints).append(p);
    }
}


// ************************************************************************* //
