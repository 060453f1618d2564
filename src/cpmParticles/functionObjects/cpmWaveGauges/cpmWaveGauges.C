/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cpmWaveGauges.H"
#include "vector2D.H"
#include "OStringStream.H"
#include "addToRunTimeSelectionTable.H"

#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(cpmWaveGauges, 0);
    addToRunTimeSelectionTable(functionObject, cpmWaveGauges, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::cpmWaveGauges::readLines(const dictionary& dict)
{
    // Tell the two forms apart by their first tokens: ( ( number ... is a
    // list of (x y), ( ( ( ... a list of line ends
    const ITstream& is = dict.lookup("gauges");
    label t = 0;
    if (t < is.size() && is[t].isLabel())
    {
        ++t;        // optional size prefix
    }
    auto isBegin = [&is](const label i)
    {
        return
            i < is.size() && is[i].isPunctuation()
         && is[i].pToken() == token::BEGIN_LIST;
    };
    if (!isBegin(t))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'gauges': expected a list of (x y) or of"
            << " ((x y z0) (x y z1))" << exit(FatalIOError);
    }

    if (isBegin(t + 1) && isBegin(t + 2))
    {
        lines_ = dict.get<List<Pair<point>>>("gauges");
    }
    else
    {
        const List<vector2D> xy(dict.get<List<vector2D>>("gauges"));

        const vector& g = info_.g();
        if (mag(g.x()) + mag(g.y()) > 1e-6*mag(g) || !(g.z() < 0))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'gauges' as (x y) takes the lines along z, but g"
                << " = " << g << " is not along -z: give the line ends"
                << " ((x y z0) (x y z1)) instead" << exit(FatalIOError);
        }
        const boundBox bb(info_.tank().bounds());
        lines_.setSize(xy.size());
        forAll(xy, i)
        {
            lines_[i] = Pair<point>
            (
                point(xy[i].x(), xy[i].y(), bb.min().z()),
                point(xy[i].x(), xy[i].y(), bb.max().z())
            );
        }
    }

    if (lines_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'gauges' is empty: expected at least one gauge"
            << exit(FatalIOError);
    }
    forAll(lines_, i)
    {
        if (!(mag(lines_[i].second() - lines_[i].first()) > info_.L0()))
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'gauges': gauge " << i << " from "
                << lines_[i].first() << " to " << lines_[i].second()
                << " is shorter than the spacing " << info_.L0()
                << exit(FatalIOError);
        }
    }
}


Foam::scalar Foam::functionObjects::cpmWaveGauges::elevation
(
    const cpm::particleSearch& search,
    const point& a,
    const point& b
)
{
    const cpm::spaceInfo& space = info_.space();
    const cpm::cpmCloudFields& cloud = search.cloud();
    const vectorField& x = cloud.positions();
    const labelField& kind = cloud.kind();
    const scalar re = info_.re();
    const scalar re2 = re*re;

    const vector ab(space.project(b - a));
    const scalar len = mag(ab);
    const vector e(ab/len);

    // 1. Particles within r_e of the line, from r_e before its start to
    //    r_e past its end: the candidates of the cells along the line, in
    //    index order (so that the sums do not depend on the binning)
    near_.clear();
    search.forEachNearSegment
    (
        a - re*e,
        a + (len + re)*e,
        re,
        [this](const label j) { near_.append(j); }
    );
    std::sort(near_.begin(), near_.end());

    s_.clear();
    r2_.clear();
    fluid_.clear();
    for (const label j : near_)
    {
        const vector d(space.project(x[j] - a));
        const scalar s = d & e;
        if (s < -re || s > len + re) continue;
        const scalar r2 = max(magSqr(d) - s*s, scalar(0));
        if (r2 >= re2) continue;
        if (!cloud.owned(j)) continue;
        s_.append(s);
        r2_.append(r2);
        fluid_.append(kind[j] == cpm::FLUID);
    }
    if (Pstream::parRun())
    {
        // Every process's owned particles near the line, everywhere (in
        // process order): the level is then computed alike on all
        List<scalarList> S(Pstream::nProcs()), R(Pstream::nProcs());
        List<boolList> F(Pstream::nProcs());
        S[Pstream::myProcNo()] = s_;
        R[Pstream::myProcNo()] = r2_;
        F[Pstream::myProcNo()] = fluid_;
        Pstream::gatherList(S);
        Pstream::scatterList(S);
        Pstream::gatherList(R);
        Pstream::scatterList(R);
        Pstream::gatherList(F);
        Pstream::scatterList(F);
        s_.clear();
        r2_.clear();
        fluid_.clear();
        forAll(S, proc)
        {
            s_.append(S[proc]);
            r2_.append(R[proc]);
            fluid_.append(F[proc]);
        }
    }
    const label m = s_.size();

    auto alphaAt = [&](const scalar sk)
    {
        scalar nf = 0, nw = 0;
        for (label j = 0; j < m; ++j)
        {
            const scalar w = info_.kernel(r2_[j] + sqr(s_[j] - sk));
            if (fluid_[j]) nf += w; else nw += w;
        }
        return info_.alpha(nf, nw) - 0.5;
    };

    // 2. alpha from the end of the line down, every L0/4, to bracket the
    //    first crossing of 1/2 (the tolerance keeps the count from
    //    depending on round-off in len)
    const label nSamples = label(std::ceil(4*len/info_.L0() - 1e-6));
    const scalar ds = len/nSamples;

    if (integral_)
    {
        // Liquid column height, as OpenFOAM's interfaceHeight: the
        // integral of alpha along the line (trapezoidal, samples L0/4
        // apart); spray above the surface adds only its own small alpha
        scalar h = 0;
        for (label k = 0; k <= nSamples; ++k)
        {
            const scalar a =
                min(max(alphaAt(k*ds) + 0.5, scalar(0)), scalar(1));
            h += ((k == 0 || k == nSamples) ? 0.5 : 1.0)*a*ds;
        }
        return h;
    }

    scalar sHi = len;
    scalar fHi = alphaAt(sHi);
    if (fHi >= 0)
    {
        return len;
    }
    for (label k = 1; k <= nSamples; ++k)
    {
        scalar sLo = len - k*ds;
        scalar fLo = alphaAt(sLo);
        if (fLo < 0)
        {
            sHi = sLo;
            fHi = fLo;
            continue;
        }

        // 3. The level itself, by regula falsi (Illinois), so that the
        //    result does not depend on where the samples fall
        scalar sl = sLo, fl = fLo, sh = sHi, fh = fHi;
        scalar sx = sl;
        int side = 0;
        for (label iter = 0; iter < 30; ++iter)
        {
            sx = (sl*fh - sh*fl)/(fh - fl);
            const scalar fx = alphaAt(sx);
            if (mag(fx) < 1e-12 || mag(sh - sl) < 1e-12*len)
            {
                break;
            }
            if (fx >= 0)
            {
                sl = sx;
                fl = fx;
                if (side == -1) fh *= 0.5;
                side = -1;
            }
            else
            {
                sh = sx;
                fh = fx;
                if (side == 1) fl *= 0.5;
                side = 1;
            }
        }
        return sx;
    }

    return 0;
}


void Foam::functionObjects::cpmWaveGauges::measure
(
    const cpm::particleSearch& search,
    scalarField& h
)
{
    const septernion T(info_.tankPose());
    forAll(lines_, i)
    {
        const point a
        (
            fixedToTank_ ? T.transformPoint(lines_[i].first())
                         : lines_[i].first()
        );
        const point b
        (
            fixedToTank_ ? T.transformPoint(lines_[i].second())
                         : lines_[i].second()
        );
        h[i] = elevation(search, a, b);
    }
}


void Foam::functionObjects::cpmWaveGauges::writeFileHeader()
{
    if (!writeToFile())
    {
        return;
    }
    OFstream& os = file();

    forAll(lines_, i)
    {
        OStringStream ends;
        ends<< lines_[i].first() << ' ' << lines_[i].second();
        if (names_.size())
        {
            ends<< "  " << names_[i];
        }
        writeHeaderValue
        (
            os, "Location " + Foam::name(i), ends.str().c_str()
        );
    }
    writeHeaderValue
    (
        os,
        "Frame",
        fixedToTank_ ? "tank (lines move with the tank)" : "global"
    );
    if (relative_)
    {
        writeHeaderValue
        (
            os,
            "h",
            "Free-surface elevation above the still level [m]"
        );
    }
    else
    {
        writeHeaderValue
        (
            os,
            "h",
            "Free-surface elevation above the location start [m]"
        );
    }

    const Omanip<int> w = valueWidth(1);
    writeCommented(os, "Location");
    forAll(lines_, i)
    {
        os  << w << i;
    }
    os.endl();
    writeCommented(os, "Time");
    forAll(lines_, i)
    {
        os  << w << "h";
    }
    os.endl();
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::cpmWaveGauges::cpmWaveGauges
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    timeFunctionObject(name, runTime),
    writeFile(runTime, name, "height", dict),
    info_(runTime, dict),
    lines_(),
    names_(),
    fixedToTank_(true),
    relative_(false),
    integral_(false),
    h0_(),
    measureH0_(false),
    near_(),
    s_(),
    r2_(),
    fluid_(),
    h_()
{
    readLines(dict);
    h_.setSize(lines_.size(), Zero);
    h0_.setSize(lines_.size(), Zero);

    read(dict);

    // A gauge line that never crosses the liquid domain measures nothing
    {
        const septernion T(info_.tankPose());
        forAll(lines_, i)
        {
            bool crosses = false;
            const label nSample = 200;
            for (label k = 0; k <= nSample && !crosses; ++k)
            {
                const point p
                (
                    lines_[i].first()
                  + (lines_[i].second() - lines_[i].first())*k/nSample
                );
                crosses = info_.inTank
                (
                    fixedToTank_ ? p : T.invTransformPoint(p)
                );
            }
            if (!crosses)
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'gauges': gauge "
                    << (names_.size() ? names_[i] : word(Foam::name(i)))
                    << " from " << lines_[i].first() << " to "
                    << lines_[i].second() << " lies outside the tank"
                    << (fixedToTank_ ? " (tank frame)" : " at the start")
                    << ", whose bounds are " << info_.tank().bounds()
                    << exit(FatalIOError);
            }
        }
    }

    if (relative_)
    {
        scalar zStill = 0;
        if (dict.readIfPresent("stillLevel", zStill))
        {
            forAll(lines_, i)
            {
                const vector ab(lines_[i].second() - lines_[i].first());
                const scalar ez = ab.z()/mag(ab);
                if (mag(ez) < 1e-6)
                {
                    FatalIOErrorInFunction(dict)
                        << "Entry 'stillLevel': gauge " << i
                        << " is horizontal, so a still level z does not"
                        << " give a height along it" << exit(FatalIOError);
                }
                h0_[i] = (zStill - lines_[i].first().z())/ez;
            }
        }
        else if (info_.search().update())
        {
            measure(info_.search(), h0_);
        }
        else
        {
            measureH0_ = true;
        }
    }

    writeFileHeader();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::cpmWaveGauges::read(const dictionary& dict)
{
    timeFunctionObject::read(dict);
    writeFile::read(dict);
    cpm::checkKeywords
    (
        dict,
        {
            "gauges", "names", "fixedToTank", "relative", "stillLevel",
            "method", "cloud"
        },
        cpm::functionObjectKeywords()
    );

    names_.clear();
    dict.readIfPresent("names", names_);
    if (names_.size() && names_.size() != lines_.size())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'names' has " << names_.size() << " names for "
            << lines_.size() << " gauges: expected one per gauge"
            << exit(FatalIOError);
    }

    fixedToTank_ = dict.getOrDefault<bool>("fixedToTank", true);
    relative_ = dict.getOrDefault<bool>("relative", false);

    const word method(dict.getOrDefault<word>("method", "crossing"));
    if (method == "integral") integral_ = true;
    else if (method == "crossing") integral_ = false;
    else
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'method' is '" << method
            << "': expected integral or crossing" << exit(FatalIOError);
    }

    return true;
}


bool Foam::functionObjects::cpmWaveGauges::execute()
{
    cpm::particleSearch& search = info_.search();
    if (!search.update())
    {
        WarningInFunction
            << name() << ": no cloud " << info_.cloudName()
            << " registered at time " << time_.timeName()
            << ": nothing measured" << endl;
        return false;
    }

    if (measureH0_)
    {
        measure(search, h0_);
        measureH0_ = false;
    }

    measure(search, h_);

    if (writeToFile() && Pstream::master())
    {
        OFstream& os = file();
        const Omanip<int> w = valueWidth(1);
        os  << time_.timeName() << tab;
        forAll(h_, i)
        {
            os  << w << (relative_ ? h_[i] - h0_[i] : h_[i]);
        }
        os.endl();
    }

    return true;
}


bool Foam::functionObjects::cpmWaveGauges::write()
{
    return true;
}


// ************************************************************************* //
