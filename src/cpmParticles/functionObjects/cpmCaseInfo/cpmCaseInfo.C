/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cpmCaseInfo.H"
#include "mathematicalConstants.H"

#include "tankMotion.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::cpmCaseInfo::cpmCaseInfo
(
    const Time& runTime,
    const dictionary& foDict
)
:
    settings_(cpmSettings::New(runTime)),
    cloudName_
    (
        foDict.getOrDefault<word>("cloud", cpmCloudFields::defaultCloudName)
    ),
    n0_(0)
{
    // Integral of the Wendland C2 kernel over space, per lattice volume
    const scalar reL = settings_.re()/settings_.L0();
    n0_ =
        settings_.space().twoD()
      ? constant::mathematical::pi*reL*reL/7
      : constant::mathematical::twoPi*reL*reL*reL/21;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::cpm::cpmCaseInfo::hasTankMotion() const
{
    return time().foundObject<tankMotion>("tankMotion");
}


Foam::septernion Foam::cpm::cpmCaseInfo::tankPose() const
{
    const Time& runTime = time();
    const tankMotion* motion = runTime.findObject<tankMotion>("tankMotion");
    return motion ? motion->transformation(runTime.value()) : septernion::I;
}


bool Foam::cpm::cpmCaseInfo::inTank(const point& p) const
{
    const tankShape& t = tank();
    if (t.inside(p))
    {
        return true;
    }
    const scalar h = 0.5*L0();
    for (direction d = 0; d < 3; ++d)
    {
        if (space().twoD() && d == space().normal) continue;
        vector e(Zero);
        e[d] = h;
        if (t.inside(p + e) || t.inside(p - e))
        {
            return true;
        }
    }
    return false;
}


const Foam::cpm::cpmCloudFields* Foam::cpm::cpmCaseInfo::cloud() const
{
    return time().findObject<cpmCloudFields>(cloudName_ + "Fields");
}


Foam::cpm::particleSearch& Foam::cpm::cpmCaseInfo::search() const
{
    return particleSearch::New(time(), cloudName_);
}


// ************************************************************************* //
