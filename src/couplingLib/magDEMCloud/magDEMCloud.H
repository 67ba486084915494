/*---------------------------------------------------------------------------*\
Class
    Foam::magDEMCloud

Description
    The DEM side of magFiltFoam: builds the magDEM scene from
    constant/magDEMProperties and the mesh, prints the force audit, advances
    the particles over each solver time step in DEM substeps, and writes
    them for ParaView as VTK/particles.vtp.series at every write time.

    Errors of the DEM (bad settings, an unstable trajectory) stop the run
    with a FatalError carrying the diagnosis; time directories already
    written are kept.

SourceFiles
    magDEMCloud.C

\*---------------------------------------------------------------------------*/

#ifndef magDEMCloud_H
#define magDEMCloud_H

#include "fvMesh.H"
#include "IOdictionary.H"

#include "magDEM/io/VtkWriter.hpp"
#include "magDEM/scene/Simulation.hpp"

#include <memory>

namespace Foam
{

class magDEMCloud
{
    const fvMesh& mesh_;
    std::unique_ptr<magDEM::Simulation> simulation_;
    magDEM::VtkSeriesWriter writer_;

public:

    magDEMCloud(const fvMesh& mesh, const dictionary& dict);

    //- Advance the particles over deltaT in substeps of the DEM time step
    void evolve(scalar deltaT);

    //- Uniform liquid velocity felt by every particle [m/s]
    void setLiquidVelocity(const vector& u);

    //- Write the particles (VTK series) for the current time
    void write();

    //- Report of the step: particles, substeps, neighbour pairs
    void report() const;

    magDEM::Simulation& simulation() { return *simulation_; }
    const magDEM::Simulation& simulation() const { return *simulation_; }
};

} // End namespace Foam

#endif
