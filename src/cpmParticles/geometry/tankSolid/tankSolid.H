/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::tankSolid

Description
    The tank's walls as a region of space in the global frame: a point is
    solid when, carried back to the tank frame by the tank's current pose,
    it lies outside the liquid domain of the tank shape (behind a wall
    face). The free-surface test asks it whether a point next to a wall is
    wall or void: a wall particle's sphere also reaches into the dry part
    of the tank above the liquid, and would hide the free surface at the
    contact line (see spoke, 'wallCover').

    The pose is set by the solver every time it moves the walls; at rest
    the tank frame is the global one.

SourceFiles
    tankSolidI.H

\*---------------------------------------------------------------------------*/

#ifndef cpm_tankSolid_H
#define cpm_tankSolid_H

#include "tankShape.H"
#include "septernion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                          Class tankSolid Declaration
\*---------------------------------------------------------------------------*/

class tankSolid
{
    // Private Data

        const tankShape& tank_;

        //- Tank frame to global frame
        septernion T_;

        bool moved_;


public:

    // Constructors

        //- The walls of a tank at rest in the global frame
        inline explicit tankSolid(const tankShape& tank);


    // Member Functions

        //- The tank's pose: tank-frame points x are at T.transformPoint(x)
        inline void setPose(const septernion& T);

        //- Whether the global point p lies in the walls (outside the liquid
        //  domain)
        inline bool solid(const point& p) const;
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "tankSolidI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
