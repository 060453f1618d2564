/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cpmDiagnostics.H"
#include "Time.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::cpmDiagnostics::cpmDiagnostics
(
    const cpmSettings& settings,
    const cpmCloudFields& cloud
)
:
    settings_(settings),
    cloud_(cloud),
    stepIndex_(0),
    maxAcc_(0),
    maxAccParticle_(-1),
    timings_(),
    trouble_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::cpm::cpmDiagnostics::fail(const string& what, const label i)
{
    OStringStream os;
    os  << what << " at time step " << stepIndex_
        << ", time " << settings_.time().timeName();
    if (i >= 0)
    {
        os  << ", particle " << i
            << " (" << (cloud_.kind()[i] == WALL ? "wall" : "fluid")
            << ", position " << cloud_.positions()[i]
            << ", U " << cloud_.U()[i] << ", p " << cloud_.p()[i] << ")";
    }
    trouble_ = os.str();
    return false;
}


bool Foam::cpm::cpmDiagnostics::checkFinite()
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
        return fail("non-finite position, velocity or pressure", bad);
    }
    return true;
}


bool Foam::cpm::cpmDiagnostics::checkSpeed
(
    const label nFluid,
    const scalar dt
)
{
    const vectorField& U = cloud_.U();
    label fast = -1;
    scalar uFast = 0;
    for (label i = 0; i < nFluid; ++i)
    {
        const scalar u = mag(U[i]);
        if (u > uFast) { uFast = u; fast = i; }
    }

    const scalar limit = settings_.speedLimit();
    if (uFast > limit)
    {
        return fail
        (
            "a fluid particle moves at " + Foam::name(uFast)
          + " m/s, above the speedLimit " + Foam::name(limit) + " m/s",
            fast
        );
    }
    const scalar L0 = settings_.L0();
    if (uFast*dt > L0)
    {
        return fail
        (
            "a fluid particle moves more than one spacing per time step"
            " (Courant number " + Foam::name(uFast*dt/L0) + ")",
            fast
        );
    }
    return true;
}


void Foam::cpm::cpmDiagnostics::accelerationPeak(const label nFluid)
{
    const vectorField& a = cloud_.a();
    const vector& g = settings_.g();
    maxAcc_ = 0;
    maxAccParticle_ = -1;
    for (label i = 0; i < nFluid; ++i)
    {
        const scalar ai = magSqr(a[i] - g);
        if (ai > maxAcc_) { maxAcc_ = ai; maxAccParticle_ = i; }
    }
    maxAcc_ = Foam::sqrt(maxAcc_);
}


void Foam::cpm::cpmDiagnostics::writeStep
(
    const label nFluid,
    const label nFree,
    const label nIsolated,
    const taylorOperators& ops,
    const pressureEquation& ppe,
    const label nCollided,
    const scalar maxShift
) const
{
    const vector& g = settings_.g();

    Info<< "cpm: fluid " << nFluid << ", wall " << cloud_.size() - nFluid
        << ", free surface " << nFree << ", isolated " << nIsolated
        << ", operator fallbacks "
        << ops.count(taylorOperators::REDUCED) << " reduced "
        << ops.count(taylorOperators::FIRST) << " first-order "
        << ops.count(taylorOperators::NONE) << " none"
        << " (+" << ops.nSurfaceFirstOrder() << " surface linear)"
        << ", PPE rows " << ppe.nFluidRows() << " fluid "
        << ppe.nWallRows() << " wall";
    if (ppe.nPinned())
    {
        Info<< " (" << ppe.nPinned() << " shut-in blocks pinned)";
    }
    Info<< ", collisions " << nCollided
        << ", max shift " << maxShift/settings_.L0() << " L0"
        << ", max |a - g| ";
    if (mag(g) > 0)
    {
        Info<< maxAcc_/mag(g) << " g";
    }
    else
    {
        Info<< maxAcc_ << " m/s^2";
    }
    Info<< " (particle " << maxAccParticle_ << ")" << nl;
    writeTimings();
}


void Foam::cpm::cpmDiagnostics::writeTimings() const
{
    Info<< "Timing [s]: neighbours " << timings_.neighbours
        << " operators " << timings_.operators
        << " freeSurface " << timings_.freeSurface
        << " pressure " << timings_.pressure
        << " (assembly " << timings_.pressureAssembly << ")"
        << " update " << timings_.update;
    // The optional models active in this run, each its share of update
    const std::pair<const char*, scalar> models[] =
    {
        {"viscosity", timings_.viscosity},
        {"wallFriction", timings_.wallFriction},
        {"collision", timings_.collision},
        {"shifting", timings_.shifting}
    };
    bool first = true;
    for (const auto& m : models)
    {
        if (m.second < 0) continue;
        Info<< (first ? " (" : " ") << m.first << ' ' << m.second;
        first = false;
    }
    Info<< (first ? "" : ")");
    if (timings_.output >= 0)
    {
        Info<< " output " << timings_.output;
    }
    Info<< nl;
}


void Foam::cpm::cpmDiagnostics::writeParallelStep
(
    const cpmDomain& domain,
    const taylorOperators& ops,
    const pressureEquation& ppe,
    const scalar maxShift
) const
{
    // Counts over the owned particles of every process
    const label nOwnF = domain.nOwnFluid();
    const label w0 = nOwnF + domain.nGhostFluid();
    const labelField& fs = cloud_.freeSurface();
    const UList<label>& rowOf = ppe.rowOf();
    FixedList<label, 9> c(Zero);
    c[0] = nOwnF;
    c[1] = domain.nOwnWall();
    for (label i = 0; i < nOwnF; ++i)
    {
        if (fs[i]) ++c[2];
        const label st = ops.stencil(i);
        if (st == taylorOperators::NONE) ++c[3];
        if (st == taylorOperators::REDUCED) ++c[4];
        if (st == taylorOperators::FIRST) ++c[5];
        if (rowOf[i] >= 0) ++c[6];
    }
    for (label w = 0; w < domain.nOwnWall(); ++w)
    {
        if (rowOf[w0 + w] >= 0) ++c[7];
    }
    c[8] = domain.nArrived();
    FixedList<label, 9> sum(c);
    forAll(sum, k) reduce(sum[k], sumOp<label>());
    label nMin = nOwnF, nMax = nOwnF, nGhost = domain.nGhostFluid();
    reduce(nMin, minOp<label>());
    reduce(nMax, maxOp<label>());
    reduce(nGhost, sumOp<label>());

    // The largest acceleration and where
    scalar acc = maxAcc_;
    reduce(acc, maxOp<scalar>());
    label where = (maxAcc_ == acc) ? Pstream::myProcNo() : Pstream::nProcs();
    reduce(where, minOp<label>());
    label particle = (where == Pstream::myProcNo()) ? maxAccParticle_ : -1;
    reduce(particle, maxOp<label>());
    scalar shift = maxShift;
    reduce(shift, maxOp<scalar>());

    const vector& g = settings_.g();
    Info<< "cpm: fluid " << sum[0] << ", wall " << sum[1]
        << ", free surface " << sum[2] << ", isolated " << sum[3]
        << ", operator fallbacks " << sum[4] << " reduced " << sum[5]
        << " first-order, PPE rows " << sum[6] << " fluid " << sum[7]
        << " wall, max shift " << shift/settings_.L0() << " L0"
        << " (ghosts included), max |a - g| ";
    if (mag(g) > 0)
    {
        Info<< acc/mag(g) << " g";
    }
    else
    {
        Info<< acc << " m/s^2";
    }
    Info<< " (processor " << where << " particle " << particle << ")" << nl
        << "cpm parallel: fluid per process " << nMin << "-" << nMax
        << ", ghost fluid " << nGhost << ", migrated " << sum[8];
    // The exchanges since the last line (the last step's migration and
    // ghosts, this step's ghost updates), summed over the processes
    FixedList<scalar, 4> traffic(domain.takeTraffic());
    forAll(traffic, k) reduce(traffic[k], sumOp<scalar>());
    Info<< ", sent " << label(traffic[0]) << " messages: "
        << label(traffic[1]) << " particles + " << label(traffic[2])
        << " values = " << traffic[3]/1e6 << " MB" << nl;
    writeTimings();
}


// ************************************************************************* //
