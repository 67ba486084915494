/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::stageWallTimes

Description
    Wall time of the stages of a coupling step (DEM, mapping, liquid
    solve, ...), cumulated over the run with std::chrono::steady_clock.
    Stages are added by name once; time(stage, work) runs work and adds its
    wall time to the stage.

SourceFiles
    stageWallTimes.C

\*---------------------------------------------------------------------------*/

#ifndef stageWallTimes_H
#define stageWallTimes_H

#include "DynamicList.H"
#include "word.H"
#include "scalar.H"

#include <chrono>

namespace Foam
{

class Ostream;

class stageWallTimes
{
    DynamicList<word> names_;
    DynamicList<scalar> seconds_;

public:

    //- Add a stage; returns its index for time()
    label add(const word& name);

    //- Run work and add its wall time to the stage
    template<class Work>
    void time(label stage, Work&& work)
    {
        const auto start = std::chrono::steady_clock::now();
        work();
        const std::chrono::duration<double> elapsed =
            std::chrono::steady_clock::now() - start;
        seconds_[stage] += elapsed.count();
    }

    label size() const { return names_.size(); }
    const word& name(label stage) const { return names_[stage]; }
    scalar seconds(label stage) const { return seconds_[stage]; }

    //- Sum over the stages [s]
    scalar total() const;

    //- One line: every stage in s and per cent of the total
    void summarise(Ostream& os) const;
};

} // End namespace Foam

#endif
