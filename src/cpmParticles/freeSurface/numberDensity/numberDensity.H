/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::freeSurfaceModels::numberDensity

Description
    The classic MPS criterion, as a cheap alternative for comparison with
    the spoke method: a fluid particle is on the free surface when it has
    fewer than beta*n0 neighbours (fluid or wall) in the neighbour list.

    n0 is the neighbour count of a particle of an ideal, full lattice of
    spacing L0 (square in 2D, cubic in 3D) within the radius of the list,
    self excluded: 32 in 3D and 12 in 2D for r_e = 2.1 L0. It is computed
    in the constructor for r_e = 2.1 L0 (the solver's default) and again
    if detect() is given a list of another radius. The tank's walls are
    not used: wall particles count as neighbours wherever they are.

    With the default beta = 0.8 the threshold separates the layers of a
    lattice block: for r_e = 2.1 L0 a particle on a flat face has 22 of 32
    neighbours (8 of 12 in 2D) and one of the second layer 31 of 32 (11 of
    12), against thresholds of 25.6 (9.6). Being a count, the criterion is
    sensitive to particle disorder and does not see holes that leave the
    count high, which the spoke method does.

Usage
    \verbatim
    freeSurface
    {
        type            numberDensity;
        beta            0.8;
    }
    \endverbatim

    \table
        Property  | Description                                  | Req'd | Default
        type      | numberDensity                                | yes   |
        beta      | threshold as a fraction of n0, 0 < beta <= 1 | no    | 0.8
    \endtable

SourceFiles
    numberDensity.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_freeSurfaceModels_numberDensity_H
#define cpm_freeSurfaceModels_numberDensity_H

#include "freeSurfaceModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace freeSurfaceModels
{

/*---------------------------------------------------------------------------*\
                        Class numberDensity Declaration
\*---------------------------------------------------------------------------*/

class numberDensity
:
    public freeSurfaceModel
{
    // Private Data

        scalar beta_;

        //- List radius n0_ was computed for [m]
        mutable scalar listRadius_;

        //- Neighbours of a full-lattice particle within listRadius_
        mutable label n0_;


    // Private Member Functions

        //- Set n0_ for a list of the given radius [m]
        void setLatticeCount(const scalar radius) const;


public:

    //- Runtime type information
    TypeName("numberDensity");


    // Constructors

        numberDensity(const dictionary& dict, const spaceInfo& space);


    //- Destructor
    virtual ~numberDensity() = default;


    // Member Functions

        //- Number of neighbours of a particle of a full lattice of spacing
        //  L0 closer than radius (self excluded), in nDims dimensions
        static label latticeCount
        (
            const label nDims,
            const scalar radiusOverL0
        );

        //- The reference count for the current list radius
        label n0() const
        {
            return n0_;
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
