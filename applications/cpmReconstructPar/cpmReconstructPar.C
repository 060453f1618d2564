/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Application
    cpmReconstructPar

Description
    Gathers the clouds of a parallel cpmSloshFoam run,
    processorN/<time>/lagrangian/cpmCloud, into the serial layout
    <time>/lagrangian/cpmCloud (the fluid particles of processor 0, 1, ...
    first, then their walls), as OpenFOAM's reconstructPar does for a mesh
    case; with each time's tank outline (<time>/polyMesh/points of a moving
    tank), its uniform/ folder and constant/polyMesh. A serial
    cpmSloshFoam run restarts from the result, on one process or, through
    a new parallel run, on any number.

Usage
    cpmReconstructPar [-case dir] [-latestTime | -time ranges] [-newTimes]

    -newTimes: only the times not yet in the case.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "timeSelector.H"
#include "cpmCloudFields.H"
#include "cpmTypes.H"
#include "OSspecific.H"
#include "polyMesh.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Gather the processorN clouds of a parallel cpmSloshFoam run into"
        " the serial layout"
    );
    timeSelector::addOptions(true, true);
    argList::noParallel();
    argList::addBoolOption("newTimes", "only times not in the case yet");
    #include "setRootCase.H"

    Info<< "Create time\n" << endl;
    Time runTime
    (
        Time::controlDictName, args.rootPath(), args.caseName(),
        word("system"), word("constant"), false
    );

    label nProcs = 0;
    while (isDir(args.path()/("processor" + Foam::name(nProcs)))) ++nProcs;
    if (nProcs == 0)
    {
        FatalErrorInFunction
            << "No processor directories in " << args.path()
            << ": nothing to reconstruct (run cpmSloshFoam -parallel first)"
            << exit(FatalError);
    }

    PtrList<Time> procTimes(nProcs);
    forAll(procTimes, proc)
    {
        procTimes.set
        (
            proc,
            new Time
            (
                Time::controlDictName, args.rootPath(),
                args.caseName()/("processor" + Foam::name(proc)),
                word("system"), word("constant"), false
            )
        );
    }

    const instantList times =
        timeSelector::select(procTimes[0].times(), args);
    const bool newTimes = args.found("newTimes");

    // The tank outline: every processor writes the same one
    const fileName meshDir("constant"/polyMesh::meshSubDir);
    if (!isDir(args.path()/meshDir))
    {
        cp(args.path()/"processor0"/meshDir, args.path()/"constant");
    }

    label nDone = 0;
    for (const instant& t : times)
    {
        const word& name = t.name();
        if (newTimes && isDir(args.path()/name/"lagrangian"))
        {
            continue;
        }

        DynamicList<vector> x, U, a;
        DynamicList<scalar> p, rho;
        DynamicList<label> kind, fs;
        label nFluid = 0;
        for (label pass = 0; pass < 2; ++pass)
        {
            // Pass 0: the fluid of every processor; pass 1: the walls
            forAll(procTimes, proc)
            {
                Time& pt = procTimes[proc];
                pt.setTime(t, 0);
                if (!cpm::cpmCloudFields::found(pt))
                {
                    FatalErrorInFunction
                        << "No cloud in " << pt.timePath()
                        << "/lagrangian: an incomplete time folder"
                        << exit(FatalError);
                }
                const cpm::cpmCloudFields c(pt, IOobject::MUST_READ);
                forAll(c.kind(), i)
                {
                    const bool fluid = (c.kind()[i] == cpm::FLUID);
                    if (fluid != (pass == 0)) continue;
                    x.append(c.positions()[i]);
                    U.append(c.U()[i]);
                    a.append(c.a()[i]);
                    p.append(c.p()[i]);
                    rho.append(c.rho()[i]);
                    kind.append(c.kind()[i]);
                    fs.append(c.freeSurface()[i]);
                }
            }
            if (pass == 0) nFluid = x.size();
        }

        runTime.setTime(t, 0);
        cpm::cpmCloudFields out(runTime);
        out.setSize(x.size());
        forAll(x, i)
        {
            out.positions()[i] = x[i];
            out.U()[i] = U[i];
            out.a()[i] = a[i];
            out.p()[i] = p[i];
            out.rho()[i] = rho[i];
            out.kind()[i] = kind[i];
            out.freeSurface()[i] = fs[i];
        }
        out.write();

        // The tank's pose and the time's state
        const fileName proc0(args.path()/"processor0"/name);
        for (const word& d : {word("polyMesh"), word("uniform")})
        {
            if (isDir(proc0/d))
            {
                cp(proc0/d, args.path()/name);
            }
        }
        Info<< "Time " << name << ": " << nFluid << " fluid and "
            << x.size() - nFluid << " wall particles from " << nProcs
            << " processors" << nl;
        ++nDone;
    }

    Info<< nl << "Reconstructed " << nDone << " times" << nl << "End\n"
        << endl;
    return 0;
}


// ************************************************************************* //
