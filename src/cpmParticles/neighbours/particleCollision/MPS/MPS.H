/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::collisionModels::MPS

Description
    Inter-particle collision of the MPS method (Koshizuka, Nobe & Oka 1998,
    Int. J. Numer. Meth. Fluids 26:751; the form of Lee et al. 2011,
    J. Comput. Phys. 230:2800): every pair closer than distance*L0 that is
    still approaching has the approaching part of its relative normal
    velocity removed (restitution e keeps the fraction e of it, reversed);
    a wall particle acts as infinite mass moving with the wall. Positions
    follow the velocity change over the step.

    Why: where the free-surface test flags one of two nearly coincident
    particles and not the other, p = 0 sits next to p > 0 a few hundredths
    of L0 away and the Taylor gradient between them grows without bound
    (the 2D dam break diverged without it). Pairs farther apart than
    distance*L0 are untouched, so a calm tank never sees the model.
    Measurements: docs/particleShiftingAndCollision.md.

Usage
    In constant/cpmProperties:
    \verbatim
    collision
    {
        type            MPS;
        distance        0.5;    // in units of L0
        restitution     0.2;    // 0 <= e <= 1
    }
    \endverbatim

    \table
        Property    | Description                                  | Req'd | Default
        type        | MPS                                          | no    | MPS
        distance    | collision distance in units of L0, 0 < d < 1 | no    | 0.5
        restitution | restitution coefficient e, 0 <= e <= 1       | no    | 0.2
    \endtable

SourceFiles
    MPS.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_collisionModels_MPS_H
#define cpm_collisionModels_MPS_H

#include "particleCollision.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace collisionModels
{

/*---------------------------------------------------------------------------*\
                             Class MPS Declaration
\*---------------------------------------------------------------------------*/

class MPS
:
    public particleCollision
{
    // Private Data

        //- Collision distance [m]
        scalar distance_;

        scalar restitution_;

        //- Velocity change of each fluid particle (work array)
        DynamicList<vector> dU_;


public:

    //- Runtime type information
    TypeName("MPS");


    // Constructors

        MPS(const spaceInfo& space, const dictionary& dict);


    //- Destructor
    virtual ~MPS() = default;


    // Member Functions

        //- Collision distance [m]
        scalar distance() const
        {
            return distance_;
        }

        scalar restitution() const
        {
            return restitution_;
        }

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
