/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "spoke.H"
#include "tankSolid.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"

#ifdef _OPENMP
#include <omp.h>
#endif

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace freeSurfaceModels
{
    defineTypeNameAndDebug(spoke, 0);
    addToRunTimeSelectionTable(freeSurfaceModel, spoke, dictionary);
}
}
}

const Foam::Enum<Foam::cpm::freeSurfaceModels::spoke::wallCoverType>
Foam::cpm::freeSurfaceModels::spoke::wallCoverTypeNames
({
    { wallCoverType::solid, "solid" },
    { wallCoverType::spheres, "spheres" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::cpm::freeSurfaceModels::spoke::makeDirections()
{
    const scalar pi = constant::mathematical::pi;

    // Components that are zero up to round-off are made exactly zero, so
    // that on a regular lattice no point/coverer test is decided by noise
    auto clean = [](vector d)
    {
        for (direction c = 0; c < vector::nComponents; ++c)
        {
            if (mag(d[c]) < 1e-14) d[c] = 0;
        }
        return d;
    };

    DynamicList<vector> dirs;

    if (space_.twoD())
    {
        const label n = label(std::ceil(360.0/beta_ - 1e-9));

        for (label k = 0; k < n; ++k)
        {
            const scalar t = 2*pi*k/n;
            vector d(Zero);
            d[space_.c0] = std::cos(t);
            d[space_.c1] = std::sin(t);
            dirs.append(clean(d));
        }
    }
    else
    {
        const label nLon = label(std::ceil(360.0/alpha_ - 1e-9));
        const label nLat = label(std::ceil(180.0/beta_ - 1e-9));

        // Poles on z. The meridians are run down and up alternately
        // (north pole, meridian 0 down, south pole, meridian 1 up, ...)
        // so that consecutive points are neighbours on the sphere and the
        // coverer of one point is likely to cover the next.
        dirs.append(vector(0, 0, 1));

        for (label m = 0; m < nLon; ++m)
        {
            const scalar phi = 2*pi*m/nLon;
            const scalar cp = std::cos(phi);
            const scalar sp = std::sin(phi);

            for (label kk = 1; kk < nLat; ++kk)
            {
                const label k = (m % 2 == 0) ? kk : nLat - kk;
                const scalar theta = pi*k/nLat;
                const scalar st = std::sin(theta);

                dirs.append(clean(vector(st*cp, st*sp, std::cos(theta))));
            }

            if (m == 0)
            {
                dirs.append(vector(0, 0, -1));
            }
        }
    }

    dirs_.transfer(dirs);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::freeSurfaceModels::spoke::spoke
(
    const dictionary& dict,
    const spaceInfo& space
)
:
    freeSurfaceModel(dict, space),
    radius_(coeffs_.getOrDefault<scalar>("radius", 1.3)),
    alpha_(coeffs_.getOrDefault<scalar>("alpha", 22.5)),
    beta_(coeffs_.getOrDefault<scalar>("beta", 22.5)),
    wallSpheres_(false),
    dirs_(),
    work_()
{
    checkKeywords
    (
        coeffs_,
        {"radius", "alpha", "beta", "wallCover"},
        {"type", "minNeighbourFraction"}
    );
    if (!(radius_ > 0 && radius_ <= 4))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry 'radius' is " << radius_
            << ": expected 0 < radius <= 4 (sphere radius in units of L0)"
            << exit(FatalIOError);
    }
    if (!(alpha_ > 0 && alpha_ <= 90))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry 'alpha' is " << alpha_
            << ": expected 0 < alpha <= 90 (degrees)"
            << exit(FatalIOError);
    }
    if (!(beta_ > 0 && beta_ <= 90))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry 'beta' is " << beta_
            << ": expected 0 < beta <= 90 (degrees)"
            << exit(FatalIOError);
    }
    if (!(space_.L0 > 0))
    {
        FatalErrorInFunction
            << "The particle spacing L0 is " << space_.L0
            << ": it must be set (> 0) before the free-surface model"
            << " is constructed" << exit(FatalError);
    }

    wallSpheres_ =
    (
        readChoice
        (
            wallCoverTypeNames, coeffs_, "wallCover", wallCoverType::solid
        )
     == wallCoverType::spheres
    );
    makeDirections();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cpm::freeSurfaceModels::spoke::detect
(
    const vectorField& x,
    const UList<label>& kind,
    const neighbourList& nbr,
    boolList& isFree,
    const tankSolid* walls
) const
{
    const label n = x.size();

    if (nbr.size() != n || kind.size() != n)
    {
        FatalErrorInFunction
            << "Sizes differ: " << n << " positions, " << kind.size()
            << " kinds, " << nbr.size() << " particles in the neighbour list"
            << exit(FatalError);
    }

    isFree.setSize(n);

    const scalar R = radius_*space_.L0;
    const scalar fourR2 = 4*R*R;
    const scalar inv2R = 0.5/R;
    const bool twoD = space_.twoD();
    const direction normal = space_.normal;

    label maxCount = 0;
    for (label i = 0; i < n; ++i)
    {
        maxCount = max(maxCount, nbr.count(i));
    }

    int nThreads = 1;
    #ifdef _OPENMP
    nThreads = omp_get_max_threads();
    #endif

    const label stride = 4*maxCount;
    if (work_.size() < stride*nThreads)
    {
        work_.setSize(stride*nThreads);
    }

    const vector* dirs = dirs_.cdata();
    const label nDirs = dirs_.size();
    const tankSolid* solid = wallSpheres_ ? nullptr : walls;

    #pragma omp parallel
    {
        int tid = 0;
        #ifdef _OPENMP
        tid = omp_get_thread_num();
        #endif
        scalar* buf = work_.data() + stride*tid;

        #pragma omp for schedule(dynamic, 64)
        for (label i = 0; i < n; ++i)
        {
            if (kind[i] != FLUID)
            {
                isFree[i] = false;
                continue;
            }

            // Candidate coverers: p = x_i + R d lies inside the sphere of j
            // iff |R d - r|^2 < R^2, i.e. d & r > |r|^2/(2R) with
            // r = x_j - x_i. Neighbours at 2R or more cannot cover.
            const vector xi = x[i];
            label m = 0;
            bool nearWall = false;
            for (label k = nbr.begin(i); k < nbr.end(i); ++k)
            {
                if (solid && kind[nbr[k]] != FLUID)
                {
                    nearWall = true;
                    continue;
                }
                vector r = x[nbr[k]] - xi;
                if (twoD) r[normal] = 0;
                const scalar rr = magSqr(r);
                if (rr < fourR2 && rr > 0)
                {
                    scalar* b = buf + 4*m;
                    b[0] = r.x();
                    b[1] = r.y();
                    b[2] = r.z();
                    b[3] = rr*inv2R;
                    ++m;
                }
            }

            bool free = (m == 0 && !nearWall);
            label last = 0;

            for (label p = 0; p < nDirs && !free; ++p)
            {
                const vector& d = dirs[p];

                if (m)
                {
                    const scalar* b = buf + 4*last;
                    if (d.x()*b[0] + d.y()*b[1] + d.z()*b[2] > b[3])
                    {
                        continue;
                    }
                }

                free = true;
                for (label c = 0; c < m; ++c)
                {
                    const scalar* bc = buf + 4*c;
                    if (d.x()*bc[0] + d.y()*bc[1] + d.z()*bc[2] > bc[3])
                    {
                        last = c;
                        free = false;
                        break;
                    }
                }

                // Not covered by liquid: covered if it is in the walls
                if (free && nearWall && solid->solid(xi + R*d))
                {
                    free = false;
                }
            }

            isFree[i] = free;
        }
    }
}


void Foam::cpm::freeSurfaceModels::spoke::writeInfo(Ostream& os) const
{
    os  << "freeSurface: spoke (";
    if (space_.twoD())
    {
        os  << "2D, R = " << radius_ << " L0, beta = " << beta_ << " deg, ";
    }
    else
    {
        os  << "R = " << radius_ << " L0, alpha = " << alpha_
            << " deg, beta = " << beta_ << " deg, ";
    }
    os  << nPoints() << " points";
    os  << (wallSpheres_ ? ", walls cover by particle spheres"
                         : ", walls cover the points behind their faces")
        << ")" << endl;
}


// ************************************************************************* //
