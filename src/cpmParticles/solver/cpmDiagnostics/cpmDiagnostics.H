/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::cpmDiagnostics

Description
    Trouble detection and the per-step log of the CPM solver. Trouble is
    non-finite values, a fluid particle faster than the speed limit or than
    one spacing per step (a blow-up under way: stopped before the values
    overflow), or a failure the solver reports (fail()); the message names
    the step, the time and the particle. The step's log line ends with the
    largest non-gravitational acceleration of a fluid particle, which rises
    over a few steps before a blow-up.

SourceFiles
    cpmDiagnostics.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_cpmDiagnostics_H
#define cpm_cpmDiagnostics_H

#include "cpmSettings.H"
#include "cpmCloudFields.H"
#include "taylorOperators.H"
#include "pressureEquation.H"
#include "cpmDomain.H"
#include <chrono>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                       Class cpmDiagnostics Declaration
\*---------------------------------------------------------------------------*/

class cpmDiagnostics
{
public:

    //- Wall-clock seconds of the parts of a step. pressureAssembly is the
    //  source and matrix part of pressure; the optional models' shares of
    //  update are negative when the model is off (not printed); output is
    //  the writing (time folders, function objects) done since the last
    //  step's line, negative when the run's Time does not count it
    struct timings
    {
        scalar neighbours = 0;
        scalar operators = 0;
        scalar freeSurface = 0;
        scalar pressure = 0;
        scalar pressureAssembly = 0;
        scalar update = 0;
        scalar viscosity = -1;
        scalar wallFriction = -1;
        scalar collision = -1;
        scalar shifting = -1;
        scalar output = -1;
    };


private:

    // Private Data

        const cpmSettings& settings_;

        const cpmCloudFields& cloud_;

        label stepIndex_;

        //- Largest |a - g| of a fluid particle in the last step, and which
        scalar maxAcc_;
        label maxAccParticle_;

        timings timings_;

        string trouble_;


    // Private Member Functions

        //- The step's timing line
        void writeTimings() const;


public:

    // Constructors

        cpmDiagnostics(const cpmSettings& settings, const cpmCloudFields& c);


    // Member Functions

        void newStep() { ++stepIndex_; }

        label stepIndex() const { return stepIndex_; }

        timings& time() { return timings_; }
        const timings& time() const { return timings_; }

        //- Record trouble at particle i (-1: none); returns false
        bool fail(const string& what, const label i);

        //- The trouble found last
        const string& troubleMessage() const { return trouble_; }

        //- Non-finite position, velocity or pressure
        bool checkFinite();

        //- A fluid particle above the speed limit or faster than one
        //  spacing per step
        bool checkSpeed(const label nFluid, const scalar dt);

        //- Find the largest |a - g| of the fluid particles
        void accelerationPeak(const label nFluid);

        //- The step's log lines
        //- The step's line of a parallel run: counts over the owned
        //  particles of all processes, and the timings of this one
        void writeParallelStep
        (
            const cpmDomain& domain,
            const taylorOperators& ops,
            const pressureEquation& ppe,
            const scalar maxShift
        ) const;

        void writeStep
        (
            const label nFluid,
            const label nFree,
            const label nIsolated,
            const taylorOperators& ops,
            const pressureEquation& ppe,
            const label nCollided,
            const scalar maxShift
        ) const;
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
