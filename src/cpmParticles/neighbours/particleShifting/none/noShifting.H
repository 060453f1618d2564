/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::shiftingModels::noShifting

Description
    No particle shifting: particles stay where the corrector put them.

Usage
    In constant/cpmProperties:
    \verbatim
    shifting
    {
        type            none;
    }
    \endverbatim

    \table
        Property | Description | Req'd | Default
        type     | none        | yes   |
    \endtable

SourceFiles
    noShifting.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_shiftingModels_noShifting_H
#define cpm_shiftingModels_noShifting_H

#include "particleShifting.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace shiftingModels
{

/*---------------------------------------------------------------------------*\
                          Class noShifting Declaration
\*---------------------------------------------------------------------------*/

class noShifting
:
    public particleShifting
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        noShifting(const spaceInfo& space, const dictionary& dict);


    //- Destructor
    virtual ~noShifting() = default;


    // Member Functions

        virtual bool active() const
        {
            return false;
        }

        //- Moves nothing; returns 0
        virtual scalar apply
        (
            vectorField& x,
            const UList<label>& kind,
            const boolList& isFree,
            const neighbourList& nbr,
            const label nFluid,
            const scalar Umax,
            const scalar dt
        );

        virtual void writeInfo(Ostream& os) const;
};


} // End namespace shiftingModels
} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
