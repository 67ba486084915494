/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Description
    Beads between the processors of a distributed DEM, for what needs the
    whole scene at once (doc/theory/parallel.md): the start of a run (every
    processor's beads read, merged, then each keeps those it owns) and the
    cake analysis at its cadence (the deposit is a connectivity through
    contacts, across slab faces).

    Each bead travels as its id, position, velocity, force, angular
    velocity, diameter, mass and frozen flag, doubles to the last bit (the
    ids are below 2^53).

SourceFiles
    particleExchange.C

\*---------------------------------------------------------------------------*/

#ifndef particleExchange_H
#define particleExchange_H

#include "magDEM/core/Particles.hpp"

namespace Foam
{

//- The first n beads of particles (a distributed scene's owned ones)
magDEM::Particles firstParticles(const magDEM::Particles& particles, magDEM::Index n);

//- Every processor's beads on every processor, ordered by id, each id
//  once (the first processor's copy of an id held by several); nextId the
//  largest
magDEM::Particles allGatherParticles(const magDEM::Particles& mine);

} // End namespace Foam

#endif
