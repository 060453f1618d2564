/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

\*---------------------------------------------------------------------------*/

#include "cpmProbes.H"
#include "PstreamReduceOps.H"
#include "IOmanip.H"
#include "addToRunTimeSelectionTable.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(cpmProbes, 0);
    addToRunTimeSelectionTable(functionObject, cpmProbes, dictionary);
}
}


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


std::string Foam::functionObjects::cpmProbes::probeName
(
    const label probei
) const
{
    OStringStream os;
    os  << "probe " << probei;
    if (names_.size())
    {
        os  << " (" << names_[probei] << ')';
    }
    os  << " at " << locations_[probei];
    return os.str();
}


void Foam::functionObjects::cpmProbes::setFaces(const dictionary& dict)
{
    const label nProbes = locations_.size();

    const bool hasOne = dict.found("diameter", keyType::LITERAL);
    const bool hasList = dict.found("diameters", keyType::LITERAL);
    if (hasOne && hasList)
    {
        FatalIOErrorInFunction(dict)
            << "Entries 'diameter' and 'diameters' both given: expected one"
            << " of them (diameter for all probes, or one per probe)"
            << exit(FatalIOError);
    }
    const word key(hasList ? "diameters" : "diameter");

    diameter_.setSize(nProbes, Zero);
    if (hasList)
    {
        diameter_ = dict.get<scalarField>("diameters");
        if (diameter_.size() != nProbes)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'diameters' has " << diameter_.size()
                << " values for " << nProbes
                << " probeLocations: expected one per probe"
                << exit(FatalIOError);
        }
    }
    else if (hasOne)
    {
        diameter_ = dict.get<scalar>("diameter");
    }
    forAll(diameter_, probei)
    {
        if (!(diameter_[probei] >= 0))
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << key << "' is " << diameter_[probei]
                << " for " << probeName(probei).c_str()
                << ": expected a sensor diameter >= 0 [m] (0: a point)"
                << exit(FatalIOError);
        }
        if (diameter_[probei] > 0 && !fixedToTank_)
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << key << "' is " << diameter_[probei]
                << " for " << probeName(probei).c_str()
                << " with fixedToTank no: a sensor face lies on a tank"
                << " wall and moves with it; expected fixedToTank yes (the"
                << " location in tank coordinates) or diameter 0"
                << exit(FatalIOError);
        }
    }

    // The faces, in the tank frame
    const scalar L0 = info_.L0();
    DynamicList<point> pts;
    DynamicList<scalar> wts;
    normal_.setSize(nProbes, Zero);
    faceStart_.setSize(nProbes + 1);
    faceStart_[0] = 0;
    forAll(locations_, probei)
    {
        const scalar D = diameter_[probei];
        if (D > 0)
        {
            const cpm::sensorFace face
            (
                info_.space(), info_.tank(), locations_[probei], D, L0
            );
            if (!face.onWall())
            {
                FatalIOErrorInFunction(dict)
                    << "Entry '" << key << "' is " << D << " for "
                    << probeName(probei).c_str()
                    << ", which is not on a wall face (no wall within"
                    << " L0 = " << L0 << " m, no wall normal): a sensor"
                    << " face lies on a wall; expected the location on the"
                    << " inner face of a wall (tank coordinates) or"
                    << " diameter 0" << exit(FatalIOError);
            }
            normal_[probei] = face.normal();
            pts.append(face.points());
            wts.append(face.weights());

            if (face.nOffWall())
            {
                WarningInFunction
                    << name() << ": the sensor face of "
                    << probeName(probei).c_str()
                    << " (diameter " << D << " m, normal " << face.normal()
                    << ") has " << face.nOffWall() << " of "
                    << face.points().size() << " points further than L0"
                    << " from the wall, up to " << face.maxOffWall()
                    << " m from the centre: is the face larger than the"
                    << " wall it sits on?" << endl;
            }
        }
        faceStart_[probei + 1] = pts.size();
    }
    facePoints_.transfer(pts);
    faceWeight_.transfer(wts);

    const label nSamples = nProbes + facePoints_.size();
    xGlobal_.setSize(nSamples);
    pSample_.setSize(nSamples, Zero);
    nSample_.setSize(nSamples, Zero);
    near_.setSize(nSamples);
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
    pressure_(info_),
    locations_(dict.get<pointField>("probeLocations")),
    names_(),
    fixedToTank_(true),
    diameter_(),
    normal_(),
    faceStart_(),
    facePoints_(),
    faceWeight_(),
    pFile_(),
    pPointFile_(),
    nFile_(),
    xGlobal_(),
    pSample_(),
    nSample_(),
    pValue_(locations_.size(), Zero),
    pPoint_(locations_.size(), Zero),
    nUsed_(locations_.size(), Zero),
    near_(),
    impacts_(),
    impactsFile_()
{
    if (locations_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'probeLocations' is empty: expected a list of points"
            << exit(FatalIOError);
    }

    read(dict);

    {
        const septernion T(info_.tankPose());
        forAll(locations_, i)
        {
            const point pt
            (
                fixedToTank_ ? locations_[i]
              : T.invTransformPoint(locations_[i])
            );
            if (!info_.inTank(pt))
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'probeLocations': probe "
                    << (names_.size() ? names_[i] : word(Foam::name(i)))
                    << " at " << locations_[i] << " lies outside the tank"
                    << (fixedToTank_ ? " (tank frame)" : " at the start")
                    << ", whose bounds are " << info_.tank().bounds()
                    << exit(FatalIOError);
            }
        }
    }

    setFaces(dict);

    if (Pstream::master())
    {
        fileName dir
        (
            time_.globalPath()/functionObject::outputPrefix/this->name()
           /time_.timeName()
        );
        dir.clean();
        pFile_ = openFile(dir, "p");
        if (facePoints_.size())
        {
            pPointFile_ = openFile(dir, "pPoint");
        }
        nFile_ = openFile(dir, "nParticles");
        impactsFile_ = dir/"impacts.dat";
    }

    const dictionary* impactsDict = dict.findDict("impacts");
    if (impactsDict)
    {
        impacts_.reset
        (
            new cpm::impactStatistics(*impactsDict, locations_.size())
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::cpmProbes::read(const dictionary& dict)
{
    timeFunctionObject::read(dict);
    cpm::checkKeywords
    (
        dict,
        {
            "probeLocations", "names", "fixedToTank", "diameter",
            "diameters", "cloud", "impacts"
        },
        cpm::functionObjectKeywords()
    );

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
    if (!fixedToTank_ && facePoints_.size())
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'fixedToTank' is no for probes with a sensor diameter:"
            << " a sensor face lies on a tank wall and moves with it;"
            << " expected fixedToTank yes" << exit(FatalIOError);
    }

    return true;
}


bool Foam::functionObjects::cpmProbes::execute()
{
    cpm::particleSearch& search = info_.search();
    if (!search.update())
    {
        WarningInFunction
            << name() << ": no cloud " << info_.cloudName()
            << " registered at time " << time_.timeName()
            << ": nothing sampled" << endl;
        return false;
    }

    const septernion T(info_.tankPose());
    const label nProbes = locations_.size();
    forAll(locations_, probei)
    {
        xGlobal_[probei] =
            fixedToTank_ ? T.transformPoint(locations_[probei])
                         : locations_[probei];
    }
    forAll(facePoints_, k)
    {
        xGlobal_[nProbes + k] = T.transformPoint(facePoints_[k]);
    }

    const label nSamples = xGlobal_.size();
    const cpm::cpmCloudFields& cloud = search.cloud();
    #pragma omp parallel for schedule(dynamic)
    for (label s = 0; s < nSamples; ++s)
    {
        // A parallel run: the process whose box holds the point samples
        // it (its ghosts make the neighbourhood whole), the others give 0
        if (cloud.ownsPoint(T.invTransformPoint(xGlobal_[s])))
        {
            pSample_[s] = pressure_.estimate
            (
                search, xGlobal_[s], near_[s], nSample_[s]
            );
        }
        else
        {
            pSample_[s] = 0;
            nSample_[s] = 0;
        }
    }
    if (Pstream::parRun())
    {
        reduce(pSample_, sumOp<scalarField>());
        labelField n(nSample_);
        reduce(n, sumOp<labelField>());
        nSample_ = n;
    }

    for (label probei = 0; probei < nProbes; ++probei)
    {
        pPoint_[probei] = pSample_[probei];
        nUsed_[probei] = nSample_[probei];
        const label k0 = faceStart_[probei], k1 = faceStart_[probei + 1];
        if (k1 > k0)
        {
            scalar sum = 0;
            for (label k = k0; k < k1; ++k)
            {
                sum += faceWeight_[k]*pSample_[nProbes + k];
            }
            pValue_[probei] = sum;
        }
        else
        {
            pValue_[probei] = pPoint_[probei];
        }
    }

    if (impacts_.valid())
    {
        impacts_->sample(time_.value(), pValue_);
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

        if (pPointFile_.valid())
        {
            OFstream& oq = *pPointFile_;
            oq  << setw(w) << time_.timeOutputValue();
            forAll(locations_, probei)
            {
                oq  << ' ' << setw(w) << pPoint_[probei];
            }
            oq  << endl;
        }
    }

    return true;
}


bool Foam::functionObjects::cpmProbes::write()
{
    if (impacts_.valid() && impacts_->changed() && Pstream::master())
    {
        OFstream os(impactsFile_);
        impacts_->writeTable(os, names_);
    }
    return true;
}


bool Foam::functionObjects::cpmProbes::end()
{
    if (impacts_.valid() && Pstream::master())
    {
        OFstream os(impactsFile_);
        impacts_->writeTable(os, names_);
    }
    return true;
}


// ************************************************************************* //
