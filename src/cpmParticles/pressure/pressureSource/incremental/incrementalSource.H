/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::pressureSources::incremental

Description
    The compression of this step's predictor, rho^n -> rho*, in full, and a
    share gamma of the accumulated density error rho0 - rho^n:

        b_i = rho*_i/dt^2 [(rho^n_i - rho*_i)/rho^n_i
                          + gamma (rho0 - rho^n_i)/rho0].

    Why: Eq. (3) asks every step for the whole of rho0 - rho*, so an error
    one step cannot remove (the kernel truncated at the surface, a particle
    squeezed at a wall) is corrected again every step and the velocity it
    costs grows as 1/dt. rho^n is the density at x^n with the neighbours of
    the last x* (the weight vanishes at r_e, so pairs that crossed it since
    add nothing). See docs/pressureEquation.md.

Usage
    \table
        Property          | Description                   | Required | Default
        pressureSource    | incremental                   | no       | incremental
        densityRelaxation | gamma, in (0, 1]              | no       | 0.1
    \endtable
    gamma 0.1: the value that holds both the liquid volume of the violent
    roll-and-pitch hard case and the free-sloshing period (measurements in
    docs/impacts.md, section 6).

SourceFiles
    incrementalSource.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_incrementalSource_H
#define cpm_incrementalSource_H

#include "pressureSource.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace pressureSources
{

/*---------------------------------------------------------------------------*\
                         Class incremental Declaration
\*---------------------------------------------------------------------------*/

class incremental
:
    public pressureSource
{
    // Private Data

        //- Share of the accumulated density error corrected per step
        scalar gamma_;

        //- Density at x^n
        scalarField rhoN_;


public:

    //- Runtime type information
    TypeName("incremental");


    // Constructors

        explicit incremental(const dictionary& cpmDict);


    // Member Functions

        virtual void storeOldDensity
        (
            const vectorField& x,
            const neighbourList& nbr,
            const densityWeight& weight,
            const scalar mass
        );

        virtual bool needsOldDensity() const
        {
            return true;
        }

        virtual void setOldDensity(const scalarField& rhoN)
        {
            rhoN_ = rhoN;
        }

        virtual void source
        (
            const scalarField& rhoStar,
            const scalar rho0,
            const scalar dt,
            scalarField& b
        ) const;

        virtual string description() const;
};


} // End namespace pressureSources
} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
