// magDEM: runs the pair loop (PairKernel.hpp) over the whole neighbour list,
// on one thread or on several (OpenMP builds) with a result that depends
// only on the thread count.
#pragma once

#include "magDEM/scene/PairKernel.hpp"

#include <vector>

namespace magDEM {

class PairForceDriver {
public:
    explicit PairForceDriver(int threads) : threads_(threads) {}

    // Adds the pair forces (and with loop.rotation the torques) of every
    // list row to p.force (p.torque); returns the largest overlap / allowed
    // overlap of a contact.
    double addForces(Particles& p, const Domain& domain, NeighbourList& list, const PairLoop& loop,
                     double dt);

    // Whether more than one thread is possible (magDEM built with OpenMP).
    static bool threadsSupported();

private:
    int threads_;
    std::vector<Vec3> threadForce_;  // pair forces of threads 1, 2, ... (threads > 1)
    std::vector<Vec3> threadTorque_; // their pair torques (threads > 1, rotation)
    std::vector<PairBlock> blocks_;  // the pair loop's buffers, one per thread
};

} // namespace magDEM
