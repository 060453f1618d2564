/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cpmCloudFields.H"
#include "cpmDecomposition.H"
#include "UIndirectList.H"
#include <type_traits>
#include "cpmTypes.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "token.H"
#include "StringStream.H"

#include <cmath>
#include <new>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
    defineTypeNameAndDebug(cpmCloudFields, 0);
}
}

const Foam::word Foam::cpm::cpmCloudFields::defaultCloudName("cpmCloud");


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{
    bool finite(const Foam::scalar s)
    {
        return std::isfinite(s);
    }

    bool finite(const Foam::vector& v)
    {
        return
            std::isfinite(v.x()) && std::isfinite(v.y())
         && std::isfinite(v.z());
    }

    //- Index of the first non-finite value and how many there are (-1, 0
    //  if all finite). std::isfinite does not raise FE_INVALID, so this is
    //  safe with FOAM_SIGFPE, unlike a comparison with a NaN
    template<class Type>
    Foam::label firstNonFinite
    (
        const Foam::UList<Type>& f,
        Foam::label& nBad
    )
    {
        Foam::label first = -1;
        nBad = 0;
        forAll(f, i)
        {
            if (!finite(f[i]))
            {
                if (first < 0) first = i;
                ++nBad;
            }
        }
        return first;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::IOobject Foam::cpm::cpmCloudFields::fieldIO
(
    const Time& runTime,
    const word& cloudName,
    const word& fieldName
)
{
    // NO_READ: the constructor reads and checks them itself; NO_WRITE: the
    // bundle writes them, after checking the sizes
    return IOobject
    (
        fieldName,
        runTime.timeName(),
        "lagrangian"/cloudName,
        runTime,
        IOobject::NO_READ,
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
        {
            // Any of the required files: a cloud with positions missing
            // (or empty) is an error, not a case to generate anew
            const fileName dir =
                runTime.path()/runTime.timeName()/"lagrangian"/cloudName;
            for (const word f : {"positions", "U", "p", "rho", "kind"})
            {
                if (isFile(dir/f))
                {
                    return true;
                }
            }
            return false;
        }
        default:
            return false;
    }
}


void Foam::cpm::cpmCloudFields::readFile
(
    const regIOobject& io,
    const char* expectedClass,
    const std::function<bool(const word&)>& classOk,
    const std::function<void(Istream&)>& readList
) const
{
    const fileName path(io.objectPath());

    if (!isFile(path))
    {
        FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, path)
            << "Cannot restart cloud " << cloudName_ << " from time "
            << io.instance().c_str() << ": the file " << io.name()
            << " is missing (expected with positions in "
            << path.path().c_str() << ")" << exit(FatalIOError);
    }

    // A compressed file (<name>.gz) is not size-checked
    const off_t bytes = isFile(path, false) ? fileSize(path) : -1;

    // OpenFOAM's parsers stop with FatalIOError, some of them through
    // abort() (a signal): as exceptions here they become one FatalIOError
    // naming the file and a normal exit status
    const bool throwingError = FatalError.throwExceptions();
    const bool throwingIOerr = FatalIOError.throwExceptions();

    std::string problem;
    label line = -1;

    // The file open at its list (after the header checked), or a problem
    auto openList = [&](std::string& why) -> autoPtr<IFstream>
    {
        autoPtr<IFstream> isPtr(new IFstream(path));
        IFstream& is = isPtr();
        if (!is.good())
        {
            why = "cannot be opened";
            return nullptr;
        }

        // The header: our own test first, readHeader() would print a
        // warning and an example header for an empty file
        token first(is);
        if (!(first.isWord() && first.wordToken() == "FoamFile"))
        {
            why =
                "has no FoamFile header (the file is empty, truncated or"
                " not an OpenFOAM field file)";
            return nullptr;
        }
        is.putBack(first);

        IOobject header(io);
        if (!header.readHeader(is))
        {
            why = "has an unreadable FoamFile header";
            return nullptr;
        }
        if (!classOk(header.headerClassName()))
        {
            why =
                "has class " + header.headerClassName()
              + ", expected " + expectedClass;
            return nullptr;
        }
        return isPtr;
    };

    // What is wrong with the file, or empty
    auto check = [&]() -> std::string
    {
        std::string why;
        {
            // A damaged count would allocate before the read fails; a
            // uniform list "N{value}" may have any count
            autoPtr<IFstream> isPtr = openList(why);
            if (!isPtr)
            {
                return why;
            }
            IFstream& is = isPtr();
            token count(is);
            token next(is);
            if
            (
                count.isLabel()
             && !(next.isPunctuation() && next.pToken() == token::BEGIN_BLOCK)
             && (
                    count.labelToken() < 0
                 || (bytes >= 0 && count.labelToken() > label(bytes))
                )
            )
            {
                line = is.lineNumber();
                return
                    "has a list count of "
                  + std::to_string(count.labelToken())
                  + ", impossible for a file of " + std::to_string(bytes)
                  + " bytes (the count is damaged)";
            }
        }

        autoPtr<IFstream> isPtr = openList(why);
        if (!isPtr)
        {
            return why;
        }
        IFstream& is = isPtr();

        readList(is);

        // A complete list ends with ')' before the end of the file
        if (is.eof())
        {
            line = is.lineNumber();
            return "ends before its list is complete (truncated)";
        }
        if (!is.good())
        {
            line = is.lineNumber();
            return "could not be read to the end of its list";
        }

        // Only the closing comment may follow the list
        token next(is);
        if (next.good())
        {
            line = is.lineNumber();
            OStringStream os;
            os  << next.info();
            return "has unexpected content after its list: " + os.str();
        }
        return std::string();
    };

    try
    {
        problem = check();
    }
    catch (const Foam::IOerror& err)
    {
        problem = "could not be read: " + err.message();
        line = err.ioStartLineNumber();
    }
    catch (const Foam::error& err)
    {
        problem = "could not be read: " + err.message();
    }
    catch (const std::bad_alloc&)
    {
        problem = "announces more values than fit in memory (damaged count)";
    }

    FatalError.throwExceptions(throwingError);
    FatalIOError.throwExceptions(throwingIOerr);

    if (!problem.empty())
    {
        FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, path, line)
            << "Cannot restart cloud " << cloudName_ << " from time "
            << io.instance().c_str() << ": the file " << io.name() << " "
            << problem.c_str() << exit(FatalIOError);
    }
}


template<class Type>
void Foam::cpm::cpmCloudFields::readField
(
    IOField<Type>& fld,
    const bool required
)
{
    if (!required && !isFile(fld.objectPath()))
    {
        return;
    }

    const word cls = IOField<Type>::typeName;
    readFile
    (
        fld,
        cls.c_str(),
        [&cls](const word& c) { return c == cls; },
        [&fld](Istream& is) { is >> static_cast<List<Type>&>(fld); }
    );
    fieldRead_.set(fld.name());
}


void Foam::cpm::cpmCloudFields::readFiles()
{
    readFile
    (
        positions_,
        "Cloud<passiveParticle> (or another Cloud<...>)",
        [](const word& c) { return c.find("Cloud") != std::string::npos; },
        [this](Istream& is) { positions_.readData(is); }
    );
    fieldRead_.set(positions_.name());

    readField(U_, true);
    readField(p_, true);
    readField(rho_, true);
    readField(kind_, true);
    readField(freeSurface_, false);
    readField(a_, false);

    checkRead();
}


void Foam::cpm::cpmCloudFields::checkRead() const
{
    const label n = size();

    auto fail = [this](const regIOobject& io) -> Ostream&
    {
        return FatalIOError
        (
            "Foam::cpm::cpmCloudFields::checkRead", __FILE__, __LINE__,
            io.objectPath()
        )   << "Cannot restart cloud " << cloudName_ << " from time "
            << io.instance().c_str() << ": ";
    };

    auto checkSize = [&](const regIOobject& io, const label m)
    {
        if (fieldRead_.found(io.name()) && m != n)
        {
            fail(io)
                << io.name() << " has " << m << " values, positions " << n
                << " (" << positions_.objectPath().c_str() << ")"
                << exit(FatalIOError);
        }
    };
    checkSize(U_, U_.size());
    checkSize(p_, p_.size());
    checkSize(rho_, rho_.size());
    checkSize(kind_, kind_.size());
    checkSize(freeSurface_, freeSurface_.size());
    checkSize(a_, a_.size());

    auto checkFinite = [&](const regIOobject& io, const auto& f)
    {
        label nBad = 0;
        const label i = firstNonFinite(f, nBad);
        if (fieldRead_.found(io.name()) && i >= 0)
        {
            fail(io)
                << io.name() << " has " << nBad << " non-finite value(s) of "
                << f.size() << ", the first at index " << i << ": " << f[i]
                << exit(FatalIOError);
        }
    };
    checkFinite(positions_, positions_.positions());
    checkFinite(U_, U_);
    checkFinite(p_, p_);
    checkFinite(rho_, rho_);
    checkFinite(a_, a_);

    label nBad = 0, first = -1;
    forAll(kind_, i)
    {
        if (kind_[i] != FLUID && kind_[i] != WALL)
        {
            if (first < 0) first = i;
            ++nBad;
        }
    }
    if (first >= 0)
    {
        fail(kind_)
            << "kind has " << nBad << " value(s) that are not a particle"
            << " kind, the first at index " << first << ": " << kind_[first]
            << " (expected " << label(FLUID) << " fluid or " << label(WALL)
            << " wall)" << exit(FatalIOError);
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
    positions_(fieldIO(runTime, cloudName, "positions")),
    U_(fieldIO(runTime, cloudName, "U")),
    p_(fieldIO(runTime, cloudName, "p")),
    rho_(fieldIO(runTime, cloudName, "rho")),
    kind_(fieldIO(runTime, cloudName, "kind")),
    // Recomputed every step: an old case without it can restart
    freeSurface_(fieldIO(runTime, cloudName, "freeSurface")),
    // Written since 2026-12 (wall pressure); older cases restart
    a_(fieldIO(runTime, cloudName, "a")),
    aRead_(false),
    fieldRead_(),
    stepAcceleration_(),
    oldDensity_(),
    viscousTerm_(),
    nOwnedFluid_(-1),
    nGhostFluid_(0),
    nOwnedWall_(0),
    decomposition_(nullptr)
{
    if (read_)
    {
        readFiles();

        aRead_ = fieldRead_.found(a_.name()) && size();

        if (freeSurface_.empty() && size())
        {
            freeSurface_.setSize(size(), 0);
        }
        if (a_.empty() && size())
        {
            a_.setSize(size(), Zero);
        }
        stepAcceleration_.setSize(size(), Zero);
        oldDensity_.setSize(size(), Zero);
        viscousTerm_.setSize(size(), Zero);
        checkSizes();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cpm::cpmCloudFields::setOwnership
(
    const label nOwnedFluid,
    const label nGhostFluid,
    const label nOwnedWall,
    const cpmDecomposition* decomposition
)
{
    nOwnedFluid_ = nOwnedFluid;
    nGhostFluid_ = nGhostFluid;
    nOwnedWall_ = nOwnedWall;
    decomposition_ = decomposition;
}


bool Foam::cpm::cpmCloudFields::ownsPoint(const point& xTank) const
{
    return
        !decomposition_
     || decomposition_->owner(xTank) == Pstream::myProcNo();
}


bool Foam::cpm::cpmCloudFields::found
(
    const Time& runTime,
    const word& cloudName
)
{
    // The file, whatever its state: an empty or damaged positions file is
    // reported when read, not taken for a missing cloud
    return isFile
    (
        runTime.path()/runTime.timeName()/"lagrangian"/cloudName/"positions"
    );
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
    grow(stepAcceleration_);
    grow(oldDensity_);
    grow(viscousTerm_);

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

    if (nOwnedFluid_ >= 0)
    {
        // Only the owned particles: the ghosts belong to other processes
        const label w0 = nOwnedFluid_ + nGhostFluid_;
        labelList sel(nOwnedFluid_ + nOwnedWall_);
        for (label i = 0; i < nOwnedFluid_; ++i) sel[i] = i;
        for (label w = 0; w < nOwnedWall_; ++w) sel[nOwnedFluid_ + w] = w0 + w;

        const Time& t = time();
        auto io = [&](const word& name)
        {
            return IOobject
            (
                name, t.timeName(), "lagrangian"/cloudName_, t,
                IOobject::NO_READ, IOobject::NO_WRITE, false
            );
        };
        auto put = [&](const auto& fld)
        {
            using Type = typename std::decay<decltype(fld[0])>::type;
            const IOField<Type> f
            (
                io(fld.name()), List<Type>(UIndirectList<Type>(fld, sel))
            );
            return f.writeObject(fmt, ver, cmp, valid);
        };
        const cpmPositions pos
        (
            io(positions_.name()),
            vectorField(UIndirectList<vector>(positions_.positions(), sel))
        );
        bool ok = pos.writeObject(fmt, ver, cmp, valid);
        ok = put(U_) && ok;
        ok = put(p_) && ok;
        ok = put(rho_) && ok;
        ok = put(kind_) && ok;
        ok = put(freeSurface_) && ok;
        ok = put(a_) && ok;
        return ok;
    }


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
