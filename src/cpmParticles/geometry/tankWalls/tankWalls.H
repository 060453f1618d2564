/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::tankWalls

Description
    The tank frame and the wall particles: the tank's motion (constant/
    dynamicMeshDict, registered as "tankMotion"), the wall particles'
    positions in the tank frame and their normals, carrying them with the
    tank (position, velocity, acceleration for the wall pressure rows), and
    the wall guard: a fluid particle that slipped through a wall face by a
    little (a splash between two pressure solves) is reflected back, in the
    tank frame with its velocity relative to the wall.

    The cloud lists the fluid particles first, the wall particles after.

SourceFiles
    tankWalls.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_tankWalls_H
#define cpm_tankWalls_H

#include "cpmSettings.H"
#include "tankSolid.H"
#include "tankMotion.H"
#include "cpmCloudFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                         Class tankWalls Declaration
\*---------------------------------------------------------------------------*/

class tankWalls
{
    // Private Data

        const cpmSettings& settings_;

        const spaceInfo& space_;

        const tankShape& tank_;

        //- Tank kinematics (registered on Time)
        const tankMotion& motion_;

        //- The tank's walls at the current pose, for the free-surface test
        tankSolid solid_;

        label nFluid_;

        //- Wall particle positions in the tank frame
        pointField x0Wall_;

        //- Wall normals (into the wall), tank frame (per wall particle)
        //  and global (per particle, zero for fluid); only when asked for
        bool withNormals_;
        vectorField n0Wall_;
        vectorField nWall_;

        //- Fluid particles put back through a wall face in the last guard
        label nReflected_;

        //- The tank's rotation at the last move (the global normals)
        quaternion R_;

        // Work arrays (grown, never shrunk)

            pointField xWallNew_;
            vectorField UWallNew_;
            vectorField AWallNew_;
            pointField xTank_;
            vectorField URigid_;
            vectorField ARigid_;
            pointField xDummy_;
            vectorField URelTank_;
            pointField xTankReflected_;


public:

    // Constructors

        tankWalls(const Time& runTime, const cpmSettings& settings);


    // Member Functions

        //- Set up the walls of a cloud (fluid particles first): their
        //  tank-frame positions and, withNormals, their normals. A
        //  generated cloud (not restarted) is put at the tank's pose at
        //  the current time with the liquid at rest relative to the tank;
        //  a cloud without accelerations gets the tank's rigid-body one
        void attach
        (
            cpmCloudFields& cloud,
            const label nFluid,
            const bool restarted,
            const bool withNormals
        );

        const tankMotion& motion() const { return motion_; }
        bool moving() const { return motion_.moving(); }

        //- A parallel run's new layout of its particles: the tank-frame
        //  positions and normals of the walls of cloud (fluid first), the
        //  cloud's time being the last move's (accelerations untouched)
        void reattach(const cpmCloudFields& cloud, const label nFluid);

        //- A parallel run: the fluid count of the cloud's layout changed
        //  (ghosts added or dropped; the walls keep their order), n the
        //  cloud's size
        void setFluidCount(const label nFluid, const label n);

        //- The walls at the current pose (free-surface test)
        const tankSolid& solid() const { return solid_; }

        //- Global wall normals per particle (zero for fluid), valid when
        //  attached withNormals
        const vectorField& normals() const { return nWall_; }

        //- Wall particles to the tank pose at time t (positions, velocity,
        //  acceleration) and the walls' solid to that pose
        void move(const scalar t, cpmCloudFields& cloud);

        //- Fluid positions in the tank frame at time t (at rest: the
        //  positions themselves), with the rigid-body velocity and
        //  acceleration of the tank at them
        const vectorField& fluidInTankFrame
        (
            const scalar t,
            const vectorField& x
        );

        //- The wall guard: reflect fluid particles that crossed a wall
        //  face back inside. Returns the number reflected; deepest and
        //  depth: the particle that went furthest into the wall and how far
        label guard
        (
            const scalar t,
            cpmCloudFields& cloud,
            label& deepest,
            scalar& depth
        );

        //- The last fluid particle outside the tank (-1: none), from the
        //  tank-frame positions of the last guard
        label lastOutside(const vectorField& x) const;

        label nReflected() const { return nReflected_; }

        //- Write constant/polyMesh and case.foam if not there
        void writeOutline() const;

        //- At a write time of a moving tank: the outline at its pose
        void writeMovedOutline() const;
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
