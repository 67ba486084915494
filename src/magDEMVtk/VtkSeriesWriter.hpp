// magDEM: particle and contact output for ParaView through VTK's XML
// PolyData writer (binary, zlib-compressed, appended data).
//
// Each call of write() makes, in the output directory,
//   <stem>_<n>.vtp: one vertex per particle; point data id, diameter,
//       velocity, force, agglomerate (Agglomerates.hpp, the bond gap of the
//       settings) and, with rotation, angularVelocity;
//   with contactNetwork, <stem>Contacts_<n>.vtp: one line per contact of
//       the neighbour list (ContactNetwork.hpp) between the two centres
//       (the second by minimum image, so that a contact across a periodic
//       face is short), cell data normalForce and tangentialForce (vectors
//       on the first particle, N), their magnitudes normalForceMagnitude
//       and tangentialForceMagnitude, and the particle ids first, second;
// and rewrites <stem>.vtp.series (and <stem>Contacts.vtp.series), the JSON
// index ParaView opens as one time series (SeriesIndex.hpp).
//
// This header names no VTK type: a program that writes output links
// libmagDEMVtk and needs neither VTK's headers nor its flags.
#pragma once

#include "magDEM/analysis/Agglomerates.hpp"
#include "magDEM/core/Domain.hpp"
#include "magDEM/core/Particles.hpp"
#include "magDEM/io/SeriesIndex.hpp"

#include <string>

namespace magDEM {

class Simulation;

struct VtkOutputSettings {
    bool contactNetwork = false;            // also the contacts as lines
    AgglomerateSettings agglomerates;       // the bonds of the agglomerate ids
};

class VtkSeriesWriter {
public:
    VtkSeriesWriter(std::string directory, std::string stem, VtkOutputSettings settings = {});

    // Writes the frame of the simulation's current state at `time`; returns
    // the path of the particle file. Throws std::runtime_error naming the
    // file if VTK cannot write it.
    std::string write(const Simulation& simulation, double time);

    // The same frame from particles alone (a distributed scene gathered on
    // one processor), in the box `domain`, angularVelocity with rotation;
    // without the contact network (std::invalid_argument if the settings
    // ask for it).
    std::string write(const Particles& particles, const Domain& domain, bool rotation, double time);

    // Continue existing series from time t (SeriesIndex::resume).
    void resume(double t);

    const VtkOutputSettings& settings() const { return settings_; }

private:
    std::string directory_;
    std::string stem_;
    VtkOutputSettings settings_;
    SeriesIndex particleIndex_;
    SeriesIndex contactIndex_;
};

} // namespace magDEM
