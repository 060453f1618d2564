/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cpmTypes.H"
#include "IOstreams.H"

// * * * * * * * * * * * * * * * Local Data  * * * * * * * * * * * * * * * * //

namespace
{

// The planeNormal names (spaceInfo is a plain struct in the header)
const Foam::Enum<Foam::vector::components> planeNormalNames
({
    { Foam::vector::X, "x" },
    { Foam::vector::Y, "y" },
    { Foam::vector::Z, "z" },
});

} // End anonymous namespace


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
        normal = direction
        (
            readChoice(planeNormalNames, dict, "planeNormal", vector::Y)
        );

        // The two other components, in increasing order
        c0 = (normal == 0 ? 1 : 0);
        c1 = (normal == 2 ? 1 : 2);
    }
}


// ************************************************************************* //
