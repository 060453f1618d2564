/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cpmLiquidState.H"
#include "addToRunTimeSelectionTable.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(cpmLiquidState, 0);
    addToRunTimeSelectionTable(functionObject, cpmLiquidState, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::cpmLiquidState::storePrevious
(
    const cpm::cpmCloudFields& cloud
)
{
    // Reuses the storage while the particle count stays the same
    Uprev_ = cloud.U();
    tPrev_ = time_.value();
    havePrev_ = true;
}


void Foam::functionObjects::cpmLiquidState::writeFileHeader()
{
    if (!writeToFile())
    {
        return;
    }
    OFstream& os = file();

    const bool twoD = info_.space().twoD();
    const word N(twoD ? "[N/m]" : "[N]");
    const word Nm(twoD ? "[N]" : "[N m]");
    const word J(twoD ? "[J/m]" : "[J]");
    const word m3(twoD ? "[m^2]" : "[m^3]");

    writeHeader(os, "Liquid state of cloud " + info_.cloudName());
    writeHeaderValue
    (
        os,
        twoD ? "Particle mass [kg/m]" : "Particle mass [kg]",
        info_.particleMass()
    );
    writeHeaderValue(os, "rho0 [kg/m^3]", info_.rho0());
    writeHeaderValue(os, "L0 [m]", info_.L0());
    writeHeaderValue(os, "g [m/s^2]", info_.g());
    writeHeaderValue(os, "CofG (tank frame) [m]", CofG_);
    writeHeaderValue
    (
        os,
        "F, M",
        "liquid on the tank, sum m (g - a), moment about CofG;"
        " global axes, *_tank: tank axes"
    );
    writeHeaderValue
    (
        os,
        "volume",
        "sum m/rho_i (free-surface particles: m/rho0)"
    );
    writeHeaderValue
    (
        os,
        "densityError",
        "mean |rho_i - rho0|/rho0, fluid off the free surface"
    );

    writeCommented(os, "Time [s]");
    const char* xyz[3] = {"x", "y", "z"};
    auto tabbed3 = [&](const word& q, const word& unit)
    {
        for (const char* c : xyz)
        {
            writeTabbed(os, q + "_" + c + " " + unit);
        }
    };
    tabbed3("xG_tank", "[m]");
    tabbed3("xG", "[m]");
    tabbed3("F", N);
    tabbed3("M", Nm);
    tabbed3("F_tank", N);
    tabbed3("M_tank", Nm);
    writeTabbed(os, "volume " + m3);
    writeTabbed(os, "densityError [-]");
    writeTabbed(os, "kineticEnergy " + J);
    writeTabbed(os, "nFluid [-]");
    writeTabbed(os, "nOutside [-]");
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::cpmLiquidState::cpmLiquidState
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    timeFunctionObject(name, runTime),
    writeFile(runTime, name, "liquidState", dict),
    info_(runTime, dict),
    CofG_(dict.get<point>("CofG")),
    Uprev_(),
    tPrev_(0),
    havePrev_(false)
{
    read(dict);

    if (info_.cloud())
    {
        storePrevious(*info_.cloud());
    }

    writeFileHeader();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::cpmLiquidState::read(const dictionary& dict)
{
    timeFunctionObject::read(dict);
    writeFile::read(dict);
    cpm::checkKeywords
    (
        dict, {"CofG", "cloud"}, cpm::functionObjectKeywords()
    );
    dict.readIfPresent("CofG", CofG_);
    return true;
}


bool Foam::functionObjects::cpmLiquidState::execute()
{
    const cpm::cpmCloudFields* cloudPtr = info_.cloud();
    if (!cloudPtr)
    {
        WarningInFunction
            << name() << ": no cloud " << info_.cloudName()
            << " registered at time " << time_.timeName()
            << ": nothing computed" << endl;
        return false;
    }
    const cpm::cpmCloudFields& cloud = *cloudPtr;

    const scalar t = time_.value();
    const scalar dt = t - tPrev_;
    if (havePrev_ && !(dt > 0))
    {
        return true;
    }

    const vectorField& x = cloud.positions();
    const vectorField& U = cloud.U();
    const scalarField& rho = cloud.rho();
    const labelField& kind = cloud.kind();
    const labelField& fs = cloud.freeSurface();
    const label n = x.size();

    // A parallel run's particles change process and order between steps:
    // the solver keeps (U^{n+1} - U^n)/dt with each particle instead
    const bool par = Pstream::parRun();
    const bool withAcc = havePrev_ && (par || Uprev_.size() == n);
    const vector* Up = (withAcc && !par) ? Uprev_.cdata() : nullptr;
    const vectorField& aCloud = cloud.stepAcceleration();
    const scalar invDt = withAcc ? 1/dt : 0;

    const septernion T(info_.tankPose());
    const point c(T.transformPoint(CofG_));
    const vector g(info_.g());
    const scalar m = info_.particleMass();
    const scalar V0 = info_.particleVolume();
    const scalar rho0 = info_.rho0();
    const cpm::tankShape& tank = info_.tank();

    scalar sx = 0, sy = 0, sz = 0;
    scalar fx = 0, fy = 0, fz = 0;
    scalar mx = 0, my = 0, mz = 0;
    scalar vol = 0, dErr = 0, ke = 0;
    label nFluid = 0, nInside = 0, nOut = 0;

    #pragma omp parallel for schedule(static) \
        reduction(+:sx,sy,sz,fx,fy,fz,mx,my,mz,vol,dErr,ke,nFluid,nInside,nOut)
    for (label i = 0; i < n; ++i)
    {
        if (kind[i] != cpm::FLUID || !cloud.owned(i)) continue;

        const vector& xi = x[i];
        const vector& Ui = U[i];
        const vector a
        (
            !withAcc ? vector::zero
          : par ? aCloud[i]
          : (Ui - Up[i])*invDt
        );
        const vector f(m*(g - a));
        const vector mi((xi - c) ^ f);

        sx += xi.x(); sy += xi.y(); sz += xi.z();
        fx += f.x(); fy += f.y(); fz += f.z();
        mx += mi.x(); my += mi.y(); mz += mi.z();
        ke += 0.5*m*magSqr(Ui);
        ++nFluid;

        if (fs[i] == 0 && rho[i] > 0)
        {
            vol += V0*rho0/rho[i];
            dErr += mag(rho[i] - rho0)/rho0;
            ++nInside;
        }
        else
        {
            vol += V0;
        }

        if (!tank.inside(T.invTransformPoint(xi)))
        {
            ++nOut;
        }
    }

    if (par)
    {
        FixedList<scalar, 12> sums
        ({
            sx, sy, sz, fx, fy, fz, mx, my, mz, vol, dErr, ke
        });
        forAll(sums, k) reduce(sums[k], sumOp<scalar>());
        sx = sums[0]; sy = sums[1]; sz = sums[2];
        fx = sums[3]; fy = sums[4]; fz = sums[5];
        mx = sums[6]; my = sums[7]; mz = sums[8];
        vol = sums[9]; dErr = sums[10]; ke = sums[11];
        reduce(nFluid, sumOp<label>());
        reduce(nInside, sumOp<label>());
        reduce(nOut, sumOp<label>());
    }

    const point xG
    (
        nFluid ? point(sx, sy, sz)/nFluid : point(Zero)
    );
    const point xGtank(T.invTransformPoint(xG));
    const vector F(fx, fy, fz);
    const vector M(mx, my, mz);
    const vector Ftank(T.r().invTransform(F));
    const vector Mtank(T.r().invTransform(M));
    const scalar densityError = nInside ? dErr/nInside : 0;

    if (writeToFile() && Pstream::master())
    {
        OFstream& os = file();
        writeCurrentTime(os);
        for (const vector& v : {xGtank, xG, F, M, Ftank, Mtank})
        {
            os  << tab << v.x() << tab << v.y() << tab << v.z();
        }
        os  << tab << vol << tab << densityError << tab << ke
            << tab << nFluid << tab << nOut << endl;
    }

    storePrevious(cloud);

    return true;
}


bool Foam::functionObjects::cpmLiquidState::write()
{
    return true;
}


// ************************************************************************* //
