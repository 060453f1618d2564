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
        and inside the fluid region. No minimum distance from the wall: each
        site stands for the cube L0^3 around it, and counting the cubes
        whose centre is inside is the unbiased estimate of the liquid
        volume. A rule "at least L0/2 from the surface" would lose a layer
        L0/2 thick along every oblique wall (-2 to -3 % of the liquid in
        the chamfered test tank at L0 = 9.25 mm). On walls aligned with the
        lattice (faces of the bounding box) the two rules coincide, and so
        does the box tank's: its fluid sites are the sites inside the box.
      - wall: the site is outside the domain and its Euclidean distance to
        the surface is below (nLayers + 1/2) L0 - tol. Behind a wall aligned
        with the lattice this is exactly nLayers layers, as for the box
        tank. Since a fluid site is at distance >= 0 from the surface, any
        lattice site outside the domain within r_e of a fluid site is at
        most r_e from the surface, and nLayers = ceil(r_e/L0 - 1/2) gives
        r_e <= (nLayers + 1/2) L0: every such site is a wall particle, on
        chamfers and curved walls too (no gaps). The box tank keeps whole
        cubes of wall sites at its edges and corners; this rule drops those
        of them that are farther than (nLayers + 1/2) L0 from the box, and
        so farther than r_e from every fluid site (for nLayers = 2 only the
        8 outermost corner sites, at 2.6 L0).

    Volume error: a wall aligned with the lattice is exact (when its
    distance from the min faces is a whole number of spacings, like the
    level of the fluid region: otherwise the count is off by up to half a
    layer). A 45 degree chamfer is parallel to lattice planes L0/sqrt(2)
    apart, so the lattice staircase sits at the same place along its whole
    length and the volume is off by up to A L0/(2 sqrt 2) (A: chamfer area
    below the level), with either sign depending on where the chamfer cuts
    the lattice; a lattice site exactly on a wall (tie) counts as fluid.
    Other angles and curved walls average out as L0 falls (a cylinder of
    radius R: +1.3 % at R = 15 L0, +0.6 % at 20 L0, +0.03 % at 30 L0).
    testTankGeometry measures these errors.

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
