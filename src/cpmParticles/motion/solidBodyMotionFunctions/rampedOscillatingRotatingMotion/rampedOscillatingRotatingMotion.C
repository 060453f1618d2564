/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "rampedOscillatingRotatingMotion.H"
#include "cpmTypes.H"
#include "addToRunTimeSelectionTable.H"
#include "unitConversion.H"
#include "Vector2D.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace solidBodyMotionFunctions
{
    defineTypeNameAndDebug(rampedOscillatingRotatingMotion, 0);
    addToRunTimeSelectionTable
    (
        solidBodyMotionFunction,
        rampedOscillatingRotatingMotion,
        dictionary
    );
}
}

const Foam::Enum
<
    Foam::solidBodyMotionFunctions::rampedOscillatingRotatingMotion::
    rotationOrderType
>
Foam::solidBodyMotionFunctions::rampedOscillatingRotatingMotion::
rotationOrderTypeNames
({
    { rotationOrderType::xyz, "xyz" },
    { rotationOrderType::yxz, "yxz" },
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidBodyMotionFunctions::rampedOscillatingRotatingMotion::
rampedOscillatingRotatingMotion
(
    const dictionary& SBMFCoeffs,
    const Time& runTime
)
:
    solidBodyMotionFunction(SBMFCoeffs, runTime),
    origin_(Zero),
    rollAmplitude_(0),
    pitchAmplitude_(0),
    rollOmega_(0),
    pitchOmega_(0),
    rollPhase_(0),
    pitchPhase_(0),
    rampTime_(0),
    xFirst_(true)
{
    read(SBMFCoeffs);
}


Foam::autoPtr<Foam::solidBodyMotionFunction>
Foam::solidBodyMotionFunctions::rampedOscillatingRotatingMotion::clone() const
{
    // The coefficients alone lack the selector keyword the base needs
    dictionary d(SBMFCoeffs_);
    d.set("solidBodyMotionFunction", type());
    return autoPtr<solidBodyMotionFunction>
    (
        new rampedOscillatingRotatingMotion(d, time_)
    );
}


// * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * * //

Foam::Vector2D<Foam::scalar>
Foam::solidBodyMotionFunctions::rampedOscillatingRotatingMotion::angles
(
    const scalar t
) const
{
    // Also for t < 0: continuing the ramp keeps the motion smooth through
    // t = 0, so differences there give the t -> 0+ values. rampTime 0: no
    // ramp (t/0 before t = 0 would be -inf)
    const scalar ramp = (rampTime_ > 0 && t < rampTime_) ? t/rampTime_ : 1;

    return Vector2D<scalar>
    (
        ramp*rollAmplitude_*sin(rollOmega_*t + rollPhase_),
        ramp*pitchAmplitude_*sin(pitchOmega_*t + pitchPhase_)
    );
}


Foam::quaternion
Foam::solidBodyMotionFunctions::rampedOscillatingRotatingMotion::rotation
(
    const scalar t
) const
{
    const Vector2D<scalar> a(angles(t));
    const quaternion qx(vector(1, 0, 0), a.x());
    const quaternion qy(vector(0, 1, 0), a.y());

    // The right-hand factor acts first on a vector
    return xFirst_ ? qx*qy : qy*qx;
}


Foam::septernion
Foam::solidBodyMotionFunctions::rampedOscillatingRotatingMotion::
transformation() const
{
    return
        septernion(-origin_)
       *septernion(rotation(time_.value()))
       *septernion(origin_);
}


bool Foam::solidBodyMotionFunctions::rampedOscillatingRotatingMotion::read
(
    const dictionary& SBMFCoeffs
)
{
    solidBodyMotionFunction::read(SBMFCoeffs);

    const dictionary& d = SBMFCoeffs_;
    cpm::checkMotionKeywords
    (
        SBMFCoeffs, type() + "Coeffs",
        {
            "origin", "rollAmplitude", "pitchAmplitude", "rollOmega",
            "pitchOmega", "rollPhase", "pitchPhase", "rampTime",
            "rotationOrder"
        }
    );

    origin_ = d.get<vector>("origin");
    rollAmplitude_ = degToRad(d.get<scalar>("rollAmplitude"));
    pitchAmplitude_ = degToRad(d.get<scalar>("pitchAmplitude"));
    rollOmega_ = d.get<scalar>("rollOmega");
    pitchOmega_ = d.get<scalar>("pitchOmega");
    rollPhase_ = d.getOrDefault<scalar>("rollPhase", 0);
    pitchPhase_ = d.getOrDefault<scalar>("pitchPhase", 0);
    rampTime_ = d.getOrDefault<scalar>("rampTime", 0);

    if (rollOmega_ < 0 || pitchOmega_ < 0)
    {
        FatalIOErrorInFunction(d)
            << "entries 'rollOmega' and 'pitchOmega' must be >= 0 [rad/s], "
            << "not " << rollOmega_ << " and " << pitchOmega_
            << exit(FatalIOError);
    }
    if (rampTime_ < 0)
    {
        FatalIOErrorInFunction(d)
            << "entry 'rampTime' must be >= 0 [s] (0: no ramp), not "
            << rampTime_ << exit(FatalIOError);
    }
    // Angles beyond a quarter turn are no rotation simulator's and most
    // likely radians typed where degrees are expected
    if (mag(rollAmplitude_) > constant::mathematical::piByTwo
     || mag(pitchAmplitude_) > constant::mathematical::piByTwo)
    {
        FatalIOErrorInFunction(d)
            << "entries 'rollAmplitude' and 'pitchAmplitude' are in degrees "
            << "and must be within [-90, 90], not "
            << radToDeg(rollAmplitude_) << " and "
            << radToDeg(pitchAmplitude_) << exit(FatalIOError);
    }
    xFirst_ =
    (
        cpm::readChoice
        (
            rotationOrderTypeNames, d, "rotationOrder", rotationOrderType::xyz
        )
     == rotationOrderType::xyz
    );

    return true;
}


// ************************************************************************* //
