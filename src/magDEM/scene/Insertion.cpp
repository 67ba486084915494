#include "magDEM/scene/Insertion.hpp"

#include "magDEM/analysis/Agglomerates.hpp"
#include "magDEM/core/Random.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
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

SizeDistribution sizeDistributionOf(const InsertionSettings& s)
{
    SizeDistributionSettings sizes = s.distribution;
    if (sizes.type == SizeDistributionSettings::Type::uniform) {
        sizes.diameter = s.diameter;
        sizes.spread = s.diameterSpread;
    }
    return SizeDistribution(sizes);
}

Particles insertRandom(const Domain& domain, const InsertionSettings& s)
{
    const SizeDistribution sizes = sizeDistributionOf(s);
    const double zMin = s.zMax > s.zMin ? s.zMin : domain.lo.z();
    const double zMax = s.zMax > s.zMin ? s.zMax : domain.hi.z();
    const Vec3 L = domain.length();
    const double regionVolume = L.x() * L.y() * (zMax - zMin);
    const long count = s.count > 0 ? s.count : std::lround(s.solidFraction * regionVolume / sizes.meanVolume());
    if (count <= 0) throw std::invalid_argument("insertion: the target gives no particle");
    if (!(sizes.largest() < zMax - zMin)) {
        std::ostringstream msg;
        msg << "insertion: the largest diameter of the distribution, " << sizes.largest()
            << " m, does not fit into the insertion region's height " << zMax - zMin << " m";
        throw std::invalid_argument(msg.str());
    }

    InsertionGrid grid(domain, sizes.largest());
    Random random(s.seed);
    Particles p;
    p.reserve(static_cast<Index>(count));
    double placedVolume = 0.0;
    for (long n = 0; n < count; ++n) {
        const double d = sizes.diameter(random.uniform());
        const double a = 0.5 * d;
        long attempt = 0;
        for (;; ++attempt) {
            if (attempt >= s.maxAttemptsPerParticle) {
                std::ostringstream msg;
                msg << "insertion: placed " << n << " of " << count << " particles (solid fraction "
                    << placedVolume / regionVolume
                    << "); the target is too dense for random insertion (limit about 0.38)";
                throw std::runtime_error(msg.str());
            }
            const Vec3 x(domain.lo.x() + L.x() * random.uniform(), domain.lo.y() + L.y() * random.uniform(),
                         random.uniform(zMin + a, zMax - a));
            if (grid.overlaps(x, d, p)) continue;
            grid.insert(x, p.add(x, d, s.solidDensity));
            placedVolume += sphereVolume(d);
            break;
        }
    }
    return p;
}

namespace {

// The four numbers of a particle row, or false: strtod takes nan and inf,
// which the caller rejects, and the row must end after the fourth number.
bool parseRow(const std::string& row, double (&values)[4])
{
    const char* at = row.c_str();
    for (double& value : values) {
        char* end = nullptr;
        value = std::strtod(at, &end);
        if (end == at || !std::isfinite(value)) return false;
        at = end;
    }
    while (std::isspace(static_cast<unsigned char>(*at))) ++at;
    return *at == '\0' && values[3] > 0.0;
}

bool blank(const std::string& row)
{
    return std::all_of(row.begin(), row.end(), [](unsigned char c) { return std::isspace(c); });
}

} // namespace

Particles readPositions(const std::string& path, double solidDensity, std::vector<long>* lines)
{
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open particle file '" + path + "'");
    Particles p;
    std::string line;
    long lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        std::string row = line.substr(0, line.find('#'));
        if (blank(row)) continue;
        double v[4];
        if (!parseRow(row, v))
            throw std::runtime_error(path + ":" + std::to_string(lineNumber) + ": '" + line
                                     + "': expected four finite numbers 'x y z diameter' (m,"
                                       " diameter > 0) and nothing else");
        p.add(Vec3(v[0], v[1], v[2]), v[3], solidDensity);
        if (lines) lines->push_back(lineNumber);
    }
    if (p.size() == 0) throw std::runtime_error("particle file '" + path + "' holds no particle");
    return p;
}

namespace {

[[noreturn]] void refuse(const std::function<std::string(Index)>& describe, Index i,
                         const std::string& what)
{
    throw std::invalid_argument(describe(i) + ": " + what);
}

void checkInsideBox(const Particles& p, const SceneSettings& s,
                    const std::function<std::string(Index)>& describe)
{
    const Domain& box = s.domain;
    for (Index i = 0; i < p.size(); ++i) {
        const Vec3& x = p.position[i];
        const double a = 0.5 * p.diameter[i], allowed = Contact::allowedOverlap(s.contact, a, a);
        std::ostringstream where;
        where << "centre (" << x.transpose() << ") m, diameter " << p.diameter[i] << " m";
        if ((x.array() < box.lo.array()).any() || (x.array() > box.hi.array()).any()) {
            std::ostringstream outside;
            outside << where.str() << " lies outside the box (" << box.lo.transpose() << ") - ("
                    << box.hi.transpose() << ") m";
            refuse(describe, i, outside.str());
        }
        if (s.walls.filterMedium && x.z() - a < box.lo.z() - allowed)
            refuse(describe, i, where.str() + " sinks into the filter medium by more than the"
                                              " allowed overlap");
        if (s.walls.liquidSurface && x.z() + a > box.hi.z() + allowed)
            refuse(describe, i, where.str() + " reaches above the liquid surface by more than the"
                                              " allowed overlap");
    }
}

void checkOverlaps(const Particles& p, const SceneSettings& s,
                   const std::function<std::string(Index)>& describe)
{
    for (const auto& [i, j] : bondedPairs(p, s.domain, 0.0)) {
        const double ai = 0.5 * p.diameter[i], aj = 0.5 * p.diameter[j];
        const double r = s.domain.minimumImage(p.position[i] - p.position[j]).norm();
        const double overlap = ai + aj - r, allowed = Contact::allowedOverlap(s.contact, ai, aj);
        if (overlap > allowed) {
            std::ostringstream what;
            what << "overlaps " << describe(j) << " by " << overlap << " m, more than the allowed "
                 << allowed << " m (contactProps/allowedOverlapFraction)";
            refuse(describe, i, what.str());
        }
    }
}

} // namespace

void checkInitialParticles(const Particles& particles, const SceneSettings& settings,
                           const std::function<std::string(Index)>& describe)
{
    checkInsideBox(particles, settings, describe);
    if (settings.models.contact) checkOverlaps(particles, settings, describe);
}

} // namespace magDEM
