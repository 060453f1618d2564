/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cpmProbes.H"
#include "IOmanip.H"
#include "addToRunTimeSelectionTable.H"

#include <Eigen/Dense>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(cpmProbes, 0);
    addToRunTimeSelectionTable(functionObject, cpmProbes, dictionary);
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Value c0 of the least-squares fit from the leading m x m block of the
//  normal matrix; Shepard mean when the block is singular (too few or
//  collinear particles for a gradient)
template<int m>
double fitValue(const Eigen::Matrix4d& M, const Eigen::Vector4d& b)
{
    const Eigen::Matrix<double, m, m> A(M.topLeftCorner<m, m>());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, m, m>> eig
    (
        A, Eigen::EigenvaluesOnly
    );
    if (eig.eigenvalues()(0) > 1e-8*eig.eigenvalues()(m - 1))
    {
        const Eigen::Matrix<double, m, 1> c(A.ldlt().solve(b.head<m>()));
        return c(0);
    }
    return b(0)/M(0, 0);
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::autoPtr<Foam::OFstream> Foam::functionObjects::cpmProbes::openFile
(
    const fileName& dir,
    const word& field
) const
{
    mkDir(dir);
    auto fPtr = autoPtr<OFstream>::New(dir/field);
    OFstream& os = *fPtr;

    // As Foam::probes::prepare() in OpenFOAM v1912
    const unsigned int w = IOstream::defaultPrecision() + 7;

    forAll(locations_, probei)
    {
        os  << "# Probe " << probei << ' ' << locations_[probei];
        if (names_.size())
        {
            os  << "  # " << names_[probei];
        }
        os  << endl;
    }

    os  << '#' << setw(IOstream::defaultPrecision() + 6) << "Probe";
    forAll(locations_, probei)
    {
        os  << ' ' << setw(w) << probei;
    }
    os  << endl;

    os  << '#' << setw(IOstream::defaultPrecision() + 6) << "Time" << endl;

    return fPtr;
}


Foam::scalar Foam::functionObjects::cpmProbes::sample
(
    const cpm::cpmCloudFields& cloud,
    const point& x,
    DynamicList<label>& near,
    label& nUsed
) const
{
    const cpm::spaceInfo& space = info_.space();
    const vectorField& xp = cloud.positions();
    const scalarField& p = cloud.p();
    const labelField& kind = cloud.kind();
    const label n = xp.size();
    const scalar re2 = sqr(info_.re());
    const scalar invL0 = 1/info_.L0();

    // Components of the fit: all three in 3D, the two in-plane ones in 2D
    const label nc = space.nDims;
    const direction comp[3] =
    {
        space.twoD() ? space.c0 : direction(0),
        space.twoD() ? space.c1 : direction(1),
        direction(2)
    };

    Eigen::Matrix4d M(Eigen::Matrix4d::Zero());
    Eigen::Vector4d b(Eigen::Vector4d::Zero());
    scalar nf = 0, nw = 0;
    label count = 0;

    // Particles within 2 r_e: those within r_e take part, the others
    // tell whether a wall particle has fluid neighbours
    near.clear();
    for (label j = 0; j < n; ++j)
    {
        if (magSqr(space.project(xp[j] - x)) < 4*re2)
        {
            near.append(j);
        }
    }

    for (const label j : near)
    {
        const vector d(space.project(xp[j] - x));
        const scalar r2 = magSqr(d);
        if (r2 >= re2) continue;

        const scalar w = info_.kernel(r2);
        if (kind[j] == cpm::FLUID)
        {
            nf += w;
        }
        else
        {
            nw += w;

            // A wall particle without fluid within r_e has no wall
            // condition (no pressure equation; the solver leaves 0)
            bool wet = false;
            for (const label k : near)
            {
                if
                (
                    kind[k] == cpm::FLUID
                 && magSqr(space.project(xp[k] - xp[j])) < re2
                )
                {
                    wet = true;
                    break;
                }
            }
            if (!wet) continue;
        }

        Eigen::Vector4d e;
        e(0) = 1;
        for (label c = 0; c < nc; ++c)
        {
            e(c + 1) = d[comp[c]]*invL0;
        }
        for (label c = nc + 1; c < 4; ++c)
        {
            e(c) = 0;
        }
        M.noalias() += w*e*e.transpose();
        b += (w*p[j])*e;
        ++count;
    }

    if (nf <= 0 || info_.alpha(nf, nw) < 0.5)
    {
        nUsed = 0;
        return 0;
    }
    nUsed = count;

    return nc == 3 ? fitValue<4>(M, b) : fitValue<3>(M, b);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::cpmProbes::cpmProbes
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    timeFunctionObject(name, runTime),
    info_(runTime, dict),
    locations_(dict.get<pointField>("probeLocations")),
    names_(),
    fixedToTank_(true),
    pFile_(),
    nFile_(),
    xGlobal_(locations_.size()),
    pValue_(locations_.size(), Zero),
    nUsed_(locations_.size(), Zero),
    near_(locations_.size())
{
    if (locations_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'probeLocations' is empty: expected a list of points"
            << exit(FatalIOError);
    }

    read(dict);

    if (Pstream::master())
    {
        fileName dir
        (
            time_.globalPath()/functionObject::outputPrefix/this->name()
           /time_.timeName()
        );
        dir.clean();
        pFile_ = openFile(dir, "p");
        nFile_ = openFile(dir, "nParticles");
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::cpmProbes::read(const dictionary& dict)
{
    timeFunctionObject::read(dict);

    names_.clear();
    dict.readIfPresent("names", names_);
    if (names_.size() && names_.size() != locations_.size())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'names' has " << names_.size() << " names for "
            << locations_.size() << " probeLocations: expected one per probe"
            << exit(FatalIOError);
    }

    fixedToTank_ = dict.getOrDefault<bool>("fixedToTank", true);

    return true;
}


bool Foam::functionObjects::cpmProbes::execute()
{
    const cpm::cpmCloudFields* cloudPtr = info_.cloud();
    if (!cloudPtr)
    {
        WarningInFunction
            << name() << ": no cloud " << info_.cloudName()
            << " registered at time " << time_.timeName()
            << ": nothing sampled" << endl;
        return false;
    }

    const septernion T(info_.tankPose());
    forAll(locations_, probei)
    {
        xGlobal_[probei] =
            fixedToTank_ ? T.transformPoint(locations_[probei])
                         : locations_[probei];
    }

    const label nProbes = locations_.size();
    #pragma omp parallel for schedule(dynamic)
    for (label probei = 0; probei < nProbes; ++probei)
    {
        pValue_[probei] =
            sample(*cloudPtr, xGlobal_[probei], near_[probei], nUsed_[probei]);
    }

    if (Pstream::master())
    {
        const unsigned int w = IOstream::defaultPrecision() + 7;
        OFstream& os = *pFile_;
        OFstream& on = *nFile_;

        os  << setw(w) << time_.timeOutputValue();
        on  << setw(w) << time_.timeOutputValue();
        forAll(locations_, probei)
        {
            os  << ' ' << setw(w) << pValue_[probei];
            on  << ' ' << setw(w) << nUsed_[probei];
        }
        os  << endl;
        on  << endl;
    }

    return true;
}


bool Foam::functionObjects::cpmProbes::write()
{
    return true;
}


// ************************************************************************* //
