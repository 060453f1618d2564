/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "triSurfaceTank.H"
#include "tankOutlineMesh.H"
#include "EdgeMap.H"
#include "OSspecific.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace tankShapes
{
    defineTypeNameAndDebug(triSurfaceTank, 0);
    addToRunTimeSelectionTable(tankShape, triSurfaceTank, dictionary);
}
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::fileName Foam::cpm::tankShapes::triSurfaceTank::surfaceFile
(
    const dictionary& dict
)
{
    fileName f(dict.get<fileName>("file"));
    f.expand();

    if (!f.isAbsolute())
    {
        // The tank dictionary is <case>/constant/tankProperties
        f = dict.topDict().name().path()/"triSurface"/f;
    }

    if (!isFile(f))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'file': no surface file " << f
            << " (a relative name is looked for in constant/triSurface)"
            << exit(FatalIOError);
    }
    return f;
}


Foam::triSurface Foam::cpm::tankShapes::triSurfaceTank::readSurface
(
    const dictionary& dict,
    const fileName& file
)
{
    const scalar scale = dict.getOrDefault<scalar>("scale", 1);
    if (!(scale > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'scale' is " << scale << ": expected a factor > 0"
            << exit(FatalIOError);
    }

    triSurface s(file, scale);

    if (s.size() < 4)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'file': " << file << " holds " << s.size()
            << " triangles, not a closed surface" << exit(FatalIOError);
    }

    // Closed and consistently oriented: every edge once in each direction
    const List<labelledTri>& tris = s.localFaces();
    EdgeMap<labelPair> uses(4*tris.size());
    for (const labelledTri& t : tris)
    {
        for (label i = 0; i < 3; ++i)
        {
            const label a = t[i];
            const label b = t[(i + 1) % 3];
            labelPair& n = uses(edge(a, b));
            (a < b ? n.first() : n.second())++;
        }
    }
    forAllConstIters(uses, iter)
    {
        if (iter.val() != labelPair(1, 1))
        {
            const edge& e = iter.key();
            FatalIOErrorInFunction(dict)
                << "Entry 'file': " << file << " is not a closed,"
                << " consistently oriented surface: the edge from "
                << s.localPoints()[e.first()] << " to "
                << s.localPoints()[e.second()] << " is used "
                << iter.val().first() << " times in one direction and "
                << iter.val().second() << " times in the other (expected"
                << " 1 and 1)" << exit(FatalIOError);
        }
    }

    scalar V = 0;
    for (const labelledTri& t : s)
    {
        V += (t.centre(s.points()) & t.areaNormal(s.points()))/3;
    }
    if (V < 0)
    {
        Info<< "triSurface tank: the triangles of " << file
            << " point inwards; turned outwards" << nl;
        List<labelledTri> flipped(s);
        for (labelledTri& t : flipped)
        {
            t.flip();
        }
        return triSurface(flipped, s.patches(), s.points());
    }
    return s;
}


Foam::pointIndexHit Foam::cpm::tankShapes::triSurfaceTank::nearest
(
    const point& p,
    const scalar distSqr
) const
{
    return search_->tree().findNearest(p, distSqr);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::tankShapes::triSurfaceTank::triSurfaceTank
(
    const dictionary& dict,
    const spaceInfo& space
)
:
    latticeTank(dict, space),
    file_(surfaceFile(dict)),
    surf_(readSurface(dict, file_)),
    search_(),
    bounds_(surf_.localPoints(), false),
    volume_(0),
    outside_()
{
    checkKeywords(dict, {"type", "file", "scale"});
    if (space_.twoD())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'type': a triSurface tank is 3D only (dimensions 3 in"
            << " cpmProperties)" << exit(FatalIOError);
    }

    for (const labelledTri& t : surf_)
    {
        volume_ += (t.centre(surf_.points()) & t.areaNormal(surf_.points()))/3;
    }

    const vector span(bounds_.span());
    if (cmptMin(span) < 2*space_.L0)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'file': the surface of " << file_ << " spans " << span
            << ": the tank must be larger than 2 spacings (L0 = "
            << space_.L0 << ") in every direction" << exit(FatalIOError);
    }

    // The demand-driven addressing of the side test
    // (triSurfaceTools::surfaceSide) and the octree's volume types, built
    // now so that the queries only read
    surf_.localPoints();
    surf_.localFaces();
    surf_.meshPoints();
    surf_.edges();
    surf_.faceEdges();
    surf_.edgeFaces();
    surf_.pointEdges();
    surf_.faceNormals();

    search_.reset(new triSurfaceSearch(surf_));
    search_->tree().getVolumeType(bounds_.centre());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::cpm::tankShapes::triSurfaceTank::inside(const point& p) const
{
    const indexedOctree<treeDataTriSurface>& tree = search_->tree();

    if (!tree.bb().contains(p))
    {
        return false;
    }
    if (tree.getVolumeType(p) == volumeType::INSIDE)
    {
        return true;
    }
    return nearest(p, sqr(tol_)).hit();
}


Foam::scalar Foam::cpm::tankShapes::triSurfaceTank::distanceOutside
(
    const point& p,
    const scalar maxDist
) const
{
    const pointIndexHit h(nearest(p, sqr(maxDist)));
    return h.hit() ? mag(h.hitPoint() - p) : GREAT;
}


Foam::label Foam::cpm::tankShapes::triSurfaceTank::reflect
(
    vectorField& x,
    vectorField& U,
    const label nFluid,
    label& deepest,
    scalar& depth
) const
{
    deepest = -1;
    depth = 0;

    // The inside test is the cost: in parallel, the few moves serially
    outside_.setSize(nFluid);
    label* out = outside_.data();

    #pragma omp parallel for schedule(static)
    for (label i = 0; i < nFluid; ++i)
    {
        out[i] = !inside(x[i]);
    }

    label nMoved = 0;
    for (label i = 0; i < nFluid; ++i)
    {
        if (!out[i]) continue;

        bool moved = false;
        for (label iter = 0; iter < 3; ++iter)
        {
            const point s(nearest(x[i], sqr(GREAT)).hitPoint());
            vector n(x[i] - s);
            const scalar pen = mag(n);
            if (pen <= tol_) break;

            n /= pen;
            x[i] = 2*s - x[i];
            const scalar un = U[i] & n;
            if (un > 0)
            {
                U[i] -= un*n;
            }
            moved = true;
            if (pen > depth)
            {
                depth = pen;
                deepest = i;
            }
            if (inside(x[i])) break;
        }
        if (moved) ++nMoved;
    }
    return nMoved;
}


Foam::cpm::tankOutlineMesh
Foam::cpm::tankShapes::triSurfaceTank::outline() const
{
    const List<labelledTri>& tris = surf_.localFaces();
    faceList faces(tris.size());
    forAll(tris, i)
    {
        faces[i] = face(labelList({tris[i][0], tris[i][1], tris[i][2]}));
    }
    return tankOutlineMesh(surf_.localPoints(), faces);
}


void Foam::cpm::tankShapes::triSurfaceTank::writeInfo(Ostream& os) const
{
    os  << "tank: triSurface " << file_ << ", " << surf_.size()
        << " triangles, bounds " << bounds_ << ", volume " << volume_ << nl;
}


// ************************************************************************* //
