/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cellLinkedList.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::cpm::cellLinkedList::bin
(
    const vectorField& x,
    const scalar cellSize
)
{
    const label n = x.size();

    cellOf_.resize(n);
    sorted_.resize(n);

    if (n == 0)
    {
        cellStart_.clear();
        cursor_.clear();
        nc_[0] = nc_[1] = nc_[2] = 0;
        return -1;
    }

    vector lo(x[0]), hi(x[0]);
    for (label i = 1; i < n; ++i)
    {
        lo = min(lo, x[i]);
        hi = max(hi, x[i]);
    }
    lo_ = lo;

    const bool twoD = space_.twoD();
    double nCellsD = 1;
    for (direction d = 0; d < 3; ++d)
    {
        nc_[d] = (twoD && d == space_.normal)
            ? 1
            : max(label(1), label((hi[d] - lo[d])/cellSize) + 1);
        nCellsD *= nc_[d];
    }

    // A box this much larger than the particle count means a runaway
    if (nCellsD > 64.0*n + 1e6)
    {
        const vector c(sum(x)/scalar(n));
        label far = 0;
        scalar dFar = -1;
        forAll(x, i)
        {
            const scalar d = magSqr(x[i] - c);
            if (d > dFar) { dFar = d; far = i; }
        }

        // One cell as large as the box: every query sees every particle
        nc_[0] = nc_[1] = nc_[2] = 1;
        inv_ = 1/max(cmptMax(hi - lo), cellSize);
        cellStart_.resize(2);
        cursor_.resize(1);
        cellStart_[0] = 0;
        cellStart_[1] = n;
        for (label i = 0; i < n; ++i)
        {
            cellOf_[i] = 0;
            sorted_[i] = i;
        }
        xSorted_ = x;
        return far;
    }

    const label nCells = nc_[0]*nc_[1]*nc_[2];
    inv_ = 1.0/cellSize;

    cellStart_.resize(nCells + 1);
    cursor_.resize(nCells);

    // Counting sort of the particles into cells (stable: increasing index
    // within a cell)
    for (label c = 0; c <= nCells; ++c)
    {
        cellStart_[c] = 0;
    }
    for (label i = 0; i < n; ++i)
    {
        label ijk[3];
        cellIndex(x[i], ijk);
        const label c = ijk[0] + nc_[0]*(ijk[1] + nc_[1]*ijk[2]);
        cellOf_[i] = c;
        ++cellStart_[c + 1];
    }
    for (label c = 0; c < nCells; ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
        cursor_[c] = cellStart_[c];
    }
    for (label i = 0; i < n; ++i)
    {
        sorted_[cursor_[cellOf_[i]]++] = i;
    }
    xSorted_.resize(n);
    #pragma omp parallel for schedule(static)
    for (label k = 0; k < n; ++k)
    {
        xSorted_[k] = x[sorted_[k]];
    }

    return -1;
}


Foam::label Foam::cpm::cellLinkedList::build
(
    const vectorField& x,
    const scalar radius,
    neighbourList& nbr
)
{
    const label n = x.size();
    nbr.radius_ = radius;
    nbr.offsets_.resize(n + 1);
    nbr.offsets_[0] = 0;

    const label far = bin(x, radius);

    if (n == 0)
    {
        nbr.indices_.clear();
        return -1;
    }
    if (far >= 0)
    {
        return far;
    }

    const label nc[3] = {nc_[0], nc_[1], nc_[2]};
    const scalar r2 = radius*radius;
    const vector* xs = xSorted_.cdata();

    // Visit the neighbours of i; the same loop counts and fills
    auto visit = [&](const label i, auto&& action)
    {
        label ijk[3];
        cellIndex(x[i], ijk);
        const label lo0 = max(label(0), ijk[0] - 1);
        const label hi0 = min(nc[0] - 1, ijk[0] + 1);
        const label lo1 = max(label(0), ijk[1] - 1);
        const label hi1 = min(nc[1] - 1, ijk[1] + 1);
        const label lo2 = max(label(0), ijk[2] - 1);
        const label hi2 = min(nc[2] - 1, ijk[2] + 1);
        const vector& xi = x[i];

        for (label c2 = lo2; c2 <= hi2; ++c2)
        {
            for (label c1 = lo1; c1 <= hi1; ++c1)
            {
                const label row = nc[0]*(c1 + nc[1]*c2);
                const label s = cellStart_[row + lo0];
                const label e = cellStart_[row + hi0 + 1];
                for (label k = s; k < e; ++k)
                {
                    if (magSqr(xs[k] - xi) < r2)
                    {
                        const label j = sorted_[k];
                        if (j != i)
                        {
                            action(j);
                        }
                    }
                }
            }
        }
    };

    DynamicList<label>& off = nbr.offsets_;

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        label cnt = 0;
        visit(i, [&cnt](const label) { ++cnt; });
        off[i + 1] = cnt;
    }
    for (label i = 0; i < n; ++i)
    {
        off[i + 1] += off[i];
    }

    resizeWork(nbr.indices_, off[n]);
    label* idx = nbr.indices_.begin();

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < n; ++i)
    {
        label k = off[i];
        visit(i, [&k, idx](const label j) { idx[k++] = j; });
    }

    return -1;
}


void Foam::cpm::cellLinkedList::query
(
    const point& p,
    const scalar radius,
    const vectorField& x,
    DynamicList<label>& result
) const
{
    result.clear();
    const scalar r2 = radius*radius;
    const vector h(vector::one*radius*(1 + 1e-9));
    visitBox
    (
        p - h,
        p + h,
        [&](const label j)
        {
            if (magSqr(space_.project(x[j] - p)) < r2)
            {
                result.append(j);
            }
            return false;
        }
    );
    std::sort(result.begin(), result.end());
}


// ************************************************************************* //
