// magDEM: O(N^2) reference pair search; see BruteForcePairs.hpp.
#include "magDEM/neighbour/BruteForcePairs.hpp"

namespace magDEM {

std::vector<std::pair<Index, Index>> bruteForcePairs(const Particles& particles,
                                                     const Domain& domain, double radius)
{
    const Index n = particles.size();
    const Vec3 L = domain.length();
    const int imagesX = domain.periodicX ? 1 : 0;
    const int imagesY = domain.periodicY ? 1 : 0;
    const double r2 = radius * radius;

    std::vector<Vec3> wrapped(n);
    for (Index i = 0; i < n; ++i) wrapped[i] = domain.wrap(particles.position[i]);

    std::vector<std::pair<Index, Index>> pairs;
    for (Index i = 0; i < n; ++i) {
        for (Index j = i + 1; j < n; ++j) {
            const Vec3 d = wrapped[i] - wrapped[j];
            bool close = false;
            for (int ix = -imagesX; ix <= imagesX && !close; ++ix)
                for (int iy = -imagesY; iy <= imagesY && !close; ++iy)
                    close = (d + Vec3(ix * L.x(), iy * L.y(), 0.0)).squaredNorm() < r2;
            if (close) pairs.emplace_back(i, j);
        }
    }
    return pairs;
}

} // namespace magDEM
