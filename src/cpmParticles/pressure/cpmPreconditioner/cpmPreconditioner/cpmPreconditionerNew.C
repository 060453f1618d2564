/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cpmPreconditioner.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::cpm::cpmPreconditioner>
Foam::cpm::cpmPreconditioner::New(const dictionary& solverDict)
{
    const word preconType
    (
        solverDict.getOrDefault<word>("preconditioner", "ILU0")
    );

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(preconType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            solverDict,
            "preconditioner",
            preconType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return cstrIter()(solverDict);
}


// ************************************************************************* //
