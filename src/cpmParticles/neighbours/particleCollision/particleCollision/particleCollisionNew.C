/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "particleCollision.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::cpm::particleCollision>
Foam::cpm::particleCollision::New
(
    const spaceInfo& space,
    const dictionary& cpmDict
)
{
    if (cpmDict.found("collision") && !cpmDict.isDict("collision"))
    {
        FatalIOErrorInFunction(cpmDict)
            << "Entry 'collision' is not a sub-dictionary: expected"
            << " collision { type <model>; ... } with <model> one of "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    const dictionary dict(cpmDict.subOrEmptyDict("collision"));

    // The old on/off switch: stop rather than let an old case run with a
    // model it did not ask for
    if (dict.found("active"))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'active' of collision is no longer read: use"
            << " 'type none;' instead of 'active no;' and 'type MPS;'"
            << " instead of 'active yes;' (valid types: "
            << dictionaryConstructorTablePtr_->sortedToc() << ")"
            << exit(FatalIOError);
    }

    const word modelType(dict.getOrDefault<word>("type", "MPS"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "collision",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<particleCollision>(cstrIter()(space, dict));
}


// ************************************************************************* //
