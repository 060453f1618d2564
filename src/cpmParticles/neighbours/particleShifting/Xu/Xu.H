/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::shiftingModels::Xu

Description
    Particle shifting of Xu, Stansby & Laurence (2009, J. Comput. Phys.
    228:6703, Eq. 32): every fluid particle moves by

        dr_i = C alpha sum_j (rbar_i^2 / r_ij^2) e_ij,

    e_ij = (x_i - x_j)/r_ij over its neighbours (fluid and wall), rbar_i
    their mean distance, alpha = U_max dt (U_max the largest fluid speed),
    C = coefficient. On a regular lattice the sum vanishes; a particle
    crowded on one side is pushed into the gap, and a calm tank
    (U_max ~ 0) is untouched. Next to the free surface (a free-surface
    neighbour, or the particle itself) the component along the surface
    normal, taken as the direction of the missing neighbours, is removed,
    so the surface layer is not pushed outwards.

    Why: without shifting a gently sloshing tank became disordered after a
    few periods. Free-surface particles are shifted too (along the
    surface): they are Dirichlet (p = 0), so nothing else keeps two of them
    apart (leaving them alone, the former 'freeSurface no', was worse in
    every case measured and is gone). Measurements:
    docs/particleShiftingAndCollision.md.

Usage
    In constant/cpmProperties:
    \verbatim
    shifting
    {
        type            Xu;
        coefficient     0.04;   // C of Xu et al. (0.01 - 0.1)
        maxShift        0.1;    // [L0] largest shift per step
    }
    \endverbatim

    \table
        Property    | Description                                      | Req'd | Default
        type        | Xu                                               | no    | Xu
        coefficient | C, 0 <= C <= 1 (Xu et al.: 0.01 - 0.1)           | no    | 0.04
        maxShift    | largest shift per step [L0], 0 < x <= 0.5          | no    | 0.1
    \endtable

SourceFiles
    Xu.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_shiftingModels_Xu_H
#define cpm_shiftingModels_Xu_H

#include "particleShifting.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace shiftingModels
{

/*---------------------------------------------------------------------------*\
                              Class Xu Declaration
\*---------------------------------------------------------------------------*/

class Xu
:
    public particleShifting
{
    // Private Data

        scalar coeff_;

        //- Largest shift of a particle in one step, in units of L0
        scalar maxShift_;

        //- Shift of each fluid particle (work array)
        DynamicList<vector> dr_;


public:

    //- Runtime type information
    TypeName("Xu");


    // Constructors

        Xu(const spaceInfo& space, const dictionary& dict);


    //- Destructor
    virtual ~Xu() = default;


    // Member Functions

        scalar coefficient() const
        {
            return coeff_;
        }


        virtual scalar apply
        (
            vectorField& x,
            const UList<label>& kind,
            const boolList& isFree,
            const neighbourList& nbr,
            const label nFluid,
            const scalar Umax,
            const scalar dt
        );

        virtual void writeInfo(Ostream& os) const;
};


} // End namespace shiftingModels
} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
