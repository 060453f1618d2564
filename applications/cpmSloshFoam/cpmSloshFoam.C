/*---------------------------------------------------------------------------*\
  cpmSloshFoam: Consistent Particle Method for violent sloshing
-------------------------------------------------------------------------------
License
    This file is part of cpmSloshFoam.

Application
    cpmSloshFoam

Group
    grpMultiphaseSolvers

Description
    Incompressible free-surface flow in (moving) tanks with the 3D
    Consistent Particle Method (Luo, Koh & Bai): Lagrangian particles, a
    predictor-corrector with a pressure Poisson equation, Taylor-series
    least-squares operators and the spoke free-surface test.

    The case is read from system/ and constant/ (see README); the cloud is
    written at every write time to <time>/lagrangian/cpmCloud, which
    ParaView's OpenFOAM reader opens with the tank outline in
    constant/polyMesh (paraview case.foam). startFrom latestTime continues
    from the cloud of the latest time folder.

    On numerical trouble the run writes the current state and exits with
    status 1. At each write time the log gives the wall time spent and an
    estimate of the wall time left (at the mean rate of the run so far).

    The run's Time is a cpm::cpmTime: every write of a time folder ends with
    <time>/uniform/cpmWriteComplete, startFrom latestTime skips a folder
    without it (a run killed while writing), and values made invalid in
    system/controlDict during the run (runTimeModifiable) are rejected with
    a warning, the run keeping its last valid settings.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include <chrono>

using namespace Foam;
#include "cpmSolver.H"
#include "cpmTime.H"
#include "cpmDomain.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Consistent Particle Method solver for violent sloshing in tanks"
    );

    // setRootCase.H, except that a parallel run creates its processorN
    // folders: the solver decomposes the particles itself (no decomposePar)
    argList args(argc, argv);
    if (Pstream::parRun())
    {
        cpm::prepareProcessorCase(args);
    }
    if (!args.checkRootCase())
    {
        FatalError.exit();
    }

    // createTime.H, with the restart and run-time checks of cpmTime
    Info<< "Create time\n" << endl;
    cpm::cpmTime runTime(Time::controlDictName, args);

    cpm::cpmSolver cpm(runTime);

    Info<< "\nStarting time loop\n" << endl;

    const auto wallStart = std::chrono::steady_clock::now();
    const scalar simStart = runTime.value();

    while (runTime.run())
    {
        cpm.setDeltaT();

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        if (!cpm.evolve())
        {
            runTime.writeNow();
            Info<< nl << "--> cpmSloshFoam: " << cpm.troubleMessage().c_str()
                << nl << "    The state at this time was written to "
                << (
                       Pstream::parRun()
                     ? runTime.globalPath()/"processor*"/runTime.timeName()
                     : runTime.timePath()
                   )
                << nl << endl;
            Serr<< "--> cpmSloshFoam: " << cpm.troubleMessage().c_str()
                << endl;

            // argList's destructor would end the run with status 0
            UPstream::exit(1);
        }

        if (runTime.write())
        {
            const scalar wall = std::chrono::duration<double>
            (
                std::chrono::steady_clock::now() - wallStart
            ).count();
            const scalar done = runTime.value() - simStart;
            const scalar left = runTime.endTime().value() - runTime.value();
            Info<< "cpmSloshFoam: wrote time " << runTime.timeName()
                << ", wall time " << label(wall + 0.5) << " s";
            if (done > 0)
            {
                Info<< ", estimated wall time left "
                    << label(wall/done*max(left, scalar(0)) + 0.5) << " s ("
                    << label(100*done/(done + max(left, scalar(0))) + 0.5)
                    << " % of the run done)";
            }
            Info<< nl;
        }

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
