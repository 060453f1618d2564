/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "particleShifting.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::cpm::particleShifting>
Foam::cpm::particleShifting::New
(
    const spaceInfo& space,
    const dictionary& cpmDict
)
{
    if (cpmDict.found("shifting") && !cpmDict.isDict("shifting"))
    {
        FatalIOErrorInFunction(cpmDict)
            << "Entry 'shifting' is not a sub-dictionary: expected"
            << " shifting { type <model>; ... } with <model> one of "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    const dictionary dict(cpmDict.subOrEmptyDict("shifting"));

    // The old on/off switch: stop rather than let an old case run with a
    // model it did not ask for
    if (dict.found("active"))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'active' of shifting is no longer read: use"
            << " 'type none;' instead of 'active no;' and 'type Xu;'"
            << " instead of 'active yes;' (valid types: "
            << dictionaryConstructorTablePtr_->sortedToc() << ")"
            << exit(FatalIOError);
    }

    const word modelType(dict.getOrDefault<word>("type", "Xu"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "shifting",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<particleShifting>(cstrIter()(space, dict));
}


// ************************************************************************* //
