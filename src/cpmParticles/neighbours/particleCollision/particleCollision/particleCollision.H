/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::particleCollision

Description
    Run-time selectable collision model: after the corrector it changes the
    velocity (and, over the step, the position) of fluid particles that
    came too close to a neighbour. Not in the paper: it keeps nearly
    coincident pairs at thin splash tips from blowing the pressure gradient
    up (see collisionModels::MPS and docs/particleShiftingAndCollision.md).

    Selected by the 'type' entry of the optional collision sub-dictionary
    of constant/cpmProperties; without the sub-dictionary or without 'type'
    the MPS model is used with its default coefficients.

Usage
    \verbatim
    collision
    {
        type            MPS;    // MPS | none
        ...                     // model coefficients
    }
    \endverbatim

    \table
        Property | Description                                 | Req'd | Default
        type     | MPS (collisionModels::MPS) or none (off)    | no    | MPS
    \endtable

    The 'active' entry of earlier versions is an error: 'type none;'
    replaces 'active no;' and 'type MPS;' replaces 'active yes;'.

SourceFiles
    particleCollision.C
    particleCollisionNew.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_particleCollision_H
#define cpm_particleCollision_H

#include "cpmTypes.H"
#include "neighbourList.H"
#include "vectorField.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                      Class particleCollision Declaration
\*---------------------------------------------------------------------------*/

class particleCollision
{
protected:

    // Protected Data

        const spaceInfo& space_;


public:

    //- Runtime type information
    TypeName("particleCollision");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            particleCollision,
            dictionary,
            (
                const spaceInfo& space,
                const dictionary& dict
            ),
            (space, dict)
        );


    // Constructors

        //- dict is the collision sub-dictionary (empty when absent)
        particleCollision(const spaceInfo& space, const dictionary& dict);


    // Selectors

        //- Select from the 'type' entry (default MPS) of cpmDict's optional
        //  collision sub-dictionary; an unknown type lists the valid ones
        static autoPtr<particleCollision> New
        (
            const spaceInfo& space,
            const dictionary& cpmDict
        );


    //- Destructor
    virtual ~particleCollision() = default;


    // Member Functions

        //- False for the model that does nothing (none)
        virtual bool active() const
        {
            return true;
        }

        //- Apply to the first nFluid particles (fluid); returns the number
        //  of fluid particles whose velocity changed
        virtual label apply
        (
            vectorField& x,
            vectorField& U,
            const UList<label>& kind,
            const neighbourList& nbr,
            const label nFluid,
            const scalar dt
        ) = 0;

        //- One line for the log: the model and its coefficients
        virtual void writeInfo(Ostream& os) const = 0;
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
