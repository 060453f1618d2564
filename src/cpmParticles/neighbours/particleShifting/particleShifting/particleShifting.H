/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::particleShifting

Description
    Run-time selectable particle shifting: after the corrector it moves
    fluid particles against the disorder that the projection leaves behind.
    Not in the paper: without it a gently sloshing tank becomes disordered
    within a few periods (see shiftingModels::Xu and
    docs/particleShiftingAndCollision.md).

    Selected by the 'type' entry of the optional shifting sub-dictionary of
    constant/cpmProperties; without the sub-dictionary or without 'type'
    the Xu model is used with its default coefficients.

Usage
    \verbatim
    shifting
    {
        type            Xu;     // Xu | none
        ...                     // model coefficients
    }
    \endverbatim

    \table
        Property | Description                                 | Req'd | Default
        type     | Xu (shiftingModels::Xu) or none (off)       | no    | Xu
    \endtable

    The 'active' entry of earlier versions is an error: 'type none;'
    replaces 'active no;' and 'type Xu;' replaces 'active yes;'.

SourceFiles
    particleShifting.C
    particleShiftingNew.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_particleShifting_H
#define cpm_particleShifting_H

#include "cpmTypes.H"
#include "neighbourList.H"
#include "vectorField.H"
#include "boolList.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                      Class particleShifting Declaration
\*---------------------------------------------------------------------------*/

class particleShifting
{
protected:

    // Protected Data

        const spaceInfo& space_;


public:

    //- Runtime type information
    TypeName("particleShifting");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            particleShifting,
            dictionary,
            (
                const spaceInfo& space,
                const dictionary& dict
            ),
            (space, dict)
        );


    // Constructors

        //- dict is the shifting sub-dictionary (empty when absent)
        particleShifting(const spaceInfo& space, const dictionary& dict);


    // Selectors

        //- Select from the 'type' entry (default Xu) of cpmDict's optional
        //  shifting sub-dictionary; an unknown type lists the valid ones
        static autoPtr<particleShifting> New
        (
            const spaceInfo& space,
            const dictionary& cpmDict
        );


    //- Destructor
    virtual ~particleShifting() = default;


    // Member Functions

        //- False for the model that does nothing (none)
        virtual bool active() const
        {
            return true;
        }

        //- Shift the first nFluid particles; returns the largest shift [m]
        virtual scalar apply
        (
            vectorField& x,
            const UList<label>& kind,
            const boolList& isFree,
            const neighbourList& nbr,
            const label nFluid,
            const scalar Umax,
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
