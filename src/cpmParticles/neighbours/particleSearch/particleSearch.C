/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "particleSearch.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
    defineTypeNameAndDebug(particleSearch, 0);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::particleSearch::particleSearch
(
    const Time& runTime,
    const word& cloudName
)
:
    regIOobject
    (
        IOobject
        (
            registryName(cloudName),
            runTime.constant(),
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        )
    ),
    runTime_(runTime),
    cloudName_(cloudName),
    settings_(cpmSettings::New(runTime)),
    cells_(settings_.space()),
    binnedIndex_(-1),
    binnedCloud_(nullptr),
    binnedSize_(-1),
    binnedData_(nullptr)
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::cpm::particleSearch& Foam::cpm::particleSearch::New
(
    const Time& runTime,
    const word& cloudName
)
{
    particleSearch* ptr =
        runTime.getObjectPtr<particleSearch>(registryName(cloudName));
    if (ptr)
    {
        return *ptr;
    }

    particleSearch* s = new particleSearch(runTime, cloudName);
    s->store();
    return *s;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::cpm::cpmCloudFields* Foam::cpm::particleSearch::findCloud() const
{
    return runTime_.findObject<cpmCloudFields>(cloudName_ + "Fields");
}


const Foam::cpm::cpmCloudFields* Foam::cpm::particleSearch::update()
{
    const cpmCloudFields* cloudPtr = findCloud();
    if (!cloudPtr)
    {
        binnedIndex_ = -1;
        binnedCloud_ = nullptr;
        return nullptr;
    }

    const vectorField& x = cloudPtr->positions();
    if
    (
        binnedIndex_ != runTime_.timeIndex()
     || binnedCloud_ != cloudPtr
     || binnedSize_ != x.size()
     || binnedData_ != x.cdata()
    )
    {
        // A runaway particle gives one cell: still correct, at O(N); the
        // solver reports it
        cells_.bin(x, settings_.re());
        binnedIndex_ = runTime_.timeIndex();
        binnedCloud_ = cloudPtr;
        binnedSize_ = x.size();
        binnedData_ = x.cdata();
    }

    return cloudPtr;
}


bool Foam::cpm::particleSearch::wetWall(const label i) const
{
    const vectorField& x = binnedCloud_->positions();
    const labelField& kind = binnedCloud_->kind();
    return cells_.anyWithin
    (
        x[i],
        settings_.re(),
        x,
        [&kind](const label k) { return kind[k] == FLUID; }
    );
}


// ************************************************************************* //
