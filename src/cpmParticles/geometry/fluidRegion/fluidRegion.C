/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "fluidRegion.H"
#include "cpmTypes.H"
#include "mathematicalConstants.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::Enum<Foam::cpm::fluidRegion::regionType>
Foam::cpm::fluidRegion::regionTypeNames
({
    { regionType::box, "box" },
    { regionType::depth, "depth" },
    { regionType::fillRatio, "fillRatio" },
});

const Foam::Enum<Foam::cpm::fluidRegion::elevationType>
Foam::cpm::fluidRegion::elevationTypeNames
({
    { elevationType::cosine, "cosine" },
    { elevationType::tilt, "tilt" },
});

const Foam::Enum<Foam::vector::components>
Foam::cpm::fluidRegion::horizontalAxisNames
({
    { vector::X, "x" },
    { vector::Y, "y" },
});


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
    depth_(0),
    level_(0),
    elevation_(elevationType::flat),
    amplitude_(0),
    axis_(0),
    sMin_(0),
    length_(0),
    waveNumber_(0),
    tol_(1e-9*mag(tankBounds.span()))
{
    type_ = readChoice(regionTypeNames, dict, "type");
    checkKeywords
    (
        dict,
        type_ == regionType::box
      ? wordList({"min", "max"})
      : type_ == regionType::depth
      ? wordList({"depth"})
      : wordList({"fillRatio"}),
        {"type", "surfaceElevation"}
    );

    if (type_ == regionType::box)
    {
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
    else
    {
        // Any tank: the bounding box cut at the level, the tank's inside
        // test does the rest
        const scalar H = tankBounds.span().z();

        if (type_ == regionType::depth)
        {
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

    level_ = box_.max().z();

    if (dict.found("surfaceElevation"))
    {
        if (!dict.isDict("surfaceElevation"))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'surfaceElevation' of 'fluid' must be a"
                << " sub-dictionary { type cosine|tilt; amplitude ...; ... }"
                << exit(FatalIOError);
        }
        readElevation(dict.subDict("surfaceElevation"), tankBounds);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::cpm::fluidRegion::readElevation
(
    const dictionary& eDict,
    const boundBox& tankBounds
)
{
    elevation_ = readChoice(elevationTypeNames, eDict, "type");
    checkKeywords
    (
        eDict, {"type", "amplitude", "direction", "mode", "wavelength"}
    );

    const vector::components dir
    (
        readChoice(horizontalAxisNames, eDict, "direction")
    );
    axis_ = direction(dir);

    sMin_ = box_.min()[axis_];
    length_ = box_.span()[axis_];
    if (!(length_ > tol_))
    {
        FatalIOErrorInFunction(eDict)
            << "Entry 'direction' of 'fluid/surfaceElevation' is "
            << horizontalAxisNames[dir]
            << ", along which the liquid has no extent (" << length_
            << " m): in 2D use the in-plane horizontal axis"
            << exit(FatalIOError);
    }

    amplitude_ = eDict.get<scalar>("amplitude");
    const scalar zBottom = box_.min().z();
    const scalar zTop = tankBounds.max().z();
    if
    (
        !std::isfinite(amplitude_)
     || !(level_ - mag(amplitude_) > zBottom)
     || level_ + mag(amplitude_) > zTop + tol_
    )
    {
        FatalIOErrorInFunction(eDict)
            << "Entry 'amplitude' of 'fluid/surfaceElevation' is "
            << amplitude_ << ": expected |amplitude| < "
            << level_ - zBottom << " (the still depth, so that the surface"
            << " stays above the bottom) and <= " << zTop - level_
            << " (the room above the still level " << level_ << ")"
            << exit(FatalIOError);
    }

    const bool hasMode = eDict.found("mode");
    const bool hasLambda = eDict.found("wavelength");

    if (elevation_ == elevationType::tilt)
    {
        if (hasMode || hasLambda)
        {
            FatalIOErrorInFunction(eDict)
                << "Entry '" << (hasMode ? "mode" : "wavelength")
                << "' of 'fluid/surfaceElevation' is for type cosine only:"
                << " a tilt is z0 + amplitude (s - s_c)/(l/2)"
                << exit(FatalIOError);
        }
    }
    else
    {
        if (hasMode == hasLambda)
        {
            FatalIOErrorInFunction(eDict)
                << "Entries of 'fluid/surfaceElevation' (type cosine): give"
                << " exactly one of 'mode' (m >= 1, wavelength 2 l/m) and"
                << " 'wavelength' [m]" << exit(FatalIOError);
        }
        scalar lambda = 0;
        if (hasMode)
        {
            const label m = eDict.get<label>("mode");
            if (m < 1)
            {
                FatalIOErrorInFunction(eDict)
                    << "Entry 'mode' of 'fluid/surfaceElevation' is " << m
                    << ": expected an integer >= 1" << exit(FatalIOError);
            }
            lambda = 2*length_/m;
        }
        else
        {
            lambda = eDict.get<scalar>("wavelength");
            if (!(lambda > 0) || !std::isfinite(lambda))
            {
                FatalIOErrorInFunction(eDict)
                    << "Entry 'wavelength' of 'fluid/surfaceElevation' is "
                    << lambda << ": expected > 0 [m]" << exit(FatalIOError);
            }
        }
        waveNumber_ = constant::mathematical::twoPi/lambda;
    }

    // Bounding box up to the crests; the test of contains() does the rest
    point hi(box_.max());
    hi.z() = level_ + mag(amplitude_);
    box_ = boundBox(box_.min(), hi);
}


// ************************************************************************* //
