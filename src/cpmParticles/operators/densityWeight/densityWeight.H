/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::densityWeight

Description
    The weighting function of the particle density, paper Eq. (5):

        w(r) = C_in/r_e^D  exp(-(2 r/r_e)^2/sigma)   0 <= r < r_c
             = C_out/r_e^D (r_e/r - 1)               r_c <= r <= r_e
             = 0                                     r > r_e

    with r_c = rcByRe r_e (0.02). 3D (D = 3): C_in = 6 alpha_d,
    C_out = 3/(2 pi), alpha_d = 78.1336 and sigma = 5.34e-4 (the paper's
    values). 2D (D = 2): C_in = alpha_d, C_out = 1/pi, and alpha_d =
    55.7215, sigma = 1.25660e-3 from the two conditions of Koh et al.
    (2013), continuity at r_c and unit integral. The paper's 3D pair meets
    the second only to 0.24 %; it is kept as the default. Derivation and
    figures: docs/densityWeight.md.

    The particle mass m = rho0/sum_j w(r_ij) is taken from an interior
    particle of the undisturbed lattice (Eq. 6).

Usage
    The optional sub-dictionary densityWeight of constant/cpmProperties
    (r_e itself is given to the constructor: influenceRadius, read by the
    solver):
    \table
        Property | Description                  | Required | Default
        alphaD   | alpha_d of Eq. (5), > 0      | no       | 78.1336 (3D), 55.7215 (2D)
        sigma    | sigma of Eq. (5), > 0        | no       | 5.34e-4 (3D), 1.25660e-3 (2D)
        rcByRe   | r_c/r_e, 0 < rcByRe < 1      | no       | 0.02
    \endtable

SourceFiles
    densityWeight.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_densityWeight_H
#define cpm_densityWeight_H

#include "cpmTypes.H"
#include "neighbourList.H"
#include "vectorField.H"
#include "scalarField.H"
#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                        Class densityWeight Declaration
\*---------------------------------------------------------------------------*/

class densityWeight
{
    // Private Data

        scalar re_;
        scalar rc_;
        scalar alphaD_;
        scalar sigma_;

        //- C_in/r_e^D and C_out/r_e^D
        scalar cIn_;
        scalar cOut_;

        //- 4/(sigma r_e^2)
        scalar expFactor_;


public:

    // Constructors

        //- Construct from the influence radius r_e [m], the dimension and the
        //  optional densityWeight sub-dictionary of dict
        densityWeight
        (
            const scalar re,
            const label nDims,
            const dictionary& dict
        );


    // Member Functions

        scalar re() const { return re_; }
        scalar rc() const { return rc_; }
        scalar alphaD() const { return alphaD_; }
        scalar sigma() const { return sigma_; }

        //- Sum of w over a full cubic (3D) or square (2D) lattice of
        //  spacing L0 around one of its points, the point included
        scalar latticeSum(const scalar L0, const label nDims) const;

        //- rho_i = m sum_j w(r_ij), Eq. (4), the particle itself and all
        //  its neighbours (fluid and wall) included
        void density
        (
            const vectorField& x,
            const neighbourList& nbr,
            const scalar mass,
            scalarField& rho
        ) const;

        //- w(r), Eq. (5)
        inline scalar operator()(const scalar r) const
        {
            if (r < rc_)
            {
                return cIn_*std::exp(-expFactor_*r*r);
            }
            if (r <= re_)
            {
                return cOut_*(re_/r - 1);
            }
            return 0;
        }
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
