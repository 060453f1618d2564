/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cpmSettings.H"
#include "Time.H"
#include "dimensionedScalar.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
    defineTypeNameAndDebug(cpmSettings, 0);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::IOobject Foam::cpm::cpmSettings::dictIO
(
    const Time& runTime,
    const word& name,
    const fileName& instance
)
{
    return IOobject
    (
        name,
        instance,
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE
    );
}


Foam::label Foam::cpm::cpmSettings::readWallLayers() const
{
    // A fluid particle half a spacing from the wall sees r_e - L0/2 into it
    const label autoLayers = label(std::ceil(re_/space_.L0 - 0.5 - 1e-9));

    const entry* ePtr = cpmDict_.findEntry("wallLayers", keyType::LITERAL);
    if (!ePtr)
    {
        return autoLayers;
    }

    // auto, or a label
    ITstream& is = ePtr->stream();
    const token t(is);
    if (t.isWord() && t.wordToken() == "auto" && is.eof())
    {
        return autoLayers;
    }
    if (!t.isLabel() || t.labelToken() < 1 || !is.eof())
    {
        FatalIOErrorInFunction(cpmDict_)
            << "Entry 'wallLayers' is " << ePtr->stream()
            << ": expected auto or a positive integer" << exit(FatalIOError);
    }
    return t.labelToken();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::cpmSettings::cpmSettings(const Time& runTime)
:
    regIOobject
    (
        IOobject
        (
            typeName,
            runTime.constant(),
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        )
    ),
    runTime_(runTime),
    cpmDict_(dictIO(runTime, "cpmProperties", runTime.constant())),
    tankDict_(dictIO(runTime, "tankProperties", runTime.constant())),
    transportDict_
    (
        dictIO(runTime, "transportProperties", runTime.constant())
    ),
    solutionDict_(dictIO(runTime, "fvSolution", runTime.system())),
    space_(),
    re_(0),
    nWallLayers_(0),
    nLattice_(0),
    rho0_(0),
    nu_(0),
    g_(Zero),
    tank_(),
    fluid_(),
    speedLimit_(GREAT),
    adjustTimeStep_
    (
        runTime.controlDict().getOrDefault("adjustTimeStep", false)
    ),
    maxCo_(runTime.controlDict().getOrDefault<scalar>("maxCo", 0.2)),
    maxDeltaT_
    (
        runTime.controlDict().getOrDefault<scalar>("maxDeltaT", GREAT)
    )
{
    // The top levels; each model checks its own sub-dictionary
    checkKeywords
    (
        cpmDict_,
        {
            "dimensions", "planeNormal", "spacing", "influenceRadius",
            "wallLayers", "speedLimit", "freeSurface", "operators",
            "densityWeight", "collision", "shifting", "pressureSource",
            "densityRelaxation", "wallPressureExtrapolation",
            "clampNegativePressure"
        }
    );
    checkKeywords(tankDict_, {"tank", "fluid"});
    checkKeywords(transportDict_, {"rho", "nu", "transportModel"});

    space_.read(cpmDict_);
    space_.L0 = cpmDict_.get<scalar>("spacing");
    if (!(space_.L0 > 0))
    {
        FatalIOErrorInFunction(cpmDict_)
            << "Entry 'spacing' is " << space_.L0
            << ": expected a positive value" << exit(FatalIOError);
    }

    const scalar reByL0 =
        cpmDict_.getOrDefault<scalar>("influenceRadius", 2.1);
    if (!(reByL0 >= 1.5 && reByL0 <= 4))
    {
        FatalIOErrorInFunction(cpmDict_)
            << "Entry 'influenceRadius' is " << reByL0
            << ": expected a value between 1.5 and 4 (units of spacing)"
            << exit(FatalIOError);
    }
    re_ = space_.L0*reByL0;

    if (adjustTimeStep_ && !(maxCo_ > 0))
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "Entry 'maxCo' is " << maxCo_ << ": expected > 0"
            << exit(FatalIOError);
    }

    rho0_ = dimensionedScalar("rho", dimDensity, transportDict_).value();
    nu_ = dimensionedScalar("nu", dimViscosity, transportDict_).value();
    if (!(rho0_ > 0))
    {
        FatalIOErrorInFunction(transportDict_)
            << "Entry 'rho' is " << rho0_ << ": expected > 0"
            << exit(FatalIOError);
    }
    if (!(nu_ >= 0))
    {
        FatalIOErrorInFunction(transportDict_)
            << "Entry 'nu' is " << nu_ << ": expected >= 0"
            << exit(FatalIOError);
    }

    nWallLayers_ = readWallLayers();

    // Lattice points within r_e of one (2D: in its plane)
    {
        const label m = label(reByL0) + 1;
        const label mz = space_.twoD() ? 0 : m;
        for (label i = -m; i <= m; ++i)
        for (label j = -m; j <= m; ++j)
        for (label k = -mz; k <= mz; ++k)
        {
            const label r2 = i*i + j*j + k*k;
            if (r2 > 0 && r2 < sqr(reByL0)) ++nLattice_;
        }
    }

    {
        const uniformDimensionedVectorField g
        (
            IOobject
            (
                "g",
                runTime.constant(),
                runTime,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            )
        );
        g_ = space_.project(g.value());
    }

    tank_ = tankShape::New(tankDict_.subDict("tank"), space_);
    fluid_.reset(new fluidRegion(tankDict_.subDict("fluid"), tank_->bounds()));

    // Free fall over ten tank sizes: no sloshing flow comes near it, a
    // blow-up passes it long before the values overflow
    const scalar Lmax = cmptMax(tank_->bounds().span());
    speedLimit_ = cpmDict_.getOrDefault<scalar>
    (
        "speedLimit",
        std::sqrt(2*mag(g_)*10*Lmax)
    );
    if (!(speedLimit_ > 0))
    {
        FatalIOErrorInFunction(cpmDict_)
            << "Entry 'speedLimit' is " << speedLimit_
            << ": expected > 0 [m/s]" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

const Foam::cpm::cpmSettings& Foam::cpm::cpmSettings::New
(
    const Time& runTime
)
{
    const cpmSettings* ptr = runTime.findObject<cpmSettings>(typeName);
    if (ptr)
    {
        return *ptr;
    }

    cpmSettings* s = new cpmSettings(runTime);
    s->store();
    return *s;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::dictionary& Foam::cpm::cpmSettings::pressureSolverDict() const
{
    return solutionDict_.subDict("solvers").subDict("p");
}


Foam::vector Foam::cpm::cpmSettings::up() const
{
    const scalar gMag = mag(g_);
    return gMag > 0 ? vector(-g_/gMag) : vector(0, 0, 1);
}


Foam::scalar Foam::cpm::cpmSettings::particleVolume() const
{
    const scalar L0 = space_.L0;
    return space_.twoD() ? L0*L0 : L0*L0*L0;
}


void Foam::cpm::cpmSettings::writeInfo(Ostream& os) const
{
    os  << "cpmSloshFoam: Consistent Particle Method, " << space_.nDims << "D";
    if (space_.twoD())
    {
        os  << " (plane normal " << vector::componentNames[space_.normal]
            << ")";
    }
    os  << nl
        << "    spacing L0 = " << space_.L0 << " m, r_e = " << re_/space_.L0
        << " L0, wall layers " << nWallLayers_ << nl
        << "    fluid: rho = " << rho0_ << " kg/m^3, ";
    if (nu_ > 0)
    {
        os  << "viscosity on (nu = " << nu_ << " m^2/s)" << nl;
    }
    else
    {
        os  << "viscosity off (nu = 0)" << nl;
    }
    os  << "    gravity " << g_ << " m/s^2" << nl;
}


// ************************************************************************* //
