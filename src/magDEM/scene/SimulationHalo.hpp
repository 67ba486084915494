// magDEM: what a distributed Simulation exchanges with its neighbours
// (SimulationDistributed.cpp).
#pragma once

#include "magDEM/scene/Simulation.hpp"

#include <array>
#include <vector>

namespace magDEM {

// The two neighbours of a slab (left: lower x) and what goes to each
// (Simulation::exchangeWithNeighbours pairs the messages).
struct Simulation::Halo {
    struct Side {
        int rank = -1;          // the neighbour, -1: none (x not periodic, end slab)
        double shift = 0.0;     // added to x on the way (through the periodic face)
        std::vector<Index> sent; // owned beads whose ghosts the neighbour holds, in its order
        Index firstGhost = 0;   // its beads' ghosts here: [firstGhost, firstGhost + ghosts)
        Index ghosts = 0;
    };
    std::array<Side, 2> side; // 0: left, 1: right
    double width = 0.0;       // the list radius
};

} // namespace magDEM
