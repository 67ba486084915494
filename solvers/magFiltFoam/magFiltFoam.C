/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Application
    magFiltFoam

Description
    Coupled CFD-DEM solver for cake filtration of superparamagnetic beads
    in a magnetic field. The liquid flow model (none | ruth1D | cfd3D) and
    the DEM scene are read from constant/magDEMProperties.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "flowModel.H"
#include "magDEMCloud.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Coupled CFD-DEM solver for magnetic-field-enhanced cake filtration"
    );

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createFields.H"

    particles.write();

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        flow->evolve();
        particles.setLiquidVelocity(flow->superficialVelocity());
        particles.evolve(runTime.deltaTValue());
        particles.report();

        runTime.write();
        if (runTime.writeTime())
        {
            particles.write();
        }

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}
