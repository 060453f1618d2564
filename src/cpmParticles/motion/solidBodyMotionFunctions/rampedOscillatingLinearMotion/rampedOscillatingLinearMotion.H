/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::solidBodyMotionFunctions::rampedOscillatingLinearMotion

Description
    Shake-table translation along a fixed direction with a linear ramp of
    the amplitude (paper Section 3):

        d(t) = A(t) sin(omega t + phase) e,
        A(t) = amplitude*min(t/rampTime, 1)

    e = direction/|direction|; rampTime 0 means no ramp. With phase = pi
    (as on the paper's shake table) displacement and velocity are zero at
    t = 0, so the liquid starts without a jerk. The ramp formula is also
    used for t < 0 (d is then an even function of t for phase pi, tiny
    for small |t|): the motion stays smooth through t = 0, so the
    finite-difference velocity and acceleration of cpm::tankMotion at a
    start time of 0 are the t -> 0+ values (U = 0, A = -2 A0 omega/t_r e
    for phase pi) instead of a mean over a kink. Cases start at t >= 0.

    Part of OpenFOAM's own solidBodyMotionFunction table (libcpmParticles),
    so interFoam can use it with libs ("libcpmParticles.so").

Usage
    \table
        Property     | Description                          | Required | Default
        solidBodyMotionFunction | rampedOscillatingLinearMotion | yes |
        amplitude    | steady amplitude A0 [m], >= 0        | yes      |
        rampTime     | ramp duration t_r [s], >= 0          | yes      |
        omega        | angular frequency [rad/s], >= 0      | yes      |
        phase        | phase [rad]                          | no       | 0
        direction    | direction of motion, normalised, non-zero | yes |
    \endtable

    Paper Section 3 (45 deg to the tank's length):
    \verbatim
    solidBodyMotionFunction rampedOscillatingLinearMotion;
    rampedOscillatingLinearMotionCoeffs
    {
        amplitude   0.005;
        rampTime    10;
        omega       6.618;
        phase       3.14159265358979;
        direction   (1 1 0);
    }
    \endverbatim

SourceFiles
    rampedOscillatingLinearMotion.C

\*---------------------------------------------------------------------------*/

#ifndef rampedOscillatingLinearMotion_H
#define rampedOscillatingLinearMotion_H

#include "solidBodyMotionFunction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidBodyMotionFunctions
{

/*---------------------------------------------------------------------------*\
                Class rampedOscillatingLinearMotion Declaration
\*---------------------------------------------------------------------------*/

class rampedOscillatingLinearMotion
:
    public solidBodyMotionFunction
{
    // Private Data

        scalar amplitude_;
        scalar rampTime_;
        scalar omega_;
        scalar phase_;

        //- Unit direction
        vector direction_;


    // Private Member Functions

        //- No copy construct
        rampedOscillatingLinearMotion
        (
            const rampedOscillatingLinearMotion&
        ) = delete;

        //- No copy assignment
        void operator=(const rampedOscillatingLinearMotion&) = delete;


public:

    //- Runtime type information
    TypeName("rampedOscillatingLinearMotion");


    // Constructors

        rampedOscillatingLinearMotion
        (
            const dictionary& SBMFCoeffs,
            const Time& runTime
        );

        virtual autoPtr<solidBodyMotionFunction> clone() const;


    //- Destructor
    virtual ~rampedOscillatingLinearMotion() = default;


    // Member Functions

        //- Ramped amplitude A(t)
        scalar rampedAmplitude(const scalar t) const;

        //- Displacement d(t) of every point of the tank
        vector displacement(const scalar t) const;

        //- Transformation at the current time of the Time given
        virtual septernion transformation() const;

        virtual bool read(const dictionary& SBMFCoeffs);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace solidBodyMotionFunctions
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
