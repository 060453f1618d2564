/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::cpmPreconditioner

Description
    Run-time selectable preconditioner M ~ A of the Krylov pressure solvers
    (GMRES, BiCGStab), which apply it from the right: they solve
    A M^-1 u = b, x = M^-1 u, so that the residual they monitor is the
    true residual b - A x.

    Selected by the 'preconditioner' entry of the solver dictionary:

    \verbatim
    p
    {
        solver          GMRES;
        preconditioner  ILU0;       // ILU0 | diagonal | none
    }
    \endverbatim

Usage
    \table
        Property       | Description                  | Required | Default
        preconditioner | ILU0, diagonal or none       | no       | ILU0
    \endtable

SourceFiles
    cpmPreconditioner.C
    cpmPreconditionerNew.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_cpmPreconditioner_H
#define cpm_cpmPreconditioner_H

#include "cpmSparseMatrix.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                      Class cpmPreconditioner Declaration
\*---------------------------------------------------------------------------*/

class cpmPreconditioner
{
public:

    //- Runtime type information
    TypeName("cpmPreconditioner");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            cpmPreconditioner,
            dictionary,
            (
                const dictionary& solverDict
            ),
            (solverDict)
        );


    // Constructors

        explicit cpmPreconditioner(const dictionary& solverDict);


    // Selectors

        //- Select from the solver dictionary's 'preconditioner' entry
        //  (default ILU0); an unknown name lists the valid ones
        static autoPtr<cpmPreconditioner> New(const dictionary& solverDict);


    //- Destructor
    virtual ~cpmPreconditioner() = default;


    // Member Functions

        //- Build the preconditioner of A (called once per solve; A must
        //  stay unchanged while precondition() is used)
        virtual void update(const cpmSparseMatrix& A) = 0;

        //- z = M^-1 r (z and r distinct, both of size A.n())
        virtual void precondition
        (
            const scalar* __restrict__ r,
            scalar* __restrict__ z
        ) const = 0;
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
