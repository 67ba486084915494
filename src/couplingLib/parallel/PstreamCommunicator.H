/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::PstreamCommunicator

Description
    magDEM's transport between processors (magDEM/parallel/Communicator.hpp)
    on OpenFOAM's Pstream, for magFiltFoam -parallel: one processor of the
    DEM per processor of the mesh, in the world communicator.

    - sendReceive: one PstreamBuffers exchange (non-blocking, binary, so
      that the doubles travel to the last bit; a buffer to this processor
      itself is copied; processor -1 is none: nothing sent, or an empty
      buffer received);
    - sum, max, min: reduce over all processors (every processor gets the
      result);
    - gather: gatherList to the master, every processor's buffer in rank
      order.

    Every call is collective, as the interface requires.

SourceFiles
    PstreamCommunicator.C

\*---------------------------------------------------------------------------*/

#ifndef PstreamCommunicator_H
#define PstreamCommunicator_H

#include "magDEM/parallel/Communicator.hpp"

namespace Foam
{

class PstreamCommunicator final
:
    public magDEM::Communicator
{
public:

    int rank() const override;
    int size() const override;

    std::vector<double> sendReceive
    (
        int to, const std::vector<double>& data, int from
    ) override;

    double sum(double value) override;
    double max(double value) override;
    double min(double value) override;
    std::int64_t sum(std::int64_t value) override;

    std::vector<std::vector<double>> gather(const std::vector<double>& data) override;
};

} // End namespace Foam

#endif
