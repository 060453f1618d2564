/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::cellLinkedList

Description
    O(N) neighbour search with a cell-linked list: particles are binned
    (counting sort) into cubic cells of the search radius over the bounding
    box of the particles; the neighbours of a particle are then found among
    the 27 (3D) or 9 (2D) surrounding cells. Both passes (count, fill) are
    OpenMP-parallel over particles; the lists are rebuilt every step.

    bin() only bins; the queries then find, for any point or segment, the
    particles of the cells around it, in O(particles in those cells)
    instead of O(N). A query radius may differ from the cell size (a larger
    one looks into more cells). In 2D the out-of-plane component of the
    query point is ignored (distances are in-plane), as spaceInfo::project.
    query() returns the particles in increasing index order, as a loop over
    all particles would find them, so that sums over the result are
    bitwise those of the brute-force loop.

    A bounding box that would need far more cells than there are particles
    means that some particle has flown far away from the others: build()
    then returns the index of the particle farthest from the centroid
    instead of searching, so that the caller can report it. bin() returns
    that index too, but still bins all particles into one cell, so that
    the queries stay correct (at O(N)).

Usage
    Reads no dictionary.
    \verbatim
        cellLinkedList cll(space);
        cll.build(x, radius, nbr);          // bins and fills nbr

        cll.bin(x, cellSize);               // or only bins, then
        cll.query(p, radius, x, result);    // particles within radius of p
        cll.anyWithin(p, radius, x, pred);  // one with pred(j) within it?
    \endverbatim

SourceFiles
    cellLinkedList.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_cellLinkedList_H
#define cpm_cellLinkedList_H

#include "neighbourList.H"
#include "cpmTypes.H"
#include "vectorField.H"
#include "point.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                        Class cellLinkedList Declaration
\*---------------------------------------------------------------------------*/

class cellLinkedList
{
    // Private Data

        const spaceInfo& space_;

        //- Lower corner of the binned box
        vector lo_;

        //- Cells per direction (1 along the normal in 2D)
        label nc_[3];

        //- 1/cell size
        scalar inv_;

        //- Cell of each particle
        DynamicList<label> cellOf_;

        //- Start of each cell in sorted_, size nCells + 1
        DynamicList<label> cellStart_;

        //- Particle indices sorted by cell
        DynamicList<label> sorted_;

        //- The positions in sorted_'s order: the neighbour search reads the
        //  candidates of a cell row contiguously instead of gathering them
        DynamicList<vector> xSorted_;

        //- Per-cell fill cursor
        DynamicList<label> cursor_;


    // Private Member Functions

        //- Cell of a binned particle position, per direction
        inline void cellIndex(const vector& p, label ijk[3]) const
        {
            for (direction d = 0; d < 3; ++d)
            {
                ijk[d] =
                    (nc_[d] == 1)
                  ? 0
                  : min(nc_[d] - 1, label((p[d] - lo_[d])*inv_));
            }
        }

        //- Range of cells [first, last] in direction d that can hold a
        //  coordinate in [a, b]; empty (first > last) outside the box
        inline void cellRange
        (
            const direction d,
            const scalar a,
            const scalar b,
            label& first,
            label& last
        ) const
        {
            if (nc_[d] == 1)
            {
                first = 0;
                last = 0;
                return;
            }
            const scalar fa = std::floor((a - lo_[d])*inv_);
            const scalar fb = std::floor((b - lo_[d])*inv_);
            if (!(fb >= 0 && fa <= nc_[d] - 1))
            {
                first = 1;
                last = 0;
                return;
            }
            // Clamped before the conversion: a far point must not overflow
            first = label(max(fa, scalar(0)));
            last = label(min(fb, scalar(nc_[d] - 1)));
        }


public:

    // Constructors

        explicit cellLinkedList(const spaceInfo& space)
        :
            space_(space),
            lo_(Zero),
            nc_{0, 0, 0},
            inv_(0)
        {}


    // Member Functions

        //- Bin the particles into cells of size cellSize (nothing else).
        //  Returns -1 on success, otherwise the index of a particle that
        //  lies absurdly far from the others (then all particles are in one
        //  cell: the queries stay correct, at O(N)).
        label bin(const vectorField& x, const scalar cellSize);

        //- Build the neighbours (distance < radius, self excluded) of every
        //  point into nbr. Returns -1 on success, otherwise the index of a
        //  particle that lies absurdly far from the others (nothing built).
        label build
        (
            const vectorField& x,
            const scalar radius,
            neighbourList& nbr
        );

        //- Number of binned particles
        label size() const { return sorted_.size(); }

        //- Visit every particle of the cells overlapping the box
        //  [pMin, pMax] (a superset of the particles in it) until visit(j)
        //  returns true. Returns whether a visit stopped it.
        template<class Visit>
        bool visitBox
        (
            const point& pMin,
            const point& pMax,
            Visit&& visit
        ) const
        {
            if (sorted_.empty())
            {
                return false;
            }
            label lo[3], hi[3];
            for (direction d = 0; d < 3; ++d)
            {
                cellRange(d, pMin[d], pMax[d], lo[d], hi[d]);
                if (lo[d] > hi[d])
                {
                    return false;
                }
            }
            for (label c2 = lo[2]; c2 <= hi[2]; ++c2)
            {
                for (label c1 = lo[1]; c1 <= hi[1]; ++c1)
                {
                    const label row = nc_[0]*(c1 + nc_[1]*c2);
                    const label s = cellStart_[row + lo[0]];
                    const label e = cellStart_[row + hi[0] + 1];
                    for (label k = s; k < e; ++k)
                    {
                        if (visit(sorted_[k]))
                        {
                            return true;
                        }
                    }
                }
            }
            return false;
        }

        //- Whether a particle j with pred(j) lies within radius of p
        //  (in-plane distance in 2D); x: the binned positions
        template<class Pred>
        bool anyWithin
        (
            const point& p,
            const scalar radius,
            const vectorField& x,
            Pred&& pred
        ) const
        {
            const scalar r2 = radius*radius;
            // The margin keeps the cell range conservative under round-off
            const vector h(vector::one*radius*(1 + 1e-9));
            return visitBox
            (
                p - h,
                p + h,
                [&](const label j)
                {
                    return magSqr(space_.project(x[j] - p)) < r2 && pred(j);
                }
            );
        }

        //- Append to result (cleared first) the particles within radius of
        //  p (in-plane distance in 2D), in increasing index order; x: the
        //  binned positions
        void query
        (
            const point& p,
            const scalar radius,
            const vectorField& x,
            DynamicList<label>& result
        ) const;

        //- Visit, with visit(j) (returning nothing), every particle of the
        //  cells that can hold a point within radius of the segment [a, b]
        //  (in-plane distance in 2D): a superset, in cell order, that the
        //  caller filters
        template<class Visit>
        void forEachNearSegment
        (
            const point& a,
            const point& b,
            const scalar radius,
            Visit&& visit
        ) const
        {
            if (sorted_.empty())
            {
                return;
            }
            const vector h(vector::one*radius*(1 + 1e-9));
            label lo[3], hi[3];
            for (direction d = 0; d < 3; ++d)
            {
                cellRange
                (
                    d, min(a[d], b[d]) - h[d], max(a[d], b[d]) + h[d],
                    lo[d], hi[d]
                );
                if (lo[d] > hi[d])
                {
                    return;
                }
            }

            // A cell is skipped when its centre is farther from the
            // segment than radius plus the centre-to-corner distance (its
            // particles lie in the cell's cube, also when nc_[d] == 1)
            const scalar cell = 1/inv_;
            scalar halfDiag2 = 0;
            for (direction d = 0; d < 3; ++d)
            {
                if (!(space_.twoD() && d == space_.normal))
                {
                    halfDiag2 += 0.25*cell*cell;
                }
            }
            const scalar reach = (radius + std::sqrt(halfDiag2))*(1 + 1e-9);
            const scalar reach2 = reach*reach;
            const vector ab(space_.project(b - a));
            const scalar len2 = magSqr(ab);

            for (label c2 = lo[2]; c2 <= hi[2]; ++c2)
            {
                for (label c1 = lo[1]; c1 <= hi[1]; ++c1)
                {
                    const label row = nc_[0]*(c1 + nc_[1]*c2);
                    for (label c0 = lo[0]; c0 <= hi[0]; ++c0)
                    {
                        const label c = row + c0;
                        const label s = cellStart_[c];
                        const label e = cellStart_[c + 1];
                        if (s == e) continue;

                        const label ijk[3] = {c0, c1, c2};
                        point centre;
                        for (direction d = 0; d < 3; ++d)
                        {
                            centre[d] = lo_[d] + (ijk[d] + 0.5)*cell;
                        }
                        const vector ac(space_.project(centre - a));
                        const scalar t =
                            len2 > 0
                          ? min(max((ac & ab)/len2, scalar(0)), scalar(1))
                          : scalar(0);
                        if (magSqr(ac - t*ab) > reach2) continue;

                        for (label k = s; k < e; ++k)
                        {
                            visit(sorted_[k]);
                        }
                    }
                }
            }
        }
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
