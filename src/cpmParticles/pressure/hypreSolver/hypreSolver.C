/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "hypreSolver.H"
#include "cpmVectorOps.H"
#include "addToRunTimeSelectionTable.H"

#include <mpi.h>
#include "HYPRE.h"
#include "HYPRE_IJ_mv.h"
#include "HYPRE_parcsr_ls.h"
#include "_hypre_parcsr_ls.h"
#include <cstdlib>
#include "PstreamReduceOps.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
    defineTypeNameAndDebug(hypreSolver, 0);
    addToRunTimeSelectionTable(cpmLinearSolver, hypreSolver, dictionary);
}
}

const Foam::Enum<Foam::cpm::hypreSolver::methodType>
Foam::cpm::hypreSolver::methodNames
({
    { methodType::FlexGMRES, "FlexGMRES" },
    { methodType::GMRES, "GMRES" },
    { methodType::BiCGSTAB, "BiCGSTAB" },
    { methodType::BoomerAMG, "BoomerAMG" },
});

const Foam::Enum<Foam::cpm::hypreSolver::coarseningType>
Foam::cpm::hypreSolver::coarseningNames
({
    { coarseningType::HMIS, "HMIS" },
    { coarseningType::PMIS, "PMIS" },
    { coarseningType::Falgout, "Falgout" },
});

const Foam::Enum<Foam::cpm::hypreSolver::interpolationType>
Foam::cpm::hypreSolver::interpolationNames
({
    { interpolationType::extendedI, "extendedI" },
    { interpolationType::classical, "classical" },
});

const Foam::Enum<Foam::cpm::hypreSolver::relaxationType>
Foam::cpm::hypreSolver::relaxationNames
({
    { relaxationType::l1GaussSeidel, "l1GaussSeidel" },
    { relaxationType::symmetricGaussSeidel, "symmetricGaussSeidel" },
    { relaxationType::l1Jacobi, "l1Jacobi" },
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- hypre's Krylov methods have the same calls under different names
struct krylovCalls
{
    HYPRE_Int (*create)(MPI_Comm, HYPRE_Solver*);
    HYPRE_Int (*setKDim)(HYPRE_Solver, HYPRE_Int);
    HYPRE_Int (*setTol)(HYPRE_Solver, HYPRE_Real);
    HYPRE_Int (*setAbsoluteTol)(HYPRE_Solver, HYPRE_Real);
    HYPRE_Int (*setMaxIter)(HYPRE_Solver, HYPRE_Int);
    HYPRE_Int (*setPrintLevel)(HYPRE_Solver, HYPRE_Int);
    HYPRE_Int (*setPrecond)
    (
        HYPRE_Solver, HYPRE_PtrToParSolverFcn, HYPRE_PtrToParSolverFcn,
        HYPRE_Solver
    );
    HYPRE_Int (*setup)
    (
        HYPRE_Solver, HYPRE_ParCSRMatrix, HYPRE_ParVector, HYPRE_ParVector
    );
    HYPRE_Int (*solve)
    (
        HYPRE_Solver, HYPRE_ParCSRMatrix, HYPRE_ParVector, HYPRE_ParVector
    );
    HYPRE_Int (*getNumIterations)(HYPRE_Solver, HYPRE_Int*);
    HYPRE_Int (*destroy)(HYPRE_Solver);
};

const krylovCalls& krylovOf(const Foam::cpm::hypreSolver::methodType m)
{
    static const krylovCalls flexGMRES
    {
        HYPRE_ParCSRFlexGMRESCreate, HYPRE_FlexGMRESSetKDim,
        HYPRE_FlexGMRESSetTol, HYPRE_FlexGMRESSetAbsoluteTol,
        HYPRE_FlexGMRESSetMaxIter, HYPRE_FlexGMRESSetPrintLevel,
        HYPRE_ParCSRFlexGMRESSetPrecond, HYPRE_ParCSRFlexGMRESSetup,
        HYPRE_ParCSRFlexGMRESSolve, HYPRE_FlexGMRESGetNumIterations,
        HYPRE_ParCSRFlexGMRESDestroy
    };
    static const krylovCalls gmres
    {
        HYPRE_ParCSRGMRESCreate, HYPRE_GMRESSetKDim, HYPRE_GMRESSetTol,
        HYPRE_GMRESSetAbsoluteTol, HYPRE_GMRESSetMaxIter,
        HYPRE_GMRESSetPrintLevel, HYPRE_ParCSRGMRESSetPrecond,
        HYPRE_ParCSRGMRESSetup, HYPRE_ParCSRGMRESSolve,
        HYPRE_GMRESGetNumIterations, HYPRE_ParCSRGMRESDestroy
    };
    static const krylovCalls biCGSTAB
    {
        HYPRE_ParCSRBiCGSTABCreate, nullptr, HYPRE_BiCGSTABSetTol,
        HYPRE_BiCGSTABSetAbsoluteTol, HYPRE_BiCGSTABSetMaxIter,
        HYPRE_BiCGSTABSetPrintLevel, HYPRE_ParCSRBiCGSTABSetPrecond,
        HYPRE_ParCSRBiCGSTABSetup, HYPRE_ParCSRBiCGSTABSolve,
        HYPRE_BiCGSTABGetNumIterations, HYPRE_ParCSRBiCGSTABDestroy
    };
    switch (m)
    {
        case Foam::cpm::hypreSolver::methodType::FlexGMRES: return flexGMRES;
        case Foam::cpm::hypreSolver::methodType::BiCGSTAB: return biCGSTAB;
        default: return gmres;
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::cpm::hypreSolver::initialise()
{
    static bool done = false;
    if (done)
    {
        return;
    }
    int flag = 0;
    MPI_Initialized(&flag);
    if (!flag)
    {
        // A serial run: one process. A parallel OpenFOAM run has MPI up
        // before any solver is built
        int provided = 0;
        MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
        std::atexit
        (
            []()
            {
                int finalised = 0;
                MPI_Finalized(&finalised);
                if (!finalised)
                {
                    MPI_Finalize();
                }
            }
        );
    }
    HYPRE_Init();
    done = true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::hypreSolver::hypreSolver
(
    const word& fieldName,
    const dictionary& dict
)
:
    cpmLinearSolver(fieldName, dict),
    method_(readChoice(methodNames, dict, "method", methodType::GMRES)),
    amgPreconditioner_(true),
    nKrylov_(dict.getOrDefault<label>("nKrylov", 30)),
    coarsening_
    (
        label(readChoice
        (
            coarseningNames, dict, "coarsening", coarseningType::PMIS
        ))
    ),
    interpolation_
    (
        label(readChoice
        (
            interpolationNames, dict, "interpolation",
            interpolationType::extendedI
        ))
    ),
    relaxation_
    (
        label(readChoice
        (
            relaxationNames, dict, "relaxation",
            relaxationType::l1GaussSeidel
        ))
    ),
    strongThreshold_(dict.getOrDefault<scalar>("strongThreshold", 0.7)),
    aggressiveLevels_(dict.getOrDefault<label>("aggressiveLevels", 1)),
    traffic_(Zero)
{
    const word pc(dict.getOrDefault<word>("preconditioner", "BoomerAMG"));
    if (pc != "BoomerAMG" && pc != "none")
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'preconditioner' is '" << pc << "' for solver hypre:"
            << " expected BoomerAMG or none" << exit(FatalIOError);
    }
    amgPreconditioner_ = (pc == "BoomerAMG");

    if
    (
        nKrylov_ < 1
     || !(strongThreshold_ > 0 && strongThreshold_ < 1)
     || aggressiveLevels_ < 0
    )
    {
        FatalIOErrorInFunction(dict)
            << "Solver hypre: entries 'nKrylov' " << nKrylov_
            << ", 'strongThreshold' " << strongThreshold_
            << ", 'aggressiveLevels' " << aggressiveLevels_
            << ": expected nKrylov >= 1, 0 < strongThreshold < 1 and"
            << " aggressiveLevels >= 0" << exit(FatalIOError);
    }
    if (minIter_ != 0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'minIter' is " << minIter_ << ": solver hypre does not"
            << " support a minimum number of iterations (expected 0)"
            << exit(FatalIOError);
    }

    initialise();
}


Foam::label Foam::cpm::hypreSolver::runHypre
(
    const bool distributed,
    const label ilower,
    const label iupper,
    const UList<int>& cols,
    const scalar target,
    UList<scalar>& x,
    scalar& res2
)
{
    static_assert(sizeof(HYPRE_BigInt) == sizeof(label), "label size");
    static_assert(sizeof(HYPRE_Real) == sizeof(scalar), "scalar size");

    const MPI_Comm comm = distributed ? MPI_COMM_WORLD : MPI_COMM_SELF;
    const label n = iupper - ilower + 1;
    HYPRE_IJMatrix Aij;
    HYPRE_IJMatrixCreate(comm, ilower, iupper, ilower, iupper, &Aij);
    HYPRE_IJMatrixSetObjectType(Aij, HYPRE_PARCSR);
    HYPRE_IJMatrixSetRowSizes(Aij, rowSizes_.cdata());
    HYPRE_IJMatrixInitialize(Aij);
    HYPRE_IJMatrixSetValues
    (
        Aij, n, rowSizes_.data(), rows_.cdata(), cols.cdata(),
        vals_.cdata()
    );
    HYPRE_IJMatrixAssemble(Aij);
    HYPRE_ParCSRMatrix parA;
    HYPRE_IJMatrixGetObject(Aij, reinterpret_cast<void**>(&parA));

    HYPRE_IJVector bij, xij;
    HYPRE_IJVectorCreate(comm, ilower, iupper, &bij);
    HYPRE_IJVectorSetObjectType(bij, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(bij);
    HYPRE_IJVectorSetValues(bij, n, rows_.cdata(), bSigned_.cdata());
    HYPRE_IJVectorAssemble(bij);
    HYPRE_IJVectorCreate(comm, ilower, iupper, &xij);
    HYPRE_IJVectorSetObjectType(xij, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(xij);
    HYPRE_IJVectorSetValues(xij, n, rows_.cdata(), x.cdata());
    HYPRE_IJVectorAssemble(xij);
    HYPRE_ParVector parB, parX;
    HYPRE_IJVectorGetObject(bij, reinterpret_cast<void**>(&parB));
    HYPRE_IJVectorGetObject(xij, reinterpret_cast<void**>(&parX));

    HYPRE_Solver amg = nullptr;
    const bool useAMG =
        amgPreconditioner_ || method_ == methodType::BoomerAMG;
    if (useAMG)
    {
        HYPRE_BoomerAMGCreate(&amg);
        HYPRE_BoomerAMGSetCoarsenType(amg, coarsening_);
        HYPRE_BoomerAMGSetInterpType(amg, interpolation_);
        HYPRE_BoomerAMGSetRelaxType(amg, relaxation_);
        HYPRE_BoomerAMGSetStrongThreshold(amg, strongThreshold_);
        HYPRE_BoomerAMGSetAggNumLevels(amg, aggressiveLevels_);
        HYPRE_BoomerAMGSetNumSweeps(amg, 1);
        HYPRE_BoomerAMGSetPrintLevel(amg, 0);
        if (method_ == methodType::BoomerAMG)
        {
            HYPRE_BoomerAMGSetTol(amg, target);
            HYPRE_BoomerAMGSetMaxIter(amg, maxIter_);
        }
        else
        {
            HYPRE_BoomerAMGSetTol(amg, 0);
            HYPRE_BoomerAMGSetMaxIter(amg, 1);
        }
    }

    HYPRE_Int nIter = 0;
    if (method_ == methodType::BoomerAMG)
    {
        HYPRE_BoomerAMGSetup(amg, parA, parB, parX);
        HYPRE_BoomerAMGSolve(amg, parA, parB, parX);
        HYPRE_BoomerAMGGetNumIterations(amg, &nIter);
    }
    else
    {
        const krylovCalls& k = krylovOf(method_);
        HYPRE_Solver krylov = nullptr;
        k.create(comm, &krylov);
        if (k.setKDim)
        {
            k.setKDim(krylov, nKrylov_);
        }
        k.setTol(krylov, target);
        k.setAbsoluteTol(krylov, 0);
        k.setMaxIter(krylov, maxIter_);
        k.setPrintLevel(krylov, 0);
        if (useAMG)
        {
            k.setPrecond
            (
                krylov, HYPRE_BoomerAMGSolve, HYPRE_BoomerAMGSetup, amg
            );
        }
        k.setup(krylov, parA, parB, parX);
        k.solve(krylov, parA, parB, parX);
        k.getNumIterations(krylov, &nIter);
        k.destroy(krylov);
    }
    // Not converging is an error code of hypre's; judged below instead
    HYPRE_ClearAllErrors();

    if (distributed)
    {
        // The halo of a matrix-vector product, finest level and summed
        // over the multigrid levels' A and P (docs/parallel.md's model)
        auto halo = [](hypre_ParCSRMatrix* M, label& msgs, label& vals)
        {
            if (!M) return;
            if (!hypre_ParCSRMatrixCommPkg(M))
            {
                hypre_MatvecCommPkgCreate(M);
            }
            hypre_ParCSRCommPkg* pkg = hypre_ParCSRMatrixCommPkg(M);
            const HYPRE_Int ns = hypre_ParCSRCommPkgNumSends(pkg);
            msgs += ns;
            vals += hypre_ParCSRCommPkgSendMapStart(pkg, ns);
        };
        traffic_ = Zero;
        traffic_[0] = nIter;
        halo
        (
            reinterpret_cast<hypre_ParCSRMatrix*>(parA),
            traffic_[2], traffic_[3]
        );
        if (amg)
        {
            hypre_ParAMGData* d = reinterpret_cast<hypre_ParAMGData*>(amg);
            const label nLevels = hypre_ParAMGDataNumLevels(d);
            traffic_[1] = nLevels;
            for (label l = 0; l < nLevels; ++l)
            {
                halo(hypre_ParAMGDataAArray(d)[l], traffic_[4], traffic_[5]);
                if (l < nLevels - 1)
                {
                    halo
                    (
                        hypre_ParAMGDataPArray(d)[l],
                        traffic_[4], traffic_[5]
                    );
                }
            }
        }
    }

    HYPRE_IJVectorGetValues(xij, n, rows_.cdata(), x.data());

    // ||b - A x|| by hypre, over the processes of comm
    if (distributed)
    {
    HYPRE_IJVector rij;
    HYPRE_IJVectorCreate(comm, ilower, iupper, &rij);
    HYPRE_IJVectorSetObjectType(rij, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(rij);
    HYPRE_IJVectorSetValues(rij, n, rows_.cdata(), bSigned_.cdata());
    HYPRE_IJVectorAssemble(rij);
    HYPRE_ParVector parR;
    HYPRE_IJVectorGetObject(rij, reinterpret_cast<void**>(&parR));
    HYPRE_ParCSRMatrixMatvec(-1.0, parA, parX, 1.0, parR);
    HYPRE_Real rr = 0;
    HYPRE_ParVectorInnerProd(parR, parR, &rr);
    res2 = rr;
    HYPRE_IJVectorDestroy(rij);
    }

    if (amg)
    {
        HYPRE_BoomerAMGDestroy(amg);
    }
    HYPRE_IJVectorDestroy(xij);
    HYPRE_IJVectorDestroy(bij);
    HYPRE_IJMatrixDestroy(Aij);

    return nIter;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::solverPerformance Foam::cpm::hypreSolver::solve
(
    const cpmSparseMatrix& A,
    UList<scalar>& x,
    const UList<scalar>& b
)
{
    using namespace vectorOps;

    const word name("hypre" + methodNames[method_]);

    startValues s0;
    solverPerformance perf0;
    if (!start(name, A, x, b, s0, perf0))
    {
        return perf0;
    }

    const label n = A.n();
    const scalar normB = s0.normB;
    const scalar nf = s0.nf;
    const scalar res0 = s0.res0;
    if (normB == 0)
    {
        // A x = 0: x = 0 (the matrix is regular)
        x = 0;
        return solverPerformance(name, fieldName_, res0, 0, 0, true, false);
    }

    // hypre's relative tolerance is on ||r||/||b||, ours on ||r||/nf
    const scalar target = max(tolerance_, relTol_*res0)*nf/normB;

    // BoomerAMG's strength of connection assumes a positive diagonal; the
    // fluid rows have a negative one (the Laplacian), the wall rows a
    // positive one. Rows with a negative diagonal go in negated (b too),
    // which changes no residual norm
    rows_.resize(n);
    rowSizes_.resize(n);
    vals_.resize(A.vals().size());
    bSigned_.resize(n);
    const UList<label>& start = A.rowStarts();
    const UList<scalar>& vals = A.vals();
    for (label i = 0; i < n; ++i)
    {
        rows_[i] = i;
        rowSizes_[i] = start[i + 1] - start[i];
        const scalar sgn = (A.diagPos()[i] >= 0 && A.diag(i) < 0) ? -1 : 1;
        for (label e = start[i]; e < start[i + 1]; ++e)
        {
            vals_[e] = sgn*vals[e];
        }
        bSigned_[i] = sgn*b[i];
    }
    scalar res2 = 0;
    const label nIter =
        runHypre(false, 0, n - 1, A.cols(), target, x, res2);

    A.residual(x, b, r_);
    const scalar res = norm2(n, r_.cdata())/nf;
    const bool conv = std::isfinite(res) && converged(res, res0, nIter);

    return solverPerformance(name, fieldName_, res0, res, nIter, conv, false);
}


Foam::solverPerformance Foam::cpm::hypreSolver::solveDistributed
(
    const cpmSparseMatrix& A,
    const labelUList& ownedRows,
    const labelUList& globalOf,
    const label ilower,
    UList<scalar>& x,
    const UList<scalar>& b
)
{
    const word name("hypre" + methodNames[method_]);
    const label n = ownedRows.size();
    const UList<label>& start = A.rowStarts();
    const UList<label>& cols = A.cols();
    const UList<scalar>& vals = A.vals();

    // The owned rows with global column numbers (BoomerAMG's sign
    // convention as in solve()), and the initial residual
    label nnz = 0;
    for (const label r : ownedRows) nnz += start[r + 1] - start[r];
    rows_.resize(n);
    rowSizes_.resize(n);
    cols_.resize(nnz);
    vals_.resize(nnz);
    bSigned_.resize(n);
    xOwned_.resize(n);
    scalar normB2 = 0;
    scalar res02 = 0;
    label e = 0;
    for (label k = 0; k < n; ++k)
    {
        const label r = ownedRows[k];
        rows_[k] = ilower + k;
        const scalar sgn = (A.diagPos()[r] >= 0 && A.diag(r) < 0) ? -1 : 1;
        scalar Ax = 0;
        label size = 0;
        for (label q = start[r]; q < start[r + 1]; ++q)
        {
            const label g = globalOf[cols[q]];
            if (g < 0) continue;
            cols_[e] = g;
            vals_[e] = sgn*vals[q];
            Ax += vals[q]*x[cols[q]];
            ++e;
            ++size;
        }
        rowSizes_[k] = size;
        bSigned_[k] = sgn*b[r];
        xOwned_[k] = x[r];
        normB2 += b[r]*b[r];
        res02 += (b[r] - Ax)*(b[r] - Ax);
    }
    reduce(normB2, sumOp<scalar>());
    reduce(res02, sumOp<scalar>());
    const scalar normB = std::sqrt(normB2);
    const scalar nf = normFactor(normB, std::sqrt(res02));
    const scalar res0 = std::sqrt(res02)/nf;

    if (normB == 0)
    {
        for (const label r : ownedRows) x[r] = 0;
        return solverPerformance(name, fieldName_, res0, 0, 0, true, false);
    }
    if (!std::isfinite(res0))
    {
        return solverPerformance
        (
            name, fieldName_, res0, res0, 0, false, false
        );
    }

    const scalar target = max(tolerance_, relTol_*res0)*nf/normB;
    scalar res2 = 0;
    const label nIter = runHypre
    (
        true, ilower, ilower + n - 1, cols_, target, xOwned_, res2
    );
    for (label k = 0; k < n; ++k)
    {
        x[ownedRows[k]] = xOwned_[k];
    }

    const scalar res = std::sqrt(res2)/nf;
    const bool conv = std::isfinite(res) && converged(res, res0, nIter);
    return solverPerformance(name, fieldName_, res0, res, nIter, conv, false);
}


// ************************************************************************* //
