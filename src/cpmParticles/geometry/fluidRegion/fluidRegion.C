/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "fluidRegion.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::cpm::fluidRegion::fluidRegion
(
    const dictionary& dict,
    const boundBox& tankBounds
)
:
    dict_(dict),
    type_(regionType::box),
    box_(),
    depth_(0)
{
    const word t(dict.get<word>("type"));

    if (t == "box")
    {
        type_ = regionType::box;
        const point lo(dict.get<point>("min"));
        const point hi(dict.get<point>("max"));

        for (direction d = 0; d < 3; ++d)
        {
            if (hi[d] <= lo[d] && tankBounds.span()[d] > 0)
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'fluid': max " << hi << " must exceed min "
                    << lo << " in every direction" << exit(FatalIOError);
            }
        }

        const scalar tol = 1e-9*mag(tankBounds.span());
        boundBox grown(tankBounds);
        grown.inflate(tol/mag(tankBounds.span()));

        if (!grown.contains(lo) || !grown.contains(hi))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'fluid': the liquid box (" << lo << " " << hi
                << ") is not inside the tank, whose bounds are "
                << tankBounds << exit(FatalIOError);
        }
        box_ = boundBox(lo, hi);
    }
    else if (t == "depth" || t == "fillRatio")
    {
        // Any tank: the bounding box cut at the level, the tank's inside
        // test does the rest
        const scalar H = tankBounds.span().z();

        if (t == "depth")
        {
            type_ = regionType::depth;
            depth_ = dict.get<scalar>("depth");

            if (!(depth_ > 0 && depth_ <= H))
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'depth' of 'fluid' is " << depth_
                    << ": expected 0 < depth <= tank height " << H
                    << exit(FatalIOError);
            }
        }
        else
        {
            type_ = regionType::fillRatio;
            const scalar r = dict.get<scalar>("fillRatio");

            if (!(r > 0 && r <= 1))
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'fillRatio' of 'fluid' is " << r
                    << ": expected 0 < fillRatio (= depth/tank height) <= 1"
                    << exit(FatalIOError);
            }
            depth_ = r*H;
        }

        point hi(tankBounds.max());
        hi.z() = tankBounds.min().z() + depth_;
        box_ = boundBox(tankBounds.min(), hi);
    }
    else
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'type' of 'fluid' is '" << t
            << "': expected box, depth or fillRatio" << exit(FatalIOError);
    }
}


// ************************************************************************* //
