/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "rampedOscillatingLinearMotion.H"
#include "cpmTypes.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace solidBodyMotionFunctions
{
    defineTypeNameAndDebug(rampedOscillatingLinearMotion, 0);
    addToRunTimeSelectionTable
    (
        solidBodyMotionFunction,
        rampedOscillatingLinearMotion,
        dictionary
    );
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidBodyMotionFunctions::rampedOscillatingLinearMotion::
rampedOscillatingLinearMotion
(
    const dictionary& SBMFCoeffs,
    const Time& runTime
)
:
    solidBodyMotionFunction(SBMFCoeffs, runTime),
    amplitude_(0),
    rampTime_(0),
    omega_(0),
    phase_(0),
    direction_(1, 0, 0)
{
    read(SBMFCoeffs);
}


Foam::autoPtr<Foam::solidBodyMotionFunction>
Foam::solidBodyMotionFunctions::rampedOscillatingLinearMotion::clone() const
{
    // The coefficients alone lack the selector keyword the base needs
    dictionary d(SBMFCoeffs_);
    d.set("solidBodyMotionFunction", type());
    return autoPtr<solidBodyMotionFunction>
    (
        new rampedOscillatingLinearMotion(d, time_)
    );
}


// * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * * //

Foam::scalar
Foam::solidBodyMotionFunctions::rampedOscillatingLinearMotion::rampedAmplitude
(
    const scalar t
) const
{
    // Also for t < 0: continuing the ramp keeps the motion smooth through
    // t = 0, so differences there give the t -> 0+ values. rampTime 0: no
    // ramp (t/0 before t = 0 would be -inf)
    if (t >= rampTime_ || !(rampTime_ > 0))
    {
        return amplitude_;
    }
    return amplitude_*t/rampTime_;
}


Foam::vector
Foam::solidBodyMotionFunctions::rampedOscillatingLinearMotion::displacement
(
    const scalar t
) const
{
    return rampedAmplitude(t)*sin(omega_*t + phase_)*direction_;
}


Foam::septernion
Foam::solidBodyMotionFunctions::rampedOscillatingLinearMotion::
transformation() const
{
    // septernion(t) maps x to x - t: the tank moves by +d
    return septernion(-displacement(time_.value()));
}


bool Foam::solidBodyMotionFunctions::rampedOscillatingLinearMotion::read
(
    const dictionary& SBMFCoeffs
)
{
    solidBodyMotionFunction::read(SBMFCoeffs);

    const dictionary& d = SBMFCoeffs_;
    cpm::checkMotionKeywords
    (
        SBMFCoeffs, type() + "Coeffs",
        {"amplitude", "rampTime", "omega", "phase", "direction"}
    );

    amplitude_ = d.get<scalar>("amplitude");
    rampTime_ = d.get<scalar>("rampTime");
    omega_ = d.get<scalar>("omega");
    phase_ = d.getOrDefault<scalar>("phase", 0);
    const vector dir(d.get<vector>("direction"));

    if (amplitude_ < 0)
    {
        FatalIOErrorInFunction(d)
            << "entry 'amplitude' must be >= 0 [m], not " << amplitude_
            << exit(FatalIOError);
    }
    if (rampTime_ < 0)
    {
        FatalIOErrorInFunction(d)
            << "entry 'rampTime' must be >= 0 [s] (0: no ramp), not "
            << rampTime_ << exit(FatalIOError);
    }
    if (omega_ < 0)
    {
        FatalIOErrorInFunction(d)
            << "entry 'omega' must be >= 0 [rad/s], not " << omega_
            << exit(FatalIOError);
    }
    // Scaled by its largest component first: mag of (1e300 1e300 0) would
    // overflow
    const scalar s = cmptMax(cmptMag(dir));
    if (!(s > VSMALL && s <= VGREAT))
    {
        FatalIOErrorInFunction(d)
            << "entry 'direction' must be a non-zero finite vector, not "
            << dir << exit(FatalIOError);
    }
    direction_ = (dir/s)/mag(dir/s);

    return true;
}


// ************************************************************************* //
