#include "readVtkOutput.H"
#include "dictionaryChecks.H"

magDEM::AgglomerateSettings Foam::magDEMInput::readAgglomerateSettings
(
    const dictionary& functionDict
)
{
    magDEM::AgglomerateSettings s;
    s.gapFraction = checkedScalar(functionDict, "agglomerateGap", 0, 10, s.gapFraction);
    return s;
}


magDEM::VtkOutputSettings Foam::magDEMInput::readVtkOutputSettings
(
    const dictionary& dict,
    const Time& runTime
)
{
    magDEM::VtkOutputSettings s;
    const dictionary out(optionalDict(dict, "vtkOutput"));
    s.contactNetwork = checkedWord(out, "contactNetwork", {"on", "off"}, "off") == "on";
    const dictionary functions(runTime.controlDict().subOrEmptyDict("functions"));
    for (const entry& e : functions)
    {
        if (e.isDict() && e.dict().getOrDefault<word>("type", "") == "cakeAnalysis")
        {
            s.agglomerates = readAgglomerateSettings(e.dict());
        }
    }
    return s;
}
