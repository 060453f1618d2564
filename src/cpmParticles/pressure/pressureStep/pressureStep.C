/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "pressureStep.H"
#include "hypreSolver.H"
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::pressureStep::pressureStep(const cpmSettings& settings)
:
    settings_(settings),
    ppe_(settings.space(), settings.cpmDict()),
    source_(pressureSource::New(settings.cpmDict())),
    solver_(cpmLinearSolver::New("p", settings.pressureSolverDict())),
    fallback_(),
    domain_(nullptr),
    hypre_(nullptr),
    nDropped_(0),
    nFallbackSolves_(0),
    assemblyTime_(0)
{
    // Entry 'fallback' of solvers.p: a solver sub-dictionary, or a solver
    // name, or none
    const dictionary& pDict = settings.pressureSolverDict();
    if (pDict.isDict("fallback"))
    {
        fallback_ = cpmLinearSolver::New("p", pDict.subDict("fallback"));
    }
    else
    {
        const word fb(pDict.getOrDefault<word>("fallback", "direct"));
        if (fb != "none" && solver_->type() != fb)
        {
            dictionary d;
            d.add("solver", fb);
            fallback_ = cpmLinearSolver::New("p", d);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cpm::pressureStep::storeOldState
(
    const vectorField& x,
    const neighbourList& nbr,
    const densityWeight& weight,
    const scalar mass
)
{
    source_->storeOldDensity(x, nbr, weight, mass);
}


void Foam::cpm::pressureStep::setDomain(const cpmDomain& domain)
{
    hypre_ = dynamic_cast<hypreSolver*>(&solver_());
    if (!hypre_)
    {
        FatalIOErrorInFunction(settings_.pressureSolverDict())
            << "Entry 'solver' is " << solver_->type() << ", which solves on"
            << " one process; a parallel run needs solver hypre (e.g. method"
            << " GMRES; preconditioner BoomerAMG;)" << exit(FatalIOError);
    }
    domain_ = &domain;
    if (fallback_.valid())
    {
        Info<< "    pressure fallback solver " << fallback_->type()
            << ": not used in a parallel run" << nl;
        fallback_.clear();
    }
}


Foam::solverPerformance Foam::cpm::pressureStep::solveDistributed
(
    scalarField& p
)
{
    const cpmDomain& dom = *domain_;
    const UList<label>& particleOf = ppe_.particleOf();
    const label nRows = particleOf.size();

    ownedRows_.clear();
    for (label r = 0; r < nRows; ++r)
    {
        if (dom.owned(particleOf[r])) ownedRows_.append(r);
    }

    // Global numbers: this process's rows follow those of the lower ones
    labelList counts(Pstream::nProcs(), 0);
    counts[Pstream::myProcNo()] = ownedRows_.size();
    Pstream::gatherList(counts);
    Pstream::scatterList(counts);
    label ilower = 0;
    for (label proc = 0; proc < Pstream::myProcNo(); ++proc)
    {
        ilower += counts[proc];
    }

    globalOf_.setSize(p.size());
    globalOf_ = -1;
    forAll(ownedRows_, k)
    {
        globalOf_[particleOf[ownedRows_[k]]] = ilower + k;
    }
    dom.updateGhosts(globalOf_);

    globalOfRow_.resize(nRows);
    xRows_.resize(nRows);
    for (label r = 0; r < nRows; ++r)
    {
        globalOfRow_[r] = globalOf_[particleOf[r]];
        xRows_[r] = p[particleOf[r]];
    }

    // Entries of owned rows whose column is not a row of its owner
    const cpmSparseMatrix& A = ppe_.matrix();
    label nDropped = 0;
    for (const label r : ownedRows_)
    {
        for (label e = A.rowStart(r); e < A.rowStart(r + 1); ++e)
        {
            if (globalOfRow_[A.cols()[e]] < 0) ++nDropped;
        }
    }
    nDropped_ = returnReduce(nDropped, sumOp<label>());

    const solverPerformance perf = hypre_->solveDistributed
    (
        A, ownedRows_, globalOfRow_, ilower, xRows_, ppe_.source()
    );

    p = 0;
    for (const label r : ownedRows_)
    {
        p[particleOf[r]] = xRows_[r];
    }
    dom.updateGhosts(p);

    // The solve's own traffic, summed over the processes (the log)
    FixedList<label, 6> t(hypre_->traffic());
    for (label k = 2; k < 6; ++k) reduce(t[k], sumOp<label>());
    Info<< "cpm parallel: pressure by hypre: " << t[0] << " iterations, "
        << t[1] << " multigrid levels; a product with the matrix sends "
        << t[2] << " messages of " << t[3] << " values (finest level), "
        << t[4] << " / " << t[5] << " over the levels' A and P" << nl;

    return perf;
}


Foam::solverPerformance Foam::cpm::pressureStep::solve
(
    const vectorField& x,
    const UList<label>& kind,
    const boolList& isFree,
    const neighbourList& nbr,
    const taylorOperators& ops,
    const densityWeight& weight,
    const scalarField& rhoStar,
    const scalar dt,
    const vectorField& a,
    const vectorField& wallNormal,
    const label nFluid,
    scalarField& p
)
{
    const scalar rho0 = settings_.rho0();
    auto t0 = std::chrono::steady_clock::now();

    source_->source(rhoStar, rho0, dt, b_);
    ppe_.assemble
    (
        x, kind, isFree, nbr, ops, weight, b_, rho0, settings_.g(), a,
        wallNormal
    );
    assemblyTime_ = lap(t0);

    pOld_ = p;
    if (domain_)
    {
        solverPerformance perf = solveDistributed(p);
        perf.print(Info.masterStream(0));
        return perf;
    }
    solverPerformance perf = ppe_.solve(solver_(), p);
    perf.print(Info.masterStream(0));

    if (!perf.converged() && fallback_.valid())
    {
        // A rare ill-conditioned system (violent impacts): solve it again
        // from the same start with the fallback (direct) solver
        Info<< "cpm: " << perf.solverName() << " did not converge; solving"
            << " again with the fallback solver" << nl;
        p = pOld_;
        perf = ppe_.solve(fallback_(), p);
        perf.print(Info.masterStream(0));
        ++nFallbackSolves_;
    }

    return perf;
}


void Foam::cpm::pressureStep::writeInfo(Ostream& os) const
{
    os  << "pressure: " << solver_->type();
    if (fallback_.valid())
    {
        os  << " (fallback " << fallback_->type() << ")";
    }
    os  << " ("
        << settings_.pressureSolverDict().getOrDefault<word>
           ("preconditioner", "ILU0")
        << "), source " << source_->description().c_str()
        << ", wall particles implicit (generalised wall pressure, "
        << (
               ppe_.needsWallNormals()
             ? "fluid acceleration along the wall"
             : "wall acceleration (Adami)"
           )
        << ")" << nl;
}


// ************************************************************************* //
