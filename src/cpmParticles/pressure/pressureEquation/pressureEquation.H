/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::pressureEquation

Description
    The pressure Poisson equation of the corrector step, assembled as one
    sparse system over the fluid particles that have a Laplacian stencil
    and are not on the free surface, and the wall particles next to fluid
    (wetWall). Free-surface, isolated and first-order-only fluid particles
    are Dirichlet, p = 0, and leave the system. The source per particle
    comes from the pressureSource model.

    Wall particles (generalised wall condition, Adami, Hu & Adams 2012,
    J. Comput. Phys. 231:7057, Eq. 27) take part implicitly:

        p_w = sum_f W_wf p_f / sum_f W_wf
            + rho0 G . sum_f W_wf (x_w - x_f) / sum_f W_wf,

    over the fluid neighbours f of w, W the density weight of Eq. (5):
    the fluid's pressure extrapolated with Euler's grad p = rho G. With
    wallPressureExtrapolation fluidAcceleration (default), G = (g - a_f)
    + ((a_f - a_w) . n_w) n_w: along the wall the fluid neighbour's own
    acceleration of the last step, normal to it the wall's (the offsets
    x_w - x_f also run along the wall, where the wall's acceleration would
    hold the liquid at the wall back); with wallAcceleration (Adami's
    form) G = g - a_w. Wall rows are scaled by 1/L0^2 to match the fluid
    rows. Measurements behind these choices: docs/pressureEquation.md.

    A block of unknowns with no Dirichlet neighbour (liquid shut in by
    walls: a pocket in a corner, a drop under the ceiling) would make the
    matrix singular; it gets p = 0 at its highest fluid particle (highest
    against gravity).

Usage
    In constant/cpmProperties:
    \table
        Property                  | Description          | Required | Default
        wallPressureExtrapolation | fluidAcceleration or wallAcceleration | no | fluidAcceleration
    \endtable

SourceFiles
    pressureEquation.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_pressureEquation_H
#define cpm_pressureEquation_H

#include "cpmSparseMatrix.H"
#include "cpmLinearSolver.H"
#include "taylorOperators.H"
#include "densityWeight.H"
#include "boolList.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                      Class pressureEquation Declaration
\*---------------------------------------------------------------------------*/

class pressureEquation
{
public:

    //- How the wall rows extrapolate the fluid's pressure (Description)
    enum class wallExtrapolation
    {
        fluidAcceleration,
        wallAcceleration
    };

    static const Enum<wallExtrapolation> wallExtrapolationNames;


private:

    // Private Data

        const spaceInfo& space_;

        const wallExtrapolation extrapolation_;

        cpmSparseMatrix A_;

        //- Right-hand side and solution by row (the row count changes
        //  every step: resizeWork keeps their storage)
        DynamicList<scalar> b_;
        DynamicList<scalar> x_;

        //- Row of each particle, -1 for Dirichlet (p = 0) particles
        DynamicList<label> rowOf_;

        //- Particle of each row
        DynamicList<label> particleOf_;

        DynamicList<label> rowSize_;

        label nFluidRows_;
        label nWallRows_;

        //- Work arrays of the floating-block search
        DynamicList<label> block_;
        DynamicList<label> queue_;

        //- Blocks pinned at the last assembly
        label nPinned_;


    // Private Member Functions

        //- Give every block of unknowns without a Dirichlet neighbour
        //  p = 0 at its highest fluid particle along up
        void pinFloatingBlocks
        (
            const vectorField& x,
            const UList<label>& kind,
            const neighbourList& nbr,
            const vector& up
        );


public:

    // Constructors

        explicit pressureEquation
        (
            const spaceInfo& space,
            const wallExtrapolation extrapolation =
                wallExtrapolation::fluidAcceleration
        )
        :
            space_(space),
            extrapolation_(extrapolation),
            nFluidRows_(0),
            nWallRows_(0),
            nPinned_(0)
        {}

        //- Read entry wallPressureExtrapolation of the CPM dictionary
        pressureEquation(const spaceInfo& space, const dictionary& cpmDict);


    // Member Functions

        //- Whether the wall rows need the walls' normals
        bool needsWallNormals() const
        {
            return extrapolation_ == wallExtrapolation::fluidAcceleration;
        }

        wallExtrapolation extrapolation() const { return extrapolation_; }

        //- A wall particle takes part (has a row) when it has a fluid
        //  neighbour: the rule for every user of wall pressures
        static bool wetWall
        (
            const label i,
            const UList<label>& kind,
            const neighbourList& nbr
        )
        {
            for (label k = nbr.begin(i); k < nbr.end(i); ++k)
            {
                if (kind[nbr[k]] == FLUID) return true;
            }
            return false;
        }

        //- Assemble lap p = source (per particle, fluid rows) for the
        //  current positions. a: per particle, the wall's acceleration for
        //  wall particles and the last step's for fluid ones; wallNormal:
        //  per particle, read only with fluidAcceleration extrapolation
        void assemble
        (
            const vectorField& x,
            const UList<label>& kind,
            const boolList& isFree,
            const neighbourList& nbr,
            const taylorOperators& ops,
            const densityWeight& weight,
            const scalarField& source,
            const scalar rho0,
            const vector& g,
            const vectorField& a,
            const vectorField& wallNormal
        );

        //- Solve with the previous pressure as the initial guess; p of
        //  Dirichlet particles is set to 0
        solverPerformance solve(cpmLinearSolver& solver, scalarField& p);

        label nRows() const { return A_.n(); }
        label nFluidRows() const { return nFluidRows_; }
        label nWallRows() const { return nWallRows_; }

        //- Blocks without a free surface pinned at the last assembly
        label nPinned() const { return nPinned_; }

        const cpmSparseMatrix& matrix() const { return A_; }

        //- Row of each particle (-1: Dirichlet) and particle of each row
        const UList<label>& rowOf() const { return rowOf_; }
        const UList<label>& particleOf() const { return particleOf_; }
        const UList<scalar>& source() const { return b_; }
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
