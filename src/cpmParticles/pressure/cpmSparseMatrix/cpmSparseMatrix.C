/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cpmSparseMatrix.H"
#include "cpmTypes.H"
#include "error.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cpm::cpmSparseMatrix::setPattern
(
    const label n,
    const UList<label>& rowSizes
)
{
    if (n < 0 || rowSizes.size() != n)
    {
        FatalErrorInFunction
            << "Matrix size " << n << " but " << rowSizes.size()
            << " row sizes given" << exit(FatalError);
    }

    n_ = n;

    // DynamicList::resize only reallocates beyond the capacity reached
    resizeWork(rowStart_, n + 1);
    rowStart_[0] = 0;
    for (label i = 0; i < n; ++i)
    {
        if (rowSizes[i] < 0)
        {
            FatalErrorInFunction
                << "Negative size " << rowSizes[i] << " of row " << i
                << exit(FatalError);
        }
        rowStart_[i + 1] = rowStart_[i] + rowSizes[i];
    }

    const label nz = rowStart_[n];
    resizeWork(cols_, nz);
    resizeWork(vals_, nz);
    resizeWork(diagPos_, n);
}


void Foam::cpm::cpmSparseMatrix::finalise()
{
    const label n = n_;
    const label* __restrict__ rs = rowStart_.cdata();
    label* __restrict__ c = cols_.data();
    scalar* __restrict__ v = vals_.data();
    label* __restrict__ dp = diagPos_.data();

    // Rows are short (tens of entries): an in-place insertion sort of the
    // (column, value) pairs needs no scratch storage.  Errors are only
    // marked here (diagPos = -2: duplicate, -3: column out of range) and
    // reported outside the parallel region.
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        const label s = rs[i];
        const label e = rs[i + 1];

        for (label k = s + 1; k < e; ++k)
        {
            const label ck = c[k];
            const scalar vk = v[k];
            label j = k - 1;
            while (j >= s && c[j] > ck)
            {
                c[j + 1] = c[j];
                v[j + 1] = v[j];
                --j;
            }
            c[j + 1] = ck;
            v[j + 1] = vk;
        }

        label d = -1;
        for (label k = s; k < e; ++k)
        {
            if (c[k] < 0 || c[k] >= n)
            {
                d = -3;
                break;
            }
            if (k > s && c[k] == c[k - 1])
            {
                d = -2;
                break;
            }
            if (c[k] == i)
            {
                d = k;
            }
        }
        dp[i] = d;
    }

    for (label i = 0; i < n; ++i)
    {
        if (dp[i] >= 0 || rs[i + 1] == rs[i])
        {
            continue;
        }

        FatalErrorInFunction
            << "Row " << i << " of the " << n << 'x' << n
            << " matrix: ";

        if (dp[i] == -1)
        {
            FatalError<< "no diagonal entry";
        }
        else if (dp[i] == -2)
        {
            FatalError<< "duplicate column entries";
        }
        else
        {
            FatalError<< "column index outside [0, " << n << ')';
        }

        FatalError
            << "; columns "
            << SubList<label>(cols_, rs[i + 1] - rs[i], rs[i])
            << exit(FatalError);
    }
}


void Foam::cpm::cpmSparseMatrix::Amul
(
    const UList<scalar>& x,
    UList<scalar>& y
) const
{
    const label n = n_;
    const label* __restrict__ rs = rowStart_.cdata();
    const label* __restrict__ c = cols_.cdata();
    const scalar* __restrict__ v = vals_.cdata();
    const scalar* __restrict__ xp = x.cdata();
    scalar* __restrict__ yp = y.data();

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        scalar s = 0;
        for (label k = rs[i]; k < rs[i + 1]; ++k)
        {
            s += v[k]*xp[c[k]];
        }
        yp[i] = s;
    }
}


void Foam::cpm::cpmSparseMatrix::residual
(
    const UList<scalar>& x,
    const UList<scalar>& b,
    UList<scalar>& r
) const
{
    const label n = n_;
    const label* __restrict__ rs = rowStart_.cdata();
    const label* __restrict__ c = cols_.cdata();
    const scalar* __restrict__ v = vals_.cdata();
    const scalar* __restrict__ xp = x.cdata();
    const scalar* __restrict__ bp = b.cdata();
    scalar* __restrict__ rp = r.data();

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        scalar s = bp[i];
        for (label k = rs[i]; k < rs[i + 1]; ++k)
        {
            s -= v[k]*xp[c[k]];
        }
        rp[i] = s;
    }
}


// ************************************************************************* //
