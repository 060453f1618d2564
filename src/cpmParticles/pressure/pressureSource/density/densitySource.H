/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::pressureSources::density

Description
    The source of the paper's Eq. (3): the whole density error of x*,

        b_i = rho*_i/dt^2 (rho0 - rho*_i)/rho0.

Usage
    \verbatim
    pressureSource  density;
    \endverbatim

SourceFiles
    densitySource.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_densitySource_H
#define cpm_densitySource_H

#include "pressureSource.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace pressureSources
{

/*---------------------------------------------------------------------------*\
                           Class density Declaration
\*---------------------------------------------------------------------------*/

class density
:
    public pressureSource
{
public:

    //- Runtime type information
    TypeName("density");


    // Constructors

        explicit density(const dictionary&) {}


    // Member Functions

        virtual void source
        (
            const scalarField& rhoStar,
            const scalar rho0,
            const scalar dt,
            scalarField& b
        ) const;

        virtual string description() const
        {
            return "density (Eq. 3)";
        }
};


} // End namespace pressureSources
} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
