/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::fluidRegion

Description
    The region of the tank initially filled with liquid (tank frame).

Usage
    The fluid sub-dictionary of constant/tankProperties:
    \table
        Property  | Description                                 | Required
        type      | box, depth or fillRatio                     | yes
        min, max  | corners of the liquid box (type box)        | box
        depth     | liquid depth above the tank bottom [m]      | depth
        fillRatio | depth / tank height, 0 < fillRatio <= 1     | fillRatio
    \endtable

    With type depth (or fillRatio) the liquid fills the tank, whatever its
    shape, up to the level z = zmin + depth, zmin and the height being
    those of the tank's bounding box (z is the vertical: the out-of-plane
    direction in 2D must be x or y):
    \verbatim
    fluid { type depth;     depth     0.185; }
    fluid { type fillRatio; fillRatio 0.5;   }
    \endverbatim

SourceFiles
    fluidRegion.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_fluidRegion_H
#define cpm_fluidRegion_H

#include "boundBox.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                        Class fluidRegion Declaration
\*---------------------------------------------------------------------------*/

class fluidRegion
{
public:

    enum class regionType { box, depth, fillRatio };


private:

    // Private Data

        const dictionary& dict_;

        regionType type_;

        boundBox box_;

        scalar depth_;


public:

    // Constructors

        //- Construct from the fluid sub-dictionary; checked against the
        //  tank's bounding box (FatalIOError naming 'fluid' if outside)
        fluidRegion(const dictionary& dict, const boundBox& tankBounds);


    // Member Functions

        regionType type() const { return type_; }

        //- Whether a point (inside the tank) is initially liquid
        bool contains(const point& p) const
        {
            return box_.contains(p);
        }

        //- The liquid box (type depth: the tank bounds cut at the depth)
        const boundBox& box() const { return box_; }

        //- The still-water level z
        scalar surfaceHeight() const { return box_.max().z(); }

        //- Liquid depth above the tank bottom (types depth and fillRatio;
        //  0 for type box)
        scalar depth() const { return depth_; }

        const dictionary& dict() const { return dict_; }
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
