/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::jacobiPreconditioner

Description
    Diagonal (Jacobi) preconditioner, M = diag(A). A zero diagonal (empty
    row) is treated as 1.

Usage
    \verbatim
    preconditioner  diagonal;
    \endverbatim

SourceFiles
    jacobiPreconditioner.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_jacobiPreconditioner_H
#define cpm_jacobiPreconditioner_H

#include "cpmPreconditioner.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                    Class jacobiPreconditioner Declaration
\*---------------------------------------------------------------------------*/

class jacobiPreconditioner
:
    public cpmPreconditioner
{
    // Private Data

        //- 1/A_ii
        DynamicList<scalar> invDiag_;


public:

    //- Runtime type information
    TypeName("diagonal");


    // Constructors

        explicit jacobiPreconditioner(const dictionary& solverDict);


    //- Destructor
    virtual ~jacobiPreconditioner() = default;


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
