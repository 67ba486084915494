#include "timeDirectories.H"
#include "IOdictionary.H"
#include "IFstream.H"

#include "magDEM/io/AtomicFile.hpp"

Foam::fileName Foam::timeDirectories::completeMarker(const fileName& timeDirectory)
{
    return timeDirectory/"uniform"/"magDEM"/"complete";
}


namespace
{

// The time of the last complete directory of the processor's case; GREAT
// when none has the marker
Foam::scalar lastCompleteTime(const Foam::fileName& caseDir, const Foam::instantList& times)
{
    using namespace Foam;
    for (label i = times.size() - 1; i >= 0; --i)
    {
        if (isFile(timeDirectories::completeMarker(caseDir/times[i].name())))
        {
            return times[i].value();
        }
    }
    return GREAT;
}

} // End anonymous namespace


void Foam::timeDirectories::removeIncomplete(const argList& args)
{
    // the clock does not exist yet: its controlDict read as a dictionary
    IFstream controlFile(args.rootPath()/args.globalCaseName()/"system"/Time::controlDictName);
    if (!controlFile.good()) return;  // the clock reports it
    if (dictionary(controlFile).getOrDefault<word>("startFrom", "latestTime") != "latestTime")
    {
        return;
    }
    const instantList times(Time::findTimes(args.path(), "constant"));
    scalar resumeTime = lastCompleteTime(args.path(), times);
    reduce(resumeTime, minOp<scalar>());
    for (const instant& t : times)
    {
        if (resumeTime < GREAT && t.value() > resumeTime)
        {
            const fileName dir(args.path()/t.name());
            Info<< "magFiltFoam: removing time directory " << dir << ": "
                << (isFile(completeMarker(dir)) ? "newer than the last time complete on every"
                    " processor" : "incomplete (no uniform/magDEM/complete: the run stopped"
                    " while writing it)") << "; resuming from the last complete time" << endl;
            rmDir(dir);
        }
    }
}


void Foam::timeDirectories::continueClock(Time& runTime)
{
    IOobject io
    (
        "time", runTime.timeName(), "uniform", runTime,
        IOobject::READ_IF_PRESENT, IOobject::NO_WRITE, false
    );
    scalar stored = 0;
    if
    (
        io.typeHeaderOk<IOdictionary>(true)
     && IOdictionary(io).readIfPresent("value", stored)
     && Time::timeName(stored) == runTime.timeName()
    )
    {
        runTime.setTime(stored, runTime.timeIndex());
    }
}


void Foam::timeDirectories::markComplete(const Time& runTime)
{
    const fileName marker(completeMarker(runTime.timePath()));
    mkDir(marker.path());
    try
    {
        magDEM::syncFiles(runTime.timePath());
        magDEM::writeFileAtomically(marker, "written completely by magFiltFoam\n");
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
}
