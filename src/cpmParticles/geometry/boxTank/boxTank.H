/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::tankShapes::boxTank

Description
    A rectangular tank: the liquid domain is the box [min, max] (the inner
    faces of the walls).

    Particles sit on a lattice of spacing L0 anchored half a spacing inside
    the min faces. Along an axis whose extent is not a whole number of
    spacings the wall particles behind the max face are anchored to that
    face instead, so the gap between the last fluid column and those wall
    particles lies between L0 and 2 L0 (a warning names the extents: an
    undisturbed lattice needs whole multiples of L0).

    In 2D the particles lie in the mid-plane of the box's out-of-plane
    extent; the outline is the box itself (given a thickness of L0 if the
    extent is zero).

Usage
    The tank sub-dictionary of constant/tankProperties:
    \verbatim
    tank
    {
        type    box;
        min     (0 0 0);        // [m]
        max     (0.584 0.146 0.35);
    }
    \endverbatim

    \table
        Property | Description                                 | Required
        type     | box                                         | yes
        min      | lower corner of the liquid domain [m]       | yes
        max      | upper corner [m]; at least 2 L0 larger than min in every in-space direction | yes
    \endtable

SourceFiles
    boxTank.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_boxTank_H
#define cpm_boxTank_H

#include "tankShape.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace tankShapes
{

/*---------------------------------------------------------------------------*\
                        Class boxTank Declaration
\*---------------------------------------------------------------------------*/

class boxTank
:
    public tankShape
{
    // Private Data

        boundBox box_;


public:

    //- Runtime type information
    TypeName("box");


    // Constructors

        boxTank(const dictionary& dict, const spaceInfo& space);


    //- Destructor
    virtual ~boxTank() = default;


    // Member Functions

        virtual boundBox bounds() const
        {
            return box_;
        }

        virtual bool inside(const point& p) const;

        virtual scalar volume() const;

        virtual void generate
        (
            const fluidRegion& fluid,
            const label nLayers,
            DynamicList<point>& fluidPoints,
            DynamicList<point>& wallPoints
        ) const;

        virtual label reflect
        (
            vectorField& x,
            vectorField& U,
            const label nFluid,
            label& deepest,
            scalar& depth
        ) const;

        virtual tankOutlineMesh outline() const;

        virtual void writeInfo(Ostream& os) const;
};


} // End namespace tankShapes
} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
