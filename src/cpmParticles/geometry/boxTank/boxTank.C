/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "boxTank.H"
#include "tankOutlineMesh.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace tankShapes
{
    defineTypeNameAndDebug(boxTank, 0);
    addToRunTimeSelectionTable(tankShape, boxTank, dictionary);
}
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::tankShapes::boxTank::boxTank
(
    const dictionary& dict,
    const spaceInfo& space
)
:
    tankShape(dict, space),
    box_(dict.get<point>("min"), dict.get<point>("max"))
{
    checkKeywords(dict, {"type", "min", "max"});
    checkCoordinates(dict, "min", box_.min());
    checkCoordinates(dict, "max", box_.max());
    for (direction d = 0; d < 3; ++d)
    {
        if (space_.twoD() && d == space_.normal)
        {
            if (box_.max()[d] < box_.min()[d])
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'max' " << box_.max() << " is below 'min' "
                    << box_.min() << exit(FatalIOError);
            }
            continue;
        }
        if (box_.max()[d] - box_.min()[d] < 2*space_.L0)
        {
            FatalIOErrorInFunction(dict)
                << "Entries 'min' " << box_.min() << " and 'max' "
                << box_.max() << ": the tank must be larger than 2 spacings"
                << " (L0 = " << space_.L0 << ") in every direction"
                << exit(FatalIOError);
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::cpm::tankShapes::boxTank::inside(const point& p) const
{
    for (direction d = 0; d < 3; ++d)
    {
        if (space_.twoD() && d == space_.normal) continue;
        if (p[d] < box_.min()[d] || p[d] > box_.max()[d]) return false;
    }
    return true;
}


Foam::scalar Foam::cpm::tankShapes::boxTank::volume() const
{
    const vector s(box_.span());
    if (space_.twoD())
    {
        return s[space_.c0]*s[space_.c1];
    }
    return s.x()*s.y()*s.z();
}


void Foam::cpm::tankShapes::boxTank::generate
(
    const fluidRegion& fluid,
    const label nLayers,
    DynamicList<point>& fluidPoints,
    DynamicList<point>& wallPoints
) const
{
    const scalar L0 = space_.L0;
    const point& lo = box_.min();
    const point& hi = box_.max();

    // Lattice coordinates along each axis: nLayers wall columns below min,
    // the interior columns, nLayers wall columns beyond max
    List<scalarList> coord(3);
    List<boolList> isWall(3);
    bool uneven = false;

    for (direction d = 0; d < 3; ++d)
    {
        if (space_.twoD() && d == space_.normal)
        {
            coord[d] = scalarList(1, 0.5*(lo[d] + hi[d]));
            isWall[d] = boolList(1, false);
            continue;
        }

        const scalar ext = (hi[d] - lo[d])/L0;
        const label nIn = label(std::floor(ext + 1e-6));
        if (mag(ext - std::round(ext)) > 1e-6) uneven = true;

        DynamicList<scalar> c;
        DynamicList<bool> w;
        for (label k = nLayers; k >= 1; --k)
        {
            c.append(lo[d] - (k - 0.5)*L0);
            w.append(true);
        }
        for (label i = 0; i < nIn; ++i)
        {
            c.append(lo[d] + (i + 0.5)*L0);
            w.append(false);
        }
        for (label k = 0; k < nLayers; ++k)
        {
            c.append(hi[d] + (k + 0.5)*L0);
            w.append(true);
        }
        coord[d].transfer(c);
        isWall[d].setSize(w.size());
        forAll(w, i) isWall[d][i] = w[i];
    }

    if (uneven)
    {
        WarningInFunction
            << "Tank extents " << box_.span() << " are not whole multiples"
            << " of the spacing " << L0 << ": the lattice is not undisturbed"
            << " at the max walls" << nl << endl;
    }

    // 2D: the fluid region is tested in its own mid-plane
    const scalar zNormal = fluid.box().centre()[space_.normal];

    forAll(coord[2], k)
    {
        forAll(coord[1], j)
        {
            forAll(coord[0], i)
            {
                const point p(coord[0][i], coord[1][j], coord[2][k]);
                if (isWall[0][i] || isWall[1][j] || isWall[2][k])
                {
                    wallPoints.append(p);
                }
                else
                {
                    point q(p);
                    if (space_.twoD())
                    {
                        q[space_.normal] = zNormal;
                    }
                    if (fluid.contains(q))
                    {
                        fluidPoints.append(p);
                    }
                }
            }
        }
    }
}


Foam::label Foam::cpm::tankShapes::boxTank::reflect
(
    vectorField& x,
    vectorField& U,
    const label nFluid,
    label& deepest,
    scalar& depth
) const
{
    const point& lo = box_.min();
    const point& hi = box_.max();
    label nMoved = 0;
    deepest = -1;
    depth = 0;

    for (label i = 0; i < nFluid; ++i)
    {
        bool moved = false;
        for (direction d = 0; d < 3; ++d)
        {
            if (space_.twoD() && d == space_.normal) continue;
            scalar pen = 0;
            if (x[i][d] < lo[d])
            {
                pen = lo[d] - x[i][d];
                x[i][d] = lo[d] + pen;
                U[i][d] = max(U[i][d], scalar(0));
            }
            else if (x[i][d] > hi[d])
            {
                pen = x[i][d] - hi[d];
                x[i][d] = hi[d] - pen;
                U[i][d] = min(U[i][d], scalar(0));
            }
            if (pen > 0)
            {
                moved = true;
                if (pen > depth)
                {
                    depth = pen;
                    deepest = i;
                }
            }
        }
        if (moved) ++nMoved;
    }
    return nMoved;
}


Foam::cpm::tankOutlineMesh Foam::cpm::tankShapes::boxTank::outline() const
{
    if (space_.twoD() && box_.span()[space_.normal] <= 0)
    {
        point lo(box_.min()), hi(box_.max());
        lo[space_.normal] -= 0.5*space_.L0;
        hi[space_.normal] += 0.5*space_.L0;
        return tankOutlineMesh::box(lo, hi);
    }
    return tankOutlineMesh::box(box_.min(), box_.max());
}


void Foam::cpm::tankShapes::boxTank::writeInfo(Ostream& os) const
{
    os  << "tank: box " << box_.min() << " " << box_.max() << nl;
}


// ************************************************************************* //
