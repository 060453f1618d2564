/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "tankWalls.H"
#include "tankOutlineMesh.H"
#include "Time.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::tankWalls::tankWalls
(
    const Time& runTime,
    const cpmSettings& settings
)
:
    settings_(settings),
    space_(settings.space()),
    tank_(settings.tank()),
    motion_(tankMotion::New(runTime)),
    solid_(settings.tank()),
    nFluid_(0),
    withNormals_(false),
    nReflected_(0),
    R_(quaternion::I)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cpm::tankWalls::attach
(
    cpmCloudFields& cloud,
    const label nFluid,
    const bool restarted,
    const bool withNormals
)
{
    nFluid_ = nFluid;
    withNormals_ = withNormals;

    vectorField& x = cloud.positions();
    const label nW = cloud.size() - nFluid_;
    x0Wall_.setSize(nW);
    const scalar t0 = settings_.time().value();

    if (motion_.moving())
    {
        const septernion T(motion_.transformation(t0));
        if (restarted)
        {
            for (label w = 0; w < nW; ++w)
            {
                x0Wall_[w] = T.invTransformPoint(x[nFluid_ + w]);
            }
        }
        else
        {
            pointField x0(x);
            pointField xg;
            vectorField Ug, Ag;
            motion_.kinematics(t0, x0, xg, Ug, Ag);
            forAll(x, i)
            {
                x[i] = xg[i];
                cloud.U()[i] = space_.project(Ug[i]);
            }
            for (label w = 0; w < nW; ++w)
            {
                x0Wall_[w] = x0[nFluid_ + w];
            }
        }
    }
    else
    {
        for (label w = 0; w < nW; ++w)
        {
            x0Wall_[w] = x[nFluid_ + w];
        }
    }

    if (withNormals_)
    {
        n0Wall_.setSize(nW);
        const scalar R = (settings_.nWallLayers() + 0.5)*space_.L0;
        for (label w = 0; w < nW; ++w)
        {
            n0Wall_[w] = space_.project(tank_.wallNormal(x0Wall_[w], R));
        }
        nWall_.setSize(cloud.size(), Zero);
        for (label w = 0; w < nW; ++w)
        {
            nWall_[nFluid_ + w] = n0Wall_[w];
        }
    }

    if (!cloud.accelerationRead())
    {
        vectorField& a = cloud.a();
        a = Zero;
        if (motion_.moving())
        {
            fluidInTankFrame(t0, x);
            for (label i = 0; i < nFluid_; ++i)
            {
                a[i] = space_.project(ARigid_[i]);
            }
        }
    }
}


void Foam::cpm::tankWalls::reattach
(
    const cpmCloudFields& cloud,
    const label nFluid
)
{
    nFluid_ = nFluid;
    const vectorField& x = cloud.positions();
    const label nW = cloud.size() - nFluid_;
    x0Wall_.setSize(nW);
    const septernion T
    (
        motion_.moving()
      ? motion_.transformation(settings_.time().value())
      : septernion::I
    );
    for (label w = 0; w < nW; ++w)
    {
        x0Wall_[w] = T.invTransformPoint(x[nFluid_ + w]);
    }
    if (withNormals_)
    {
        n0Wall_.setSize(nW);
        const scalar R = (settings_.nWallLayers() + 0.5)*space_.L0;
        for (label w = 0; w < nW; ++w)
        {
            n0Wall_[w] = space_.project(tank_.wallNormal(x0Wall_[w], R));
        }
    }
    setFluidCount(nFluid_, cloud.size());
}


void Foam::cpm::tankWalls::setFluidCount(const label nFluid, const label n)
{
    nFluid_ = nFluid;
    if (withNormals_)
    {
        nWall_.setSize(n);
        nWall_ = Zero;
        const label nW = min(n0Wall_.size(), n - nFluid_);
        for (label w = 0; w < nW; ++w)
        {
            nWall_[nFluid_ + w] = space_.project(R_.transform(n0Wall_[w]));
        }
    }
}


void Foam::cpm::tankWalls::move(const scalar t, cpmCloudFields& cloud)
{
    motion_.kinematics(t, x0Wall_, xWallNew_, UWallNew_, AWallNew_);
    const septernion T(motion_.transformation(t));
    solid_.setPose(T);
    R_ = T.r();

    vectorField& x = cloud.positions();
    vectorField& U = cloud.U();
    vectorField& a = cloud.a();
    const label nW = x0Wall_.size();

    #pragma omp parallel for schedule(static)
    for (label w = 0; w < nW; ++w)
    {
        const label i = nFluid_ + w;
        if (space_.twoD())
        {
            // The particles stay in their plane
            const scalar c = x[i][space_.normal];
            x[i] = xWallNew_[w];
            x[i][space_.normal] = c;
        }
        else
        {
            x[i] = xWallNew_[w];
        }
        U[i] = space_.project(UWallNew_[w]);
        a[i] = space_.project(AWallNew_[w]);
    }
    if (withNormals_)
    {
        const quaternion& R = T.r();
        #pragma omp parallel for schedule(static)
        for (label w = 0; w < nW; ++w)
        {
            nWall_[nFluid_ + w] = space_.project(R.transform(n0Wall_[w]));
        }
    }
}


const Foam::vectorField& Foam::cpm::tankWalls::fluidInTankFrame
(
    const scalar t,
    const vectorField& x
)
{
    if (!motion_.moving())
    {
        // At rest the tank frame is the global one
        return x;
    }

    xTank_.setSize(nFluid_);
    const septernion T(motion_.transformation(t));
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid_; ++i)
    {
        xTank_[i] = T.invTransformPoint(x[i]);
    }
    motion_.kinematics(t, xTank_, xDummy_, URigid_, ARigid_);
    return xTank_;
}


Foam::label Foam::cpm::tankWalls::guard
(
    const scalar t,
    cpmCloudFields& cloud,
    label& deepest,
    scalar& depth
)
{
    deepest = -1;
    depth = 0;

    if (!motion_.moving())
    {
        nReflected_ = tank_.reflect
        (
            cloud.positions(), cloud.U(), nFluid_, deepest, depth
        );
        return nReflected_;
    }

    // Reflect in the tank frame with the velocity relative to the wall
    fluidInTankFrame(t, cloud.positions());
    const septernion T(motion_.transformation(t));
    vectorField& Ug = cloud.U();
    vectorField& Urel = URelTank_;
    pointField& xT = xTankReflected_;
    Urel.resize(nFluid_);
    xT.resize(nFluid_);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid_; ++i)
    {
        Urel[i] = T.r().invTransform(Ug[i] - URigid_[i]);
        xT[i] = xTank_[i];
    }
    nReflected_ = tank_.reflect(xT, Urel, nFluid_, deepest, depth);
    if (nReflected_)
    {
        vectorField& xg = cloud.positions();
        for (label i = 0; i < nFluid_; ++i)
        {
            if (xT[i] != xTank_[i])
            {
                xg[i] = T.transformPoint(xT[i]);
                Ug[i] = space_.project(T.r().transform(Urel[i]) + URigid_[i]);
                xTank_[i] = xT[i];
            }
        }
    }
    return nReflected_;
}


Foam::label Foam::cpm::tankWalls::lastOutside(const vectorField& x) const
{
    const vectorField& xT = motion_.moving() ? xTank_ : x;
    label out = -1;
    #pragma omp parallel for schedule(static) reduction(max:out)
    for (label i = 0; i < nFluid_; ++i)
    {
        if (!tank_.inside(xT[i]))
        {
            out = max(out, i);
        }
    }
    return out;
}


void Foam::cpm::tankWalls::writeOutline() const
{
    const Time& runTime = settings_.time();
    const fileName meshDir(runTime.path()/runTime.constant()/"polyMesh");
    if (!isFile(meshDir/"faces"))
    {
        tank_.outline().write(runTime);
        Info<< "Wrote the tank outline to " << meshDir << nl;
    }
    tankOutlineMesh::writeCaseFoam(runTime);
}


void Foam::cpm::tankWalls::writeMovedOutline() const
{
    const Time& runTime = settings_.time();
    if (motion_.moving() && runTime.writeTime())
    {
        tank_.outline().writeMoved
        (
            runTime, motion_.transformation(runTime.value())
        );
    }
}


// ************************************************************************* //
