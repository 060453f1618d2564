/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "tankOutlineMesh.H"
#include "Time.H"
#include "polyMesh.H"
#include "wallPolyPatch.H"
#include "pointIOField.H"
#include "EdgeMap.H"
#include "OFstream.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::cpm::tankOutlineMesh::patchName("walls");


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::cpm::tankOutlineMesh::check() const
{
    if (points_.size() < 4 || faces_.size() < 4)
    {
        FatalErrorInFunction
            << "a closed tank needs at least 4 points and 4 faces, got "
            << points_.size() << " points and " << faces_.size() << " faces"
            << exit(FatalError);
    }

    // Closed and consistently oriented: every edge once in each direction
    EdgeMap<labelPair> uses(4*faces_.size());

    forAll(faces_, facei)
    {
        const face& f = faces_[facei];

        if (f.size() < 3 || min(f) < 0 || max(f) >= points_.size())
        {
            FatalErrorInFunction
                << "face " << facei << " " << f << " is not a polygon of"
                << " the " << points_.size() << " points" << exit(FatalError);
        }

        forAll(f, i)
        {
            const label a = f[i];
            const label b = f.nextLabel(i);
            labelPair& n = uses(edge(a, b));
            (a < b ? n.first() : n.second())++;
        }
    }

    forAllConstIters(uses, iter)
    {
        if (iter.val() != labelPair(1, 1))
        {
            FatalErrorInFunction
                << "the tank outline is not a closed, consistently oriented"
                << " surface: edge " << iter.key() << " is used "
                << iter.val().first() << " times in one direction and "
                << iter.val().second() << " times in the other (expected 1"
                << " and 1)" << exit(FatalError);
        }
    }

    const scalar V = volume();
    const boundBox bb(points_, false);

    if (V <= 1e-9*pow3(bb.mag()))
    {
        FatalErrorInFunction
            << "the tank outline encloses the volume " << V
            << " (bounding box " << bb << "): the faces must point outwards"
            << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::tankOutlineMesh::tankOutlineMesh
(
    const pointField& points,
    const faceList& faces
)
:
    points_(points),
    faces_(faces)
{
    check();
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::cpm::tankOutlineMesh Foam::cpm::tankOutlineMesh::box
(
    const point& min,
    const point& max
)
{
    if (min.x() >= max.x() || min.y() >= max.y() || min.z() >= max.z())
    {
        FatalErrorInFunction
            << "empty box: min " << min << " max " << max
            << exit(FatalError);
    }

    // OpenFOAM's hex numbering; the faces are those of cellModel hex,
    // which point out of the cell
    pointField p(8);
    p[0] = point(min.x(), min.y(), min.z());
    p[1] = point(max.x(), min.y(), min.z());
    p[2] = point(max.x(), max.y(), min.z());
    p[3] = point(min.x(), max.y(), min.z());
    p[4] = point(min.x(), min.y(), max.z());
    p[5] = point(max.x(), min.y(), max.z());
    p[6] = point(max.x(), max.y(), max.z());
    p[7] = point(min.x(), max.y(), max.z());

    faceList f(6);
    f[0] = face(labelList({0, 4, 7, 3}));   // x-min
    f[1] = face(labelList({1, 2, 6, 5}));   // x-max
    f[2] = face(labelList({0, 1, 5, 4}));   // y-min
    f[3] = face(labelList({3, 7, 6, 2}));   // y-max
    f[4] = face(labelList({0, 3, 2, 1}));   // z-min
    f[5] = face(labelList({4, 5, 6, 7}));   // z-max

    return tankOutlineMesh(p, f);
}


Foam::cpm::tankOutlineMesh Foam::cpm::tankOutlineMesh::box2D
(
    const spaceInfo& space,
    const point& min,
    const point& max,
    const scalar thickness
)
{
    if (!(thickness > 0))
    {
        FatalErrorInFunction
            << "the 2D tank needs a thickness > 0, got " << thickness
            << exit(FatalError);
    }

    point lo(min);
    point hi(max);
    lo[space.normal] = -0.5*thickness;
    hi[space.normal] = 0.5*thickness;

    return box(lo, hi);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::cpm::tankOutlineMesh::volume() const
{
    // Divergence theorem with the (planar or not) face area vectors
    scalar V = 0;
    for (const face& f : faces_)
    {
        V += (f.centre(points_) & f.areaNormal(points_))/3;
    }
    return V;
}


Foam::tmp<Foam::pointField> Foam::cpm::tankOutlineMesh::transformedPoints
(
    const septernion& T
) const
{
    tmp<pointField> tp(new pointField(points_.size()));
    pointField& p = tp.ref();
    forAll(points_, i)
    {
        p[i] = T.transformPoint(points_[i]);
    }
    return tp;
}


void Foam::cpm::tankOutlineMesh::write(const Time& runTime) const
{
    const label nFaces = faces_.size();

    // Not registered under a name the solver might use: destroyed on return
    polyMesh mesh
    (
        IOobject
        (
            polyMesh::defaultRegion,
            runTime.constant(),
            runTime,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        pointField(points_),
        faceList(faces_),
        labelList(nFaces, Zero),    // all faces owned by cell 0
        labelList(),                // no internal faces
        false                       // no parallel synchronisation
    );

    List<polyPatch*> patches(1);
    patches[0] = new wallPolyPatch
    (
        patchName,
        nFaces,
        0,
        0,
        mesh.boundaryMesh(),
        wallPolyPatch::typeName
    );
    mesh.addPatches(patches);

    if (Pstream::master())
    {
        // Stale zones, cells, ... of an earlier mesh would not match
        mesh.removeFiles();
    }

    if (!mesh.write())
    {
        FatalErrorInFunction
            << "could not write the tank mesh to "
            << runTime.path()/runTime.constant()/polyMesh::meshSubDir
            << exit(FatalError);
    }

    writeCaseFoam(runTime);
}


void Foam::cpm::tankOutlineMesh::writePoints
(
    const Time& runTime,
    const pointField& points
) const
{
    if (points.size() != points_.size())
    {
        FatalErrorInFunction
            << "got " << points.size() << " points for a tank outline of "
            << points_.size() << " points" << exit(FatalError);
    }

    pointIOField p
    (
        IOobject
        (
            "points",
            runTime.timeName(),
            polyMesh::meshSubDir,
            runTime,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        points
    );

    if (!p.write())
    {
        FatalErrorInFunction
            << "could not write " << p.objectPath() << exit(FatalError);
    }
}


void Foam::cpm::tankOutlineMesh::writeMoved
(
    const Time& runTime,
    const septernion& T
) const
{
    writePoints(runTime, transformedPoints(T)());
}


void Foam::cpm::tankOutlineMesh::writeCaseFoam(const Time& runTime)
{
    if (Pstream::master())
    {
        const fileName foamFile(runTime.globalPath()/"case.foam");
        if (!isFile(foamFile))
        {
            OFstream os(foamFile);
            if (!os.good())
            {
                FatalErrorInFunction
                    << "could not create " << foamFile << exit(FatalError);
            }
        }
    }
}


// ************************************************************************* //
