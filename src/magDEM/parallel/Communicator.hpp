// magDEM: what a distributed scene needs from its processors' transport.
//
// A scene split over processors (DomainDecomposition.hpp) talks only to
// its neighbours, once per exchange, and reduces scalars. magDEM itself
// knows no MPI: SerialCommunicator is the one-processor default,
// InProcessCommunicator runs processors as threads of one program (tests
// and the standalone benchmarks), and couplingLib implements the interface
// with OpenFOAM's Pstream for magFiltFoam -parallel.
//
// Every call is collective: all processors make the same calls in the
// same order (a processor that has nothing to send sends an empty buffer).
#pragma once

#include <cstdint>
#include <vector>

namespace magDEM {

class Communicator {
public:
    virtual ~Communicator() = default;
    virtual int rank() const = 0;
    virtual int size() const = 0;

    // Send `data` to processor `to` and return what processor `from` sends
    // to this one in the same call (to == from == rank(): data itself).
    // -1 for either: no processor (nothing sent, or nothing received: empty).
    virtual std::vector<double> sendReceive(int to, const std::vector<double>& data, int from) = 0;

    // Over all processors.
    virtual double sum(double value) = 0;
    virtual double max(double value) = 0;
    virtual double min(double value) = 0;
    virtual std::int64_t sum(std::int64_t value) = 0;
    bool any(bool value) { return max(value ? 1.0 : 0.0) > 0.0; }

    // Every processor's buffer, on processor 0, in rank order (elsewhere
    // empty). For output and analysis at the write cadence only, never per step.
    virtual std::vector<std::vector<double>> gather(const std::vector<double>& data) = 0;
};

class SerialCommunicator final : public Communicator {
public:
    int rank() const override { return 0; }
    int size() const override { return 1; }
    std::vector<double> sendReceive(int, const std::vector<double>& data, int from) override
    {
        return from < 0 ? std::vector<double>{} : data;
    }
    double sum(double value) override { return value; }
    double max(double value) override { return value; }
    double min(double value) override { return value; }
    std::int64_t sum(std::int64_t value) override { return value; }
    std::vector<std::vector<double>> gather(const std::vector<double>& data) override { return {data}; }
};

} // namespace magDEM
