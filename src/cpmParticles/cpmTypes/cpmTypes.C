/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cpmTypes.H"
#include "IOstreams.H"
#include "DynamicList.H"
#include <algorithm>
#include <cctype>
#include <vector>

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


// Edit distance of two keywords, for the "did you mean" of checkKeywords
std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t up = row[j];
            row[j] = std::min
            ({
                row[j] + 1,
                row[j-1] + 1,
                diag + (std::tolower(a[i-1]) == std::tolower(b[j-1]) ? 0 : 1)
            });
            diag = up;
        }
    }
    return row[b.size()];
}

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

    // Checked in 3D too, where it is not used: a wrong value is a mistake
    const direction n
    (
        readChoice(planeNormalNames, dict, "planeNormal", vector::Y)
    );
    if (nDims == 2)
    {
        normal = n;

        // The two other components, in increasing order
        c0 = (normal == 0 ? 1 : 0);
        c1 = (normal == 2 ? 1 : 2);
    }
}


void Foam::cpm::checkKeywords(const dictionary& dict, const wordList& valid)
{
    checkKeywords(dict, valid, wordList());
}


void Foam::cpm::checkKeywords
(
    const dictionary& dict,
    const wordList& valid,
    const wordList& common
)
{
    for (const entry& e : dict)
    {
        const keyType& key = e.keyword();
        if
        (
            key.empty() || key[0] == '_'
         || valid.found(key) || common.found(key)
        )
        {
            continue;
        }

        word closest;
        std::size_t best = 3;
        for (const wordList* lst : {&valid, &common})
        {
            for (const word& w : *lst)
            {
                const std::size_t d = editDistance(key, w);
                if (d < best)
                {
                    best = d;
                    closest = w;
                }
            }
        }

        FatalIOErrorInFunction(dict)
            << "Unknown entry '" << key << "' (line " << e.startLineNumber()
            << ") in " << dict.dictName();
        if (!closest.empty())
        {
            FatalIOError<< ": did you mean '" << closest << "'?";
        }
        FatalIOError<< nl << "Valid entries of " << dict.dictName() << ':';
        for (const wordList* lst : {&valid, &common})
        {
            for (const word& w : *lst)
            {
                FatalIOError<< ' ' << w;
            }
        }
        FatalIOError<< exit(FatalIOError);
    }
}


void Foam::cpm::checkCoordinates
(
    const dictionary& dict,
    const word& key,
    const vector& v
)
{
    for (direction d = 0; d < 3; ++d)
    {
        if (!(std::abs(v[d]) <= maxTankCoordinate))
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << key << "' is " << v << ": expected finite"
                << " coordinates within +-" << maxTankCoordinate << " m"
                << exit(FatalIOError);
        }
    }
}


void Foam::cpm::checkLength
(
    const dictionary& dict,
    const word& key,
    const scalar v
)
{
    if (!(v > 0 && v <= maxTankCoordinate))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' is " << v << ": expected a size > 0"
            << " and <= " << maxTankCoordinate << " m" << exit(FatalIOError);
    }
}


const Foam::dictionary& Foam::cpm::getSubDict
(
    const dictionary& dict,
    const word& key
)
{
    const dictionary* dPtr = findSubDict(dict, key);
    if (!dPtr)
    {
        FatalIOErrorInFunction(dict)
            << "Sub-dictionary '" << key << "' is missing: expected "
            << key << " { ... } in " << dict.name() << exit(FatalIOError);
    }
    return *dPtr;
}


const Foam::dictionary* Foam::cpm::findSubDict
(
    const dictionary& dict,
    const word& key
)
{
    const entry* ePtr = dict.findEntry(key, keyType::LITERAL);
    if (ePtr && !ePtr->isDict())
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' (line " << ePtr->startLineNumber()
            << ") is '" << ePtr->stream() << "': expected a sub-dictionary "
            << key << " { ... }" << exit(FatalIOError);
    }
    return ePtr ? &ePtr->dict() : nullptr;
}


void Foam::cpm::checkMotionKeywords
(
    const dictionary& parent,
    const word& coeffsName,
    const wordList& valid
)
{
    if (parent.isDict(coeffsName))
    {
        checkKeywords(parent.subDict(coeffsName), valid);
        return;
    }

    DynamicList<word> common
    ({
        "solidBodyMotionFunction", "dynamicFvMesh", "motionSolverLibs",
        "motionSolver", "solver", "cellZone", "cellSet", "differenceStep"
    });
    for (const entry& e : parent)
    {
        const word& k = e.keyword();
        if (k.size() > 6 && k.compare(k.size() - 6, 6, "Coeffs") == 0)
        {
            common.append(k);
        }
    }
    checkKeywords(parent, valid, common);
}


const Foam::wordList& Foam::cpm::functionObjectKeywords()
{
    static const wordList keys
    ({
        "type", "libs", "functionObjectLibs", "enabled", "log", "region",
        "subRegion", "timeStart", "timeEnd", "controlMode", "triggerStart",
        "triggerEnd", "executeControl", "executeInterval", "writeControl",
        "writeInterval", "outputControl", "outputInterval", "deltaTCoeff",
        "nStepsToStartTimeChange", "writeToFile", "writePrecision",
        "useUserTime"
    });
    return keys;
}


// ************************************************************************* //
