/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "jacobiPreconditioner.H"
#include "cpmVectorOps.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
    defineTypeNameAndDebug(jacobiPreconditioner, 0);
    addToRunTimeSelectionTable
    (
        cpmPreconditioner,
        jacobiPreconditioner,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::jacobiPreconditioner::jacobiPreconditioner
(
    const dictionary& solverDict
)
:
    cpmPreconditioner(solverDict)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cpm::jacobiPreconditioner::update(const cpmSparseMatrix& A)
{
    const label n = A.n();
    invDiag_.resize(n);

    const label* __restrict__ dp = A.diagPos().cdata();
    const scalar* __restrict__ v = A.vals().cdata();
    scalar* __restrict__ invD = invDiag_.data();

    #pragma omp parallel for schedule(static) if(n > vectorOps::ompMinSize)
    for (label i = 0; i < n; ++i)
    {
        const scalar d = (dp[i] >= 0) ? v[dp[i]] : 0;
        invD[i] = (d != 0) ? 1.0/d : 1.0;
    }
}


void Foam::cpm::jacobiPreconditioner::precondition
(
    const scalar* __restrict__ r,
    scalar* __restrict__ z
) const
{
    const label n = invDiag_.size();
    const scalar* __restrict__ invD = invDiag_.cdata();

    #pragma omp parallel for schedule(static) if(n > vectorOps::ompMinSize)
    for (label i = 0; i < n; ++i)
    {
        z[i] = invD[i]*r[i];
    }
}


// ************************************************************************* //
