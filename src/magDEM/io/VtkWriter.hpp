// magDEM: particle output for ParaView as a VTK PolyData series.
//
// Each call of write() makes <dir>/<stem>_<index>.vtp (XML PolyData, one
// vertex per particle, point data: id, diameter, velocity, force, and with
// rotation angularVelocity) and
// rewrites <dir>/<stem>.vtp.series, the JSON index with the times that
// ParaView reads as one time series.
#pragma once

#include "magDEM/core/Particles.hpp"

#include <string>
#include <utility>
#include <vector>

namespace magDEM {

class VtkSeriesWriter {
public:
    VtkSeriesWriter(std::string directory, std::string stem);

    // Returns the path of the file written. rotation: also the angular velocities.
    std::string write(const Particles& particles, double time, bool rotation = false);

    // Continue an existing series from time t: keep the frames of the
    // index file up to t (the restart state itself), drop the later ones
    // (a restarted run rewrites them).
    void resume(double t);

private:
    void writeSeriesIndex() const;

    std::string directory_;
    std::string stem_;
    std::vector<std::pair<std::string, double>> frames_;
};

} // namespace magDEM
