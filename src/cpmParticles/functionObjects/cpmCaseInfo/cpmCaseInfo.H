/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::cpmCaseInfo

Description
    The CPM function objects' (cpmProbes, cpmWaveGauges, cpmLiquidState)
    view of the case. Reads nothing of the case itself: the space, L0,
    r_e, rho0, g (out-of-plane component zeroed in 2D), the tank shape and
    the particle volume are those of the registered cpmSettings, the
    solver's own, read and checked once. Adds what only the function
    objects use:

      - the particles: the cpmCloudFields registered to Time as
        "<cloud>Fields", and their particleSearch (binned at the current
        positions once per time step, shared by all function objects);
      - the tank pose: the transformation of the regIOobject "tankMotion"
        (tank-frame points to global ones) at the current time when it is
        registered, else the identity;
      - the liquid fraction alpha of a point.

    Particle mass and volume: a particle stands for one cell of the initial
    lattice, volume V0 = L0^3 (3D) or L0^2 (2D, per unit depth), mass
    m = rho0 V0. (The solver's Eq. 6 mass rho0/sum_j w is a normalisation
    of the density kernel, not a physical mass.)

    Liquid fraction: the function objects use their own smooth kernel, the
    Wendland C2 function w(q) = (1 - q)^4 (1 + 4q), q = r/r_e < 1, which,
    unlike the density weight of Eq. 5, has no spike at r = 0 and so can be
    sampled at any point. n0 is the number density sum_j w of a full
    lattice averaged over the lattice offsets, i.e. the integral of w
    over space divided by V0: 2 pi r_e^3/21/L0^3 (3D), pi r_e^2/7/L0^2
    (2D). At a point x, with n_f and n_w the sums of w over the fluid and
    wall particles,

        alpha(x) = n_f/max(n0 - n_w, 0.05 n0)

    is the fraction of the space not taken by wall particles that the
    fluid fills: 1 in the liquid, also next to a wall or in a corner
    (where the wall particles take a part of the kernel), 0 in the air,
    and 1/2 on a flat free surface half a spacing above the last particle
    layer. Lone particles and pairs stay below 1/2 (peaks 0.36 and 0.48,
    3D).

Usage
    In the function object's dictionary:
    \table
        Property | Description                        | Required | Default
        cloud    | name of the cloud that is sampled  | no       | cpmCloud
    \endtable
    The case entries are those of cpmSettings.

SourceFiles
    cpmCaseInfo.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_cpmCaseInfo_H
#define cpm_cpmCaseInfo_H

#include "cpmSettings.H"
#include "cpmCloudFields.H"
#include "particleSearch.H"
#include "septernion.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                        Class cpmCaseInfo Declaration
\*---------------------------------------------------------------------------*/

class cpmCaseInfo
{
    // Private Data

        const cpmSettings& settings_;

        //- Name of the cloud whose fields are sampled
        word cloudName_;

        //- Full-lattice number density of the Wendland kernel
        scalar n0_;


public:

    // Constructors

        //- Construct from the Time (its registered cpmSettings, read
        //  first if there are none) and the function object's dictionary
        cpmCaseInfo(const Time& runTime, const dictionary& foDict);


    // Member Functions

        const cpmSettings& settings() const { return settings_; }

        const Time& time() const { return settings_.time(); }

        const word& cloudName() const { return cloudName_; }

        const spaceInfo& space() const { return settings_.space(); }

        scalar L0() const { return settings_.L0(); }

        scalar re() const { return settings_.re(); }

        scalar rho0() const { return settings_.rho0(); }

        const vector& g() const { return settings_.g(); }

        //- Lattice volume of one particle: L0^3, or L0^2 in 2D
        scalar particleVolume() const { return settings_.particleVolume(); }

        //- rho0 particleVolume()
        scalar particleMass() const { return rho0()*particleVolume(); }

        const tankShape& tank() const { return settings_.tank(); }

        //- Whether the tank pose comes from a registered tankMotion (else
        //  identity)
        bool hasTankMotion() const;

        //- Tank frame to global at the current time
        septernion tankPose() const;

        //- Whether the tank-frame point p lies in the liquid domain or on
        //  its walls (within L0/2 of it along an axis): sensors and gauges
        //  outside the tank are input errors, found before the first step
        bool inTank(const point& p) const;

        //- The registered cloud, or nullptr if there is none (yet)
        const cpmCloudFields* cloud() const;

        //- The search of the cloud, registered on Time (call its update()
        //  before a query)
        particleSearch& search() const;

        //- Wendland C2 kernel of the squared distance (0 beyond r_e)
        inline scalar kernel(const scalar r2) const
        {
            const scalar re = settings_.re();
            const scalar re2 = re*re;
            if (r2 >= re2)
            {
                return 0;
            }
            const scalar q = std::sqrt(r2/re2);
            const scalar a = (1 - q)*(1 - q);
            return a*a*(1 + 4*q);
        }

        //- Full-lattice number density of kernel()
        scalar n0() const { return n0_; }

        //- Liquid fraction from the fluid and wall kernel sums
        inline scalar alpha(const scalar nf, const scalar nw) const
        {
            return nf/max(n0_ - nw, 0.05*n0_);
        }
};


} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
