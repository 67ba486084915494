// magDEM: the contact network of a scene, one entry per touching pair of
// the neighbour list, with the contact force on the first particle.
//
// Description
//     A pair (i, j) of the neighbour list is in contact when its overlap
//     lambda = a_i + a_j - |x_i - x_j| (minimum image) is positive. Its force
//     is the Contact law's (Contact.hpp, doc/theory/physics.md S7-S11) at
//     the scene's current state: Contact::forceParts with the pair's
//     coefficients, the normal n = (x_i - x_j)/|x_i - x_j|, the relative
//     velocity at the contact point (with rotation, doc/models/rotation.md
//     R1-R2) and a copy of the pair's tangential spring from the contact
//     history, advanced by dt = 0 (the spring as stored, not stepped on).
//     Particle walls are not pairs of the list and are not included.
//
// Usage
//     const ContactNetwork net = contactNetwork(sim);
//     net.first[c], net.second[c];     // storage indices, first < second
//     net.normal[c], net.tangential[c]; // force on `first`, N
#pragma once

#include "magDEM/core/Types.hpp"

#include <vector>

namespace magDEM {

class Simulation;

struct ContactNetwork {
    std::vector<Index> first, second; // storage indices of the pair
    std::vector<Vec3> normal;         // normal force on `first`, N
    std::vector<Vec3> tangential;     // tangential force on `first`, N
    Index size() const { return static_cast<Index>(first.size()); }
};

// The contacts of the simulation's neighbour list at its current state;
// empty when the contact model is off.
ContactNetwork contactNetwork(const Simulation& simulation);

} // namespace magDEM
