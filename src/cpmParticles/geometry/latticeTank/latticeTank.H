/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::tankShapes::latticeTank

Description
    Abstract base of the tanks of general shape (prismatic, triSurface):
    fluid and wall particles on one undisturbed lattice, chosen by an inside
    test and the distance to the wall surface, so that the wall layers
    follow oblique and curved walls as well as flat ones.

    The lattice has spacing L0 and is anchored like the box tank's: half a
    spacing inside the min faces of the bounding box (in 2D the particles
    lie in the mid-plane of the bounding box). Every particle, fluid or
    wall, is a lattice site, so no two particles are closer than L0.

    Rules, with tol = 1e-4 L0 (absorbs the float rounding of STL files):
      - fluid: the site is inside the domain or on its surface within tol,
        and inside the fluid region. No minimum distance from the wall:
        each site stands for the cube L0^3 around it, so counting the
        sites inside is the unbiased estimate of the liquid volume.
      - wall: the site is outside the domain and its distance to the
        surface is below (nLayers + 1/2) L0 - tol: exactly nLayers layers
        behind a wall aligned with the lattice, and, with nLayers =
        ceil(r_e/L0 - 1/2), every site within r_e of a fluid site on
        chamfers and curved walls too (no gaps).

    Why these rules, and the volume errors they give (chamfers, curved
    walls): docs/wallsAndGeometry.md; testTankGeometry measures them.

SourceFiles
    latticeTank.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_latticeTank_H
#define cpm_latticeTank_H

#include "tankShape.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace tankShapes
{

/*---------------------------------------------------------------------------*\
                        Class latticeTank Declaration
\*---------------------------------------------------------------------------*/

class latticeTank
:
    public tankShape
{
protected:

    // Protected Data

        //- Distance below which a point counts as on the surface [m]
        const scalar tol_;


public:

    //- Runtime type information
    TypeName("latticeTank");


    // Constructors

        latticeTank(const dictionary& dict, const spaceInfo& space);


    //- Destructor
    virtual ~latticeTank() = default;


    // Member Functions

        //- Distance to the wall surface of a point outside the domain,
        //  or a value >= maxDist if it is at least maxDist away
        virtual scalar distanceOutside
        (
            const point& p,
            const scalar maxDist
        ) const = 0;

        //- Distance [m] below which a point counts as on the surface
        scalar tolerance() const
        {
            return tol_;
        }

        //- Lattice site (0 0 0); site (i j k) is at origin + (i j k) L0
        point latticeOrigin() const;

        //- Thickness of the wall layer for nLayers layers [m]
        scalar wallThickness(const label nLayers) const
        {
            return (nLayers + 0.5)*space_.L0 - tol_;
        }

        virtual void generate
        (
            const fluidRegion& fluid,
            const label nLayers,
            DynamicList<point>& fluidPoints,
            DynamicList<point>& wallPoints
        ) const;
};


} // End namespace tankShapes
} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
