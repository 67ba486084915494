/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Application
    magFiltFoam

Description
    Coupled CFD-DEM solver for cake filtration of superparamagnetic beads
    in a magnetic field. The liquid flow model (none | ruth1D | cfd3D) and
    the DEM scene are read from constant/magDEMProperties. A run started
    from a written time continues from it exactly (startFrom latestTime:
    from the last complete one, timeDirectories.H).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "flowModel.H"
#include "magDEMCloud.H"
#include "timeDirectories.H"
#include "progressReport.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Coupled CFD-DEM solver for magnetic-field-enhanced cake filtration"
    );

    #include "setRootCase.H"
    timeDirectories::removeIncomplete(args);  // resume from a complete time only
    #include "createTime.H"
    timeDirectories::continueClock(runTime);
    #include "createMesh.H"
    #include "createFields.H"

    if (!isFile(magDEMCloud::stateFile(runTime, runTime.timeName())))
    {
        particles.writeParticles();  // the initial state
        timeDirectories::markComplete(runTime);
    }

    Info<< "\nStarting time loop\n" << endl;
    progressReport progress(runTime);
    progress.start(particles);

    while (runTime.run())
    {
        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        // the liquid first (from the current cake), then the particles
        flow->advance(particles, runTime.deltaTValue());
        particles.report();
        progress.stepDone(particles);

        const bool lastStep = flow->finished();
        if (lastStep)
        {
            Info<< "The flow model has finished: ending the run" << endl;
            runTime.writeAndEnd();
        }
        else
        {
            runTime.write();
        }
        if (runTime.writeTime() || lastStep)
        {
            particles.writeParticles();
            flow->write();
            timeDirectories::markComplete(runTime);  // last: the directory is complete
        }

        runTime.printExecutionTime(Info);
    }

    flow->reportCost();
    Info<< "End\n" << endl;

    return 0;
}
