/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Description
    Small types shared by every part of libcpmParticles: the particle kinds
    and the description of the space the particles live in (2D or 3D).

    In 2D the particles move in the plane normal to one coordinate axis
    (default y, so that x is horizontal and z points up as in sloshing
    practice); that component of every position and velocity stays constant
    and the operators use only the two in-plane components c0, c1.

SourceFiles
    cpmTypes.C

\*---------------------------------------------------------------------------*/

#ifndef cpmTypes_H
#define cpmTypes_H

#include "vector.H"
#include "label.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

//- Particle kinds, stored per particle as a label in the cloud
enum particleKind : int
{
    FLUID = 0,
    WALL = 1
};


/*---------------------------------------------------------------------------*\
                        Class spaceInfo Declaration
\*---------------------------------------------------------------------------*/

//- Dimension of the problem and, in 2D, which components are active
struct spaceInfo
{
    //- 2 or 3
    label nDims = 3;

    //- 2D only: the constant component (0 = x, 1 = y, 2 = z)
    direction normal = 1;

    //- 2D only: the two active components, in increasing order
    direction c0 = 0;
    direction c1 = 2;

    //- Initial particle spacing L0 [m]
    scalar L0 = 0;

    bool twoD() const
    {
        return nDims == 2;
    }

    //- Set nDims and the 2D plane from the CPM dictionary:
    //      dimensions  3;          // 2 or 3
    //      planeNormal y;          // 2D only: x, y or z
    void read(const dictionary& dict);

    //- Zero the out-of-plane component (2D), leave 3D vectors as they are
    inline vector project(const vector& v) const
    {
        if (nDims == 2)
        {
            vector p(v);
            p[normal] = 0;
            return p;
        }
        return v;
    }
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
