/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cpmSolver.H"
#include "tankOutlineMesh.H"
#include "dimensionedScalar.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::cpm::cpmSolver::readPositive
(
    const dictionary& dict,
    const word& key
)
{
    const scalar v = dict.get<scalar>(key);
    if (!(v > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' is " << v
            << ": expected a positive value" << exit(FatalIOError);
    }
    return v;
}


Foam::scalar Foam::cpm::cpmSolver::readSpace
(
    const dictionary& dict,
    spaceInfo& space
)
{
    space.read(dict);
    space.L0 = readPositive(dict, "spacing");
    return space.L0*dict.getOrDefault<scalar>("influenceRadius", 2.1);
}


Foam::scalar Foam::cpm::cpmSolver::lap
(
    std::chrono::steady_clock::time_point& t0
)
{
    const auto t1 = std::chrono::steady_clock::now();
    const scalar s = std::chrono::duration<double>(t1 - t0).count();
    t0 = t1;
    return s;
}


void Foam::cpm::cpmSolver::setTrouble(const string& what, const label i)
{
    OStringStream os;
    os  << what << " at time step " << stepIndex_
        << ", time " << runTime_.timeName();
    if (i >= 0)
    {
        os  << ", particle " << i
            << " (" << (cloud_.kind()[i] == WALL ? "wall" : "fluid")
            << ", position " << cloud_.positions()[i]
            << ", U " << cloud_.U()[i] << ", p " << cloud_.p()[i] << ")";
    }
    trouble_ = os.str();
}


void Foam::cpm::cpmSolver::generateParticles()
{
    DynamicList<point> fluidPts, wallPts;
    tank_->generate(fluid_(), nWallLayers_, fluidPts, wallPts);

    if (fluidPts.empty())
    {
        FatalIOErrorInFunction(fluid_->dict())
            << "Entry 'fluid': the region holds no particle at spacing "
            << space_.L0 << exit(FatalIOError);
    }

    const label nF = fluidPts.size();
    const label n = nF + wallPts.size();
    cloud_.setSize(n);

    vectorField& x = cloud_.positions();
    labelField& kind = cloud_.kind();
    scalarField& p = cloud_.p();

    // Hydrostatic initial guess for the first pressure solve
    const scalar zs = fluid_->surfaceHeight();
    const scalar gMag = mag(g_.value());

    for (label i = 0; i < n; ++i)
    {
        x[i] = (i < nF) ? fluidPts[i] : wallPts[i - nF];
        kind[i] = (i < nF) ? FLUID : WALL;
        p[i] = rho0_*gMag*max(zs - x[i].z(), scalar(0));
    }
    cloud_.U() = Zero;
    cloud_.rho() = rho0_;
    cloud_.freeSurface() = 0;
}


bool Foam::cpm::cpmSolver::updateGeometry()
{
    auto t0 = std::chrono::steady_clock::now();

    const vectorField& x = cloud_.positions();
    const labelField& kind = cloud_.kind();

    const label runaway = search_.build(x, re_, nbr_);
    if (runaway >= 0)
    {
        setTrouble("a particle flew far away from the others", runaway);
        return false;
    }
    timings_.neighbours = lap(t0);

    weight_.density(x, nbr_, mass_, cloud_.rho());
    freeSurface_->detect(x, kind, nbr_, isFree_, walls_.get());
    timings_.freeSurface = lap(t0);

    ops_.update(x, kind, nbr_, &isFree_);
    ops_.setShiftMask(isFree_, nbr_);

    // Isolated particles: no neighbour at all, or no usable stencil
    label nIso = 0;
    labelField& fsOut = cloud_.freeSurface();
    for (label i = 0; i < nFluid_; ++i)
    {
        if (ops_.stencil(i) == taylorOperators::NONE) ++nIso;
        fsOut[i] = isFree_[i];
    }
    nIsolated_ = nIso;
    timings_.operators = lap(t0);

    return true;
}


bool Foam::cpm::cpmSolver::checkState()
{
    const vectorField& x = cloud_.positions();
    const vectorField& U = cloud_.U();
    const scalarField& p = cloud_.p();
    const label n = x.size();

    label bad = -1;
    #pragma omp parallel for schedule(static) reduction(max:bad)
    for (label i = 0; i < n; ++i)
    {
        const vector& xi = x[i];
        const vector& ui = U[i];
        if
        (
            !std::isfinite(xi.x()) || !std::isfinite(xi.y())
         || !std::isfinite(xi.z()) || !std::isfinite(ui.x())
         || !std::isfinite(ui.y()) || !std::isfinite(ui.z())
         || !std::isfinite(p[i])
        )
        {
            bad = max(bad, i);
        }
    }
    if (bad >= 0)
    {
        setTrouble("non-finite position, velocity or pressure", bad);
        return false;
    }

    // A particle faster than one spacing per step is a blow-up under way
    // (stop before the values overflow)
    const scalar dt = runTime_.deltaTValue();
    label fast = -1;
    scalar uFast = 0;
    for (label i = 0; i < nFluid_; ++i)
    {
        const scalar u = mag(U[i]);
        if (u > uFast) { uFast = u; fast = i; }
    }
    if (uFast > speedLimit_)
    {
        setTrouble
        (
            "a fluid particle moves at " + Foam::name(uFast)
          + " m/s, above the speedLimit " + Foam::name(speedLimit_) + " m/s",
            fast
        );
        return false;
    }
    if (uFast*dt > space_.L0)
    {
        setTrouble
        (
            "a fluid particle moves more than one spacing per time step"
            " (Courant number " + Foam::name(uFast*dt/space_.L0) + ")",
            fast
        );
        return false;
    }

    // A particle that slipped through a wall face by less than half a
    // spacing (a splash reaching the wall between two pressure solves) is
    // reflected back; one that went deeper into the wall layers means the
    // wall condition failed, and that is trouble
    label deepest = -1;
    scalar depth = 0;
    if (motion_.moving())
    {
        // Reflect in the tank frame with the velocity relative to the wall
        const scalar t = runTime_.value();
        fluidInTankFrame(t);
        const septernion T(motion_.transformation(t));
        vectorField& Ug = cloud_.U();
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
        nReflected_ = tank_->reflect(xT, Urel, nFluid_, deepest, depth);
        if (nReflected_)
        {
            vectorField& xg = cloud_.positions();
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
    }
    else
    {
        nReflected_ = tank_->reflect
        (
            cloud_.positions(), cloud_.U(), nFluid_, deepest, depth
        );
    }
    if (depth > 0.5*space_.L0)
    {
        setTrouble
        (
            "a fluid particle went " + Foam::name(depth/space_.L0)
          + " L0 into the wall",
            deepest
        );
        return false;
    }

    const vectorField& xT = motion_.moving() ? xTank_ : x;
    label out = -1;
    #pragma omp parallel for schedule(static) reduction(max:out)
    for (label i = 0; i < nFluid_; ++i)
    {
        if (!tank_->inside(xT[i]))
        {
            out = max(out, i);
        }
    }
    if (out >= 0)
    {
        setTrouble("a fluid particle left the tank", out);
        return false;
    }
    return true;
}


void Foam::cpm::cpmSolver::writeOutline() const
{
    const fileName meshDir(runTime_.path()/runTime_.constant()/"polyMesh");
    if (!isFile(meshDir/"faces"))
    {
        tank_->outline().write(runTime_);
        Info<< "Wrote the tank outline to " << meshDir << nl;
    }
    tankOutlineMesh::writeCaseFoam(runTime_);
}


void Foam::cpm::cpmSolver::moveWalls(const scalar t)
{
    motion_.kinematics(t, x0Wall_, xWallNew_, UWallNew_, AWallNew_);
    const septernion T(motion_.transformation(t));
    walls_->setPose(T);

    vectorField& x = cloud_.positions();
    vectorField& U = cloud_.U();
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
        cloud_.a()[i] = space_.project(AWallNew_[w]);
    }
    if (wallFluidAcc_)
    {
        const quaternion& R = T.r();
        #pragma omp parallel for schedule(static)
        for (label w = 0; w < nW; ++w)
        {
            nWall_[nFluid_ + w] = space_.project(R.transform(n0Wall_[w]));
        }
    }
}


void Foam::cpm::cpmSolver::fluidInTankFrame(const scalar t)
{
    const vectorField& x = cloud_.positions();

    if (!motion_.moving())
    {
        // At rest the tank frame is the global one: checks use x itself
        return;
    }

    xTank_.setSize(nFluid_);
    const septernion T(motion_.transformation(t));
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid_; ++i)
    {
        xTank_[i] = T.invTransformPoint(x[i]);
    }
    motion_.kinematics(t, xTank_, xDummy_, URigid_, ARigid_);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::cpmSolver::cpmSolver(Time& runTime)
:
    runTime_(runTime),
    cpmDict_
    (
        IOobject
        (
            "cpmProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    tankDict_
    (
        IOobject
        (
            "tankProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    transportDict_
    (
        IOobject
        (
            "transportProperties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    solutionDict_
    (
        IOobject
        (
            "fvSolution",
            runTime.system(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    g_
    (
        IOobject
        (
            "g",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    space_(),
    rho0_(0),
    nu_(0),
    re_(readSpace(cpmDict_, space_)),
    nWallLayers_(0),
    tank_(),
    walls_(),
    fluid_(),
    motion_(tankMotion::New(runTime)),
    x0Wall_(),
    weight_(re_, space_.nDims, cpmDict_),
    mass_(0),
    search_(space_),
    nbr_(),
    ops_(space_, re_, cpmDict_),
    freeSurface_
    (
        freeSurfaceModel::New(cpmDict_.subDict("freeSurface"), space_)
    ),
    ppe_(space_),
    collision_(space_, cpmDict_),
    shifting_(space_, cpmDict_),
    incrementalSource_(false),
    densityRelaxation_(1),
    wallFluidAcc_(true),
    clampNegative_(cpmDict_.getOrDefault<bool>("clampNegativePressure", false)),
    pSolver_
    (
        cpmLinearSolver::New
        (
            "p",
            solutionDict_.subDict("solvers").subDict("p")
        )
    ),
    pFallback_(),
    nFallbackSolves_(0),
    cloud_(runTime, IOobject::READ_IF_PRESENT),
    nFluid_(0),
    nIsolated_(0),
    nReflected_(0),
    nCollided_(0),
    maxShift_(0),
    maxAcc_(0),
    maxAccParticle_(-1),
    speedLimit_(GREAT),
    stepIndex_(0),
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
    {
        // Entry 'fallback' of solvers.p: a solver sub-dictionary, or none;
        // default the direct solver
        const dictionary& pDict =
            solutionDict_.subDict("solvers").subDict("p");
        if (pDict.isDict("fallback"))
        {
            pFallback_ =
                cpmLinearSolver::New("p", pDict.subDict("fallback"));
        }
        else
        {
            const word fb(pDict.getOrDefault<word>("fallback", "direct"));
            if (fb != "none" && pSolver_->type() != fb)
            {
                dictionary d;
                d.add("solver", fb);
                pFallback_ = cpmLinearSolver::New("p", d);
            }
        }
    }

    {
        const word src(cpmDict_.getOrDefault<word>("pressureSource", "density"));
        if (src == "incremental") incrementalSource_ = true;
        else if (src == "density") incrementalSource_ = false;
        else
        {
            FatalIOErrorInFunction(cpmDict_)
                << "Entry 'pressureSource' is '" << src
                << "': expected density (Eq. 3 of the paper) or incremental"
                << " (the step's own compression plus densityRelaxation x"
                << " the accumulated density error)" << exit(FatalIOError);
        }
        if (incrementalSource_)
        {
            densityRelaxation_ =
                cpmDict_.getOrDefault<scalar>("densityRelaxation", 0.05);
            if (!(densityRelaxation_ > 0 && densityRelaxation_ <= 1))
            {
                FatalIOErrorInFunction(cpmDict_)
                    << "Entry 'densityRelaxation' is " << densityRelaxation_
                    << ": expected a value in (0, 1] (the share of the"
                    << " accumulated density error corrected per step)"
                    << exit(FatalIOError);
            }
        }
    }

    {
        const word wx
        (
            cpmDict_.getOrDefault<word>
            (
                "wallPressureExtrapolation", "fluidAcceleration"
            )
        );
        if (wx == "fluidAcceleration") wallFluidAcc_ = true;
        else if (wx == "wallAcceleration") wallFluidAcc_ = false;
        else
        {
            FatalIOErrorInFunction(cpmDict_)
                << "Entry 'wallPressureExtrapolation' is '" << wx
                << "': expected fluidAcceleration (along the wall the fluid"
                << " neighbour's own acceleration, normal to it the wall's)"
                << " or wallAcceleration (the wall's in every direction,"
                << " Adami et al. 2012)" << exit(FatalIOError);
        }
    }

    const scalar reByL0 = re_/space_.L0;
    if (reByL0 < 1.5 || reByL0 > 4)
    {
        FatalIOErrorInFunction(cpmDict_)
            << "Entry 'influenceRadius' is " << reByL0
            << ": expected a value between 1.5 and 4 (units of spacing)"
            << exit(FatalIOError);
    }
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
    if (nu_ < 0)
    {
        FatalIOErrorInFunction(transportDict_)
            << "Entry 'nu' is " << nu_ << ": expected >= 0"
            << exit(FatalIOError);
    }

    // Wall layers: a fluid particle half a spacing from the wall sees
    // r_e - L0/2 into it
    const label autoLayers = label(std::ceil(reByL0 - 0.5 - 1e-9));
    {
        const entry* ePtr = cpmDict_.findEntry("wallLayers", keyType::LITERAL);
        const bool isAuto =
            ePtr && ePtr->isStream() && ePtr->stream().size()
         && ePtr->stream()[0].isWord()
         && ePtr->stream()[0].wordToken() == "auto";

        if (!ePtr || isAuto)
        {
            nWallLayers_ = autoLayers;
        }
        else
        {
            nWallLayers_ = cpmDict_.get<label>("wallLayers");
            if (nWallLayers_ < 1)
            {
                FatalIOErrorInFunction(cpmDict_)
                    << "Entry 'wallLayers' is " << nWallLayers_
                    << ": expected auto or a positive integer"
                    << exit(FatalIOError);
            }
        }
    }

    if (space_.twoD())
    {
        g_.value()[space_.normal] = 0;
    }

    tank_ = tankShape::New(tankDict_.subDict("tank"), space_);
    walls_.reset(new tankSolid(tank_()));
    fluid_.reset(new fluidRegion(tankDict_.subDict("fluid"), tank_->bounds()));

    mass_ = rho0_/weight_.latticeSum(space_.L0, space_.nDims);

    // Free fall over ten tank sizes: no sloshing flow comes near it, a
    // blow-up passes it long before the values overflow
    {
        const scalar Lmax = cmptMax(tank_->bounds().span());
        speedLimit_ = cpmDict_.getOrDefault<scalar>
        (
            "speedLimit",
            std::sqrt(2*mag(g_.value())*10*Lmax)
        );
        if (!(speedLimit_ > 0))
        {
            FatalIOErrorInFunction(cpmDict_)
                << "Entry 'speedLimit' is " << speedLimit_
                << ": expected > 0 [m/s]" << exit(FatalIOError);
        }
    }

    if (cloud_.wasRead())
    {
        Info<< "Restart: read " << cloud_.size() << " particles from "
            << runTime.timeName()/"lagrangian"/cloud_.cloudName() << nl;
    }
    else
    {
        generateParticles();
    }

    const labelField& kind = cloud_.kind();
    nFluid_ = 0;
    forAll(kind, i)
    {
        if (kind[i] == FLUID)
        {
            if (nFluid_ != i)
            {
                FatalErrorInFunction
                    << "The cloud must list the fluid particles first:"
                    << " particle " << i << " is fluid after a wall one"
                    << exit(FatalError);
            }
            ++nFluid_;
        }
    }

    // Wall particles: tank-frame reference positions; a generated cloud is
    // put at the tank's pose at the start time, the liquid at rest
    // relative to the tank
    {
        vectorField& x = cloud_.positions();
        const label nW = cloud_.size() - nFluid_;
        x0Wall_.setSize(nW);
        const scalar t0 = runTime.value();
        if (motion_.moving())
        {
            const septernion T(motion_.transformation(t0));
            if (cloud_.wasRead())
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
                    cloud_.U()[i] = space_.project(Ug[i]);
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
    }

    // Wall normals in the tank frame; the liquid's initial acceleration:
    // that of the tank (it starts at rest relative to it)
    if (wallFluidAcc_)
    {
        const label nW = x0Wall_.size();
        n0Wall_.setSize(nW);
        const scalar R = (nWallLayers_ + 0.5)*space_.L0;
        for (label w = 0; w < nW; ++w)
        {
            n0Wall_[w] = space_.project(tank_->wallNormal(x0Wall_[w], R));
        }
        nWall_.setSize(cloud_.size(), Zero);
        for (label w = 0; w < nW; ++w)
        {
            nWall_[nFluid_ + w] = n0Wall_[w];
        }
    }
    if (!cloud_.accelerationRead())
    {
        vectorField& a = cloud_.a();
        a = Zero;
        if (motion_.moving())
        {
            fluidInTankFrame(runTime.value());
            for (label i = 0; i < nFluid_; ++i)
            {
                a[i] = space_.project(ARigid_[i]);
            }
        }
    }

    // Log the active models
    Info<< nl << "cpmSloshFoam: Consistent Particle Method, "
        << space_.nDims << "D";
    if (space_.twoD())
    {
        Info<< " (plane normal " << vector::componentNames[space_.normal]
            << ")";
    }
    Info<< nl
        << "    spacing L0 = " << space_.L0 << " m, r_e = " << reByL0
        << " L0, wall layers " << nWallLayers_ << nl
        << "    fluid: rho = " << rho0_ << " kg/m^3, ";
    if (nu_ > 0)
    {
        Info<< "viscosity on (nu = " << nu_ << " m^2/s)" << nl;
    }
    else
    {
        Info<< "viscosity off (nu = 0)" << nl;
    }
    Info<< "    gravity " << g_.value() << " m/s^2" << nl
        << "    density weight: alpha_d = " << weight_.alphaD()
        << ", sigma = " << weight_.sigma() << ", particle mass "
        << mass_ << " kg" << nl << "    ";
    tank_->writeInfo(Info);
    Info<< "    ";
    motion_.writeInfo(Info);
    Info<< "    ";
    freeSurface_->writeInfo(Info);
    Info<< nl << "    ";
    ops_.writeInfo(Info);
    Info<< "    ";
    collision_.writeInfo(Info);
    Info<< "    ";
    shifting_.writeInfo(Info);
    Info<< "    pressure: " << pSolver_->type();
    if (pFallback_.valid())
    {
        Info<< " (fallback " << pFallback_->type() << ")";
    }
    Info<< " ("
        << solutionDict_.subDict("solvers").subDict("p").getOrDefault<word>
           ("preconditioner", "ILU0")
        << "), source "
        << (
               incrementalSource_
             ? "incremental (rho^n -> rho*, + "
             + Foam::name(densityRelaxation_) + " x (rho0 - rho^n))"
             : string("density (Eq. 3)")
           )
        << ", wall particles implicit (generalised wall pressure, "
        << (
               wallFluidAcc_
             ? "fluid acceleration along the wall"
             : "wall acceleration (Adami)"
           )
        << ")" << nl
        << "    time step: "
        << (adjustTimeStep_ ? "adjustable, maxCo " : "fixed")
        << (adjustTimeStep_ ? Foam::name(maxCo_) : word()) << nl
        << "    particles: " << nFluid_ << " fluid, "
        << cloud_.size() - nFluid_ << " wall" << nl << endl;

    if (motion_.moving())
    {
        moveWalls(runTime.value());
    }

    writeOutline();

    if (!updateGeometry())
    {
        FatalErrorInFunction
            << "Initial particles: " << trouble_ << exit(FatalError);
    }

    if (!cloud_.wasRead())
    {
        // The initial state, so that a run can restart from its start
        runTime_.writeNow();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::cpm::cpmSolver::maxFluidSpeed() const
{
    const vectorField& U = cloud_.U();
    scalar umax = 0;
    #pragma omp parallel for schedule(static) reduction(max:umax)
    for (label i = 0; i < nFluid_; ++i)
    {
        umax = max(umax, magSqr(U[i]));
    }
    return std::sqrt(umax);
}


void Foam::cpm::cpmSolver::setDeltaT()
{
    const scalar umax = maxFluidSpeed();
    const scalar dt0 = runTime_.deltaTValue();

    if (adjustTimeStep_)
    {
        const scalar dtCo = (umax > SMALL) ? maxCo_*space_.L0/umax : GREAT;
        const scalar dt = min(min(dtCo, 1.2*dt0), maxDeltaT_);
        runTime_.setDeltaT(dt);
    }

    Info<< "Courant Number max: "
        << umax*runTime_.deltaTValue()/space_.L0
        << " (U max " << umax << " m/s)" << nl;
}


bool Foam::cpm::cpmSolver::evolve()
{
    ++stepIndex_;
    const scalar dt = runTime_.deltaTValue();
    const label n = cloud_.size();
    vectorField& x = cloud_.positions();
    vectorField& U = cloud_.U();
    scalarField& p = cloud_.p();
    const labelField& kind = cloud_.kind();
    const vector g(g_.value());

    auto t0 = std::chrono::steady_clock::now();

    if (incrementalSource_)
    {
        // rho^n at x^n with the neighbours of the last x* (the weight
        // vanishes at r_e, so pairs that crossed it since add nothing)
        weight_.density(x, nbr_, mass_, rhoN_);
    }

    // 0. Walls to the tank's pose at the new time
    if (motion_.moving())
    {
        moveWalls(runTime_.value());
    }

    U0_.resize(nFluid_);
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid_; ++i)
    {
        U0_[i] = U[i];
    }

    // 1. Predictor, viscous term from the previous step's operators
    Ustar_.resize(n);
    const bool viscous = (nu_ > 0);
    const scalar nu = nu_;

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid_; ++i)
    {
        vector a(g);
        if (viscous)
        {
            a += nu*ops_.laplacian(i, nbr_, U);
        }
        Ustar_[i] = space_.project(U[i] + dt*a);
    }
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid_; ++i)
    {
        U[i] = Ustar_[i];
        x[i] += dt*Ustar_[i];
    }
    scalar tUpdate = lap(t0);

    // 2-4. Neighbours, density, free surface, operators at x*
    if (!updateGeometry())
    {
        return false;
    }
    t0 = std::chrono::steady_clock::now();

    // 5. Pressure Poisson equation
    if (incrementalSource_)
    {
        pressureEquation::incrementalSource
        (
            cloud_.rho(), rhoN_, rho0_, densityRelaxation_, dt, source_
        );
    }
    else
    {
        pressureEquation::densitySource(cloud_.rho(), rho0_, dt, source_);
    }
    ppe_.assemble
    (
        x, kind, isFree_, nbr_, ops_, weight_, source_, rho0_, g, cloud_.a(),
        wallFluidAcc_ ? &cloud_.a() : nullptr,
        wallFluidAcc_ ? &nWall_ : nullptr
    );
    pOld_ = p;
    solverPerformance perf = ppe_.solve(pSolver_(), p);
    perf.print(Info.masterStream(0));

    if (!perf.converged() && pFallback_.valid())
    {
        // A rare ill-conditioned system (violent impacts): solve it again
        // from the same start with the fallback (direct) solver
        Info<< "cpm: " << perf.solverName() << " did not converge; solving"
            << " again with the fallback solver" << nl;
        p = pOld_;
        perf = ppe_.solve(pFallback_(), p);
        perf.print(Info.masterStream(0));
        ++nFallbackSolves_;
    }
    if (clampNegative_)
    {
        // Liquid does not carry tension: negative pressure of fluid
        // particles is cut at zero before the gradient (MPS practice)
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < nFluid_; ++i)
        {
            if (p[i] < 0) p[i] = 0;
        }
    }
    timings_.pressure = lap(t0);

    if (!perf.converged())
    {
        setTrouble
        (
            "the pressure solver did not converge (" + perf.solverName()
          + ", final residual " + Foam::name(perf.finalResidual())
          + ", " + Foam::name(perf.nIterations()) + " iterations)",
            -1
        );
        return false;
    }

    // 6. Corrector
    const scalar dtByRho = dt/rho0_;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid_; ++i)
    {
        const vector dU(space_.project(-dtByRho*ops_.grad(i, nbr_, p)));
        U[i] += dU;
        x[i] += dt*dU;
    }
    {
        // The step's acceleration, for the next wall pressures and the
        // output (collisions excluded: impulsive, not a pressure gradient)
        vectorField& a = cloud_.a();
        const scalar invDt = 1.0/dt;
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < nFluid_; ++i)
        {
            a[i] = (U[i] - U0_[i])*invDt;
        }
        // The largest non-gravitational acceleration: in a violent run the
        // particle that is about to fly off shows here steps before the
        // speed limit stops the run
        maxAcc_ = 0;
        maxAccParticle_ = -1;
        for (label i = 0; i < nFluid_; ++i)
        {
            const scalar ai = magSqr(a[i] - g);
            if (ai > maxAcc_) { maxAcc_ = ai; maxAccParticle_ = i; }
        }
        maxAcc_ = Foam::sqrt(maxAcc_);
    }

    // 7. Collision of pairs that came too close
    nCollided_ = collision_.apply(x, U, kind, nbr_, nFluid_, dt);

    // 8. Shifting against disorder
    maxShift_ = shifting_.apply
    (
        x, kind, isFree_, nbr_, nFluid_, maxFluidSpeed(), dt
    );
    timings_.update = tUpdate + lap(t0);

    label nFree = 0;
    for (label i = 0; i < nFluid_; ++i)
    {
        if (isFree_[i]) ++nFree;
    }

    Info<< "cpm: fluid " << nFluid_ << ", wall " << n - nFluid_
        << ", free surface " << nFree << ", isolated " << nIsolated_
        << ", operator fallbacks "
        << ops_.count(taylorOperators::REDUCED) << " reduced "
        << ops_.count(taylorOperators::FIRST) << " first-order "
        << ops_.count(taylorOperators::NONE) << " none"
        << " (+" << ops_.nSurfaceFirstOrder() << " surface linear)"
        << ", PPE rows " << ppe_.nFluidRows() << " fluid "
        << ppe_.nWallRows() << " wall";
    if (ppe_.nPinned())
    {
        Info<< " (" << ppe_.nPinned() << " shut-in blocks pinned)";
    }
    Info<< ", collisions " << nCollided_
        << ", max shift " << maxShift_/space_.L0 << " L0"
        << ", max |a - g| ";
    if (mag(g) > 0)
    {
        Info<< maxAcc_/mag(g) << " g";
    }
    else
    {
        Info<< maxAcc_ << " m/s^2";
    }
    Info<< " (particle " << maxAccParticle_ << ")" << nl
        << "Timing [s]: neighbours " << timings_.neighbours
        << " operators " << timings_.operators
        << " freeSurface " << timings_.freeSurface
        << " pressure " << timings_.pressure
        << " update " << timings_.update << nl;

    const bool ok = checkState();

    if (motion_.moving() && runTime_.writeTime())
    {
        tank_->outline().writeMoved
        (
            runTime_, motion_.transformation(runTime_.value())
        );
    }
    if (nReflected_)
    {
        Info<< "cpm: " << nReflected_
            << " fluid particles reflected back through a wall face" << nl;
    }
    return ok;
}


// ************************************************************************* //
