/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "prismaticTank.H"
#include "tankOutlineMesh.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace cpm
{
namespace tankShapes
{
    defineTypeNameAndDebug(prismaticTank, 0);
    addToRunTimeSelectionTable(tankShape, prismaticTank, dictionary);
}
}
}


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- A length under its name or its alias (the later blockMeshDict's name)
scalar readSize(const dictionary& dict, const word& key, const word& alias)
{
    const bool hasKey = dict.found(key);
    const bool hasAlias = !alias.empty() && dict.found(alias);

    if (hasKey && hasAlias)
    {
        FatalIOErrorInFunction(dict)
            << "Entries '" << key << "' and '" << alias << "' are the same"
            << " size: give one of them" << exit(FatalIOError);
    }
    if (!hasKey && !hasAlias)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "'"
            << (alias.empty() ? word::null : word(" (or '" + alias + "')"))
            << " is missing: the tank's size [m]" << exit(FatalIOError);
    }

    const word name(hasKey ? key : alias);
    const scalar v = dict.get<scalar>(name);
    Foam::cpm::checkLength(dict, name, v);
    return v;
}


//- Horizontal width of a chamfer from its height and angle entries
scalar chamferWidth
(
    const dictionary& dict,
    const word& heightKey,
    const word& angleKey,
    scalar& h
)
{
    h = dict.get<scalar>(heightKey);
    if (!(h >= 0 && h <= Foam::cpm::maxTankCoordinate))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << heightKey << "' is " << h
            << ": expected a chamfer height >= 0 [m] (0: no chamfer)"
            << exit(FatalIOError);
    }
    if (h == 0)
    {
        return 0;
    }

    const scalar a = dict.get<scalar>(angleKey);
    if (!(a > 0 && a < 90))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << angleKey << "' is " << a
            << ": expected an angle to the horizontal 0 < angle < 90 [deg]"
            << exit(FatalIOError);
    }
    return h/std::tan(a*constant::mathematical::pi/180);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::tankShapes::prismaticTank::prismaticTank
(
    const dictionary& dict,
    const spaceInfo& space
)
:
    latticeTank(dict, space),
    length_(readSize(dict, "length", "depth")),
    breadth_(readSize(dict, "breadth", "width")),
    height_(readSize(dict, "height", word::null)),
    lowerHeight_(0),
    upperHeight_(0),
    lowerWidth_(chamferWidth(dict, "lowerHeight", "lowerAngle", lowerHeight_)),
    upperWidth_(chamferWidth(dict, "upperHeight", "upperAngle", upperHeight_)),
    origin_(dict.getOrDefault<point>("origin", Zero))
{
    checkKeywords
    (
        dict,
        {
            "type", "length", "depth", "breadth", "width", "height",
            "lowerHeight", "lowerAngle", "upperHeight", "upperAngle",
            "origin"
        }
    );
    checkCoordinates(dict, "origin", origin_);
    if (space_.twoD() && space_.normal == vector::Z)
    {
        FatalIOErrorInFunction(dict)
            << "A 2D prismatic tank needs planeNormal x (the chamfered"
            << " section) or y (the length-height section), not z"
            << exit(FatalIOError);
    }
    if (2*lowerWidth_ >= breadth_)
    {
        FatalIOErrorInFunction(dict)
            << "Entries 'lowerHeight' and 'lowerAngle': the lower chamfers"
            << " are " << lowerWidth_ << " m wide each, which leaves no"
            << " bottom of the breadth " << breadth_ << exit(FatalIOError);
    }
    if (2*upperWidth_ >= breadth_)
    {
        FatalIOErrorInFunction(dict)
            << "Entries 'upperHeight' and 'upperAngle': the upper chamfers"
            << " are " << upperWidth_ << " m wide each, which leaves no"
            << " top of the breadth " << breadth_ << exit(FatalIOError);
    }
    if (lowerHeight_ + upperHeight_ > height_*(1 + 1e-12))
    {
        FatalIOErrorInFunction(dict)
            << "Entries 'lowerHeight' " << lowerHeight_ << " and"
            << " 'upperHeight' " << upperHeight_ << " exceed the 'height' "
            << height_ << exit(FatalIOError);
    }
    const vector size(length_, breadth_, height_);
    for (direction d = 0; d < 3; ++d)
    {
        if (space_.twoD() && d == space_.normal) continue;
        if (size[d] < 2*space_.L0)
        {
            FatalIOErrorInFunction(dict)
                << "Entries 'length', 'breadth', 'height' " << size
                << ": the tank must be larger than 2 spacings (L0 = "
                << space_.L0 << ") in every direction" << exit(FatalIOError);
        }
    }

    // Cross-section (y z) counter-clockwise seen from +x, from the bottom
    // left; a chamfer of zero height leaves a repeated corner, dropped
    const scalar yl = -0.5*breadth_;
    const scalar yr = 0.5*breadth_;
    const scalar H = height_;
    const List<vector2D> corners
    ({
        vector2D(yl + lowerWidth_, 0),
        vector2D(yr - lowerWidth_, 0),
        vector2D(yr, lowerHeight_),
        vector2D(yr, H - upperHeight_),
        vector2D(yr - upperWidth_, H),
        vector2D(yl + upperWidth_, H),
        vector2D(yl, H - upperHeight_),
        vector2D(yl, lowerHeight_)
    });

    DynamicList<vector2D> poly;
    forAll(corners, i)
    {
        const vector2D& next = corners[corners.fcIndex(i)];
        if (mag(corners[i] - next) > 1e-12*H)
        {
            poly.append(corners[i]);
        }
    }

    const label n = poly.size();
    points_.setSize(2*n);
    forAll(poly, i)
    {
        points_[i] = origin_ + vector(-0.5*length_, poly[i].x(), poly[i].y());
        points_[n + i] =
            origin_ + vector(0.5*length_, poly[i].x(), poly[i].y());
    }

    faces_.setSize(n + 2);
    labelList back(n), front(n);
    forAll(poly, i)
    {
        front[i] = n + i;
        back[i] = n - 1 - i;
    }
    faces_[0] = face(back);
    faces_[1] = face(front);
    forAll(poly, i)
    {
        const label j = poly.fcIndex(i);
        faces_[2 + i] = face(labelList({i, j, n + j, n + i}));
    }

    normals_.setSize(faces_.size());
    offsets_.setSize(faces_.size());
    DynamicList<label> active;
    forAll(faces_, facei)
    {
        normals_[facei] = faces_[facei].unitNormal(points_);
        offsets_[facei] = normals_[facei] & faces_[facei].centre(points_);
        if (!space_.twoD() || mag(normals_[facei][space_.normal]) < 1e-9)
        {
            // Exactly in-plane, so that reflect() keeps the particles on
            // their plane
            if (space_.twoD())
            {
                normals_[facei][space_.normal] = 0;
                normals_[facei].normalise();
                offsets_[facei] =
                    normals_[facei] & faces_[facei].centre(points_);
            }
            active.append(facei);
        }
    }
    active_.transfer(active);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::cpm::tankShapes::prismaticTank::inside(const point& p) const
{
    const point q(inPlane(p));
    for (const label facei : active_)
    {
        if ((normals_[facei] & q) - offsets_[facei] > tol_) return false;
    }
    return true;
}


Foam::scalar Foam::cpm::tankShapes::prismaticTank::sectionArea
(
    const scalar depth
) const
{
    // Width breadth at every height, less the chamfers' triangles
    const scalar z = min(max(depth, scalar(0)), height_);
    scalar A = breadth_*z;

    if (lowerHeight_ > 0)
    {
        const scalar a = min(z, lowerHeight_);
        A -= 2*lowerWidth_*(a - sqr(a)/(2*lowerHeight_));
    }
    const scalar zu = height_ - upperHeight_;
    if (upperHeight_ > 0 && z > zu)
    {
        A -= 2*upperWidth_*sqr(z - zu)/(2*upperHeight_);
    }
    return A;
}


Foam::scalar Foam::cpm::tankShapes::prismaticTank::filledVolume
(
    const scalar depth
) const
{
    if (space_.twoD())
    {
        return
            space_.normal == vector::X
          ? sectionArea(depth)
          : length_*min(max(depth, scalar(0)), height_);
    }
    return length_*sectionArea(depth);
}


Foam::scalar Foam::cpm::tankShapes::prismaticTank::volume() const
{
    return filledVolume(height_);
}


Foam::scalar Foam::cpm::tankShapes::prismaticTank::distanceOutside
(
    const point& p,
    const scalar maxDist
) const
{
    // Convex: the nearest point of the surface is on one of the faces
    const point q(inPlane(p));
    scalar d = GREAT;
    for (const label facei : active_)
    {
        // The plane distance bounds the face distance from below
        if ((normals_[facei] & q) - offsets_[facei] >= d) continue;
        d = min(d, faces_[facei].nearestPoint(q, points_).distance());
    }
    return d;
}


Foam::label Foam::cpm::tankShapes::prismaticTank::reflect
(
    vectorField& x,
    vectorField& U,
    const label nFluid,
    label& deepest,
    scalar& depth
) const
{
    label nMoved = 0;
    deepest = -1;
    depth = 0;

    for (label i = 0; i < nFluid; ++i)
    {
        // Near an edge the mirror image can lie outside the other face:
        // mirror again, at most once per face
        bool moved = false;
        for (label iter = 0; iter < active_.size(); ++iter)
        {
            label worst = -1;
            scalar pen = 0;
            for (const label facei : active_)
            {
                const scalar v = (normals_[facei] & x[i]) - offsets_[facei];
                if (v > pen)
                {
                    pen = v;
                    worst = facei;
                }
            }
            if (worst < 0) break;

            const vector& n = normals_[worst];
            x[i] -= 2*pen*n;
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
        }
        if (moved) ++nMoved;
    }
    return nMoved;
}


Foam::cpm::tankOutlineMesh
Foam::cpm::tankShapes::prismaticTank::outline() const
{
    return tankOutlineMesh(points_, faces_);
}


void Foam::cpm::tankShapes::prismaticTank::writeInfo(Ostream& os) const
{
    os  << "tank: prismatic, length (x) " << length_ << " breadth (y) "
        << breadth_ << " height (z) " << height_ << " m, lower chamfers "
        << lowerHeight_ << " m high x " << lowerWidth_ << " m wide, upper "
        << upperHeight_ << " x " << upperWidth_ << ", bottom centre "
        << origin_ << ", volume " << volume() << nl;
}


// ************************************************************************* //
