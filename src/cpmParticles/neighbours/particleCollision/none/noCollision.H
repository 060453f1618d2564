/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::collisionModels::noCollision

Description
    No collision model: particles are left as the corrector put them.

Usage
    In constant/cpmProperties:
    \verbatim
    collision
    {
        type            none;
    }
    \endverbatim

    \table
        Property | Description | Req'd | Default
        type     | none        | yes   |
    \endtable

SourceFiles
    noCollision.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_collisionModels_noCollision_H
#define cpm_collisionModels_noCollision_H

#include "particleCollision.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace collisionModels
{

/*---------------------------------------------------------------------------*\
                         Class noCollision Declaration
\*---------------------------------------------------------------------------*/

class noCollision
:
    public particleCollision
{
public:

    //- Runtime type information
    TypeName("none");


    // Constructors

        noCollision(const spaceInfo& space, const dictionary& dict);


    //- Destructor
    virtual ~noCollision() = default;


    // Member Functions

        virtual bool active() const
        {
            return false;
        }

        //- Changes nothing; returns 0
        virtual label apply
        (
            vectorField& x,
            vectorField& U,
            const UList<label>& kind,
            const neighbourList& nbr,
            const label nFluid,
            const scalar dt
        );

        virtual void writeInfo(Ostream& os) const;
};


} // End namespace collisionModels
} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
