/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "pressureSource.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::cpm::pressureSource> Foam::cpm::pressureSource::New
(
    const dictionary& cpmDict
)
{
    const word modelType
    (
        cpmDict.getOrDefault<word>("pressureSource", "incremental")
    );

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            cpmDict,
            "pressureSource",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<pressureSource>(cstrIter()(cpmDict));
}


// ************************************************************************* //
