/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::cpmSolver

Description
    The Consistent Particle Method of Luo, Koh & Bai (paper Section 2):
    reads the case, owns the particles and every model, and advances one
    time step with the predictor-corrector scheme of Section 2.1:

      1. predictor: v* = v + dt (g + nu lap v), x* = x + dt v*
         (nu lap v from the previous step's operators; off when nu = 0)
      2. neighbours at x* (cell-linked list, radius r_e)
      3. density rho* (Eq. 4), free-surface recognition (Section 2.3)
      4. Taylor operators at x* (Eqs. 7-11)
      5. pressure Poisson equation (Eq. 3, or the incremental source) with
         wall particles implicit
      6. corrector: v = v* - dt/rho0 grad p, x = x* - dt^2/rho0 grad p
      7. collision of pairs closer than L0/2 (particleCollision; optional)
      8. particle shifting against disorder (particleShifting; optional)

    Numerical trouble (non-finite values, a fluid particle outside the
    tank, a runaway particle, a pressure solve that does not converge) is
    detected every step; evolve() then returns false with the step, time
    and particle in troubleMessage().

Usage
    Dictionaries read (see README):
    \table
        File                          | Entries
        constant/transportProperties  | rho, nu
        constant/g                    | value
        constant/cpmProperties        | dimensions, planeNormal, spacing,
                                        influenceRadius, wallLayers,
                                        freeSurface{}, operators{},
                                        densityWeight{}, collision{},
                                        shifting{}, pressureSource,
                                        densityRelaxation,
                                        wallPressureExtrapolation,
                                        clampNegativePressure
        constant/tankProperties       | tank{}, fluid{}
        system/fvSolution             | solvers{p{}}
        system/controlDict            | adjustTimeStep, maxCo, maxDeltaT
    \endtable

SourceFiles
    cpmSolver.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_cpmSolver_H
#define cpm_cpmSolver_H

#include "cpmTypes.H"
#include "cellLinkedList.H"
#include "densityWeight.H"
#include "taylorOperators.H"
#include "freeSurfaceModel.H"
#include "pressureEquation.H"
#include "particleCollision.H"
#include "particleShifting.H"
#include "cpmLinearSolver.H"
#include "tankShape.H"
#include "tankSolid.H"
#include "fluidRegion.H"
#include "cpmCloudFields.H"
#include "tankMotion.H"
#include "tankOutlineMesh.H"
#include "IOdictionary.H"
#include "uniformDimensionedFields.H"
#include <chrono>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                        Class cpmSolver Declaration
\*---------------------------------------------------------------------------*/

class cpmSolver
{
public:

    //- Wall-clock seconds of the parts of a step
    struct timings
    {
        scalar neighbours = 0;
        scalar operators = 0;
        scalar freeSurface = 0;
        scalar pressure = 0;
        scalar update = 0;
    };


private:

    // Private Data

        Time& runTime_;

        IOdictionary cpmDict_;
        IOdictionary tankDict_;
        IOdictionary transportDict_;
        IOdictionary solutionDict_;
        uniformDimensionedVectorField g_;

        spaceInfo space_;

        scalar rho0_;
        scalar nu_;

        //- Influence radius [m]
        scalar re_;

        label nWallLayers_;

        autoPtr<tankShape> tank_;

        //- The tank's walls at the current pose, for the free-surface test
        autoPtr<tankSolid> walls_;

        autoPtr<fluidRegion> fluid_;

        //- Tank kinematics from constant/dynamicMeshDict (registered)
        const tankMotion& motion_;

        //- Wall particle positions in the tank frame
        pointField x0Wall_;

        //- Wall normals (into the wall), tank frame (per wall particle)
        //  and global (per particle, zero for fluid)
        vectorField n0Wall_;
        vectorField nWall_;

        densityWeight weight_;

        //- Particle mass, Eq. (6)
        scalar mass_;

        cellLinkedList search_;
        neighbourList nbr_;

        taylorOperators ops_;

        autoPtr<freeSurfaceModel> freeSurface_;

        pressureEquation ppe_;

        particleCollision collision_;

        particleShifting shifting_;

        //- Pressure source: Eq. (3) (false), or incremental: the
        //  compression of this step's predictor, rho^n -> rho*, plus
        //  densityRelaxation_ x the accumulated error rho0 - rho^n
        bool incrementalSource_;

        //- Share of the accumulated density error corrected per step
        //  (incremental source only)
        scalar densityRelaxation_;

        //- Wall pressure extrapolated along the wall with the fluid's own
        //  acceleration, normal to it with the wall's (true), or with the
        //  wall's in every direction (Adami et al.; see pressureEquation)
        bool wallFluidAcc_;

        //- Cut negative fluid pressure at zero after the solve
        bool clampNegative_;

        autoPtr<cpmLinearSolver> pSolver_;

        //- Solver tried when pSolver_ does not converge (entry fallback
        //  of solvers.p: default direct, none to switch it off)
        autoPtr<cpmLinearSolver> pFallback_;

        //- Number of solves that needed the fallback
        label nFallbackSolves_;

        //- The particles (registered for output)
        cpmCloudFields cloud_;

        // Work arrays (grown, never shrunk)

            boolList isFree_;
            scalarField rhoN_;
            vectorField Ustar_;
            vectorField U0_;
            scalarField source_;
            scalarField pOld_;
            pointField xWallNew_;
            vectorField UWallNew_;
            vectorField AWallNew_;
            pointField xTank_;
            vectorField URigid_;
            vectorField ARigid_;
            pointField xDummy_;
            vectorField URelTank_;
            pointField xTankReflected_;

        label nFluid_;
        label nIsolated_;

        //- Fluid particles put back through a wall face in the last step
        label nReflected_;

        //- Fluid particles whose velocity the collision model changed
        label nCollided_;

        //- Largest particle shift of the last step [m]
        scalar maxShift_;

        //- Largest |a - g| of a fluid particle in the last step, and which
        scalar maxAcc_;
        label maxAccParticle_;

        //- Fluid speed taken as a blow-up [m/s] (entry speedLimit)
        scalar speedLimit_;
        label stepIndex_;

        bool adjustTimeStep_;
        scalar maxCo_;
        scalar maxDeltaT_;

        timings timings_;

        string trouble_;


    // Private Member Functions

        //- Read and check a positive scalar
        static scalar readPositive(const dictionary& dict, const word& key);

        //- The space (dimension, plane, L0) and the influence radius [m]
        //  from cpmProperties; returns r_e (the members that follow
        //  space_ in the class need both at construction)
        static scalar readSpace(const dictionary& dict, spaceInfo& space);

        //- Create the particles from the tank and fluid region
        void generateParticles();

        //- Neighbours, density, free surface and operators at the current
        //  positions; false on a runaway particle
        bool updateGeometry();

        //- Non-finite values, fluid outside the tank; false on trouble
        bool checkState();

        //- Record trouble at particle i
        void setTrouble(const string& what, const label i);

        //- Write constant/polyMesh and case.foam if not there
        void writeOutline() const;

        //- Wall particles to the tank pose at time t (positions, velocity,
        //  acceleration for the wall pressure condition)
        void moveWalls(const scalar t);

        //- Moving tank: fluid positions in the tank frame into xTank_ and
        //  the rigid-body velocity of the tank at them into URigid_ (at
        //  rest the tank frame is the global one and nothing is done)
        void fluidInTankFrame(const scalar t);

        //- Elapsed seconds since t0, and reset t0
        static scalar lap(std::chrono::steady_clock::time_point& t0);


public:

    // Constructors

        //- Read the case; restart from the cloud in the start time folder
        //  if there is one, else generate the particles (written at once)
        explicit cpmSolver(Time& runTime);


    // Member Functions

        //- Set the time step (adjustTimeStep yes: maxCo on the fluid
        //  velocity, at most maxDeltaT, growth limited to 20 % a step)
        void setDeltaT();

        //- Advance one time step (runTime already incremented); false on
        //  numerical trouble
        bool evolve();

        //- The trouble found by the last evolve()
        const string& troubleMessage() const { return trouble_; }

        const cpmCloudFields& cloud() const { return cloud_; }
        const spaceInfo& space() const { return space_; }
        label nFluid() const { return nFluid_; }
        const timings& lastTimings() const { return timings_; }

        //- Largest fluid particle speed
        scalar maxFluidSpeed() const;
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
