/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::particleCollision

Description
    Inter-particle collision of the MPS method (Koshizuka, Nobe & Oka 1998,
    Int. J. Numer. Meth. Fluids 26:751; the form of Lee et al. 2011,
    J. Comput. Phys. 230:2800): after the corrector, every pair closer than
    distance*L0 that is still approaching has the approaching part of its
    relative normal velocity removed (restitution e keeps the fraction e of
    it, reversed); a wall particle acts as infinite mass moving with the
    wall. Positions follow the velocity change over the step.

    Why it is needed: at thin splash and surge tips the free-surface test
    can flag one of two nearly coincident particles and not the other; the
    Dirichlet p = 0 of the first then sits a few hundredths of L0 from a
    particle with p > 0 and, with the inverse-distance weight of the Taylor
    fit, the gradient between them grows without bound. Measured in the
    2D dam break (L0 = a/40): without collision a pair 0.037 L0 apart took
    one particle from 2.9 m/s to 34 m/s in one step at T = 1.05 and the run
    diverged; with it the run is stable (see tests/cases/damBreak2D).
    Pairs that are not closer than distance*L0 are untouched, so a calm
    flow (the tank at rest) never sees the model.

Usage
    In constant/cpmProperties:
    \verbatim
    collision
    {
        active          yes;    // no switches the model off
        distance        0.5;    // in units of L0
        restitution     0.2;    // 0 <= e <= 1
    }
    \endverbatim

SourceFiles
    particleCollision.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_particleCollision_H
#define cpm_particleCollision_H

#include "cpmTypes.H"
#include "neighbourList.H"
#include "vectorField.H"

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
    // Private Data

        const spaceInfo& space_;

        bool active_;

        //- Collision distance [m]
        scalar distance_;

        scalar restitution_;

        //- Velocity change of each fluid particle (work array)
        DynamicList<vector> dU_;


public:

    // Constructors

        particleCollision(const spaceInfo& space, const dictionary& dict);


    // Member Functions

        bool active() const { return active_; }

        //- Apply to the first nFluid particles (fluid); returns the number
        //  of fluid particles whose velocity changed
        label apply
        (
            vectorField& x,
            vectorField& U,
            const UList<label>& kind,
            const neighbourList& nbr,
            const label nFluid,
            const scalar dt
        );

        void writeInfo(Ostream& os) const;
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
