/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cpmCloudFields.H"
#include "cpmTypes.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
    defineTypeNameAndDebug(cpmCloudFields, 0);
}
}

const Foam::word Foam::cpm::cpmCloudFields::defaultCloudName("cpmCloud");


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::IOobject Foam::cpm::cpmCloudFields::fieldIO
(
    const Time& runTime,
    const word& cloudName,
    const word& fieldName,
    IOobject::readOption r
)
{
    // NO_WRITE: the bundle writes them, after checking the sizes
    return IOobject
    (
        fieldName,
        runTime.timeName(),
        "lagrangian"/cloudName,
        runTime,
        r,
        IOobject::NO_WRITE
    );
}


bool Foam::cpm::cpmCloudFields::readRequired
(
    const Time& runTime,
    const word& cloudName,
    IOobject::readOption r
)
{
    switch (r)
    {
        case IOobject::MUST_READ:
        case IOobject::MUST_READ_IF_MODIFIED:
            return true;
        case IOobject::READ_IF_PRESENT:
            return found(runTime, cloudName);
        default:
            return false;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::cpmCloudFields::cpmCloudFields
(
    const Time& runTime,
    IOobject::readOption r,
    const word& cloudName
)
:
    regIOobject
    (
        IOobject
        (
            cloudName + "Fields",
            runTime.timeName(),
            "lagrangian"/cloudName,
            runTime,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        )
    ),
    cloudName_(cloudName),
    read_(readRequired(runTime, cloudName, r)),
    positions_
    (
        fieldIO
        (
            runTime, cloudName, "positions",
            read_ ? IOobject::MUST_READ : IOobject::NO_READ
        )
    ),
    U_
    (
        fieldIO
        (
            runTime, cloudName, "U",
            read_ ? IOobject::MUST_READ : IOobject::NO_READ
        )
    ),
    p_
    (
        fieldIO
        (
            runTime, cloudName, "p",
            read_ ? IOobject::MUST_READ : IOobject::NO_READ
        )
    ),
    rho_
    (
        fieldIO
        (
            runTime, cloudName, "rho",
            read_ ? IOobject::MUST_READ : IOobject::NO_READ
        )
    ),
    kind_
    (
        fieldIO
        (
            runTime, cloudName, "kind",
            read_ ? IOobject::MUST_READ : IOobject::NO_READ
        )
    ),
    freeSurface_
    (
        // Recomputed every step: an old case without it can restart
        fieldIO
        (
            runTime, cloudName, "freeSurface",
            read_ ? IOobject::READ_IF_PRESENT : IOobject::NO_READ
        )
    ),
    a_
    (
        // Written since 2026-12 (wall pressure); older cases restart
        fieldIO
        (
            runTime, cloudName, "a",
            read_ ? IOobject::READ_IF_PRESENT : IOobject::NO_READ
        )
    ),
    aRead_(read_ && (a_.size() == size()) && size())
{
    if (read_)
    {
        if (freeSurface_.empty() && size())
        {
            freeSurface_.setSize(size(), 0);
        }
        if (a_.empty() && size())
        {
            a_.setSize(size(), Zero);
        }
        checkSizes();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::cpm::cpmCloudFields::found
(
    const Time& runTime,
    const word& cloudName
)
{
    return
        IOobject
        (
            "positions",
            runTime.timeName(),
            "lagrangian"/cloudName,
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ).typeHeaderOk<cpmPositions>(false);
}


void Foam::cpm::cpmCloudFields::setSize(const label n)
{
    auto grow = [n](auto& f)
    {
        const label n0 = f.size();
        f.setSize(n);
        for (label i = n0; i < n; ++i)
        {
            f[i] = Zero;
        }
    };

    grow(positions_.positions());
    grow(U_);
    grow(p_);
    grow(rho_);
    grow(a_);

    // Labels: Zero is not convertible to label in v1912
    const label n0 = kind_.size();
    kind_.setSize(n);
    freeSurface_.setSize(n);
    for (label i = n0; i < n; ++i)
    {
        kind_[i] = FLUID;
        freeSurface_[i] = 0;
    }
}


void Foam::cpm::cpmCloudFields::checkSizes() const
{
    const label n = size();

    const bool ok =
        U_.size() == n && p_.size() == n && rho_.size() == n
     && kind_.size() == n && freeSurface_.size() == n && a_.size() == n;

    if (!ok)
    {
        FatalErrorInFunction
            << "cloud " << cloudName_ << " in " << positions_.path()
            << ": the fields do not have the size of positions (" << n
            << "):" << nl
            << "    U " << U_.size() << ", p " << p_.size()
            << ", rho " << rho_.size() << ", kind " << kind_.size()
            << ", freeSurface " << freeSurface_.size() << ", a " << a_.size()
            << exit(FatalError);
    }
}


bool Foam::cpm::cpmCloudFields::writeObject
(
    IOstream::streamFormat fmt,
    IOstream::versionNumber ver,
    IOstream::compressionType cmp,
    const bool valid
) const
{
    checkSizes();

    bool ok = positions_.writeObject(fmt, ver, cmp, valid);
    ok = U_.writeObject(fmt, ver, cmp, valid) && ok;
    ok = p_.writeObject(fmt, ver, cmp, valid) && ok;
    ok = rho_.writeObject(fmt, ver, cmp, valid) && ok;
    ok = kind_.writeObject(fmt, ver, cmp, valid) && ok;
    ok = freeSurface_.writeObject(fmt, ver, cmp, valid) && ok;
    ok = a_.writeObject(fmt, ver, cmp, valid) && ok;

    return ok;
}


// ************************************************************************* //
