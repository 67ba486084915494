#include "magDEM/scene/Insertion.hpp"

#include "magDEM/core/Random.hpp"

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace magDEM {

namespace {

// Hash grid of accepted particles for the local overlap test.
class InsertionGrid {
public:
    InsertionGrid(const Domain& domain, double cell) : domain_(domain), cell_(cell)
    {
        const Vec3 L = domain.length();
        for (int a = 0; a < 3; ++a) n_[a] = std::max(1, static_cast<int>(std::floor(L[a] / cell)));
    }

    bool overlaps(const Vec3& x, double d, const Particles& p) const
    {
        const auto c = cellOf(x);
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dz = -1; dz <= 1; ++dz) {
                    const auto it = cells_.find(key(c[0] + dx, c[1] + dy, c[2] + dz));
                    if (it == cells_.end()) continue;
                    for (Index j : it->second) {
                        const double contact = 0.5 * (d + p.diameter[j]);
                        if (domain_.minimumImage(x - p.position[j]).squaredNorm() < contact * contact)
                            return true;
                    }
                }
        return false;
    }

    void insert(const Vec3& x, Index i) { const auto c = cellOf(x); cells_[key(c[0], c[1], c[2])].push_back(i); }

private:
    std::array<int, 3> cellOf(const Vec3& x) const
    {
        std::array<int, 3> c{};
        for (int a = 0; a < 3; ++a)
            c[a] = std::min(n_[a] - 1, std::max(0, static_cast<int>((x[a] - domain_.lo[a]) / cell_)));
        return c;
    }
    long long key(int i, int j, int k) const
    {
        if (domain_.periodicX) i = (i % n_[0] + n_[0]) % n_[0];
        if (domain_.periodicY) j = (j % n_[1] + n_[1]) % n_[1];
        return (static_cast<long long>(i) * 1000003LL + j) * 1000003LL + k;
    }

    const Domain& domain_;
    double cell_;
    int n_[3];
    std::unordered_map<long long, std::vector<Index>> cells_;
};

} // namespace

Particles insertRandom(const Domain& domain, const InsertionSettings& s)
{
    if (s.diameter <= 0.0) throw std::invalid_argument("insertion: diameter must be > 0");
    if (s.diameterSpread < 0.0 || s.diameterSpread >= 1.0)
        throw std::invalid_argument("insertion: diameterSpread must be in [0, 1)");
    const double zMin = s.zMax > s.zMin ? s.zMin : domain.lo.z();
    const double zMax = s.zMax > s.zMin ? s.zMax : domain.hi.z();
    const Vec3 L = domain.length();
    const double regionVolume = L.x() * L.y() * (zMax - zMin);
    const long count = s.count > 0 ? s.count
                                   : std::lround(s.solidFraction * regionVolume / sphereVolume(s.diameter));
    if (count <= 0) throw std::invalid_argument("insertion: the target gives no particle");

    const double dMax = s.diameter * (1.0 + s.diameterSpread);
    InsertionGrid grid(domain, dMax);
    Random random(s.seed);
    Particles p;
    p.reserve(static_cast<Index>(count));
    for (long n = 0; n < count; ++n) {
        const double d = s.diameter * (1.0 + s.diameterSpread * (2.0 * random.uniform() - 1.0));
        const double a = 0.5 * d;
        long attempt = 0;
        for (;; ++attempt) {
            if (attempt >= s.maxAttemptsPerParticle) {
                std::ostringstream msg;
                msg << "insertion: placed " << n << " of " << count << " particles (solid fraction "
                    << n * sphereVolume(s.diameter) / regionVolume
                    << "); the target is too dense for random insertion (limit about 0.38)";
                throw std::runtime_error(msg.str());
            }
            const Vec3 x(domain.lo.x() + L.x() * random.uniform(), domain.lo.y() + L.y() * random.uniform(),
                         random.uniform(zMin + a, zMax - a));
            if (grid.overlaps(x, d, p)) continue;
            grid.insert(x, p.add(x, d, s.solidDensity));
            break;
        }
    }
    return p;
}

Particles readPositions(const std::string& path, double solidDensity)
{
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open particle file '" + path + "'");
    Particles p;
    std::string line;
    long lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::istringstream fields(line);
        double x, y, z, d;
        if (!(fields >> x)) continue; // blank line
        if (!(fields >> y >> z >> d) || d <= 0.0)
            throw std::runtime_error(path + ":" + std::to_string(lineNumber)
                                     + ": expected 'x y z diameter' (m, diameter > 0)");
        p.add(Vec3(x, y, z), d, solidDensity);
    }
    if (p.size() == 0) throw std::runtime_error("particle file '" + path + "' holds no particle");
    return p;
}

} // namespace magDEM
