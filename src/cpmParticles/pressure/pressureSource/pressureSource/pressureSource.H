/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::pressureSource

Description
    The right-hand side of the pressure Poisson equation, per particle:
    what density error the corrector removes. Run-time selectable.

Usage
    In constant/cpmProperties:
    \table
        Property        | Description                     | Required | Default
        pressureSource  | incremental or density          | no       | incremental
    \endtable

SourceFiles
    pressureSource.C
    pressureSourceNew.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_pressureSource_H
#define cpm_pressureSource_H

#include "cpmTypes.H"
#include "neighbourList.H"
#include "densityWeight.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                       Class pressureSource Declaration
\*---------------------------------------------------------------------------*/

class pressureSource
{
public:

    //- Runtime type information
    TypeName("pressureSource");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            pressureSource,
            dictionary,
            (const dictionary& cpmDict),
            (cpmDict)
        );


    // Constructors

        pressureSource() = default;


    // Selectors

        //- The source named by entry pressureSource of cpmDict
        static autoPtr<pressureSource> New(const dictionary& cpmDict);


    //- Destructor
    virtual ~pressureSource() = default;


    // Member Functions

        //- Called with the positions x^n before the predictor moves them,
        //  and the neighbours of the last step (for a source that needs
        //  the density at x^n); nothing by default
        virtual void storeOldDensity
        (
            const vectorField& x,
            const neighbourList& nbr,
            const densityWeight& weight,
            const scalar mass
        )
        {}

        //- Whether the source needs the density at x^n
        virtual bool needsOldDensity() const
        {
            return false;
        }

        //- A parallel run: the density at x^n, computed by the solver at
        //  the end of the last step (as storeOldDensity would)
        virtual void setOldDensity(const scalarField& rhoN)
        {}

        //- The source per particle from the density rho* at x*
        virtual void source
        (
            const scalarField& rhoStar,
            const scalar rho0,
            const scalar dt,
            scalarField& b
        ) const = 0;

        //- One-line description for the log
        virtual string description() const = 0;
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
