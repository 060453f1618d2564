/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::tankShapes::prismaticTank

Description
    The prismatic membrane (LNG) tank of OpenFOAM's interFoam sloshingTank3D
    tutorial (system/blockMeshDict.m4): a prism along x whose cross-section
    in the breadth-height (y-z) plane is a rectangle with its four corners
    cut by chamfers running along the whole length, two lower and two upper
    ones, symmetric about the mid-plane y = origin.y.

    Axes: x = length, y = breadth, z = height (vertical, up). The m4 file
    names the same quantities l (x), b (y), h (z, "depth" in its comments),
    hlc, thetalc, huc, thetauc; the blockMeshDict of later OpenFOAM
    versions names them depth (x), width (y), height (z), lowerHeight,
    lowerAngle, upperHeight, upperAngle: depth and width are accepted as
    aliases of length and breadth.

    A lower chamfer rises from the bottom, lowerHeight/tan(lowerAngle) in
    from the side wall, to the side wall at lowerHeight above the bottom;
    an upper chamfer falls from the top, upperHeight/tan(upperAngle) in
    from the side wall, to the side wall at upperHeight below the top.

    The tank is convex: the inside test is the intersection of the
    half-spaces of its faces (10 with all four chamfers; within 1e-4 L0),
    the volume is analytic, the outline is the polyhedron itself, and a
    fluid particle that crossed a wall is mirrored through the face plane
    it violates most (repeated if it is then outside another face, near an
    edge), its velocity component into that wall removed. Particles: see
    latticeTank.

    2D: planeNormal x gives the chamfered cross-section (the particles in
    the plane x = origin.x, the end walls ignored); planeNormal y gives the
    length-height section through the middle of the breadth (a rectangle,
    as the chamfers do not reach it). The outline is the 3D tank.

Usage
    The tank sub-dictionary of constant/tankProperties, e.g. the
    sloshingTank3D tank:
    \verbatim
    tank
    {
        type        prismatic;
        length      20;         // [m] x (alias: depth)
        breadth     40;         // [m] y (alias: width)
        height      30;         // [m] z
        lowerHeight 5;          // [m] lower chamfers' height, 0 for none
        lowerAngle  45;         // [deg] to the horizontal
        upperHeight 10;         // [m] upper chamfers' height, 0 for none
        upperAngle  45;         // [deg] to the horizontal
        origin      (0 0 -10);  // [m] centre of the bottom face
    }
    \endverbatim

    \table
        Property    | Description                              | Required
        length      | extent in x [m] (or depth)               | yes
        breadth     | extent in y [m] (or width)               | yes
        height      | extent in z [m]                          | yes
        lowerHeight | height of the lower chamfers [m], >= 0   | yes
        lowerAngle  | their angle to the horizontal [deg], 0 < a < 90 | if lowerHeight > 0
        upperHeight | height of the upper chamfers [m], >= 0   | yes
        upperAngle  | their angle to the horizontal [deg], 0 < a < 90 | if upperHeight > 0
        origin      | centre of the bottom face [m]            | no, (0 0 0)
    \endtable

    The chamfers' horizontal widths must leave a bottom and a top of
    positive width (2 lowerHeight/tan(lowerAngle) < breadth, same for the
    upper ones) and lowerHeight + upperHeight <= height.

SourceFiles
    prismaticTank.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_prismaticTank_H
#define cpm_prismaticTank_H

#include "latticeTank.H"
#include "faceList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace tankShapes
{

/*---------------------------------------------------------------------------*\
                       Class prismaticTank Declaration
\*---------------------------------------------------------------------------*/

class prismaticTank
:
    public latticeTank
{
    // Private Data

        scalar length_;
        scalar breadth_;
        scalar height_;
        scalar lowerHeight_;
        scalar upperHeight_;

        //- Horizontal widths of the chamfers [m]
        scalar lowerWidth_;
        scalar upperWidth_;

        //- Centre of the bottom face
        point origin_;

        //- Outline: the cross-section polygon at x = -length/2, then at
        //  x = +length/2
        pointField points_;

        //- Outward faces: the two ends, then one per polygon edge
        faceList faces_;

        //- Unit outward normals and offsets of the face planes
        //  (inside: n & p <= offset)
        vectorField normals_;
        scalarField offsets_;

        //- Faces that bound the domain (all in 3D; in 2D those parallel
        //  to the plane normal)
        labelList active_;


    // Private Member Functions

        //- The point moved into the particles' plane (2D)
        inline point inPlane(const point& p) const
        {
            if (space_.twoD())
            {
                point q(p);
                q[space_.normal] = origin_[space_.normal];
                return q;
            }
            return p;
        }

        //- Cross-section area between the bottom and z above it
        scalar sectionArea(const scalar z) const;


public:

    //- Runtime type information
    TypeName("prismatic");


    // Constructors

        prismaticTank(const dictionary& dict, const spaceInfo& space);


    //- Destructor
    virtual ~prismaticTank() = default;


    // Member Functions

        virtual boundBox bounds() const
        {
            return boundBox(points_, false);
        }

        virtual bool inside(const point& p) const;

        //- Volume of the tank (2D: area of the section)
        virtual scalar volume() const;

        //- Analytic volume (2D: area) of the tank up to depth above the
        //  bottom
        scalar filledVolume(const scalar depth) const;

        virtual scalar distanceOutside
        (
            const point& p,
            const scalar maxDist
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
