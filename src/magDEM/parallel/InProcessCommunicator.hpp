// magDEM: processors as threads of one program, for the tests and the
// standalone benchmarks of a distributed scene (magFiltFoam's processors
// are MPI ranks: couplingLib's Pstream communicator).
//
// Messages between two processors arrive in the order they were sent;
// reductions combine the processors' values in rank order, so that every
// processor gets the same bits and a run is reproducible.
//
// Usage
//     InProcessCommunicator::run(3, [&](std::shared_ptr<Communicator> comm) {
//         Simulation sim(settings, ownedBy(all, slabs, comm->rank()), comm, slabs);
//         sim.advance(1e-3);
//     });
#pragma once

#include "magDEM/parallel/Communicator.hpp"

#include <functional>
#include <memory>

namespace magDEM {

class InProcessCommunicator final : public Communicator {
public:
    // Runs body on `processors` threads, one communicator each, and waits
    // for them; the first exception thrown by any is rethrown (the others
    // are stopped at their next collective call).
    static void run(int processors, const std::function<void(std::shared_ptr<Communicator>)>& body);

    int rank() const override { return rank_; }
    int size() const override;
    std::vector<double> sendReceive(int to, const std::vector<double>& data, int from) override;
    double sum(double value) override;
    double max(double value) override;
    double min(double value) override;
    std::int64_t sum(std::int64_t value) override;
    std::vector<std::vector<double>> gather(const std::vector<double>& data) override;

    struct Shared; // the mailboxes and the collective slots of a group

    InProcessCommunicator(std::shared_ptr<Shared> shared, int rank) : shared_(std::move(shared)), rank_(rank) {}

private:
    std::vector<std::vector<double>> allGather(const std::vector<double>& data);

    std::shared_ptr<Shared> shared_;
    int rank_;
};

} // namespace magDEM
