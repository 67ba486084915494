/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Application
    pstreamCommunicatorTest

Description
    Checks PstreamCommunicator (couplingLib/parallel) under mpirun against
    values every processor knows in closed form from its rank r and the
    processor count N:
    - sendReceive around the ring both ways, buffers of different lengths
      (processor 0's empty) whose entries are exact functions of the
      sender's rank, received to the last bit; to and from itself; along
      an open line, where processor -1 (none) sends and receives nothing;
    - sum, max, min of r + 1 + 1/3 (double) and the sum of 2^40 (r + 1)
      (int64, beyond 32 bits): sums N(N+1)/2 (+ N/3), 2^40 N(N+1)/2;
    - gather: on processor 0 N buffers, buffer r of r entries r + k/7;
      elsewhere nothing.
    Prints one line per check; exits non-zero if any fails on any processor.

Usage
    mpirun -np N pstreamCommunicatorTest -parallel   (in any case folder)

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "PstreamCommunicator.H"

#include <cmath>
#include <cstdint>

using namespace Foam;

namespace
{

// The buffer processor r sends: r entries, exact functions of r
std::vector<double> bufferOf(int r)
{
    std::vector<double> data;
    for (int k = 0; k < r; ++k)
    {
        data.push_back(r + k/7.0);
    }
    return data;
}

label failures = 0;

// One check of this processor, reported by all: passes when it holds on every one
void check(const char* what, bool holds)
{
    if (!holds)
    {
        Pout<< "FAILED on processor " << Pstream::myProcNo() << ": " << what << endl;
        ++failures;
    }
    const bool everywhere = returnReduce(holds, andOp<bool>());
    Info<< (everywhere ? "passed: " : "FAILED: ") << what << endl;
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote("Checks PstreamCommunicator under mpirun (-parallel)");
    argList::noBanner();
    argList::noCheckProcessorDirectories();  // no mesh: any folder with system/controlDict
    #include "setRootCase.H"

    PstreamCommunicator comm;
    const int r = comm.rank();
    const int N = comm.size();
    Info<< "pstreamCommunicatorTest on " << N << " processors" << endl;

    check("rank and size are Pstream's", r == Pstream::myProcNo() && N == Pstream::nProcs());

    const int right = (r + 1) % N;
    const int left = (r + N - 1) % N;
    check
    (
        "sendReceive to the right neighbour: the left one's buffer, exactly",
        comm.sendReceive(right, bufferOf(r), left) == bufferOf(left)
    );
    check
    (
        "sendReceive to the left neighbour: the right one's buffer, exactly",
        comm.sendReceive(left, bufferOf(r), right) == bufferOf(right)
    );
    check
    (
        "sendReceive to itself: its own buffer",
        comm.sendReceive(r, bufferOf(r + 1), r) == bufferOf(r + 1)
    );
    // along an open line: the first has no left neighbour, the last no right
    const int lineRight = r + 1 < N ? r + 1 : -1;
    const int lineLeft = r > 0 ? r - 1 : -1;
    check
    (
        "sendReceive along an open line (-1: none): the left one's buffer, nothing at the start",
        comm.sendReceive(lineRight, bufferOf(r), lineLeft)
     == (lineLeft < 0 ? std::vector<double>() : bufferOf(lineLeft))
    );

    const double n = N;
    const double third = 1.0/3.0;
    check
    (
        "sum of r + 1 + 1/3 is N(N+1)/2 + N/3 (to round-off)",
        std::abs(comm.sum(r + 1 + third) - (n*(n + 1)/2 + n*third)) <= 1e-14*n*n
    );
    check("max of r + 1 + 1/3 is N + 1/3", comm.max(r + 1 + third) == n + third);
    check("min of r + 1 + 1/3 is 1 + 1/3", comm.min(r + 1 + third) == 1 + third);
    const std::int64_t big = std::int64_t(1) << 40;
    check
    (
        "int64 sum of 2^40 (r + 1) is 2^40 N(N+1)/2",
        comm.sum(big*(r + 1)) == big*N*(N + 1)/2
    );

    const std::vector<std::vector<double>> gathered = comm.gather(bufferOf(r));
    bool gatherHolds = true;
    if (Pstream::master())
    {
        gatherHolds = int(gathered.size()) == N;
        for (int p = 0; gatherHolds && p < N; ++p)
        {
            gatherHolds = gathered[p] == bufferOf(p);
        }
    }
    else
    {
        gatherHolds = gathered.empty();
    }
    check("gather: every buffer on processor 0 in rank order, nothing elsewhere", gatherHolds);

    const label failed = returnReduce(failures, sumOp<label>());
    Info<< (failed ? "pstreamCommunicatorTest: FAILED" : "pstreamCommunicatorTest: all passed")
        << endl;
    return failed ? 1 : 0;
}
