/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Class
    Foam::solidBodyMotionFunctions::rampedOscillatingRotatingMotion

Description
    Rotation simulator (paper Section 4.2): the tank rotates about a fixed
    pivot with independent harmonic roll (about x) and pitch (about y):

        roll(t)  = R(t) rollAmplitude  sin(rollOmega t  + rollPhase)
        pitch(t) = R(t) pitchAmplitude sin(pitchOmega t + pitchPhase)
        R(t)     = min(t/rampTime, 1)     (R = 1 if rampTime = 0)

    The ramp formula is also used for t < 0, so the motion is smooth
    through t = 0 and the finite differences of cpm::tankMotion at a start
    time of 0 give the t -> 0+ values. Cases start at t >= 0.

        x = Q (x0 - origin) + origin,   Q = Rx(roll) Ry(pitch)

    Rotation order (rotationOrder xyz, OpenFOAM's quaternion::XYZ, the
    convention of tabulated6DoFMotion and SDA): Q = Rx(roll) Ry(pitch),
    i.e. roll about the body's x axis first, then pitch about the rolled
    body y axis; equivalently pitch about the fixed y axis first, then
    roll about the fixed x axis. rotationOrder yxz gives Q = Ry Rx.

    Naming: here roll is about x and pitch about y (ship convention, as in
    tabulated6DoFMotion's "(roll pitch yaw)"). The paper's Section 4.2
    names them the other way round (rotation about x = "pitch", about y =
    "roll"), so its "roll 5.598 rad/s" is the rotation about y: pitchOmega
    here when the tank's length is along x.

    Part of OpenFOAM's own solidBodyMotionFunction table (libcpmParticles),
    so interFoam can use it with libs ("libcpmParticles.so").

Usage
    \table
        Property       | Description                        | Required | Default
        solidBodyMotionFunction | rampedOscillatingRotatingMotion | yes |
        origin         | pivot point [m]                    | yes      |
        rollAmplitude  | amplitude about x [deg]            | yes      |
        rollOmega      | angular frequency about x [rad/s], >= 0 | yes |
        rollPhase      | phase about x [rad]                | no       | 0
        pitchAmplitude | amplitude about y [deg]            | yes      |
        pitchOmega     | angular frequency about y [rad/s], >= 0 | yes |
        pitchPhase     | phase about y [rad]                | no       | 0
        rampTime       | linear ramp of both amplitudes [s], >= 0 | no | 0
        rotationOrder  | xyz or yxz (see above)             | no       | xyz
    \endtable

    \verbatim
    solidBodyMotionFunction rampedOscillatingRotatingMotion;
    rampedOscillatingRotatingMotionCoeffs
    {
        origin          (0 0 -0.14949);
        rollAmplitude   2;
        rollOmega       7.471;
        pitchAmplitude  2;
        pitchOmega      5.598;
        rampTime        2;
    }
    \endverbatim

SourceFiles
    rampedOscillatingRotatingMotion.C

\*---------------------------------------------------------------------------*/

#ifndef rampedOscillatingRotatingMotion_H
#define rampedOscillatingRotatingMotion_H

#include "solidBodyMotionFunction.H"
#include "quaternion.H"
#include "point.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace solidBodyMotionFunctions
{

/*---------------------------------------------------------------------------*\
               Class rampedOscillatingRotatingMotion Declaration
\*---------------------------------------------------------------------------*/

class rampedOscillatingRotatingMotion
:
    public solidBodyMotionFunction
{
public:

    //- rotationOrder: Q = Rx Ry (xyz) or Q = Ry Rx (yxz)
    enum class rotationOrderType { xyz, yxz };

    static const Enum<rotationOrderType> rotationOrderTypeNames;


private:

    // Private Data

        //- Pivot
        point origin_;

        //- Amplitudes [rad]
        scalar rollAmplitude_;
        scalar pitchAmplitude_;

        scalar rollOmega_;
        scalar pitchOmega_;
        scalar rollPhase_;
        scalar pitchPhase_;
        scalar rampTime_;

        //- True: Q = Rx Ry (xyz); false: Q = Ry Rx (yxz)
        bool xFirst_;


    // Private Member Functions

        //- No copy construct
        rampedOscillatingRotatingMotion
        (
            const rampedOscillatingRotatingMotion&
        ) = delete;

        //- No copy assignment
        void operator=(const rampedOscillatingRotatingMotion&) = delete;


public:

    //- Runtime type information
    TypeName("rampedOscillatingRotatingMotion");


    // Constructors

        rampedOscillatingRotatingMotion
        (
            const dictionary& SBMFCoeffs,
            const Time& runTime
        );

        virtual autoPtr<solidBodyMotionFunction> clone() const;


    //- Destructor
    virtual ~rampedOscillatingRotatingMotion() = default;


    // Member Functions

        //- Roll (about x) and pitch (about y) angles at t [rad]
        Vector2D<scalar> angles(const scalar t) const;

        //- Rotation at t (about the origin)
        quaternion rotation(const scalar t) const;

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
