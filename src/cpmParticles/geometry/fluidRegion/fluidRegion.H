/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::fluidRegion

Description
    The region of the tank initially filled with liquid (tank frame).

    The liquid is a box (type box), or the tank cut at a level (types depth
    and fillRatio). Optionally its free surface is not flat but displaced
    by z_s(s) - z0 along one horizontal axis s (sub-dictionary
    surfaceElevation), to start free sloshing from a perturbed surface at
    rest:
      - cosine: z_s = z0 + a cos(2 pi (s - s_min)/lambda); with 'mode m'
        lambda = 2 l/m, the m-th standing mode of a rectangular tank of
        length l (antinodes at the walls, z_s = z0 + a at s = s_min);
      - tilt:   z_s = z0 + a (s - s_c)/(l/2), a plane through the middle
        (z0 + a at s = s_max, z0 - a at s = s_min).
    z0 is the still level (box max z, or tank bottom + depth), s_min,
    s_max, s_c = (s_min + s_max)/2 and l = s_max - s_min are those of the
    liquid box along s (for depth/fillRatio: of the tank's bounding box).
    Both shapes keep the liquid volume of the flat fill in a rectangular
    tank (cosine with a whole number of half wavelengths, i.e. 'mode').
    A cosine mode is a linear eigenmode of the closed rectangular tank; a
    tilt also contains the odd modes 3, 5, ... (amplitudes 8a/(n pi)^2).

Usage
    The fluid sub-dictionary of constant/tankProperties:
    \table
        Property  | Description                                 | Required
        type      | box, depth or fillRatio                     | yes
        min, max  | corners of the liquid box (type box)        | box
        depth     | liquid depth above the tank bottom [m]      | depth
        fillRatio | depth / tank height, 0 < fillRatio <= 1     | fillRatio
        surfaceElevation | sub-dictionary, see below (flat if absent) | no
    \endtable

    With type depth (or fillRatio) the liquid fills the tank, whatever its
    shape, up to the level z = zmin + depth, zmin and the height being
    those of the tank's bounding box (z is the vertical: the out-of-plane
    direction in 2D must be x or y):
    \verbatim
    fluid { type depth;     depth     0.185; }
    fluid { type fillRatio; fillRatio 0.5;   }
    \endverbatim

    surfaceElevation:
    \table
        Property   | Description                              | Required
        type       | cosine or tilt                           | yes
        amplitude  | a [m], may be negative; the surface must stay above
                     the tank bottom and below the tank top    | yes
        direction  | horizontal axis s: x or y (in 2D the in-plane one) | yes
        mode       | cosine: m >= 1, lambda = 2 l/m            | cosine *
        wavelength | cosine: lambda [m] > 0                     | cosine *
    \endtable
    * cosine needs exactly one of mode and wavelength; tilt takes neither.
    \verbatim
    fluid
    {
        type        depth;
        depth       0.15;
        surfaceElevation
        {
            type        cosine;     // first sloshing mode along x
            amplitude   0.004;
            mode        1;
            direction   x;
        }
    }
    \endverbatim

    box() is the bounding box of the liquid (up to z0 + |a|); contains()
    tests the box and the surface, so the particle generators must use
    contains() and not only box(). The surface is a function of the
    tank-frame coordinate s only; in 2D the out-of-plane coordinate does
    not enter, hence direction must be the in-plane horizontal axis.

SourceFiles
    fluidRegion.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_fluidRegion_H
#define cpm_fluidRegion_H

#include "boundBox.H"
#include "dictionary.H"
#include "Enum.H"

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

    static const Enum<regionType> regionTypeNames;

    enum class elevationType { flat, cosine, tilt };

    //- The surfaceElevation types (flat is its absence, not a name)
    static const Enum<elevationType> elevationTypeNames;

    //- The surfaceElevation directions: the horizontal axes x, y
    static const Enum<vector::components> horizontalAxisNames;


private:

    // Private Data

        const dictionary& dict_;

        regionType type_;

        //- Bounding box of the liquid (flat part plus the surface crests)
        boundBox box_;

        scalar depth_;

        //- Still-water level z0
        scalar level_;

        elevationType elevation_;

        //- Amplitude a [m]
        scalar amplitude_;

        //- Horizontal axis of the elevation (0 = x, 1 = y)
        direction axis_;

        //- Liquid extent along axis_: start and length
        scalar sMin_;
        scalar length_;

        //- cosine: wavenumber 2 pi/lambda
        scalar waveNumber_;

        //- Absolute tolerance of contains(): points on the boundary count
        //  as inside whatever the round-off of the lattice
        scalar tol_;


    // Private Member Functions

        //- Read the surfaceElevation sub-dictionary (box_ and level_ set)
        void readElevation(const dictionary& eDict, const boundBox& tankBounds);


public:

    // Constructors

        //- Construct from the fluid sub-dictionary; checked against the
        //  tank's bounding box (FatalIOError naming 'fluid' if outside)
        fluidRegion(const dictionary& dict, const boundBox& tankBounds);


    // Member Functions

        regionType type() const { return type_; }

        elevationType elevation() const { return elevation_; }

        //- Level z of the free surface above the tank-frame point p
        //  (the still level if the surface is flat)
        scalar surfaceHeight(const point& p) const
        {
            if (elevation_ == elevationType::flat)
            {
                return level_;
            }
            const scalar s = p[axis_] - sMin_;
            if (elevation_ == elevationType::cosine)
            {
                return level_ + amplitude_*std::cos(waveNumber_*s);
            }
            return level_ + amplitude_*(2*s/length_ - 1);
        }

        //- Whether a point (inside the tank) is initially liquid: in the
        //  box (boundary included) and not above the free surface
        bool contains(const point& p) const
        {
            for (direction d = 0; d < 3; ++d)
            {
                if (p[d] < box_.min()[d] - tol_ || p[d] > box_.max()[d] + tol_)
                {
                    return false;
                }
            }
            return
                elevation_ == elevationType::flat
             || p.z() <= surfaceHeight(p) + tol_;
        }

        //- The bounding box of the liquid (type depth: the tank bounds cut
        //  at the depth; with a surfaceElevation up to z0 + |a|)
        const boundBox& box() const { return box_; }

        //- The still-water level z0 (the mean level of a perturbed surface)
        scalar surfaceHeight() const { return level_; }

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
