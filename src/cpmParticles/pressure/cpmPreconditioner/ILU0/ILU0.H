/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::ILU0

Description
    Incomplete LU factorisation with zero fill-in, ILU(0): L (unit lower)
    and U are restricted to the sparsity pattern of A and share its CSR
    arrays, so that the factor needs one array of nnz values plus the
    inverse pivots. This is the preconditioner of the paper's GMRES
    solver of the pressure Poisson equation.

    The factorisation (IKJ variant) and the triangular solves are
    recurrences over the rows and run serially; all storage is member
    data that only grows. A pivot that vanishes relative to its row (not
    possible for the M-matrix-like PPE, but possible for a badly assembled
    row) is replaced by the row's largest magnitude, with a warning.

Usage
    \verbatim
    preconditioner  ILU0;
    \endverbatim

SourceFiles
    ILU0.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_ILU0_H
#define cpm_ILU0_H

#include "cpmPreconditioner.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                            Class ILU0 Declaration
\*---------------------------------------------------------------------------*/

class ILU0
:
    public cpmPreconditioner
{
    // Private Data

        //- The factorised matrix (pattern only is used)
        const cpmSparseMatrix* APtr_;

        //- L (strictly lower part, unit diagonal implied) and U values,
        //  on the pattern of A
        DynamicList<scalar> lu_;

        //- 1/U_ii
        DynamicList<scalar> invDiag_;

        //- Position in row i of each column during the factorisation,
        //  -1 elsewhere (kept all -1 between rows)
        DynamicList<label> colPos_;


public:

    //- Runtime type information
    TypeName("ILU0");


    // Constructors

        explicit ILU0(const dictionary& solverDict);


    //- Destructor
    virtual ~ILU0() = default;


    // Member Functions

        virtual void update(const cpmSparseMatrix& A);

        virtual void precondition
        (
            const scalar* __restrict__ r,
            scalar* __restrict__ z
        ) const;
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
