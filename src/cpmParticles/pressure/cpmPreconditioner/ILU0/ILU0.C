/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "ILU0.H"
#include "cpmTypes.H"
#include "cpmVectorOps.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
    defineTypeNameAndDebug(ILU0, 0);
    addToRunTimeSelectionTable(cpmPreconditioner, ILU0, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::ILU0::ILU0(const dictionary& solverDict)
:
    cpmPreconditioner(solverDict),
    APtr_(nullptr)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cpm::ILU0::update(const cpmSparseMatrix& A)
{
    APtr_ = &A;

    const label n = A.n();
    const label nz = A.nnz();

    resizeWork(lu_, nz);
    resizeWork(invDiag_, n);
    if (colPos_.size() < n)
    {
        const label old = colPos_.size();
        colPos_.resize(n);
        for (label i = old; i < n; ++i)
        {
            colPos_[i] = -1;
        }
    }

    const label* __restrict__ rs = A.rowStarts().cdata();
    const label* __restrict__ c = A.cols().cdata();
    const label* __restrict__ dp = A.diagPos().cdata();
    scalar* __restrict__ lu = lu_.data();
    scalar* __restrict__ invD = invDiag_.data();
    label* __restrict__ pos = colPos_.data();

    vectorOps::copy(nz, A.vals().cdata(), lu);

    label nFixed = 0;

    for (label i = 0; i < n; ++i)
    {
        const label s = rs[i];
        const label e = rs[i + 1];
        const label d = dp[i];

        if (d < 0)
        {
            // Empty row: acts as identity
            invD[i] = 1;
            continue;
        }

        for (label k = s; k < e; ++k)
        {
            pos[c[k]] = k;
        }

        // Columns ascending, so every L_ij used below is already final
        for (label k = s; k < d; ++k)
        {
            const label j = c[k];
            const scalar lij = (lu[k] *= invD[j]);

            if (dp[j] < 0)
            {
                continue;
            }
            for (label m = dp[j] + 1; m < rs[j + 1]; ++m)
            {
                const label p = pos[c[m]];
                if (p >= 0)
                {
                    lu[p] -= lij*lu[m];
                }
            }
        }

        scalar pivot = lu[d];
        scalar rowMax = 0;
        for (label k = s; k < e; ++k)
        {
            rowMax = max(rowMax, mag(lu[k]));
            pos[c[k]] = -1;
        }
        if (mag(pivot) <= 1e-12*rowMax)
        {
            pivot = (pivot < 0 ? -rowMax : rowMax);
            lu[d] = pivot;
            ++nFixed;
        }
        invD[i] = (pivot != 0) ? 1.0/pivot : 1.0;
    }

    if (nFixed)
    {
        WarningInFunction
            << nFixed << " vanishing ILU0 pivots of the " << n << 'x' << n
            << " matrix replaced by their row's largest magnitude" << endl;
    }
}


void Foam::cpm::ILU0::precondition
(
    const scalar* __restrict__ r,
    scalar* __restrict__ z
) const
{
    const cpmSparseMatrix& A = *APtr_;
    const label n = A.n();
    const label* __restrict__ rs = A.rowStarts().cdata();
    const label* __restrict__ c = A.cols().cdata();
    const label* __restrict__ dp = A.diagPos().cdata();
    const scalar* __restrict__ lu = lu_.cdata();
    const scalar* __restrict__ invD = invDiag_.cdata();

    // L y = r (unit diagonal), y stored in z
    for (label i = 0; i < n; ++i)
    {
        scalar s = r[i];
        const label d = dp[i];
        for (label k = rs[i]; k < d; ++k)
        {
            s -= lu[k]*z[c[k]];
        }
        z[i] = s;
    }

    // U z = y, in place
    for (label i = n - 1; i >= 0; --i)
    {
        const label d = dp[i];
        if (d < 0)
        {
            continue;
        }
        scalar s = z[i];
        for (label k = d + 1; k < rs[i + 1]; ++k)
        {
            s -= lu[k]*z[c[k]];
        }
        z[i] = s*invD[i];
    }
}


// ************************************************************************* //
