// magDEM benchmarks: the processors of a distributed scene as MPI ranks
// (mpirun -np N magDEMBenchSettle ...), without OpenFOAM. Counts the bytes
// each rank sends, for the communication-volume model (doc/theory/parallel.md),
// and the time it spends in the calls (sending and waiting for the others).
#pragma once

#include "magDEM/parallel/Communicator.hpp"

#include <cstdint>

namespace bench {

class MpiCommunicator final : public magDEM::Communicator {
public:
    // MPI_Init on construction, MPI_Finalize on destruction (one per program).
    MpiCommunicator(int& argc, char**& argv);
    ~MpiCommunicator() override;

    int rank() const override { return rank_; }
    int size() const override { return size_; }
    std::vector<double> sendReceive(int to, const std::vector<double>& data, int from) override;
    double sum(double value) override;
    double max(double value) override;
    double min(double value) override;
    std::int64_t sum(std::int64_t value) override;
    std::vector<std::vector<double>> gather(const std::vector<double>& data) override;

    std::int64_t bytesSent() const { return bytesSent_; } // by sendReceive, so far
    double secondsInside() const { return seconds_; }      // wall time in every call so far (waiting included)
    double cpuSecondsInside() const { return cpuSeconds_; } // the CPU time of those calls (MPI polls while waiting)

private:
    int rank_ = 0, size_ = 1;
    std::int64_t bytesSent_ = 0;
    double seconds_ = 0.0, cpuSeconds_ = 0.0;
};

} // namespace bench
