#include "MpiCommunicator.hpp"

#include "BenchSupport.hpp"

#include <mpi.h>

namespace bench {

namespace {
// Adds the wall and CPU time of its scope to the totals.
class Clock {
public:
    Clock(double& wall, double& cpu) : wall_(wall), cpu_(cpu), start_(MPI_Wtime()), cpuStart_(processCpuSeconds()) {}
    ~Clock()
    {
        wall_ += MPI_Wtime() - start_;
        cpu_ += processCpuSeconds() - cpuStart_;
    }

private:
    double &wall_, &cpu_;
    double start_, cpuStart_;
};
} // namespace

MpiCommunicator::MpiCommunicator(int& argc, char**& argv)
{
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiCommunicator::~MpiCommunicator() { MPI_Finalize(); }

std::vector<double> MpiCommunicator::sendReceive(int to, const std::vector<double>& data, int from)
{
    const Clock clock(seconds_, cpuSeconds_);
    // One message each way; the receiver learns its length from the probe.
    MPI_Request sent = MPI_REQUEST_NULL;
    if (to >= 0)
        MPI_Isend(data.data(), static_cast<int>(data.size()), MPI_DOUBLE, to, 0, MPI_COMM_WORLD, &sent);
    std::vector<double> received;
    if (from >= 0) {
        MPI_Status status;
        MPI_Probe(from, 0, MPI_COMM_WORLD, &status);
        int count = 0;
        MPI_Get_count(&status, MPI_DOUBLE, &count);
        received.resize(static_cast<std::size_t>(count));
        MPI_Recv(received.data(), count, MPI_DOUBLE, from, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    }
    MPI_Wait(&sent, MPI_STATUS_IGNORE);
    if (to >= 0) bytesSent_ += static_cast<std::int64_t>(data.size() * sizeof(double));
    return received;
}

double MpiCommunicator::sum(double value)
{
    const Clock clock(seconds_, cpuSeconds_);
    double total = 0.0;
    MPI_Allreduce(&value, &total, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return total;
}

double MpiCommunicator::max(double value)
{
    const Clock clock(seconds_, cpuSeconds_);
    double m = 0.0;
    MPI_Allreduce(&value, &m, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    return m;
}

double MpiCommunicator::min(double value)
{
    const Clock clock(seconds_, cpuSeconds_);
    double m = 0.0;
    MPI_Allreduce(&value, &m, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
    return m;
}

std::int64_t MpiCommunicator::sum(std::int64_t value)
{
    const Clock clock(seconds_, cpuSeconds_);
    long long v = value, total = 0;
    MPI_Allreduce(&v, &total, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    return total;
}

std::vector<std::vector<double>> MpiCommunicator::gather(const std::vector<double>& data)
{
    const Clock clock(seconds_, cpuSeconds_);
    const int count = static_cast<int>(data.size());
    std::vector<int> counts(rank_ == 0 ? size_ : 0), offsets(rank_ == 0 ? size_ : 0);
    MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    int total = 0;
    for (int r = 0; r < static_cast<int>(counts.size()); ++r) {
        offsets[r] = total;
        total += counts[r];
    }
    std::vector<double> all(static_cast<std::size_t>(total));
    MPI_Gatherv(data.data(), count, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, 0,
                MPI_COMM_WORLD);
    std::vector<std::vector<double>> parts;
    for (int r = 0; r < static_cast<int>(counts.size()); ++r)
        parts.emplace_back(all.begin() + offsets[r], all.begin() + offsets[r] + counts[r]);
    return parts;
}

} // namespace bench
