/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.
\*---------------------------------------------------------------------------*/

#include "cpmDomain.H"
#include "Time.H"
#include "PstreamBuffers.H"
#include "PstreamReduceOps.H"
#include "IOdictionary.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- Particles in transit: the seven fields of the cloud and the three it
//  carries for parallel runs
struct records
{
    DynamicList<vector> x, U, a, aStep, visc;
    DynamicList<scalar> p, rho, rhoN;
    DynamicList<label> kind, fs;

    label size() const { return x.size(); }

    void add(const cpm::cpmCloudFields& c, const label i)
    {
        x.append(c.positions()[i]);
        U.append(c.U()[i]);
        a.append(c.a()[i]);
        aStep.append(c.stepAcceleration()[i]);
        visc.append(c.viscousTerm()[i]);
        p.append(c.p()[i]);
        rho.append(c.rho()[i]);
        rhoN.append(c.oldDensity()[i]);
        kind.append(c.kind()[i]);
        fs.append(c.freeSurface()[i]);
    }

    void add(const records& r, const label i)
    {
        x.append(r.x[i]);
        U.append(r.U[i]);
        a.append(r.a[i]);
        aStep.append(r.aStep[i]);
        visc.append(r.visc[i]);
        p.append(r.p[i]);
        rho.append(r.rho[i]);
        rhoN.append(r.rhoN[i]);
        kind.append(r.kind[i]);
        fs.append(r.fs[i]);
    }

    void addAll(const records& r)
    {
        for (label i = 0; i < r.size(); ++i) add(r, i);
    }

    void write(Ostream& os) const
    {
        os << x << U << a << aStep << visc << p << rho << rhoN << kind << fs;
    }

    void read(Istream& is)
    {
        List<vector> lx, lU, la, ls, lv;
        List<scalar> lp, lrho, lrn;
        List<label> lk, lf;
        is >> lx >> lU >> la >> ls >> lv >> lp >> lrho >> lrn >> lk >> lf;
        visc.transfer(lv);
        rhoN.transfer(lrn);
        x.transfer(lx);
        U.transfer(lU);
        a.transfer(la);
        aStep.transfer(ls);
        p.transfer(lp);
        rho.transfer(lrho);
        kind.transfer(lk);
        fs.transfer(lf);
    }

    //- Replace the cloud's fields by these
    void copyTo(cpm::cpmCloudFields& c) const
    {
        const label n = size();
        c.setSize(n);
        for (label i = 0; i < n; ++i)
        {
            c.positions()[i] = x[i];
            c.U()[i] = U[i];
            c.a()[i] = a[i];
            c.stepAcceleration()[i] = aStep[i];
            c.viscousTerm()[i] = visc[i];
            c.p()[i] = p[i];
            c.rho()[i] = rho[i];
            c.oldDensity()[i] = rhoN[i];
            c.kind()[i] = kind[i];
            c.freeSurface()[i] = fs[i];
        }
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::cpm::cpmDomain::recut(const UList<point>& xTank)
{
    List<pointField> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = xTank;
    Pstream::gatherList(all);
    if (Pstream::master())
    {
        label n = 0;
        forAll(all, proc) n += all[proc].size();
        pointField x(n);
        n = 0;
        forAll(all, proc)
        {
            for (const point& p : all[proc]) x[n++] = p;
        }
        decomp_.cut(x);
    }
    FixedList<scalarList, 3> cuts(decomp_.cuts());
    Pstream::scatter(cuts);
    decomp_.setCuts(cuts);
}


Foam::label Foam::cpm::cpmDomain::sendToOwners
(
    cpmCloudFields& cloud,
    label& nFluid,
    const septernion& T,
    const bool withWalls
)
{
    // Fluid and walls of a cloud [fluid (nFluid) | walls] to their owners
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const vectorField& x = cloud.positions();

    records keepFluid, keepWall;
    List<records> out(nProcs);
    forAll(x, i)
    {
        if (i >= nFluid && !withWalls)
        {
            keepWall.add(cloud, i);
            continue;
        }
        const label o = decomp_.owner(T.invTransformPoint(x[i]));
        if (o == me)
        {
            (i < nFluid ? keepFluid : keepWall).add(cloud, i);
        }
        else
        {
            out[o].add(cloud, i);
        }
    }

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == me) continue;
        UOPstream os(proc, pBufs);
        out[proc].write(os);
        count(out[proc].size(), 0);
    }
    pBufs.finishedSends();

    const label nStayed = keepFluid.size();
    records all;
    all.addAll(keepFluid);
    List<records> in(nProcs);
    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == me) continue;
        UIPstream is(proc, pBufs);
        in[proc].read(is);
        for (label k = 0; k < in[proc].size(); ++k)
        {
            if (in[proc].kind[k] == FLUID) all.add(in[proc], k);
        }
    }
    nFluid = all.size();
    all.addAll(keepWall);
    for (label proc = 0; proc < nProcs; ++proc)
    {
        for (label k = 0; k < in[proc].size(); ++k)
        {
            if (in[proc].kind[k] != FLUID) all.add(in[proc], k);
        }
    }
    all.copyTo(cloud);
    return nStayed;
}


void Foam::cpm::cpmDomain::addGhosts
(
    cpmCloudFields& cloud,
    label& nFluid,
    const septernion& T,
    const bool wallsOnly
)
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const vectorField& x = cloud.positions();
    const label nOwnF = nFluid;
    const label nOwnW = cloud.size() - nFluid;

    // Fluid within the halo of each other box
    List<DynamicList<label>> fluidSend(nProcs);
    if (!wallsOnly)
    {
        for (label i = 0; i < nOwnF; ++i)
        {
            const point xt(T.invTransformPoint(x[i]));
            for (label proc = 0; proc < nProcs; ++proc)
            {
                if (proc != me && decomp_.distance(xt, proc) < halo_)
                {
                    fluidSend[proc].append(i);
                }
            }
        }
    }

    PstreamBuffers pBufs(Pstream::commsTypes::nonBlocking);
    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == me) continue;
        records r;
        for (const label i : fluidSend[proc]) r.add(cloud, i);
        for (const label w : wallSend_[proc]) r.add(cloud, nOwnF + w);
        UOPstream os(proc, pBufs);
        os << fluidSend[proc].size();
        r.write(os);
        count(r.size(), 0);
    }
    pBufs.finishedSends();

    List<records> in(nProcs);
    labelList nInFluid(nProcs, 0);
    for (label proc = 0; proc < nProcs; ++proc)
    {
        if (proc == me) continue;
        UIPstream is(proc, pBufs);
        is >> nInFluid[proc];
        in[proc].read(is);
    }

    records all;
    for (label i = 0; i < nOwnF; ++i) all.add(cloud, i);
    for (label proc = 0; proc < nProcs; ++proc)
    {
        for (label k = 0; k < nInFluid[proc]; ++k) all.add(in[proc], k);
    }
    const label nGhostF = all.size() - nOwnF;
    for (label w = 0; w < nOwnW; ++w) all.add(cloud, nOwnF + w);
    for (label proc = 0; proc < nProcs; ++proc)
    {
        for (label k = nInFluid[proc]; k < in[proc].size(); ++k)
        {
            all.add(in[proc], k);
        }
    }
    all.copyTo(cloud);

    nOwnFluid_ = nOwnF;
    nGhostFluid_ = nGhostF;
    nOwnWall_ = nOwnW;
    nGhostWall_ = cloud.size() - nOwnF - nGhostF - nOwnW;
    nRecvFluid_ = nInFluid;
    nRecvWall_.setSize(nProcs);
    sendMap_.setSize(nProcs);
    for (label proc = 0; proc < nProcs; ++proc)
    {
        nRecvWall_[proc] = in[proc].size() - nInFluid[proc];
        DynamicList<label>& m = sendMap_[proc];
        m.clear();
        m.append(fluidSend[proc]);
        for (const label w : wallSend_[proc])
        {
            m.append(nOwnF + nGhostF + w);
        }
    }
    nFluid = nOwnF + nGhostF;
    cloud.setOwnership(nOwnFluid_, nGhostFluid_, nOwnWall_, &decomp_);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::cpmDomain::cpmDomain
(
    const Time& runTime,
    const spaceInfo& space,
    const scalar L0,
    const scalar re
)
:
    dict_
    (
        IOobject
        (
            "decomposeParDict",
            runTime.system(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    ),
    decomp_(dict_, space),
    halo_(4*re + L0),
    maxImbalance_(0.2),
    nOwnFluid_(0),
    nGhostFluid_(0),
    nOwnWall_(0),
    nGhostWall_(0),
    wallSend_(Pstream::nProcs()),
    sendMap_(Pstream::nProcs()),
    nRecvFluid_(Pstream::nProcs(), 0),
    nRecvWall_(Pstream::nProcs(), 0),
    nArrived_(0),
    nLeft_(0),
    nRebalanced_(0),
    nMessages_(0),
    nParticlesSent_(0),
    nValuesSent_(0),
    bytesSent_(0)
{
    const IOdictionary& dict = dict_;
    if (decomp_.nDomains() != Pstream::nProcs())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'numberOfSubdomains' is " << decomp_.nDomains()
            << " but the run has " << Pstream::nProcs() << " processes"
            << " (mpirun -np " << decomp_.nDomains() << ")"
            << exit(FatalIOError);
    }
    const scalar hByL0 = dict.getOrDefault<scalar>("haloWidth", halo_/L0);
    if (hByL0 < re/L0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'haloWidth' is " << hByL0 << ": expected at least"
            << " the influence radius, " << re/L0 << " L0"
            << exit(FatalIOError);
    }
    halo_ = hByL0*L0;
    maxImbalance_ = dict.getOrDefault<scalar>("maxImbalance", maxImbalance_);
    if (maxImbalance_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'maxImbalance' is " << maxImbalance_ << ": expected a"
            << " positive fraction" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cpm::cpmDomain::count
(
    const label nParticles,
    const label nValues,
    const label valueBytes
) const
{
    if (nParticles + nValues > 0) ++nMessages_;
    nParticlesSent_ += nParticles;
    nValuesSent_ += nValues;
    bytesSent_ += scalar(nParticles)*particleBytes + scalar(nValues)*valueBytes;
}


Foam::FixedList<Foam::scalar, 4> Foam::cpm::cpmDomain::takeTraffic() const
{
    FixedList<scalar, 4> t
    ({
        scalar(nMessages_), scalar(nParticlesSent_), scalar(nValuesSent_),
        bytesSent_
    });
    nMessages_ = nParticlesSent_ = nValuesSent_ = 0;
    bytesSent_ = 0;
    return t;
}


bool Foam::cpm::cpmDomain::active()
{
    return Pstream::parRun();
}


void Foam::cpm::cpmDomain::distribute
(
    cpmCloudFields& cloud,
    label& nFluid,
    const septernion& T,
    const bool holdsAll
)
{
    const label me = Pstream::myProcNo();
    const vectorField& x = cloud.positions();

    // The cuts from the fluid held (once if every process holds it all)
    {
        pointField xt;
        if (!holdsAll || Pstream::master())
        {
            xt.setSize(nFluid);
            for (label i = 0; i < nFluid; ++i)
            {
                xt[i] = T.invTransformPoint(x[i]);
            }
        }
        recut(xt);
    }

    if (holdsAll)
    {
        records own;
        label nF = 0;
        forAll(x, i)
        {
            if (i == nFluid) nF = own.size();
            if (decomp_.owner(T.invTransformPoint(x[i])) == me)
            {
                own.add(cloud, i);
            }
        }
        if (nFluid == x.size()) nF = own.size();
        own.copyTo(cloud);
        nFluid = nF;
    }
    else
    {
        sendToOwners(cloud, nFluid, T, true);
    }

    // The owned walls in each other box's halo: fixed from now on
    const label nProcs = Pstream::nProcs();
    const label nW = cloud.size() - nFluid;
    for (label proc = 0; proc < nProcs; ++proc)
    {
        DynamicList<label> s;
        if (proc != me)
        {
            for (label w = 0; w < nW; ++w)
            {
                const point xt(T.invTransformPoint(x[nFluid + w]));
                if (decomp_.distance(xt, proc) < halo_) s.append(w);
            }
        }
        wallSend_[proc].transfer(s);
    }

    addGhosts(cloud, nFluid, T, true);
}


void Foam::cpm::cpmDomain::expand
(
    cpmCloudFields& cloud,
    label& nFluid,
    const septernion& T
)
{
    // Migration: the fluid that left the box goes to its owner (the walls
    // stay, in their order: their boxes move with the tank)
    const label nHeld = nFluid;
    const label nStayed = sendToOwners(cloud, nFluid, T, false);
    nLeft_ = nHeld - nStayed;
    nArrived_ = nFluid - nStayed;

    addGhosts(cloud, nFluid, T, false);
}


void Foam::cpm::cpmDomain::strip(cpmCloudFields& cloud, label& nFluid)
{
    records own;
    for (label i = 0; i < nOwnFluid_; ++i) own.add(cloud, i);
    const label w0 = nOwnFluid_ + nGhostFluid_;
    for (label w = 0; w < nOwnWall_; ++w) own.add(cloud, w0 + w);
    own.copyTo(cloud);
    nFluid = nOwnFluid_;
    nGhostFluid_ = 0;
    nGhostWall_ = 0;
    cloud.setOwnership(nOwnFluid_, 0, nOwnWall_, &decomp_);
}


bool Foam::cpm::cpmDomain::imbalanced(scalar& ratio) const
{
    label nMax = nOwnFluid_;
    label nSum = nOwnFluid_;
    reduce(nMax, maxOp<label>());
    reduce(nSum, sumOp<label>());
    const scalar mean = scalar(nSum)/Pstream::nProcs();
    ratio = (mean > 0) ? nMax/mean : 1;
    return ratio - 1 > maxImbalance_;
}


void Foam::cpm::cpmDomain::writeInfo(Ostream& os) const
{
    decomp_.writeInfo(os);
    os  << "    parallel: " << Pstream::nProcs() << " processes (Pstream),"
        << " halo " << halo_ << " m, re-cut when the largest share of the"
        << " fluid exceeds the mean by " << maxImbalance_ << nl;
}


void Foam::cpm::prepareProcessorCase(const argList& args)
{
    const fileName procDir(args.path());
    const fileName caseDir(args.rootPath()/args.globalCaseName());
    if (!isDir(procDir))
    {
        mkDir(procDir);
    }

    // The latest numbered time folder of the case with a cloud
    auto latestCloud = [](const fileName& dir)
    {
        word latest;
        scalar tMax = -GREAT;
        for (const fileName& d : readDir(dir, fileName::DIRECTORY))
        {
            scalar v;
            if
            (
                readScalar(d, v) && v > tMax
             && isFile(dir/d/"lagrangian"/cpmCloudFields::defaultCloudName
                      /"positions")
            )
            {
                tMax = v;
                latest = d;
            }
        }
        return latest;
    };

    bool hasTime = false;
    for (const fileName& d : readDir(procDir, fileName::DIRECTORY))
    {
        scalar v;
        if (readScalar(d, v)) hasTime = true;
    }
    if (hasTime)
    {
        return;
    }
    const word latest(latestCloud(caseDir));
    if (latest.empty())
    {
        return;
    }

    mkDir(procDir/latest);
    if (isDir(caseDir/latest/"uniform"))
    {
        cp(caseDir/latest/"uniform", procDir/latest);
    }
    if (Pstream::master())
    {
        mkDir(procDir/latest/"lagrangian");
        cp
        (
            caseDir/latest/"lagrangian"/cpmCloudFields::defaultCloudName,
            procDir/latest/"lagrangian"
        );
        Info<< "Parallel start from the case's latest time " << latest
            << ": its cloud is distributed from processor0" << nl;
    }
}


// ************************************************************************* //
