/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cpmCaseInfo.H"
#include "uniformDimensionedFields.H"
#include "dimensionedScalar.H"
#include "mathematicalConstants.H"

#include "tankMotion.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::autoPtr<Foam::IOdictionary> Foam::cpm::cpmCaseInfo::readConstantDict
(
    const word& name,
    const bool mandatory
) const
{
    IOobject io
    (
        name,
        runTime_.constant(),
        runTime_,
        mandatory ? IOobject::MUST_READ : IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE,
        false
    );

    if (!mandatory && !io.typeHeaderOk<IOdictionary>(true))
    {
        return autoPtr<IOdictionary>();
    }

    return autoPtr<IOdictionary>::New(io);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::cpmCaseInfo::cpmCaseInfo
(
    const Time& runTime,
    const dictionary& foDict
)
:
    runTime_(runTime),
    cloudName_
    (
        foDict.getOrDefault<word>("cloud", cpmCloudFields::defaultCloudName)
    ),
    space_(),
    re_(0),
    rho0_(0),
    g_(Zero),
    tankDict_(),
    tank_(),
    n0_(0)
{
    {
        autoPtr<IOdictionary> cpmDict(readConstantDict("cpmProperties", true));
        space_.read(*cpmDict);
        space_.L0 = cpmDict->get<scalar>("spacing");
        if (!(space_.L0 > 0))
        {
            FatalIOErrorInFunction(*cpmDict)
                << "Entry 'spacing' is " << space_.L0 << ": expected > 0"
                << exit(FatalIOError);
        }
        re_ = space_.L0*cpmDict->getOrDefault<scalar>("influenceRadius", 2.1);
        if (!(re_ > space_.L0))
        {
            FatalIOErrorInFunction(*cpmDict)
                << "Entry 'influenceRadius' is " << re_/space_.L0
                << ": expected > 1 (units of spacing)" << exit(FatalIOError);
        }
    }
    {
        autoPtr<IOdictionary> tr(readConstantDict("transportProperties", true));
        rho0_ = dimensionedScalar("rho", dimDensity, *tr).value();
        if (!(rho0_ > 0))
        {
            FatalIOErrorInFunction(*tr)
                << "Entry 'rho' is " << rho0_ << ": expected > 0"
                << exit(FatalIOError);
        }
    }
    {
        const uniformDimensionedVectorField g
        (
            IOobject
            (
                "g",
                runTime.constant(),
                runTime,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            )
        );
        g_ = space_.project(g.value());
    }

    tankDict_ = readConstantDict("tankProperties", false);
    if (tankDict_.valid() && tankDict_->isDict("tank"))
    {
        tank_ = tankShape::New(tankDict_->subDict("tank"), space_);
    }

    // Integral of the Wendland C2 kernel over space, per lattice volume
    const scalar reL = re_/space_.L0;
    n0_ =
        space_.twoD()
      ? constant::mathematical::pi*reL*reL/7
      : constant::mathematical::twoPi*reL*reL*reL/21;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::cpm::cpmCaseInfo::particleVolume() const
{
    const scalar L0 = space_.L0;
    return space_.twoD() ? L0*L0 : L0*L0*L0;
}


bool Foam::cpm::cpmCaseInfo::hasTankMotion() const
{
    return runTime_.foundObject<tankMotion>("tankMotion");
}


Foam::septernion Foam::cpm::cpmCaseInfo::tankPose() const
{
    const tankMotion* motion = runTime_.findObject<tankMotion>("tankMotion");
    return motion ? motion->transformation(runTime_.value()) : septernion::I;
}


const Foam::cpm::cpmCloudFields* Foam::cpm::cpmCaseInfo::cloud() const
{
    return runTime_.findObject<cpmCloudFields>(cloudName_ + "Fields");
}


// ************************************************************************* //
