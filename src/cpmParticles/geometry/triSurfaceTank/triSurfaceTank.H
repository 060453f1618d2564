/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::tankShapes::triSurfaceTank

Description
    A tank of any shape: the liquid domain is the inside of a closed,
    consistently oriented triangulated surface (any format OpenFOAM's
    triSurface reads: STL ascii or binary, OBJ, VTK, ...), in tank
    coordinates (z up).

    OpenFOAM's tools do the geometry: triSurface reads the file and merges
    the STL's repeated points, the octree of triSurfaceSearch finds the
    nearest surface point, and its volume type (triSurfaceTools::
    surfaceSide: the normal of the nearest face, edge or point) tells
    inside from outside. A point within 1e-4 L0 of the surface counts as
    inside, as for the prismatic tank. The demand-driven addressing these
    queries use is built in the constructor, so that inside() may be
    called from several threads. Particles: see latticeTank.

    A surface that is not closed (an edge not shared by exactly two
    triangles) or not consistently oriented is rejected; one oriented
    inwards (negative enclosed volume) is turned outwards, with a note.

    The outline written to constant/polyMesh is one cell whose faces are
    the triangles: a closed, outward surface, as tankOutlineMesh checks,
    whether convex or not. ParaView draws the "walls" patch as the surface
    itself; a non-convex cell may look odd in the internalMesh only when
    ParaView's "Decompose polyhedra" is on.

    reflect(): a fluid particle outside the surface is mirrored about the
    tangent plane at the nearest surface point s (x -> 2 s - x; the plane
    normal is x - s, which is the surface normal at s for a point outside),
    its velocity component along that normal, if outwards, removed; repeated
    (at most 3 times) if the image is outside again (concave walls).

    3D only.

Usage
    The tank sub-dictionary of constant/tankProperties:
    \verbatim
    tank
    {
        type    triSurface;
        file    "tank.stl";     // in constant/triSurface
        scale   0.001;          // optional: mm in the file -> m
    }
    \endverbatim

    \table
        Property | Description                                  | Required
        file     | surface file; a relative name is looked for in <case>/constant/triSurface ($FOAM_CASE etc. expanded) | yes
        scale    | factor on the file's coordinates, > 0        | no, 1
    \endtable

SourceFiles
    triSurfaceTank.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_triSurfaceTank_H
#define cpm_triSurfaceTank_H

#include "latticeTank.H"
#include "triSurface.H"
#include "triSurfaceSearch.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace tankShapes
{

/*---------------------------------------------------------------------------*\
                       Class triSurfaceTank Declaration
\*---------------------------------------------------------------------------*/

class triSurfaceTank
:
    public latticeTank
{
    // Private Data

        //- The file read
        fileName file_;

        triSurface surf_;

        autoPtr<triSurfaceSearch> search_;

        boundBox bounds_;

        scalar volume_;

        //- Work list of reflect(): fluid particles found outside
        mutable DynamicList<label> outside_;


    // Private Member Functions

        //- The surface file named by the 'file' entry
        static fileName surfaceFile(const dictionary& dict);

        //- The surface of the file, checked closed and oriented outwards
        static triSurface readSurface
        (
            const dictionary& dict,
            const fileName& file
        );

        //- Nearest surface point within sqrt(distSqr)
        pointIndexHit nearest(const point& p, const scalar distSqr) const;


public:

    //- Runtime type information
    TypeName("triSurface");


    // Constructors

        triSurfaceTank(const dictionary& dict, const spaceInfo& space);


    //- Destructor
    virtual ~triSurfaceTank() = default;


    // Member Functions

        const triSurface& surface() const
        {
            return surf_;
        }

        virtual boundBox bounds() const
        {
            return bounds_;
        }

        virtual bool inside(const point& p) const;

        virtual scalar volume() const
        {
            return volume_;
        }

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
