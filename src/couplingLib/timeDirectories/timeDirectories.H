/*---------------------------------------------------------------------------*\
Description
    Complete time directories, for restarts after a crash.

    OpenFOAM writes a time directory file by file, not atomically, so a run
    killed while writing leaves one half written. magFiltFoam writes the
    marker <time>/uniform/magDEM/complete last, once every file of the
    directory is on the disk (fsync): a time directory counts as complete
    only with it. With startFrom latestTime the run resumes from the last
    complete time directory: the newer ones are removed first, each named in
    the log. A case with no marker at all (new, or written by an older
    version) is left as it is. In a parallel run the processors resume from
    the last time complete on all of them.

    The solver's clock of a continued run is the stored time value of
    <time>/uniform/time (all digits), not the one of the directory's name, so
    that the coupling steps fall at the times of the uninterrupted run.

SourceFiles
    timeDirectories.C

\*---------------------------------------------------------------------------*/

#ifndef timeDirectories_H
#define timeDirectories_H

#include "argList.H"
#include "Time.H"

namespace Foam
{
namespace timeDirectories
{

//- The marker of a complete time directory
fileName completeMarker(const fileName& timeDirectory);

//- startFrom latestTime: remove the time directories newer than the last
//  complete one (before the clock is built on the latest)
void removeIncomplete(const argList& args);

//- Set the clock of a continued run to the stored value of its start time
void continueClock(Time& runTime);

//- Mark the current time directory complete: its files onto the disk,
//  then the marker
void markComplete(const Time& runTime);

} // End namespace timeDirectories
} // End namespace Foam

#endif
