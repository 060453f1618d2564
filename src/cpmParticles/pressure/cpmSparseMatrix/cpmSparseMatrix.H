/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::cpmSparseMatrix

Description
    Square sparse matrix in compressed-row (CSR) form, the storage of the
    pressure Poisson equation. Columns within a row are sorted; every
    non-empty row must hold its diagonal entry (finalise() stops with a
    FatalError otherwise), an empty row has none (diagPos -1).

    Filled row by row in two passes (count, then fill) by the assembly; the
    storage only grows, so that re-assembling every step allocates nothing
    once the largest size has been seen.

SourceFiles
    cpmSparseMatrix.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_cpmSparseMatrix_H
#define cpm_cpmSparseMatrix_H

#include "DynamicList.H"
#include "scalarField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                        Class cpmSparseMatrix Declaration
\*---------------------------------------------------------------------------*/

class cpmSparseMatrix
{
    // Private Data

        label n_;

        //- Start of each row in cols_/vals_, size n + 1
        DynamicList<label> rowStart_;

        //- Column index of each entry (sorted within a row)
        DynamicList<label> cols_;

        //- Value of each entry
        DynamicList<scalar> vals_;

        //- Position of the diagonal entry of each row (-1: empty row)
        DynamicList<label> diagPos_;


public:

    // Constructors

        cpmSparseMatrix()
        :
            n_(0)
        {}


    // Member Functions

        // Assembly

            //- Start assembling an n x n matrix with the given number of
            //  entries in each row (rowSizes.size() == n)
            void setPattern(const label n, const UList<label>& rowSizes);

            //- After setPattern: entries of row i are
            //  cols()[rowStart(i) .. rowStart(i+1)-1]; the caller writes
            //  them (any order), then calls finalise() which sorts the
            //  columns of each row and locates the diagonal.
            label* colsData() { return cols_.begin(); }
            scalar* valsData() { return vals_.begin(); }

            void finalise();


        // Access

            label n() const { return n_; }
            label nnz() const { return rowStart_[n_]; }

            label rowStart(const label i) const { return rowStart_[i]; }
            const DynamicList<label>& rowStarts() const { return rowStart_; }
            const DynamicList<label>& cols() const { return cols_; }
            const DynamicList<scalar>& vals() const { return vals_; }
            DynamicList<scalar>& vals() { return vals_; }
            const DynamicList<label>& diagPos() const { return diagPos_; }

            scalar diag(const label i) const { return vals_[diagPos_[i]]; }


        // Operations

            //- y = A x (OpenMP over rows)
            void Amul(const UList<scalar>& x, UList<scalar>& y) const;

            //- r = b - A x
            void residual
            (
                const UList<scalar>& x,
                const UList<scalar>& b,
                UList<scalar>& r
            ) const;
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
