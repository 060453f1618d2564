/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::pressureEquation

Description
    The pressure Poisson equation of the corrector step, paper Eq. (3),

        lap p_i = rho*_i/dt^2 (rho0 - rho*_i)/rho0,

    assembled as one sparse system over the fluid particles that have a
    Laplacian stencil and are not on the free surface, and the wall
    particles next to fluid. Free-surface, isolated and first-order-only
    fluid particles are Dirichlet, p = 0, and leave the system.

    Wall particles (generalised wall condition, Adami, Hu & Adams 2012,
    J. Comput. Phys. 231:7057, Eq. 27) take part implicitly:

        p_w = sum_f W_wf p_f / sum_f W_wf
            + rho0 (g - a_w) . sum_f W_wf (x_w - x_f) / sum_f W_wf,

    over the fluid neighbours f of w, W the density weight of Eq. (5) and
    a_w the wall's acceleration. The wall pressure is thus the fluid's,
    extrapolated along the hydrostatic gradient of the accelerated frame,
    so the Taylor gradient at a fluid particle next to a wall sees a
    pressure field that is consistent to first order across the wall:
    hydrostatics is exact, and fluid pressed against a wall raises its own
    density and pressure and is pushed back, which stops penetration.

    With the fluid's accelerations a_f (of the last step) and the wall
    normals n_w given (cpmProperties 'wallPressureExtrapolation
    fluidAcceleration', the default), the gradient along the wall is the
    fluid's own, from Euler's equation grad p = rho (g - a), and only the
    normal part is the wall condition:

        (g - a_w) -> (g - a_f) + ((a_f - a_w) . n_w) n_w.

    Why: the offsets x_w - x_f also run along the wall (at a contact line
    all fluid neighbours lie below the wall particle), where Adami's form
    imposes the hydrostatic gradient of the tank frame and so holds the
    liquid next to the wall back from accelerating vertically. Measured in
    the 2D forced sway (tests/pending/forcedSway2D): the first column of
    liquid lagged the rest and fell back in one piece, launching short
    waves; the wall-gauge error in the first period fell from 6.6 % / 9.7 %
    to 2.0 % / 2.3 %. The normal part must stay the wall's: with a_f in
    full the feedback through the floor blew the run up within 0.6 s.
    Solving the wall rows together with the fluid ones (rather than
    extrapolating after the solve) keeps this consistent within the step.
    Wall rows are scaled by 1/L0^2 to match the fluid rows.

    A block of unknowns with no Dirichlet neighbour (liquid shut in by
    walls, no free-surface particle: a pocket in a corner, a drop under the
    ceiling) would make the matrix singular; it gets p = 0 at its highest
    fluid particle (measured: the 3D dam break hit this at t = 0.326 s,
    after the jet reached the ceiling, and GMRES and UMFPACK both failed).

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
    // Private Data

        const spaceInfo& space_;

        cpmSparseMatrix A_;

        scalarField b_;
        scalarField x_;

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
        //  p = 0 at its highest fluid particle
        void pinFloatingBlocks
        (
            const vectorField& x,
            const UList<label>& kind,
            const neighbourList& nbr
        );


public:

    // Constructors

        explicit pressureEquation(const spaceInfo& space)
        :
            space_(space),
            nFluidRows_(0),
            nWallRows_(0),
            nPinned_(0)
        {}


    // Member Functions

        //- Assemble lap p = source (per particle, fluid rows) for the
        //  current positions. fluidAcc and wallNormal (both or neither,
        //  per particle): the fluid's acceleration and the walls' normals
        //  for the wall rows (see Description)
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
            const vectorField& wallAcc,
            const vectorField* fluidAcc = nullptr,
            const vectorField* wallNormal = nullptr
        );

        //- The source of Eq. (3): rho*/dt^2 (rho0 - rho*)/rho0
        static void densitySource
        (
            const scalarField& rhoStar,
            const scalar rho0,
            const scalar dt,
            scalarField& source
        );

        //- The incremental source: rho*/dt^2 [(rho^n - rho*)/rho^n
        //  + gamma (rho0 - rho^n)/rho0]: the compression of this step's
        //  predictor in full, the share gamma of the accumulated error
        static void incrementalSource
        (
            const scalarField& rhoStar,
            const scalarField& rhoN,
            const scalar rho0,
            const scalar gamma,
            const scalar dt,
            scalarField& source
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
        const scalarField& source() const { return b_; }
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
