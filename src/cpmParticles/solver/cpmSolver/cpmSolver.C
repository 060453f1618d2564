/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cpmSolver.H"
#include "cpmTime.H"
#include "PstreamReduceOps.H"

using std::chrono::steady_clock;

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::cpm::cpmSolver::generateParticles()
{
    const fluidRegion& fluid = settings_.fluid();
    DynamicList<point> fluidPts, wallPts;
    settings_.tank().generate
    (
        fluid, settings_.nWallLayers(), fluidPts, wallPts
    );

    if (fluidPts.empty())
    {
        FatalIOErrorInFunction(fluid.dict())
            << "Entry 'fluid': the region holds no particle at spacing "
            << space_.L0 << exit(FatalIOError);
    }

    const label nF = fluidPts.size();
    const label n = nF + wallPts.size();
    cloud_.setSize(n);

    vectorField& x = cloud_.positions();
    labelField& kind = cloud_.kind();
    for (label i = 0; i < n; ++i)
    {
        x[i] = (i < nF) ? fluidPts[i] : wallPts[i - nF];
        kind[i] = (i < nF) ? FLUID : WALL;
    }

    // Hydrostatic initial guess for the first pressure solve, below the
    // region's level when gravity is along -z, else below the top particle
    const vector up(settings_.up());
    scalar hs = fluid.surfaceHeight();
    if (up != vector(0, 0, 1))
    {
        hs = -GREAT;
        for (label i = 0; i < nF; ++i)
        {
            hs = max(hs, x[i] & up);
        }
        hs += 0.5*space_.L0;
    }
    const scalar rhoG = settings_.rho0()*mag(settings_.g());
    scalarField& p = cloud_.p();
    for (label i = 0; i < n; ++i)
    {
        p[i] = rhoG*max(hs - (x[i] & up), scalar(0));
    }

    cloud_.U() = Zero;
    cloud_.rho() = settings_.rho0();
    cloud_.freeSurface() = 0;
}


Foam::label Foam::cpm::cpmSolver::countFluid() const
{
    const labelField& kind = cloud_.kind();
    label nF = 0;
    forAll(kind, i)
    {
        if (kind[i] == FLUID)
        {
            if (nF != i)
            {
                FatalErrorInFunction
                    << "The cloud must list the fluid particles first:"
                    << " particle " << i << " is fluid after a wall one"
                    << exit(FatalError);
            }
            ++nF;
        }
    }
    return nF;
}


void Foam::cpm::cpmSolver::writeInfo() const
{
    Info<< nl;
    settings_.writeInfo(Info);
    Info<< "    density weight: alpha_d = " << weight_.alphaD()
        << ", sigma = " << weight_.sigma() << ", particle mass "
        << mass_ << " kg" << nl << "    ";
    settings_.tank().writeInfo(Info);
    Info<< "    ";
    walls_.motion().writeInfo(Info);
    Info<< "    ";
    freeSurface_->writeInfo(Info);
    Info<< nl << "    ";
    ops_.writeInfo(Info);
    Info<< "    ";
    collision_->writeInfo(Info);
    Info<< "    ";
    shifting_->writeInfo(Info);
    Info<< "    ";
    friction_->writeInfo(Info);
    Info<< "    ";
    pressure_.writeInfo(Info);
    Info<< "    time step: "
        << (settings_.adjustTimeStep() ? "adjustable, maxCo " : "fixed")
        << (settings_.adjustTimeStep() ? Foam::name(settings_.maxCo()) : word())
        << nl
        << "    particles: " << nFluid_ << " fluid, "
        << cloud_.size() - nFluid_ << " wall";
    if (domain_.valid())
    {
        label nF = domain_->nOwnFluid();
        label nW = domain_->nOwnWall();
        reduce(nF, sumOp<label>());
        reduce(nW, sumOp<label>());
        Info<< " on processor 0 (ghosts included); " << nF << " fluid, "
            << nW << " wall in all" << nl;
        domain_->writeInfo(Info);
    }
    Info<< nl << endl;
}


void Foam::cpm::cpmSolver::predictor(const scalar dt)
{
    vectorField& x = cloud_.positions();
    vectorField& U = cloud_.U();
    const vector g(settings_.g());
    const scalar nu = settings_.nu();
    const bool viscous = (nu > 0);

    // A parallel run carries nu lap U^n with its particles (computed at
    // the end of the last step, with that step's operators, as here)
    const bool carried = domain_.valid();
    const vectorField& viscTerm = cloud_.viscousTerm();

    U0_.resize(nFluid_);
    Ustar_.resize(cloud_.size());

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid_; ++i)
    {
        U0_[i] = U[i];
    }

    cpmDiagnostics::timings& time = diagnostics_.time();
    auto t0 = steady_clock::now();

    // Viscous term from the previous step's operators (without it this
    // loop is a streaming pass, so its time is the viscosity's cost)
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid_; ++i)
    {
        vector a(g);
        if (viscous)
        {
            a += carried ? viscTerm[i] : nu*ops_.laplacian(i, nbr_, U);
        }
        Ustar_[i] = space_.project(U[i] + dt*a);
    }
    time.viscosity = viscous ? lap(t0) : -1;

    friction_->apply
    (
        x, U, cloud_.kind(), walls_.normals(), nbr_, nFluid_, dt, Ustar_
    );
    time.wallFriction =
        friction_->active() ? lap(t0) : -1;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid_; ++i)
    {
        U[i] = Ustar_[i];
        x[i] += dt*Ustar_[i];
    }
}


bool Foam::cpm::cpmSolver::updateGeometry()
{
    auto t0 = steady_clock::now();
    cpmDiagnostics::timings& time = diagnostics_.time();

    const vectorField& x = cloud_.positions();
    const labelField& kind = cloud_.kind();

    const label runaway = search_.build(x, settings_.re(), nbr_);
    if (runaway >= 0)
    {
        return diagnostics_.fail
        (
            "a particle flew far away from the others", runaway
        );
    }
    time.neighbours = lap(t0);

    weight_.density(x, nbr_, mass_, cloud_.rho());
    freeSurface_->detect(x, kind, nbr_, isFree_, &walls_.solid());
    freeSurface_->markSparse(kind, nbr_, settings_.nLattice(), isFree_);
    time.freeSurface = lap(t0);

    ops_.update(x, kind, nbr_, &isFree_);

    // Isolated particles: no neighbour at all, or no usable stencil
    label nIso = 0;
    labelField& fsOut = cloud_.freeSurface();
    for (label i = 0; i < nFluid_; ++i)
    {
        if (ops_.stencil(i) == taylorOperators::NONE) ++nIso;
        fsOut[i] = isFree_[i];
    }
    nIsolated_ = nIso;
    time.operators = lap(t0);

    return true;
}


void Foam::cpm::cpmSolver::corrector(const scalar dt)
{
    vectorField& x = cloud_.positions();
    vectorField& U = cloud_.U();
    const scalarField& p = cloud_.p();
    const scalar dtByRho = dt/settings_.rho0();
    const scalar dUMax = correctorLimit_/dt;

    label nLimited = 0;
    scalar maxMove = 0;
    #pragma omp parallel for schedule(static) \
        reduction(+:nLimited) reduction(max:maxMove)
    for (label i = 0; i < nFluid_; ++i)
    {
        vector dU(space_.project(-dtByRho*ops_.grad(i, nbr_, p)));
        const scalar m = mag(dU);
        maxMove = max(maxMove, m*dt);
        if (m > dUMax)
        {
            dU *= dUMax/m;
            ++nLimited;
        }
        U[i] += dU;
        x[i] += dt*dU;
    }
    nLimited_ = nLimited;
    maxCorrection_ = maxMove;

    // The step's acceleration, for the next wall pressures and the output
    // (collisions excluded: impulsive, not a pressure gradient)
    vectorField& a = cloud_.a();
    const scalar invDt = 1.0/dt;
    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid_; ++i)
    {
        a[i] = (U[i] - U0_[i])*invDt;
    }
    diagnostics_.accelerationPeak(nOwnedFluid());
}


bool Foam::cpm::cpmSolver::checkState()
{
    if
    (
        !diagnostics_.checkFinite()
     || !diagnostics_.checkSpeed(nOwnedFluid(), runTime_.deltaTValue())
    )
    {
        return false;
    }

    // A particle that slipped through a wall face by less than half a
    // spacing (a splash reaching the wall between two pressure solves) is
    // reflected back; one that went deeper into the wall layers means the
    // wall condition failed, and that is trouble
    label deepest = -1;
    scalar depth = 0;
    walls_.guard(runTime_.value(), cloud_, deepest, depth);
    if (depth > 0.5*space_.L0)
    {
        return diagnostics_.fail
        (
            "a fluid particle went " + Foam::name(depth/space_.L0)
          + " L0 into the wall",
            deepest
        );
    }

    const label out = walls_.lastOutside(cloud_.positions());
    if (out >= 0)
    {
        return diagnostics_.fail("a fluid particle left the tank", out);
    }
    return true;
}


Foam::label Foam::cpm::cpmSolver::nOwnedFluid() const
{
    return domain_.valid() ? domain_->nOwnFluid() : nFluid_;
}


void Foam::cpm::cpmSolver::carryNextStepState(const bool withGhosts)
{
    // What the serial run computes at the start of the next step, from the
    // positions and velocities now and this step's neighbours and operators
    const vectorField& x = cloud_.positions();
    if (pressure_.needsOldDensity())
    {
        weight_.density(x, nbr_, mass_, cloud_.oldDensity());
    }
    const scalar nu = settings_.nu();
    if (nu > 0)
    {
        const vectorField& U = cloud_.U();
        vectorField& visc = cloud_.viscousTerm();
        // The ghosts' own values only before the first step: later the
        // fresh ghosts bring their owners'
        const label n = withGhosts ? nFluid_ : nOwnedFluid();
        #pragma omp parallel for schedule(static)
        for (label i = 0; i < n; ++i)
        {
            visc[i] = nu*ops_.laplacian(i, nbr_, U);
        }
    }
}


Foam::septernion Foam::cpm::cpmSolver::tankPose(const scalar t) const
{
    return
        walls_.moving()
      ? walls_.motion().transformation(t)
      : septernion::I;
}


bool Foam::cpm::cpmSolver::syncOk(const bool ok)
{
    if (!domain_.valid())
    {
        return ok;
    }
    if (returnReduce(ok, andOp<bool>()))
    {
        return true;
    }

    // The first process in trouble reports it (the master prints it)
    List<string> msgs(Pstream::nProcs());
    if (!ok)
    {
        msgs[Pstream::myProcNo()] =
            "processor " + Foam::name(Pstream::myProcNo()) + ": "
          + diagnostics_.troubleMessage();
    }
    Pstream::gatherList(msgs);
    Pstream::scatterList(msgs);
    parallelTrouble_.clear();
    for (const string& m : msgs)
    {
        if (!m.empty())
        {
            parallelTrouble_ = m;
            break;
        }
    }
    return false;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::cpmSolver::cpmSolver(Time& runTime)
:
    runTime_(runTime),
    cpmRunTime_(dynamic_cast<const cpmTime*>(&runTime)),
    settings_(cpmSettings::New(runTime)),
    space_(settings_.space()),
    cloud_(runTime, IOobject::READ_IF_PRESENT),
    walls_(runTime, settings_),
    weight_(settings_.re(), space_.nDims, settings_.cpmDict()),
    mass_
    (
        settings_.rho0()/weight_.latticeSum(space_.L0, space_.nDims)
    ),
    search_(space_),
    nbr_(),
    ops_(space_, settings_.re(), settings_.cpmDict()),
    freeSurface_
    (
        freeSurfaceModel::New
        (
            getSubDict(settings_.cpmDict(), "freeSurface"), space_
        )
    ),
    pressure_(settings_),
    collision_(particleCollision::New(space_, settings_.cpmDict())),
    shifting_(particleShifting::New(space_, settings_.cpmDict())),
    friction_
    (
        wallFriction::New(space_, settings_.cpmDict(), settings_.nu())
    ),
    diagnostics_(settings_, cloud_),
    domain_
    (
        cpmDomain::active()
      ? new cpmDomain(runTime, space_, space_.L0, settings_.re())
      : nullptr
    ),
    nFluid_(0),
    nIsolated_(0),
    nCollided_(0),
    maxShift_(0),
    functionsChecked_(false),
    correctorLimit_
    (
        space_.L0
       *settings_.cpmDict().getOrDefault<scalar>("correctorLimit", 0.5)
    ),
    nLimited_(0),
    maxCorrection_(0)
{
    if (!(correctorLimit_ > 0 && correctorLimit_ <= space_.L0))
    {
        FatalIOErrorInFunction(settings_.cpmDict())
            << "Entry 'correctorLimit' is " << correctorLimit_/space_.L0
            << ": expected 0 < correctorLimit <= 1 (units of spacing)"
            << exit(FatalIOError);
    }

    // A parallel run restarts when any process read a cloud (a process
    // may hold none: a restart on more processes than wrote the state)
    bool restarted = cloud_.wasRead();
    if (domain_.valid())
    {
        reduce(restarted, orOp<bool>());
    }
    if (restarted)
    {
        label n = cloud_.size();
        if (domain_.valid())
        {
            reduce(n, sumOp<label>());
        }
        Info<< "Restart: read " << n << " particles from "
            << runTime.timeName()/"lagrangian"/cloud_.cloudName() << nl;
    }
    else
    {
        generateParticles();
    }
    nFluid_ = countFluid();

    walls_.attach
    (
        cloud_, nFluid_, restarted,
        pressure_.needsWallNormals() || friction_->active()
    );

    if (domain_.valid())
    {
        // Every process generated the whole cloud, or read its share of a
        // parallel run: each keeps what its box owns
        const septernion T0(tankPose(runTime.value()));
        domain_->distribute(cloud_, nFluid_, T0, !restarted);
        walls_.reattach(cloud_, nFluid_);
        pressure_.setDomain(domain_());
        domain_->strip(cloud_, nFluid_);
        domain_->expand(cloud_, nFluid_, T0);
        walls_.setFluidCount(nFluid_, cloud_.size());
    }

    writeInfo();

    if (walls_.moving())
    {
        walls_.move(runTime.value(), cloud_);
    }

    walls_.writeOutline();

    if (!syncOk(updateGeometry()))
    {
        FatalErrorInFunction
            << "Initial particles: " << troubleMessage() << exit(FatalError);
    }
    if (domain_.valid())
    {
        carryNextStepState(true);
    }

    if (!restarted)
    {
        // The initial state, so that a run can restart from its start
        runTime_.writeNow();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::cpm::cpmSolver::maxFluidSpeed() const
{
    const vectorField& U = cloud_.U();
    const label nOwn = nOwnedFluid();
    scalar umax = 0;
    #pragma omp parallel for schedule(static) reduction(max:umax)
    for (label i = 0; i < nOwn; ++i)
    {
        umax = max(umax, magSqr(U[i]));
    }
    if (domain_.valid())
    {
        reduce(umax, maxOp<scalar>());
    }
    return std::sqrt(umax);
}


void Foam::cpm::cpmSolver::setDeltaT()
{
    const scalar umax = maxFluidSpeed();
    const scalar dt0 = runTime_.deltaTValue();

    if (settings_.adjustTimeStep())
    {
        const scalar dtCo =
            (umax > SMALL) ? settings_.maxCo()*space_.L0/umax : GREAT;
        const scalar dt = min(min(dtCo, 1.2*dt0), settings_.maxDeltaT());
        runTime_.setDeltaT(dt);
    }

    Info<< "Courant Number max: "
        << umax*runTime_.deltaTValue()/space_.L0
        << " (U max " << umax << " m/s)" << nl;
}


bool Foam::cpm::cpmSolver::evolve()
{
    if (!domain_.valid())
    {
        return step();
    }

    // The cloud is expanded and its ghosts fresh (the end of the last
    // step), with rho^n and the viscous term carried; the wall friction
    // needs the neighbours of this layout (the nearest wall particle)
    if (friction_->active())
    {
        search_.build(cloud_.positions(), settings_.re(), nbr_);
    }

    const bool ok = step();
    carryNextStepState(false);

    // Migration and fresh ghosts at t^{n+1}: the function objects and the
    // next step see exact values around every owned particle; the output
    // writes the owned ones only
    const septernion T(tankPose(runTime_.value()));
    domain_->strip(cloud_, nFluid_);
    walls_.setFluidCount(nFluid_, cloud_.size());
    scalar ratio = 1;
    if (ok && domain_->imbalanced(ratio))
    {
        Info<< "cpm: the largest share of the fluid is " << ratio
            << " x the mean: the boxes are cut again" << nl;
        domain_->distribute(cloud_, nFluid_, T, false);
        walls_.reattach(cloud_, nFluid_);
        domain_->strip(cloud_, nFluid_);
        domain_->countRebalance();
        domain_->decomposition().writeInfo(Info);
    }
    if (ok)
    {
        domain_->expand(cloud_, nFluid_, T);
        walls_.setFluidCount(nFluid_, cloud_.size());
    }
    return ok;
}


bool Foam::cpm::cpmSolver::step()
{
    if (!functionsChecked_)
    {
        settings_.checkFunctions();
        functionsChecked_ = true;
    }

    diagnostics_.newStep();
    cpmDiagnostics::timings& time = diagnostics_.time();
    const scalar dt = runTime_.deltaTValue();
    vectorField& x = cloud_.positions();
    vectorField& U = cloud_.U();
    const labelField& kind = cloud_.kind();

    auto t0 = steady_clock::now();

    // 0. What the pressure source needs of x^n; walls to the new time
    if (domain_.valid())
    {
        pressure_.setOldDensity(cloud_.oldDensity());
    }
    else
    {
        pressure_.storeOldState(x, nbr_, weight_, mass_);
    }
    if (walls_.moving())
    {
        walls_.move(runTime_.value(), cloud_);
    }

    // 1. Predictor
    predictor(dt);
    const scalar tPredictor = lap(t0);

    // 2-4. Neighbours, density, free surface, operators at x*
    if (!syncOk(updateGeometry()))
    {
        return false;
    }
    t0 = steady_clock::now();

    // 5. Pressure Poisson equation
    const solverPerformance perf = pressure_.solve
    (
        x, kind, isFree_, nbr_, ops_, weight_, cloud_.rho(), dt, cloud_.a(),
        walls_.normals(), nFluid_, cloud_.p()
    );
    time.pressure = lap(t0);
    time.pressureAssembly = pressure_.assemblyTime();
    if (!perf.converged())
    {
        return diagnostics_.fail
        (
            "the pressure solver did not converge (" + perf.solverName()
          + ", final residual " + Foam::name(perf.finalResidual())
          + ", " + Foam::name(perf.nIterations()) + " iterations)",
            -1
        );
    }

    // 6. Corrector
    corrector(dt);

    // 7. Collision of pairs that came too close
    auto tModel = steady_clock::now();
    nCollided_ = collision_->apply(x, U, kind, nbr_, nFluid_, dt);
    time.collision =
        collision_->active() ? lap(tModel) : -1;

    // 8. Shifting against disorder
    maxShift_ = shifting_->apply
    (
        x, kind, isFree_, nbr_, nFluid_, maxFluidSpeed(), dt
    );
    time.shifting =
        shifting_->active() ? lap(tModel) : -1;
    time.update = tPredictor + lap(t0);

    label nFree = 0;
    for (label i = 0; i < nFluid_; ++i)
    {
        if (isFree_[i]) ++nFree;
    }
    // The writing since the last step's line
    time.output = cpmRunTime_ ? cpmRunTime_->takeOutputTime() : -1;
    if (domain_.valid())
    {
        diagnostics_.writeParallelStep
        (
            domain_(), ops_, pressure_.equation(), maxShift_
        );
        if (pressure_.nDropped())
        {
            Info<< "cpm parallel: " << pressure_.nDropped() << " pressure"
                << " matrix entries dropped (a ghost's row decided apart"
                << " from its owner's)" << nl;
        }
    }
    else
    {
        diagnostics_.writeStep
        (
            nFluid_, nFree, nIsolated_, ops_, pressure_.equation(),
            nCollided_, maxShift_
        );
    }

    // 9. Wall guard and trouble detection
    const bool ok = syncOk(checkState());

    if (domain_.valid())
    {
        // The step's whole velocity change, for the liquid state (the
        // particles change order before the function objects run)
        vectorField& aStep = cloud_.stepAcceleration();
        const label nOwn = nOwnedFluid();
        const scalar invDt = 1/dt;
        for (label i = 0; i < nOwn; ++i)
        {
            aStep[i] = (U[i] - U0_[i])*invDt;
        }
    }

    walls_.writeMovedOutline();
    if (nLimited_)
    {
        Info<< "cpm: " << nLimited_ << " fluid particles' pressure"
            << " correction capped at " << correctorLimit_/space_.L0
            << " L0 (largest asked for " << maxCorrection_/space_.L0
            << " L0)" << nl;
    }
    if (walls_.nReflected())
    {
        Info<< "cpm: " << walls_.nReflected()
            << " fluid particles reflected back through a wall face" << nl;
    }
    return ok;
}


// ************************************************************************* //
