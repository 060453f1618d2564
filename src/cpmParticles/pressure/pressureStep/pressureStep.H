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
    carries no tension).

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
