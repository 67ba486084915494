#include "magDEM/scene/PairForceDriver.hpp"

#include <algorithm>
#include <cstdint>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace magDEM {

bool PairForceDriver::threadsSupported()
{
#ifdef _OPENMP
    return true;
#else
    return false;
#endif
}

double PairForceDriver::addForces(Particles& p, const Domain& domain, NeighbourList& list,
                                  const PairLoop& loop, double dt)
{
    const Index n = p.size();
    const int threads = std::max(1, std::min<int>(threads_, n));
    blocks_.resize(threads);
    if (threads == 1)
        return accumulatePairForces(p, p.force.data(), p.torque.data(), 0, n, domain, list, loop, dt, blocks_[0]);
    double worst = 0.0;
#ifdef _OPENMP
    // Thread t takes a contiguous range of rows holding about 1/threads of
    // the list entries and writes its forces (and torques) to its own arrays
    // (thread 0: the particles' own); the arrays are then summed in thread
    // order, so the result is the same on every run with this thread count.
    // In the half list j > i, so thread t only writes entries >= rows[t]; its
    // arrays are cleared as they are summed, ready for the next step.
    const auto& offsets = list.offsets();
    std::vector<Index> rows(threads + 1, n);
    rows[0] = 0;
    for (int t = 1; t < threads; ++t) {
        const Index entries = static_cast<Index>(std::int64_t(offsets[n]) * t / threads);
        rows[t] = static_cast<Index>(std::lower_bound(offsets.begin(), offsets.end(), entries)
                                     - offsets.begin());
    }
    const bool rotation = loop.rotation;
    threadForce_.resize(std::size_t(threads - 1) * n, Vec3::Zero());
    if (rotation) threadTorque_.resize(threadForce_.size(), Vec3::Zero());
    const auto threadArray = [&](int t) { return threadForce_.data() + std::size_t(t - 1) * n; };
    const auto threadTorqueArray = [&](int t) {
        return rotation ? threadTorque_.data() + std::size_t(t - 1) * n : nullptr;
    };
    Vec3* const force = p.force.data();
    Vec3* const torque = p.torque.data();
#pragma omp parallel num_threads(threads) reduction(max : worst)
    {
        const int t = omp_get_thread_num();
        worst = accumulatePairForces(p, t == 0 ? force : threadArray(t), t == 0 ? torque : threadTorqueArray(t),
                                     rows[t], rows[t + 1], domain, list, loop, dt, blocks_[t]);
#pragma omp barrier
#pragma omp for schedule(static) nowait
        for (Index i = rows[1]; i < n; ++i)
            for (int s = 1; s < threads && rows[s] <= i; ++s) {
                force[i] += threadArray(s)[i];
                threadArray(s)[i].setZero();
                if (rotation) {
                    torque[i] += threadTorqueArray(s)[i];
                    threadTorqueArray(s)[i].setZero();
                }
            }
    }
#endif
    return worst;
}

} // namespace magDEM
