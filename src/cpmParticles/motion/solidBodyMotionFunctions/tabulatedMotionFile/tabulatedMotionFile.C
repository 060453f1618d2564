/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "tabulatedMotionFile.H"
#include "cpmTypes.H"
#include "addToRunTimeSelectionTable.H"
#include "unitConversion.H"
#include "IFstream.H"
#include "DynamicList.H"
#include <algorithm>
#include <cstdlib>
#include <cerrno>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace solidBodyMotionFunctions
{
    defineTypeNameAndDebug(tabulatedMotionFile, 0);
    addToRunTimeSelectionTable
    (
        solidBodyMotionFunction,
        tabulatedMotionFile,
        dictionary
    );
}
}

const Foam::Enum
<
    Foam::solidBodyMotionFunctions::tabulatedMotionFile::angleUnitType
>
Foam::solidBodyMotionFunctions::tabulatedMotionFile::angleUnitTypeNames
({
    { angleUnitType::degrees, "degrees" },
    { angleUnitType::radians, "radians" },
});

const Foam::Enum
<
    Foam::solidBodyMotionFunctions::tabulatedMotionFile::lengthUnitType
>
Foam::solidBodyMotionFunctions::tabulatedMotionFile::lengthUnitTypeNames
({
    { lengthUnitType::m, "m" },
    { lengthUnitType::dm, "dm" },
    { lengthUnitType::cm, "cm" },
    { lengthUnitType::mm, "mm" },
});

// The names must stay the axis letters: read() takes the axes from them
const Foam::Enum
<
    Foam::solidBodyMotionFunctions::tabulatedMotionFile::rotationOrderType
>
Foam::solidBodyMotionFunctions::tabulatedMotionFile::rotationOrderTypeNames
({
    { rotationOrderType::xyz, "xyz" },
    { rotationOrderType::xzy, "xzy" },
    { rotationOrderType::yxz, "yxz" },
    { rotationOrderType::yzx, "yzx" },
    { rotationOrderType::zxy, "zxy" },
    { rotationOrderType::zyx, "zyx" },
});

const Foam::Enum
<
    Foam::solidBodyMotionFunctions::tabulatedMotionFile::interpolationType
>
Foam::solidBodyMotionFunctions::tabulatedMotionFile::interpolationTypeNames
({
    { interpolationType::spline, "spline" },
    { interpolationType::linear, "linear" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::solidBodyMotionFunctions::tabulatedMotionFile::readTable
(
    const scalar lengthScale,
    const scalar angleScale
)
{
    IFstream is(file_);
    if (!is.good())
    {
        FatalIOErrorInFunction(SBMFCoeffs_)
            << "entry 'file': cannot open the motion table " << file_
            << exit(FatalIOError);
    }

    DynamicList<scalar> t;
    FixedList<DynamicList<scalar>, 6> v;

    std::string line;
    label lineNo = 0;
    while (is.good())
    {
        is.getLine(line);
        if (is.eof() && line.empty())
        {
            break;
        }
        ++lineNo;

        for (char& c : line)
        {
            if (c == ',' || c == ';' || c == '\t' || c == '\r')
            {
                c = ' ';
            }
        }
        const auto first = line.find_first_not_of(' ');
        if
        (
            first == std::string::npos
         || line[first] == '#'
         || line.compare(first, 2, "//") == 0
        )
        {
            continue;
        }

        FixedList<scalar, 7> row;
        const char* p = line.c_str() + first;
        label nRead = 0;
        while (true)
        {
            while (*p == ' ') ++p;
            if (*p == '\0') break;
            char* end = nullptr;
            errno = 0;
            const double x = std::strtod(p, &end);
            if (end == p || errno == ERANGE || nRead == 7)
            {
                nRead = -1;
                break;
            }
            row[nRead++] = x;
            p = end;
        }
        if (nRead != 7)
        {
            FatalErrorInFunction
                << "motion table " << file_ << " line " << lineNo
                << ": expected 7 numbers (t x y z roll pitch yaw), got '"
                << line.c_str() << "'" << exit(FatalError);
        }
        if (t.size() && row[0] <= t.last())
        {
            FatalErrorInFunction
                << "motion table " << file_ << " line " << lineNo
                << ": time " << row[0] << " does not exceed the previous "
                << "time " << t.last() << " (times must increase strictly)"
                << exit(FatalError);
        }
        t.append(row[0]);
        for (label j = 0; j < 6; ++j)
        {
            v[j].append(row[j + 1]*(j < 3 ? lengthScale : angleScale));
        }
    }

    if (t.size() < 2)
    {
        FatalErrorInFunction
            << "motion table " << file_ << " has " << t.size()
            << " rows; at least 2 are needed" << exit(FatalError);
    }

    times_.transfer(t);
    for (label j = 0; j < 6; ++j)
    {
        values_[j].transfer(v[j]);
    }
}


void Foam::solidBodyMotionFunctions::tabulatedMotionFile::makeSpline()
{
    const label n = times_.size();
    scalarField h(n - 1);
    for (label i = 0; i < n - 1; ++i)
    {
        h[i] = times_[i + 1] - times_[i];
    }

    // Thomas algorithm on the interior rows; natural ends M_0 = M_n-1 = 0
    scalarField cPrime(n, 0), dPrime(n, 0);
    for (label j = 0; j < 6; ++j)
    {
        const scalarField& y = values_[j];
        scalarField& M = curvature_[j];
        M.setSize(n);
        M = 0;
        for (label i = 1; i < n - 1; ++i)
        {
            const scalar a = h[i - 1];
            const scalar b = 2*(h[i - 1] + h[i]);
            const scalar c = h[i];
            const scalar d =
                6*((y[i + 1] - y[i])/h[i] - (y[i] - y[i - 1])/h[i - 1]);
            const scalar denom = b - a*cPrime[i - 1];
            cPrime[i] = c/denom;
            dPrime[i] = (d - a*dPrime[i - 1])/denom;
        }
        for (label i = n - 2; i >= 1; --i)
        {
            M[i] = dPrime[i] - cPrime[i]*M[i + 1];
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solidBodyMotionFunctions::tabulatedMotionFile::tabulatedMotionFile
(
    const dictionary& SBMFCoeffs,
    const Time& runTime
)
:
    solidBodyMotionFunction(SBMFCoeffs, runTime),
    file_(),
    CofG_(Zero),
    times_(),
    values_(),
    curvature_(),
    axisOrder_({0, 1, 2}),
    spline_(true)
{
    read(SBMFCoeffs);
}


Foam::autoPtr<Foam::solidBodyMotionFunction>
Foam::solidBodyMotionFunctions::tabulatedMotionFile::clone() const
{
    // The coefficients alone lack the selector keyword the base needs
    dictionary d(SBMFCoeffs_);
    d.set("solidBodyMotionFunction", type());
    return autoPtr<solidBodyMotionFunction>(new tabulatedMotionFile(d, time_));
}


// * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * * //

Foam::FixedList<Foam::scalar, 6>
Foam::solidBodyMotionFunctions::tabulatedMotionFile::values
(
    const scalar tIn
) const
{
    const scalar t0 = times_.first();
    const scalar t1 = times_.last();
    const scalar tol = 1e-10*(t1 - t0);

    if (tIn < t0 - tol || tIn > t1 + tol)
    {
        FatalErrorInFunction
            << "time " << tIn << " is outside the time range [" << t0
            << ", " << t1 << "] of the motion table " << file_
            << exit(FatalError);
    }
    const scalar t = min(max(tIn, t0), t1);

    const label n = times_.size();
    label i = label
    (
        std::upper_bound(times_.cbegin(), times_.cend(), t) - times_.cbegin()
    ) - 1;
    i = min(max(i, 0), n - 2);

    const scalar h = times_[i + 1] - times_[i];
    const scalar b = (t - times_[i])/h;
    const scalar a = 1 - b;

    FixedList<scalar, 6> r;
    for (label j = 0; j < 6; ++j)
    {
        const scalarField& y = values_[j];
        r[j] = a*y[i] + b*y[i + 1];
        if (spline_)
        {
            const scalarField& M = curvature_[j];
            r[j] += ((a*a*a - a)*M[i] + (b*b*b - b)*M[i + 1])*h*h/6;
        }
    }
    return r;
}


Foam::septernion
Foam::solidBodyMotionFunctions::tabulatedMotionFile::transformation
(
    const scalar t
) const
{
    const FixedList<scalar, 6> r(values(t));

    // Q = R_a R_b R_c: the right-hand factor acts first on a vector
    quaternion Q(quaternion::I);
    for (const label axis : axisOrder_)
    {
        vector e(Zero);
        e[axis] = 1;
        Q *= quaternion(e, r[3 + axis]);
    }

    const vector T(r[0], r[1], r[2]);
    return septernion(-CofG_ - T)*septernion(Q)*septernion(CofG_);
}


Foam::septernion
Foam::solidBodyMotionFunctions::tabulatedMotionFile::transformation() const
{
    return transformation(time_.value());
}


bool Foam::solidBodyMotionFunctions::tabulatedMotionFile::read
(
    const dictionary& SBMFCoeffs
)
{
    solidBodyMotionFunction::read(SBMFCoeffs);

    const dictionary& d = SBMFCoeffs_;
    cpm::checkMotionKeywords
    (
        SBMFCoeffs, type() + "Coeffs",
        {
            "file", "CofG", "angleUnits", "lengthScale", "lengthUnits",
            "rotationOrder", "interpolation"
        }
    );

    file_ = d.get<fileName>("file").expand();
    CofG_ = d.get<vector>("CofG");

    const angleUnitType angleUnits
    (
        cpm::readChoice
        (
            angleUnitTypeNames, d, "angleUnits", angleUnitType::degrees
        )
    );
    const scalar angleScale =
        (angleUnits == angleUnitType::degrees ? degToRad() : 1);

    scalar lengthScale = 1;
    if (d.found("lengthScale"))
    {
        if (d.found("lengthUnits"))
        {
            FatalIOErrorInFunction(d)
                << "give either entry 'lengthUnits' or 'lengthScale', "
                << "not both" << exit(FatalIOError);
        }
        lengthScale = d.get<scalar>("lengthScale");
        if (lengthScale <= 0)
        {
            FatalIOErrorInFunction(d)
                << "entry 'lengthScale' (factor to metres) must be > 0, "
                << "not " << lengthScale << exit(FatalIOError);
        }
    }
    else
    {
        switch
        (
            cpm::readChoice
            (
                lengthUnitTypeNames, d, "lengthUnits", lengthUnitType::m
            )
        )
        {
            case lengthUnitType::m: lengthScale = 1; break;
            case lengthUnitType::dm: lengthScale = 0.1; break;
            case lengthUnitType::cm: lengthScale = 0.01; break;
            case lengthUnitType::mm: lengthScale = 0.001; break;
        }
    }

    const word& order = rotationOrderTypeNames
    [
        cpm::readChoice
        (
            rotationOrderTypeNames, d, "rotationOrder", rotationOrderType::xyz
        )
    ];
    for (label k = 0; k < 3; ++k)
    {
        axisOrder_[k] = label(order[k]) - label('x');
    }

    spline_ =
    (
        cpm::readChoice
        (
            interpolationTypeNames, d, "interpolation",
            interpolationType::spline
        )
     == interpolationType::spline
    );

    readTable(lengthScale, angleScale);
    if (spline_)
    {
        makeSpline();
    }

    return true;
}


// ************************************************************************* //
