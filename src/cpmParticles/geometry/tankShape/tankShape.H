/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::tankShape

Description
    Run-time selectable tank geometry, in the tank's own (reference) frame:
    the inside test of the liquid domain, the fluid and wall particles that
    fill it, and the outline written as constant/polyMesh.

    Wall particles continue the fluid lattice behind every wall face, in
    as many layers as the influence radius needs: a fluid particle half a
    spacing from the wall must see wall particles out to r_e, so
    nLayers = ceil(r_e/L0 - 1/2) (2 for r_e = 2.1 L0), and no more.

    Selected by the 'type' entry of the tank sub-dictionary of
    constant/tankProperties.

SourceFiles
    tankShape.C
    tankShapeNew.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_tankShape_H
#define cpm_tankShape_H

#include "cpmTypes.H"
#include "fluidRegion.H"
#include "DynamicList.H"
#include "boundBox.H"
#include "Time.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

class tankOutlineMesh;

/*---------------------------------------------------------------------------*\
                        Class tankShape Declaration
\*---------------------------------------------------------------------------*/

class tankShape
{
protected:

    // Protected Data

        const spaceInfo& space_;

        //- The tank sub-dictionary (for error messages)
        const dictionary& dict_;


public:

    //- Runtime type information
    TypeName("tankShape");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            tankShape,
            dictionary,
            (
                const dictionary& dict,
                const spaceInfo& space
            ),
            (dict, space)
        );


    // Constructors

        tankShape(const dictionary& dict, const spaceInfo& space);


    // Selectors

        static autoPtr<tankShape> New
        (
            const dictionary& dict,
            const spaceInfo& space
        );


    //- Destructor
    virtual ~tankShape() = default;


    // Member Functions

        //- Bounding box of the liquid domain
        virtual boundBox bounds() const = 0;

        //- Whether a point lies inside the liquid domain (walls excluded)
        virtual bool inside(const point& p) const = 0;

        //- Unit normal into the walls at a wall point p (tank frame), from
        //  the inside test sampled at distance R around p; zero if p is
        //  surrounded by wall or by liquid alike
        vector wallNormal(const point& p, const scalar R) const;

        //- Volume of the whole liquid domain (2D: area of the section),
        //  for checks
        virtual scalar volume() const = 0;

        //- Fluid particles (lattice points inside the domain and the fluid
        //  region) and wall particles (nLayers behind every wall)
        virtual void generate
        (
            const fluidRegion& fluid,
            const label nLayers,
            DynamicList<point>& fluidPoints,
            DynamicList<point>& wallPoints
        ) const = 0;

        //- Put fluid particles (tank frame) that crossed a wall face back
        //  inside by reflection about the face, their velocity component
        //  into the wall removed (an outward one is kept). Returns the
        //  number of particles moved; deepest is set to the particle that
        //  went deepest (-1 if none) and depth to its depth [m].
        virtual label reflect
        (
            vectorField& x,
            vectorField& U,
            const label nFluid,
            label& deepest,
            scalar& depth
        ) const = 0;

        //- Outline of the tank for constant/polyMesh
        virtual tankOutlineMesh outline() const = 0;

        //- Log line
        virtual void writeInfo(Ostream& os) const = 0;
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
