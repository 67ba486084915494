#include "PstreamCommunicator.H"
#include "PstreamBuffers.H"
#include "PstreamReduceOps.H"
#include "UIPstream.H"
#include "UOPstream.H"
#include "scalarList.H"

namespace
{

Foam::List<Foam::scalar> toList(const std::vector<double>& data)
{
    return Foam::List<Foam::scalar>(data.begin(), data.end());
}

} // End anonymous namespace


int Foam::PstreamCommunicator::rank() const
{
    return Pstream::myProcNo();
}


int Foam::PstreamCommunicator::size() const
{
    return Pstream::nProcs();
}


std::vector<double> Foam::PstreamCommunicator::sendReceive
(
    int to, const std::vector<double>& data, int from
)
{
    if (!Pstream::parRun())
    {
        return from < 0 ? std::vector<double>() : data;
    }
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    if (to >= 0)
    {
        UOPstream toProcessor(to, buffers);
        toProcessor << toList(data);
    }
    buffers.finishedSends();
    if (from < 0)
    {
        return {};
    }
    List<scalar> received;
    UIPstream fromProcessor(from, buffers);
    fromProcessor >> received;
    return std::vector<double>(received.begin(), received.end());
}


double Foam::PstreamCommunicator::sum(double value)
{
    return returnReduce(value, sumOp<scalar>());
}


double Foam::PstreamCommunicator::max(double value)
{
    return returnReduce(value, maxOp<scalar>());
}


double Foam::PstreamCommunicator::min(double value)
{
    return returnReduce(value, minOp<scalar>());
}


std::int64_t Foam::PstreamCommunicator::sum(std::int64_t value)
{
    return returnReduce(value, sumOp<std::int64_t>());
}


std::vector<std::vector<double>> Foam::PstreamCommunicator::gather
(
    const std::vector<double>& data
)
{
    List<List<scalar>> buffers(Pstream::nProcs());
    buffers[Pstream::myProcNo()] = toList(data);
    Pstream::gatherList(buffers);
    std::vector<std::vector<double>> gathered;
    if (Pstream::master())
    {
        for (const List<scalar>& buffer : buffers)
        {
            gathered.emplace_back(buffer.begin(), buffer.end());
        }
    }
    return gathered;
}
