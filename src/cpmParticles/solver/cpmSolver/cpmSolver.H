/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::cpmSolver

Description
    The Consistent Particle Method of Luo, Koh & Bai: owns the particles
    and the models and advances one time step with the predictor-corrector
    scheme of the paper's Section 2.1:

      0. walls to the tank's pose at the new time (tankWalls)
      1. predictor: v* = v + dt (g + nu lap v) + the wall shear stress
         (wallFriction), x* = x + dt v* (nu lap v from the previous
         step's operators; off when nu = 0)
      2. neighbours at x* (cell-linked list, radius r_e)
      3. density rho* (Eq. 4), free-surface recognition (Section 2.3)
      4. Taylor operators at x* (Eqs. 7-11)
      5. pressure Poisson equation with wall particles implicit
         (pressureStep)
      6. corrector: v = v* - dt/rho0 grad p, x = x* - dt^2/rho0 grad p
      7. collision of pairs that came too close (particleCollision)
      8. particle shifting against disorder (particleShifting)
      9. wall guard (tankWalls) and trouble detection (cpmDiagnostics)

    The case description is the registered cpmSettings. evolve() returns
    false on numerical trouble, with the step, time and particle in
    troubleMessage().

    In a parallel run (cpmDomain) the steps run on the process's owned and
    ghost particles; what the serial run computes at the start of a step
    from the last step's neighbours (rho^n, the viscous term) is computed
    at the end of the last one and carried by the particles through the
    migration and the fresh ghosts; the pressure is solved distributed.
    Trouble on one process stops all of them, the first one's message
    reported.

Usage
    Dictionaries: see cpmSettings, tankWalls, pressureStep and the models;
    constant/cpmProperties also holds freeSurface{}, operators{},
    densityWeight{}, collision{}, shifting{} and wallFriction{}, and
    \table
        Property        | Description                          | Required | Default
        correctorLimit  | largest move of a particle by the pressure correction in one step [L0], 0 < c <= 1 | no | 0.5
    \endtable
    The corrector's move dt^2 |grad p|/rho of a particle is capped at
    correctorLimit L0 (its velocity change scaled down, the log counts
    them): the PPE of a cluster of particles bunched closer than L0 asks
    for a move of a spacing or more in one step, which the next step
    cannot follow (docs/impacts.md). A flow resolved at maxCo 0.2 never
    comes near the cap: a velocity at most reverses, 2 maxCo L0 = 0.4 L0.

SourceFiles
    cpmSolver.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_cpmSolver_H
#define cpm_cpmSolver_H

#include "cpmSettings.H"
#include "cpmCloudFields.H"
#include "tankWalls.H"
#include "cpmDomain.H"
#include "cellLinkedList.H"
#include "densityWeight.H"
#include "taylorOperators.H"
#include "freeSurfaceModel.H"
#include "pressureStep.H"
#include "particleCollision.H"
#include "particleShifting.H"
#include "wallFriction.H"
#include "cpmDiagnostics.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

class cpmTime;

/*---------------------------------------------------------------------------*\
                        Class cpmSolver Declaration
\*---------------------------------------------------------------------------*/

class cpmSolver
{
    // Private Data

        Time& runTime_;

        //- runTime_ as cpmSloshFoam's Time, which counts the output
        //  phase; null for another Time
        const cpmTime* cpmRunTime_;

        const cpmSettings& settings_;

        const spaceInfo& space_;

        //- The particles (registered for output), fluid first
        cpmCloudFields cloud_;

        tankWalls walls_;

        densityWeight weight_;

        //- Particle mass, Eq. (6)
        scalar mass_;

        cellLinkedList search_;
        neighbourList nbr_;

        taylorOperators ops_;

        autoPtr<freeSurfaceModel> freeSurface_;

        pressureStep pressure_;

        autoPtr<particleCollision> collision_;

        autoPtr<particleShifting> shifting_;

        autoPtr<wallFriction> friction_;

        cpmDiagnostics diagnostics_;

        //- The process's share of a parallel run (else null)
        autoPtr<cpmDomain> domain_;

        //- A parallel run's trouble, as the master reports it
        string parallelTrouble_;

        label nFluid_;
        label nIsolated_;

        //- Fluid particles whose velocity the collision model changed
        label nCollided_;

        //- Largest particle shift of the last step [m]
        scalar maxShift_;

        //- The function objects were checked (at the first step, once
        //  Time has started them)
        bool functionsChecked_;

        //- Largest move by the pressure correction in one step [m]
        scalar correctorLimit_;

        //- Fluid particles whose correction was capped in the last step
        label nLimited_;

        //- Largest move the last step's correction asked for [m]
        scalar maxCorrection_;

        // Work arrays (grown, never shrunk)

            boolList isFree_;
            vectorField Ustar_;
            vectorField U0_;


    // Private Member Functions

        //- Create the particles from the tank and fluid region, with the
        //  hydrostatic pressure as the first solve's initial guess
        void generateParticles();

        //- Number of fluid particles; FatalError unless they come first
        label countFluid() const;

        //- Log the active models
        void writeInfo() const;

        //- Step 1
        void predictor(const scalar dt);

        //- Steps 2-4 at the current positions; false on a runaway particle
        bool updateGeometry();

        //- Step 6, and the step's acceleration a = (U - U^n)/dt
        void corrector(const scalar dt);

        //- Step 9: trouble checks around the wall guard; false on trouble
        bool checkState();

        //- Steps 0-9 on the particles held (owned and ghosts)
        bool step();

        //- A parallel run, at the end of a step: rho^n and nu lap U^n of
        //  the next step, which the particles carry through the migration
        void carryNextStepState(const bool withGhosts);

        //- Fluid particles owned by this process (all in a serial run)
        label nOwnedFluid() const;

        //- The tank's pose at time t (identity at rest)
        septernion tankPose(const scalar t) const;

        //- A parallel run: true if ok on every process; else the first
        //  process's trouble becomes everyone's troubleMessage()
        bool syncOk(const bool ok);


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
        const string& troubleMessage() const
        {
            return
                parallelTrouble_.empty()
              ? diagnostics_.troubleMessage()
              : parallelTrouble_;
        }

        const cpmCloudFields& cloud() const { return cloud_; }
        const spaceInfo& space() const { return space_; }
        label nFluid() const { return nFluid_; }
        const cpmDiagnostics::timings& lastTimings() const
        {
            return diagnostics_.time();
        }

        //- Largest fluid particle speed
        scalar maxFluidSpeed() const;
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
