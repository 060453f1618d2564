/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::pressureStep

Description
    Step 5 of the paper's Section 2.1: the pressure of the corrector. Forms
    the source (pressureSource model), assembles the Poisson equation with
    the wall rows (pressureEquation), solves it from the previous pressure
    with the linear solver of system/fvSolution solvers.p and, when that
    does not converge, again from the same start with the fallback solver;
    optionally cuts negative fluid pressure at zero (MPS practice: liquid
    carries no tension). In a parallel run (setDomain) the owned rows are
    solved with all processes by hypre (solvers.p must be solver hypre;
    no fallback) and the ghosts get their owners' pressure.

Usage
    \table
        File                   | Entry                 | Default
        system/fvSolution      | solvers.p{}           | (required)
        system/fvSolution      | solvers.p.fallback    | direct (none: off)
        constant/cpmProperties | pressureSource        | incremental
        constant/cpmProperties | densityRelaxation     | 0.1 (incremental)
        constant/cpmProperties | wallPressureExtrapolation | fluidAcceleration
    \endtable

SourceFiles
    pressureStep.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_pressureStep_H
#define cpm_pressureStep_H

#include "cpmSettings.H"
#include "pressureEquation.H"
#include "pressureSource.H"
#include "cpmLinearSolver.H"
#include "cpmDomain.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                        Class pressureStep Declaration
\*---------------------------------------------------------------------------*/

class pressureStep
{
    // Private Data

        const cpmSettings& settings_;

        pressureEquation ppe_;

        autoPtr<pressureSource> source_;

        autoPtr<cpmLinearSolver> solver_;

        //- Solver tried when solver_ does not converge (or none)
        autoPtr<cpmLinearSolver> fallback_;

        //- The process's particles in a parallel run (else null)
        const cpmDomain* domain_;

        //- Parallel run: the hypre solver, and work arrays
        class hypreSolver* hypre_;
        DynamicList<label> ownedRows_;
        DynamicList<label> globalOfRow_;
        labelField globalOf_;
        DynamicList<scalar> xRows_;
        label nDropped_;

        //- Number of solves that needed the fallback
        label nFallbackSolves_;

        //- Wall time of the last solve's source and matrix assembly [s]
        scalar assemblyTime_;

        // Work arrays (grown, never shrunk)

            scalarField b_;
            scalarField pOld_;


public:

    // Constructors

        explicit pressureStep(const cpmSettings& settings);


    // Member Functions

        //- Whether the wall rows need the walls' normals
        bool needsWallNormals() const { return ppe_.needsWallNormals(); }

        //- Before the predictor, at x^n (a source may need rho^n)
        void storeOldState
        (
            const vectorField& x,
            const neighbourList& nbr,
            const densityWeight& weight,
            const scalar mass
        );

        //- Source, assembly and solve at x*; p holds the previous pressure
        //  on entry and the new one on return. a: the cloud's
        //  accelerations (walls': the wall's; fluid's: the last step's),
        //  wallNormal: per particle (see pressureEquation)
        solverPerformance solve
        (
            const vectorField& x,
            const UList<label>& kind,
            const boolList& isFree,
            const neighbourList& nbr,
            const taylorOperators& ops,
            const densityWeight& weight,
            const scalarField& rhoStar,
            const scalar dt,
            const vectorField& a,
            const vectorField& wallNormal,
            const label nFluid,
            scalarField& p
        );

        const pressureEquation& equation() const { return ppe_; }

        //- Whether the source needs the density at x^n
        bool needsOldDensity() const { return source_->needsOldDensity(); }

        //- A parallel run: the density at x^n computed by the solver
        void setOldDensity(const scalarField& rhoN)
        {
            source_->setOldDensity(rhoN);
        }

        //- A parallel run: solve the owned rows with the other processes
        //  (needs solver hypre; FatalIOError naming system/fvSolution
        //  otherwise)
        void setDomain(const cpmDomain& domain);

        //- The parallel solve (setDomain)
        solverPerformance solveDistributed(scalarField& p);

        //- Parallel run: matrix entries of owned rows dropped at the last
        //  solve because the column's owner did not make it a row (a
        //  halo too thin for the free-surface decision; 0 expected)
        label nDropped() const { return nDropped_; }

        label nFallbackSolves() const { return nFallbackSolves_; }

        //- Wall time of the last solve's assembly (source and matrix) [s]
        scalar assemblyTime() const { return assemblyTime_; }

        //- Log the solver, source and wall condition
        void writeInfo(Ostream& os) const;
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
