/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::taylorOperators

Description
    Gradient and Laplacian of the Consistent Particle Method, paper
    Eqs. (7)-(11): a second-order Taylor expansion about each fluid particle
    fitted to its neighbours (r_ij < r_e) by weighted least squares with the
    inverse-distance weight w_j = r_e/r_ij. The 9x9 (3D) or 5x5 (2D) normal
    matrix sum_j w_j^2 P_j P_j^T, P_j = (h, k, l, h^2/2, k^2/2, l^2/2, hk, hl,
    kl), is factorised by Cholesky; the derivative weights of every pair,

        grad f_i = sum_j a_ij (f_j - f_i'),   lap f_i = sum_j d_ij (f_j - f_i),

    are stored per pair (same numbering as the neighbourList), so that the
    pressure Poisson matrix, the pressure gradient and the viscous term reuse
    them. Offsets are scaled by r_e before the fit so that the normal matrix
    is O(1) and its condition number means the same at every spacing.

    Pressure gradient, Eq. (9): gradientShift none (default) uses
    f_i' = f_i; minNeighbourEverywhere the paper's f_i' = min(f_j, j within
    r_e, i included), kept to compare with the paper. The paper's shift is
    not the default because, where the stencil is one-sided, it adds a
    force of the order of the hydrostatic gradient.

    Fallback: where the normal matrix is singular or ill-conditioned (few or
    coplanar neighbours: splashes, jets, corners) the stencil is reduced
    step by step, and each particle's level is kept:
      - full:     second order with cross terms (9 / 5 unknowns)
      - reduced:  without the cross derivatives (6 / 4)
      - first:    linear fit (3 / 2): gradient only; no Laplacian, so the
                  pressure equation treats the particle as Dirichlet (p = 0)
      - none:     no gradient; the particle moves ballistically
    A level is accepted when the particle has at least as many neighbours
    as unknowns, the Cholesky factorisation succeeds, its reciprocal
    condition estimate is at least minRcond and, for the levels with a
    Laplacian, sum_j d_ij (the magnitude of the diagonal of the pressure
    row it makes) is at least minLaplacianDiagonal x 2 nDims/L0^2: a stencil
    whose Laplacian weights nearly cancel makes the pressure matrix close to
    singular.

    Free-surface particles are Dirichlet and need only a gradient: they get
    the linear fit only (their one-sided second-order fit let the surface
    layer cluster; the former option freeSurfaceGradient full is gone).
    Every linear fit needs minLinearFitNeighbours neighbours (default
    2 nDims, twice its unknowns): with fewer the plane through a few
    pressures amplifies their errors, so such spray particles get no
    gradient (level none) and fly ballistically.

    Measurements behind these choices: docs/taylorOperators.md.

Usage
    The optional sub-dictionary operators of constant/cpmProperties:
    \verbatim
    operators
    {
        gradientShift           none;
        minRcond                1e-6;
        minLinearFitNeighbours  6;      // 3D default (2 nDims)
        minLaplacianDiagonal    0.1;
    }
    \endverbatim

    \table
        Property               | Description                        | Required | Default
        gradientShift          | none or minNeighbourEverywhere (Eq. 9) | no | none
        minRcond               | smallest accepted reciprocal condition estimate, 0 < minRcond < 1 | no | 1e-6
        minLinearFitNeighbours | fewest neighbours of a linear fit, >= nDims | no | 2 nDims
        minLaplacianDiagonal   | smallest accepted sum_j d_ij in units of 2 nDims/L0^2, >= 0 (full lattice: 0.40-0.45) | no | 0.1
    \endtable

SourceFiles
    taylorOperators.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_taylorOperators_H
#define cpm_taylorOperators_H

#include "cpmTypes.H"
#include "neighbourList.H"
#include "vectorField.H"
#include "scalarField.H"
#include "Enum.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                        Class taylorOperators Declaration
\*---------------------------------------------------------------------------*/

class taylorOperators
{
public:

    //- Stencil level of a particle
    enum level : char
    {
        NONE = 0,
        FIRST = 1,
        REDUCED = 2,
        FULL = 3
    };

    enum class shiftType { minNeighbourEverywhere, none };

    static const Enum<shiftType> shiftTypeNames;


private:

    // Private Data

        const spaceInfo& space_;

        //- Influence radius [m]
        scalar re_;

        scalar minRcond_;

        //- Fewest neighbours of a linear fit (entry
        //  minLinearFitNeighbours); fewer: no gradient (ballistic)
        label minLinearNbr_;

        //- Smallest accepted -diagonal sum_j d_ij of a Laplacian stencil,
        //  and that value in units of 2 nDims/L0^2
        scalar minLapDiag_;
        scalar minLapDiagFactor_;

        shiftType shift_;

        //- Gradient weight of each pair
        DynamicList<vector> gradCoeff_;

        //- Laplacian weight of each pair
        DynamicList<scalar> lapCoeff_;

        //- Level of each particle (NONE for wall particles)
        DynamicList<char> level_;

        //- Number of fluid particles at each level, last update
        label count_[4];

        //- Free-surface particles given the linear fit on purpose
        label nSurfaceFirst_;


    // Private Member Functions

        //- Fit particle i with the N-term basis; true if accepted
        template<int N>
        bool fit
        (
            const label i,
            const vectorField& x,
            const neighbourList& nbr,
            const level lev
        );


public:

    // Constructors

        taylorOperators
        (
            const spaceInfo& space,
            const scalar re,
            const dictionary& dict
        );


    // Member Functions

        //- Recompute the pair weights of every fluid particle; isFree
        //  (optional) selects the free-surface gradient
        void update
        (
            const vectorField& x,
            const UList<label>& kind,
            const neighbourList& nbr,
            const boolList* isFree = nullptr
        );

        level stencil(const label i) const
        {
            return level(level_[i]);
        }

        bool hasLaplacian(const label i) const
        {
            return level_[i] >= REDUCED;
        }

        //- Number of fluid particles at a level in the last update,
        //  free-surface particles fitted linearly on purpose excluded
        label count(const level lev) const
        {
            return count_[lev];
        }

        //- Free-surface particles given the linear fit on purpose
        label nSurfaceFirstOrder() const
        {
            return nSurfaceFirst_;
        }

        const DynamicList<vector>& gradCoeff() const { return gradCoeff_; }
        const DynamicList<scalar>& lapCoeff() const { return lapCoeff_; }

        shiftType gradientShift() const { return shift_; }

        //- Pressure gradient of Eq. (9) at particle i
        inline vector grad
        (
            const label i,
            const neighbourList& nbr,
            const UList<scalar>& f
        ) const;

        //- Divergence of a vector field at particle i (the gradient
        //  weights, no shift)
        inline scalar divergence
        (
            const label i,
            const neighbourList& nbr,
            const UList<vector>& v
        ) const
        {
            scalar d = 0;
            for (label k = nbr.begin(i); k < nbr.end(i); ++k)
            {
                d += gradCoeff_[k] & (v[nbr[k]] - v[i]);
            }
            return d;
        }

        //- Laplacian at particle i (zero without a Laplacian stencil)
        template<class Type>
        inline Type laplacian
        (
            const label i,
            const neighbourList& nbr,
            const UList<Type>& f
        ) const;

        //- Log line
        void writeInfo(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * Inline Functions  * * * * * * * * * * * * //

inline Foam::vector Foam::cpm::taylorOperators::grad
(
    const label i,
    const neighbourList& nbr,
    const UList<scalar>& f
) const
{
    const label b = nbr.begin(i), e = nbr.end(i);

    scalar fShift = f[i];
    if (shift_ != shiftType::none)
    {
        for (label k = b; k < e; ++k)
        {
            fShift = min(fShift, f[nbr[k]]);
        }
    }

    vector g(Zero);
    for (label k = b; k < e; ++k)
    {
        g += gradCoeff_[k]*(f[nbr[k]] - fShift);
    }
    return g;
}


template<class Type>
inline Type Foam::cpm::taylorOperators::laplacian
(
    const label i,
    const neighbourList& nbr,
    const UList<Type>& f
) const
{
    Type l(Zero);
    if (level_[i] >= REDUCED)
    {
        for (label k = nbr.begin(i); k < nbr.end(i); ++k)
        {
            l += lapCoeff_[k]*(f[nbr[k]] - f[i]);
        }
    }
    return l;
}


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
