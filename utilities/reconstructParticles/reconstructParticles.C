/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Application
    reconstructParticles

Description
    The particle state of the whole scene from a decomposed run
    (doc/theory/parallel.md, "Output and restart"): for every selected time
    of processor0, the owned beads of every processor's
    processor<r>/<time>/uniform/magDEM/particles.dat in one
    <time>/uniform/magDEM/particles.dat of the case, ordered by id (an id
    held by two processors is an error). The engine states stay the
    processors' own: an engineState.dat in the case's time folder (the one
    reconstructPar copies from processor 0) is removed, so that a serial run
    from the time continues from the beads without their history, as its
    log says.

Usage
    reconstructParticles [-latestTime] [-time <ranges>]   (after or without
    reconstructPar)

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "timeSelector.H"
#include "Time.H"
#include "OSspecific.H"
#include "magDEMAdapter.H"

#include "magDEM/io/ParticleState.hpp"

#include <algorithm>
#include <numeric>

using namespace Foam;

namespace
{

// The processor folders of the case: processor0 ... processor<N-1>
label processorCount(const fileName& casePath)
{
    label n = 0;
    while (isDir(casePath/("processor" + Foam::name(n))))
    {
        ++n;
    }
    return n;
}


// Every processor's beads at the time, ordered by id, each id once
magDEM::Particles mergedParticles(const fileName& casePath, label processors, const word& time)
{
    // the masses are not written: any density reads the rows
    const double anyDensity = 1;
    magDEM::Particles all;
    for (label r = 0; r < processors; ++r)
    {
        const fileName state
        (
            casePath/("processor" + Foam::name(r))/time/"uniform"/"magDEM"/"particles.dat"
        );
        const magDEM::Particles mine = magDEMAdapter::guarded("reading the particle state", [&]
        {
            return magDEM::readParticleState(state, anyDensity);
        });
        for (magDEM::Index i = 0; i < mine.size(); ++i)
        {
            const magDEM::Index k = all.add
            (
                mine.position[i], mine.diameter[i], anyDensity, mine.velocity[i]
            );
            all.id[k] = mine.id[i];
            all.angularVelocity[k] = mine.angularVelocity[i];
        }
    }
    std::vector<magDEM::Index> order(all.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](magDEM::Index a, magDEM::Index b)
    {
        return all.id[a] < all.id[b];
    });
    for (std::size_t k = 1; k < order.size(); ++k)
    {
        if (all.id[order[k]] == all.id[order[k - 1]])
        {
            FatalErrorInFunction
                << "Particle id " << all.id[order[k]] << " is held by two processors at time "
                << time << " (processor*/" << time << "/uniform/magDEM/particles.dat):"
                << " not the states of one decomposed run" << exit(FatalError);
        }
    }
    all.permute(order);
    return all;
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "The particle state of the whole scene from the processors' states"
        " of a decomposed run"
    );
    argList::noParallel();
    timeSelector::addOptions();
    #include "setRootCase.H"

    const fileName casePath(args.path());
    const label processors = processorCount(casePath);
    if (processors == 0)
    {
        FatalErrorInFunction
            << "No processor0 folder in " << casePath << ": not a decomposed case"
            << exit(FatalError);
    }
    Time processor0(Time::controlDictName, args.rootPath(), args.caseName()/"processor0");
    const instantList times = timeSelector::select(processor0.times(), args);

    for (const instant& t : times)
    {
        const fileName state(casePath/t.name()/"uniform"/"magDEM"/"particles.dat");
        if (!isFile(processor0.path()/t.name()/"uniform"/"magDEM"/"particles.dat"))
        {
            continue;  // a time without particles (e.g. constant)
        }
        const magDEM::Particles all = mergedParticles(casePath, processors, t.name());
        mkDir(state.path());
        magDEMAdapter::guarded("writing the particles", [&]
        {
            magDEM::writeParticleState(state, all);
        });
        const fileName engineState(state.path()/"engineState.dat");
        if (isFile(engineState))
        {
            rm(engineState);
        }
        Info<< "Time " << t.name() << ": " << all.size() << " particles of " << processors
            << " processors in " << state << " (without an engine state: a serial run from"
            << " it continues without contact history)" << endl;
    }
    Info<< "End" << endl;
    return 0;
}
