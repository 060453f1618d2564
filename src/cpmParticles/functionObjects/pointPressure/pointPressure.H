/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::cpm::pointPressure

Description
    Pressure estimate of a CPM cloud at a point x (global position), from
    the particles within r_e of x, found with the cloud's particleSearch
    (the cell list binned at the current positions once per step), so an
    estimate costs O(neighbours), not O(N). Used by cpmProbes for the probe
    points and the points of the sensor faces:
      1. Wet or dry: the liquid fraction alpha(x) of cpmCaseInfo (fluid
         kernel sum over the part of the kernel not taken by wall
         particles). alpha < 1/2, in particular no fluid particle within
         r_e (a dry sensor), gives p = 0 and nParticles = 0: the point is
         in the air, where the gauge pressure is zero. Without this test a
         point just above the free surface would read the (negative)
         extrapolation of the hydrostatic field.
      2. Wet: a first-order weighted least-squares fit
             p(y) ~ c0 + c . (y - x)/L0
         through the pressures of all fluid AND wall particles within r_e
         of x, weights the Wendland C2 kernel; p(x) = c0. Wall particles
         that do not take part in the pressure equation (the rule of
         pressureEquation::wetWall: no fluid particle within r_e, see
         particleSearch::wetWall) are left out: they have no wall
         condition (the solver sets them to 0), which matters at wall
         edges and corners. The fit reproduces any linear field exactly,
         whatever the particle distribution, so hydrostatic pressure (also
         in an accelerated frame) is exact anywhere, next to the free
         surface included. If the 3x3 (2D) or 4x4 (3D) normal matrix is
         singular (smallest over largest eigenvalue below 1e-8: too few or
         collinear particles) the Shepard mean sum w p/sum w is used
         instead.

    Wall-mounted sensors (a point on the inner face of a wall): the same
    fit, which there is an interpolation across the wall rather than an
    extrapolation, because the wall particles carry the pressure of the
    generalised wall condition (see pressureEquation): the fluid pressure
    continued into the wall along the hydrostatic gradient rho0 (g - a_w).
    Fluid and wall values together thus form a field that is linear
    across the wall face to first order, and the fit at the face gives
    the wall pressure. The alternatives (a mean of first-layer wall
    particles, a fluid-only fit), why they were rejected and the particle
    counts of the fit: docs/functionObjects.md.

    Reads nothing: the case (space, L0, r_e, kernel, alpha) is that of the
    cpmCaseInfo it is constructed with. Safe to call from several threads
    at once, each with its own neighbour list.

See also
    Foam::functionObjects::cpmProbes
    Foam::cpm::cpmCaseInfo
    Foam::cpm::particleSearch

SourceFiles
    pointPressure.C

\*---------------------------------------------------------------------------*/

#ifndef cpm_pointPressure_H
#define cpm_pointPressure_H

#include "cpmCaseInfo.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{

/*---------------------------------------------------------------------------*\
                       Class pointPressure Declaration
\*---------------------------------------------------------------------------*/

class pointPressure
{
    // Private Data

        const cpmCaseInfo& info_;


public:

    // Constructors

        //- Construct for the case of info (kept by reference)
        explicit pointPressure(const cpmCaseInfo& info);


    // Member Functions

        //- Pressure at x [Pa] and the number of particles used (0: dry);
        //  near: work list for the particles within r_e (only grows)
        scalar estimate
        (
            const particleSearch& search,
            const point& x,
            DynamicList<label>& near,
            label& nUsed
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace cpm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
