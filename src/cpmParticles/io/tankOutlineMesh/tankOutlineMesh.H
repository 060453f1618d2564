/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::tankOutlineMesh

Description
    The outline of the tank as a one-cell OpenFOAM polyMesh, written to
    constant/polyMesh (points, faces, owner, neighbour, boundary with the
    single wall patch "walls"), together with an empty case.foam, so that
    ParaView's OpenFOAM reader opens the case (5.11 refuses a case without
    constant/polyMesh, and then also ignores the lagrangian clouds) and
    shows the tank around the particles.

    The tank is a closed polyhedron: points and faces, every face oriented
    outwards (right-hand rule), forming one cell; boxes and prismatic tanks
    with chamfers are convex, which ParaView draws correctly. The
    constructor checks that the surface is closed and consistently oriented
    (every edge used once in each direction) and that the enclosed volume
    is positive (faces outward), so a wrongly oriented face list stops with
    a FatalError instead of producing an inside-out mesh.

    OpenFOAM meshes are always 3D. In 2D each tank shape's outline()
    decides: the box tank writes its box (given a thickness of L0 about its
    plane if its out-of-plane extent is zero), the prismatic tank its 3D
    polyhedron. box2D() builds a box of a given thickness centred on
    out-of-plane coordinate 0 (used by testCloudIO).

    For a moving tank, writePoints() / writeMoved() write
    <time>/polyMesh/points with the transformed points; ParaView then moves
    the outline with the time steps.

SourceFiles
    tankOutlineMesh.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_tankOutlineMesh_H
#define cpm_tankOutlineMesh_H

#include "pointField.H"
#include "faceList.H"
#include "septernion.H"
#include "cpmTypes.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Time;

namespace cpm
{

/*---------------------------------------------------------------------------*\
                       Class tankOutlineMesh Declaration
\*---------------------------------------------------------------------------*/

class tankOutlineMesh
{
    // Private Data

        //- Points in the tank's reference (initial) position
        pointField points_;

        //- Outward-oriented faces of the single cell
        faceList faces_;


    // Private Member Functions

        //- FatalError if not closed, inconsistently oriented or inside out
        void check() const;


public:

    // Static Data

        //- Name of the wall patch
        static const word patchName;


    // Constructors

        //- Construct from points and outward-oriented faces (checked)
        tankOutlineMesh(const pointField& points, const faceList& faces);


    // Selectors

        //- Axis-aligned box
        static tankOutlineMesh box(const point& min, const point& max);

        //- 2D: the box spanned by the in-plane components of min and max,
        //  of the given thickness (> 0) in the out-of-plane direction,
        //  centred on the plane (out-of-plane coordinate 0)
        static tankOutlineMesh box2D
        (
            const spaceInfo& space,
            const point& min,
            const point& max,
            const scalar thickness
        );


    // Member Functions

        const pointField& points() const
        {
            return points_;
        }

        const faceList& faces() const
        {
            return faces_;
        }

        //- Enclosed volume (divergence theorem over the faces)
        scalar volume() const;

        //- The points moved by a solid-body transformation
        tmp<pointField> transformedPoints(const septernion& T) const;

        //- Write constant/polyMesh and the empty case.foam of the case
        //  of runTime (existing mesh files there are replaced)
        void write(const Time& runTime) const;

        //- Write <runTime.timeName()>/polyMesh/points (one per point of
        //  the outline, same order) in runTime's write format
        void writePoints(const Time& runTime, const pointField& points) const;

        //- Write <runTime.timeName()>/polyMesh/points for the tank moved
        //  by T (e.g. solidBodyMotionFunction::transformation())
        void writeMoved(const Time& runTime, const septernion& T) const;

        //- Write an empty <case>/case.foam (ParaView's handle on the case)
        static void writeCaseFoam(const Time& runTime);
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
