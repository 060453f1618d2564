/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::freeSurfaceModels::spoke

Description
    The 3D spoke method of the paper (Section 2.3, after Dilts 2000): a
    sphere of radius R is put around the fluid particle i and a set of
    points on it is scanned. Circles of longitude are taken at angle
    interval alpha and, on each, points at angle interval beta. If every
    point is covered, i.e. lies strictly inside the sphere of radius R of
    some neighbour (or in the walls, see wallCover), i is interior;
    otherwise it is on the free surface.

    Walls (wallCover): the paper lets wall particles cover points as fluid
    ones do ('spheres'). But a wall particle's sphere also reaches into the
    dry tank above the liquid and hides the contact-line particle, which is
    then taken for interior. With 'solid' (default) wall particles are no
    coverers; a point not covered by a fluid neighbour is covered if it
    lies in the walls (tankSolid: behind a wall face at the tank's current
    pose). Without the tank's walls (detect() called without them) the rule
    is 'spheres'. Measurements: docs/freeSurface.md.

    The points are the two poles plus, on each of the ceil(360/alpha)
    meridians, the ceil(180/beta) - 1 points between the poles (so that the
    poles are scanned once only): 114 points for alpha = beta = 22.5 deg.
    When 360/alpha or 180/beta is not an integer the intervals are reduced
    to the next divisor so that the points stay uniform. In 2D the circle
    of radius R in the plane (c0, c1) is scanned at interval beta
    (16 points for beta = 22.5 deg).

    The candidate coverers are the neighbours in the list given to detect()
    and no others (the solver builds it with r_e = 2.1 L0 by default). A
    neighbour can only cover a point when it is closer than 2R, so the list
    radius limits the coverers whenever it is below 2R (2.6 L0 for the
    default R): a particle whose point is covered only by a particle
    outside the list is flagged. On a regular lattice the nearest lattice
    site of any point at R = 1.3 L0 from i is at most sqrt(3) L0 from i, so
    r_e = 2.1 L0 never loses a needed coverer there.

    Cost: for each point the neighbour that covered the previous point is
    tried first (the points are ordered so that consecutive ones are close),
    and the scan stops at the first uncovered point.

Usage
    \verbatim
    freeSurface
    {
        type            spoke;
        radius          1.3;    // R / L0
        alpha           22.5;   // deg, interval of the circles of longitude
        beta            22.5;   // deg, interval of the points on a circle
        wallCover       solid;  // or spheres (the paper's)
    }
    \endverbatim

    \table
        Property      | Description                               | Req'd | Default
        type          | spoke                                     | yes   |
        radius        | R in units of L0, > 0                     | no    | 1.3
        alpha         | longitude interval [deg], 0 < alpha <= 90 | no    | 22.5
        beta          | point interval [deg], 0 < beta <= 90      | no    | 22.5
        wallCover     | solid: walls cover the points behind their faces; spheres: wall particles' spheres | no | solid
    \endtable

SourceFiles
    spoke.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_freeSurfaceModels_spoke_H
#define cpm_freeSurfaceModels_spoke_H

#include "freeSurfaceModel.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace freeSurfaceModels
{

/*---------------------------------------------------------------------------*\
                            Class spoke Declaration
\*---------------------------------------------------------------------------*/

class spoke
:
    public freeSurfaceModel
{
public:

    //- What covers the points in the walls (wallCover)
    enum class wallCoverType { solid, spheres };

    static const Enum<wallCoverType> wallCoverTypeNames;


private:

    // Private Data

        //- R / L0
        scalar radius_;

        //- Requested intervals [deg]
        scalar alpha_;
        scalar beta_;

        //- Wall particles cover with their spheres (the paper) instead of
        //  the walls covering the points behind their faces
        bool wallSpheres_;

        //- Unit vectors from the particle to the scanned points
        List<vector> dirs_;

        //- Per-thread scratch: for each candidate coverer its position
        //  relative to i and |r|^2/(2R), 4 scalars back to back
        mutable DynamicList<scalar> work_;


    // Private Member Functions

        //- Fill dirs_ from alpha_, beta_ and the space dimension
        void makeDirections();


public:

    //- Runtime type information
    TypeName("spoke");


    // Constructors

        spoke(const dictionary& dict, const spaceInfo& space);


    //- Destructor
    virtual ~spoke() = default;


    // Member Functions

        //- Number of scanned points per particle
        label nPoints() const
        {
            return dirs_.size();
        }

        //- The unit directions of the scanned points
        const List<vector>& directions() const
        {
            return dirs_;
        }

        virtual void detect
        (
            const vectorField& x,
            const UList<label>& kind,
            const neighbourList& nbr,
            boolList& isFree,
            const tankSolid* walls = nullptr
        ) const;

        virtual void writeInfo(Ostream& os) const;
};


} // End namespace freeSurfaceModels
} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
