/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cpmPositions.H"
#include "IOstreams.H"
#include "token.H"

#include <cstring>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
    defineTypeNameAndDebug(cpmPositions, 0);
}
}


namespace
{
    // One particle of the v1706 binary format: position then cell label, the
    // prefix of particle::positionsCompat1706 that writePosition() writes
    constexpr std::size_t blockSize =
        Foam::vector::nComponents*sizeof(Foam::scalar) + sizeof(Foam::label);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::cpm::cpmPositions::readOne(Istream& is, vector& x) const
{
    label celli = -1;

    if (is.format() == IOstream::ASCII)
    {
        is >> x >> celli;
    }
    else if (!is.checkLabelSize<>() || !is.checkScalarSize<>())
    {
        // Written with other label/scalar sizes (header arch entry)
        is.beginRawRead();
        readRawScalar(is, x.data(), vector::nComponents);
        readRawLabel(is, &celli);
        is.endRawRead();
    }
    else
    {
        char buf[blockSize];
        is.read(buf, blockSize);
        std::memcpy(x.data(), buf, vector::nComponents*sizeof(scalar));
    }
}


void Foam::cpm::cpmPositions::readPositions(Istream& is)
{
    token firstToken(is);

    if (firstToken.isLabel())
    {
        const label n = firstToken.labelToken();

        if (n < 0)
        {
            FatalIOErrorInFunction(is)
                << "negative particle count " << n << exit(FatalIOError);
        }

        positions_.setSize(n);

        is.readBeginList(FUNCTION_NAME);
        for (label i = 0; i < n; ++i)
        {
            readOne(is, positions_[i]);
        }
        is.readEndList(FUNCTION_NAME);
    }
    else if
    (
        firstToken.isPunctuation()
     && firstToken.pToken() == token::BEGIN_LIST
    )
    {
        DynamicList<vector> x;

        token next(is);
        while
        (
            is.good()
         && !(next.isPunctuation() && next.pToken() == token::END_LIST)
        )
        {
            is.putBack(next);
            vector xi;
            readOne(is, xi);
            x.append(xi);
            is >> next;
        }

        positions_.transfer(x);
    }
    else
    {
        FatalIOErrorInFunction(is)
            << "incorrect first token, expected <int> or '(', found "
            << firstToken.info() << exit(FatalIOError);
    }

    is.check(FUNCTION_NAME);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::cpmPositions::cpmPositions(const IOobject& io)
:
    regIOobject(io),
    positions_()
{
    if
    (
        io.readOpt() == IOobject::MUST_READ
     || io.readOpt() == IOobject::MUST_READ_IF_MODIFIED
     || (io.readOpt() == IOobject::READ_IF_PRESENT && headerOk())
    )
    {
        // The class is checked here rather than by readStream: positions
        // of any OpenFOAM cloud (Cloud<basicKinematicParcel>, ...) are
        // in the same format
        Istream& is = readStream(word::null);

        if (headerClassName().find("Cloud") == std::string::npos)
        {
            FatalIOErrorInFunction(is)
                << "unexpected class name " << headerClassName()
                << ", expected " << typeName << " (or another Cloud<...>)"
                << nl << "    while reading object " << name()
                << exit(FatalIOError);
        }

        readPositions(is);
        close();
    }
}


Foam::cpm::cpmPositions::cpmPositions
(
    const IOobject& io,
    const vectorField& positions
)
:
    regIOobject(io),
    positions_(positions)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::cpm::cpmPositions::readData(Istream& is)
{
    readPositions(is);
    return !is.bad();
}


bool Foam::cpm::cpmPositions::writeData(Ostream& os) const
{
    const label noCell = -1;

    os  << positions_.size() << nl << token::BEGIN_LIST << nl;

    if (os.format() == IOstream::ASCII)
    {
        for (const vector& x : positions_)
        {
            os  << x << token::SPACE << noCell << nl;
        }
    }
    else
    {
        char buf[blockSize];
        std::memcpy
        (
            buf + vector::nComponents*sizeof(scalar),
            &noCell,
            sizeof(label)
        );

        for (const vector& x : positions_)
        {
            std::memcpy(buf, x.cdata(), vector::nComponents*sizeof(scalar));
            os.write(buf, blockSize);
            os  << nl;
        }
    }

    os  << token::END_LIST << endl;

    os.check(FUNCTION_NAME);
    return os.good();
}


// ************************************************************************* //
