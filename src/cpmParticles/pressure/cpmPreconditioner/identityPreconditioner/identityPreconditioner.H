/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::identityPreconditioner

Description
    No preconditioning, M = I.

Usage
    \verbatim
    preconditioner  none;
    \endverbatim

SourceFiles
    identityPreconditioner.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_identityPreconditioner_H
#define cpm_identityPreconditioner_H

#include "cpmPreconditioner.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                   Class identityPreconditioner Declaration
\*---------------------------------------------------------------------------*/

class identityPreconditioner
:
    public cpmPreconditioner
{
    // Private Data

        label n_;


public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        explicit identityPreconditioner(const dictionary& solverDict);


    //- Destructor
    virtual ~identityPreconditioner() = default;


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
