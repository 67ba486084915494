/*---------------------------------------------------------------------------*\
  magFiltFoam: magnetic-field-enhanced cake filtration, CFD-DEM on OpenFOAM
-------------------------------------------------------------------------------
Class
    Foam::progressReport

Description
    The progress of a long run in the log, set in system/controlDict:

    \verbatim
    progressControl     clockTime;  // clockTime (wall seconds) | timeStep (coupling steps)
    progressInterval    10;         // s of wall time, or coupling steps
    \endverbatim

    Both are optional (the defaults above, named in the log); a value out
    of range is a fatal error. Before the first step the log shows the
    scene's regime (the force audit's largest forces and the drag at the
    liquid speed), the DEM time step and the DEM steps to endTime; after
    the first coupling step the projected wall time to endTime (measured on
    that step, the short start); then every interval one line

        Progress: t = <t> s of <endTime> s (<%>), wall <w> s, DEM steps <n>
        (<n/w> per wall s), rate <r> simulated s per wall s, ETA <e> s

    with the rate r = (t - t_start)/w over the run so far and
    ETA = (endTime - t)/r. The wall time counts from the first step. The
    report writes nothing but the log: results and restarts are unchanged.

SourceFiles
    progressReport.C

\*---------------------------------------------------------------------------*/

#ifndef progressReport_H
#define progressReport_H

#include "Time.H"

#include <chrono>

namespace Foam
{

class magDEMCloud;

class progressReport
{
    using clock = std::chrono::steady_clock;

    const Time& time_;
    bool byWallTime_;             // progressControl clockTime, else timeStep
    scalar interval_;             // wall s, or coupling steps
    scalar startTime_;            // simulated time of the first step's start
    long startSteps_;             // DEM steps done before it
    clock::time_point wallStart_;
    scalar lastReportWall_;       // wall s of the last line
    label stepsSinceReport_;      // coupling steps since the last line
    label couplingSteps_;

    //- Wall seconds since the first step
    scalar wallSeconds() const;

    //- Simulated seconds per wall second since the first step, at the
    //  given wall seconds since it (one reading of the clock per line)
    scalar rate(scalar wall) const;

    //- The line of the current time, at wall seconds since the first step
    void printProgress(const magDEMCloud& cloud, scalar wall) const;

    //- After the first coupling step: the wall time to endTime at its rate
    void printProjection(const magDEMCloud& cloud) const;

public:

    //- The settings of the time's controlDict
    explicit progressReport(const Time& runTime);

    //- Before the first step: the regime, the DEM step, the DEM steps to
    //  endTime; the wall clock starts
    void start(const magDEMCloud& cloud);

    //- After a coupling step: the projection after the first, a progress
    //  line when the interval has passed
    void stepDone(const magDEMCloud& cloud);
};

} // End namespace Foam

#endif
