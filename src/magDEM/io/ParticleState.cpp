#include "magDEM/io/ParticleState.hpp"

#include "magDEM/io/AtomicFile.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace magDEM {

namespace {
// Nothing but white space is left in the row.
bool endOfRow(std::istringstream& fields)
{
    fields >> std::ws;
    return fields.eof();
}
} // namespace

void writeParticleState(const std::string& path, const Particles& p)
{
    std::string text = "# magDEM particle state: id x y z vx vy vz d wx wy wz (SI units)\n";
    char row[512];
    for (Index i = 0; i < p.size(); ++i) {
        const Vec3& x = p.position[i];
        const Vec3& v = p.velocity[i];
        const Vec3& w = p.angularVelocity[i];
        std::snprintf(row, sizeof row,
                      "%lld %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n",
                      static_cast<long long>(p.id[i]), x.x(), x.y(), x.z(), v.x(), v.y(), v.z(),
                      p.diameter[i], w.x(), w.y(), w.z());
        text += row;
    }
    writeFileAtomically(path, text);
}

Particles readParticleState(const std::string& path, double solidDensity)
{
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open particle state '" + path + "'");
    Particles p;
    std::string line;
    long lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        if (line.empty() || line[0] == '#') continue;
        std::istringstream fields(line);
        long long id;
        double x, y, z, vx, vy, vz, d;
        Vec3 w = Vec3::Zero();
        const bool valid = (fields >> id >> x >> y >> z >> vx >> vy >> vz >> d) && d > 0.0
                           && (endOfRow(fields) || (fields >> w.x() >> w.y() >> w.z() && endOfRow(fields)));
        if (!valid)
            throw std::runtime_error(path + ":" + std::to_string(lineNumber)
                                     + ": expected 'id x y z vx vy vz d [wx wy wz]' with d > 0");
        const Index i = p.add(Vec3(x, y, z), d, solidDensity, Vec3(vx, vy, vz));
        p.id[i] = id;
        p.angularVelocity[i] = w;
    }
    if (p.size() == 0) throw std::runtime_error("particle state '" + path + "' holds no particle");
    p.nextId = *std::max_element(p.id.begin(), p.id.end()) + 1;
    return p;
}

} // namespace magDEM
