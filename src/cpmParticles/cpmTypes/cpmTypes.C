/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cpmTypes.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cpm::spaceInfo::read(const dictionary& dict)
{
    nDims = dict.get<label>("dimensions");

    if (nDims != 2 && nDims != 3)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'dimensions' is " << nDims
            << ": expected 2 or 3" << exit(FatalIOError);
    }

    if (nDims == 2)
    {
        const word n(dict.getOrDefault<word>("planeNormal", "y"));

        if (n == "x") { normal = 0; c0 = 1; c1 = 2; }
        else if (n == "y") { normal = 1; c0 = 0; c1 = 2; }
        else if (n == "z") { normal = 2; c0 = 0; c1 = 1; }
        else
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'planeNormal' is '" << n
                << "': expected x, y or z" << exit(FatalIOError);
        }
    }
}


// ************************************************************************* //
