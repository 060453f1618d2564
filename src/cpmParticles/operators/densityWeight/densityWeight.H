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

    with r_c = 0.02 r_e. 3D (D = 3): C_in = 6 alpha_d, C_out = 3/(2 pi),
    alpha_d = 78.1336 and sigma = 5.34e-4 (the paper's values).

    2D (D = 2): C_in = alpha_d, C_out = 1/pi, so that the outer branch alone
    integrates to one over the disc of radius r_e, as the 3D outer branch
    does over the ball. alpha_d and sigma then follow from the two
    conditions of Koh et al. (2013): continuity at r_c and partition of
    unity (integral of w = 1, the Gaussian core carrying the same mass as
    the outer branch would on r < r_c). Solving them (bisection, see
    README) gives alpha_d = 55.7215, sigma = 1.25660e-3.

    Note: the paper's 3D pair satisfies continuity at r_c to 0.1 % but puts
    about three times the outer branch's mass into the core (integral of w
    = 1.0024 instead of 1); the same two conditions would give alpha_d =
    10.0953, sigma = 1.68196e-3 in 3D. The paper's values are kept as the
    default (the issue asks for them); both can be set in the dictionary.
    Only the self term w(0) and near-collisions (r < 0.042 L0) see the core.

    The particle mass m = rho0/sum_j w(r_ij) is taken from an interior
    particle of the undisturbed lattice (Eq. 6).

Usage
    In constant/cpmProperties, all optional:
    \table
        Property        | Description                    | Default
        influenceRadius | r_e in units of L0             | 2.1
        densityWeight   | { alphaD ..; sigma ..; rcByRe ..; } | paper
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
        densityWeight(const scalar re, const label nDims, const dictionary& dict);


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
