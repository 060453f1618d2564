/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::hypreSolver

Description
    The pressure system solved by hypre (Debian's libhypre-dev, 2.26):
    FlexGMRES, GMRES or BiCGSTAB preconditioned by BoomerAMG (algebraic
    multigrid, one V-cycle per application), or BoomerAMG on its own.
    The matrix goes to hypre's IJ / ParCSR interface once per step (its
    pattern changes with the neighbours). In a parallel run
    (solveDistributed) each process gives the rows it owns, numbered
    globally, and hypre solves on MPI_COMM_WORLD: the only pressure solver
    of parallel runs. In a serial run MPI is initialised here (one
    process) if nobody has; hypre 2.26 of Debian has no OpenMP, so a solve
    uses one core.

    Residuals are those of every cpmLinearSolver (||b - A x||/||b||,
    computed here before and after hypre's solve); hypre is asked for
    max(tolerance, relTol x initial residual) relative to ||b||.

Usage
    In system/fvSolution, solvers.p:
    \table
        Property        | Description                                  | Required | Default
        solver          | hypre                                        | yes      |
        method          | GMRES, FlexGMRES, BiCGSTAB or BoomerAMG      | no       | GMRES
        preconditioner  | BoomerAMG or none (Krylov methods)           | no       | BoomerAMG
        nKrylov         | (Flex)GMRES restart length, >= 1             | no       | 30
        coarsening      | PMIS, HMIS or Falgout                        | no       | PMIS
        interpolation   | extendedI or classical                       | no       | extendedI
        relaxation      | l1GaussSeidel, symmetricGaussSeidel, l1Jacobi | no      | l1GaussSeidel
        strongThreshold | AMG strength of connection, in (0, 1)        | no       | 0.7
        aggressiveLevels | levels of aggressive coarsening, >= 0       | no       | 1
    \endtable
    (and tolerance, relTol, maxIter, minIter as every solver). minIter is
    not supported by hypre's Krylov methods and must be 0. The defaults
    are the fastest of the settings measured on the 3D prismatic tank
    (docs/linearSolvers.md): the 3D CPM stencil has 30-60 entries a row,
    and BoomerAMG's set-up with hypre's own defaults costs more than the
    solve.

SourceFiles
    hypreSolver.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_hypreSolver_H
#define cpm_hypreSolver_H

#include "cpmLinearSolver.H"
#include "DynamicList.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                         Class hypreSolver Declaration
\*---------------------------------------------------------------------------*/

class hypreSolver
:
    public cpmLinearSolver
{
public:

    enum class methodType { FlexGMRES, GMRES, BiCGSTAB, BoomerAMG };

    //- hypre's numbers of the BoomerAMG choices
    enum class coarseningType { HMIS = 10, PMIS = 8, Falgout = 6 };
    enum class interpolationType { extendedI = 6, classical = 0 };
    enum class relaxationType
    {
        l1GaussSeidel = 8, symmetricGaussSeidel = 6, l1Jacobi = 18
    };

    static const Enum<methodType> methodNames;
    static const Enum<coarseningType> coarseningNames;
    static const Enum<interpolationType> interpolationNames;
    static const Enum<relaxationType> relaxationNames;


private:

    // Private Data

        methodType method_;
        bool amgPreconditioner_;
        label nKrylov_;
        label coarsening_;
        label interpolation_;
        label relaxation_;
        scalar strongThreshold_;
        label aggressiveLevels_;

        //- Work storage (only grows)
        DynamicList<int> rows_;
        DynamicList<int> rowSizes_;
        DynamicList<int> cols_;
        DynamicList<scalar> vals_;
        DynamicList<scalar> bSigned_;
        DynamicList<scalar> xOwned_;

        //- The last distributed solve: iterations, multigrid levels, the
        //  messages and values this process sends for a product with the
        //  matrix, and the same summed over the levels' A and P
        FixedList<label, 6> traffic_;


    // Private Member Functions

        //- Initialise MPI (one process) and hypre once per program
        static void initialise();

        //- Build the IJ system of rows [ilower, iupper] (global numbers:
        //  rows_, rowSizes_, cols, vals_, bSigned_ of this process), solve
        //  it to the relative tolerance target from x, write x; returns
        //  the iterations and, in res2, ||b - A x||^2 (over all processes
        //  when distributed: MPI_COMM_WORLD, else MPI_COMM_SELF)
        label runHypre
        (
            const bool distributed,
            const label ilower,
            const label iupper,
            const UList<int>& cols,
            const scalar target,
            UList<scalar>& x,
            scalar& res2
        );


public:

    //- Runtime type information
    TypeName("hypre");


    // Constructors

        hypreSolver(const word& fieldName, const dictionary& dict);


    //- Destructor
    virtual ~hypreSolver() = default;


    // Member Functions

        virtual solverPerformance solve
        (
            const cpmSparseMatrix& A,
            UList<scalar>& x,
            const UList<scalar>& b
        );

        //- The rows of a parallel run's system owned by this process
        //  (ownedRows: local rows of A, in global order from ilower),
        //  solved with all processes; globalOf: global number of every
        //  local row of A (-1: not a row anywhere, the entry dropped).
        //  x: local rows, the non-owned ones holding their owners' values
        //  (for the initial residual). Residuals as in solve(), over all
        //  processes.
        //- The last distributed solve's traffic (traffic_)
        const FixedList<label, 6>& traffic() const { return traffic_; }

        solverPerformance solveDistributed
        (
            const cpmSparseMatrix& A,
            const labelUList& ownedRows,
            const labelUList& globalOf,
            const label ilower,
            UList<scalar>& x,
            const UList<scalar>& b
        );
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
