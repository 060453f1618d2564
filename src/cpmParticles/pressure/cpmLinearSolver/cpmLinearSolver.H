/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::cpmLinearSolver

Description
    Run-time selectable solver for the (non-symmetric) pressure Poisson
    system A x = b in cpmSparseMatrix form, selected like OpenFOAM's
    fvSolution solvers, from system/fvSolution:

    \verbatim
    solvers
    {
        p
        {
            solver          GMRES;      // GMRES | BiCGStab | direct
            preconditioner  ILU0;       // ILU0 | diagonal | none
            tolerance       1e-8;       // absolute, on the normalised residual
            relTol          0;          // ratio to the initial residual
            maxIter         1000;
            nKrylov         50;         // GMRES restart length
        }
    }
    \endverbatim

    Residuals are normalised as ||b - A x||_2 / ||b||_2 (1 when b = 0 and
    x = 0; then the solve returns at once). Each solve returns an OpenFOAM
    solverPerformance, printed by the caller in the usual format
    "GMRES:  Solving for p, Initial residual = ..., Final residual = ...,
    No Iterations N".

SourceFiles
    cpmLinearSolver.C
    cpmLinearSolverNew.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_cpmLinearSolver_H
#define cpm_cpmLinearSolver_H

#include "cpmSparseMatrix.H"
#include "SolverPerformance.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                        Class cpmLinearSolver Declaration
\*---------------------------------------------------------------------------*/

class cpmLinearSolver
{
protected:

    // Protected Data

        //- Name of the solved field (for the log)
        word fieldName_;

        //- The solver's dictionary (solvers.p)
        dictionary dict_;

        scalar tolerance_;
        scalar relTol_;
        label maxIter_;
        label minIter_;


public:

    //- Runtime type information
    TypeName("cpmLinearSolver");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            cpmLinearSolver,
            dictionary,
            (
                const word& fieldName,
                const dictionary& dict
            ),
            (fieldName, dict)
        );


    // Constructors

        cpmLinearSolver(const word& fieldName, const dictionary& dict);


    // Selectors

        //- Select from dict's 'solver' entry; an unknown name is a
        //  FatalIOError listing the valid names
        static autoPtr<cpmLinearSolver> New
        (
            const word& fieldName,
            const dictionary& dict
        );


    //- Destructor
    virtual ~cpmLinearSolver() = default;


    // Member Functions

        //- Solve A x = b, x holding the initial guess on entry
        virtual solverPerformance solve
        (
            const cpmSparseMatrix& A,
            scalarField& x,
            const scalarField& b
        ) = 0;
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
