/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "identityPreconditioner.H"
#include "cpmVectorOps.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
    defineTypeNameAndDebug(identityPreconditioner, 0);
    addToRunTimeSelectionTable
    (
        cpmPreconditioner,
        identityPreconditioner,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::identityPreconditioner::identityPreconditioner
(
    const dictionary& solverDict
)
:
    cpmPreconditioner(solverDict),
    n_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cpm::identityPreconditioner::update(const cpmSparseMatrix& A)
{
    n_ = A.n();
}


void Foam::cpm::identityPreconditioner::precondition
(
    const scalar* __restrict__ r,
    scalar* __restrict__ z
) const
{
    vectorOps::copy(n_, r, z);
}


// ************************************************************************* //
