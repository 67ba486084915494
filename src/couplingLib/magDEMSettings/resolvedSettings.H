/*---------------------------------------------------------------------------*\
Description
    The settings of a run as used, defaults included, in the vocabulary of
    constant/magDEMProperties: forceScale auto as its number, the time step
    in use, the flow model's and the cake analysis's props. Put into a
    magDEMProperties, they give the same run. Every table of the case
    records them (caseTable) with the revision of the source.

SourceFiles
    resolvedSettings.C

\*---------------------------------------------------------------------------*/

#ifndef resolvedSettings_H
#define resolvedSettings_H

#include "dictionary.H"

#include "magDEM/scene/Simulation.hpp"

namespace Foam
{

class flowModel;

namespace magDEMInput
{

//- The settings of the scene, its particles (input: magDEMProperties) and
//  the flow model
dictionary resolvedSettings
(
    const dictionary& input,
    const magDEM::Simulation& sim,
    const flowModel& flow
);

//- The dictionary in dictionary syntax, every number in the fewest digits
//  that read back to the same value
std::string settingsText(const dictionary& dict);

//- settingsText on one line
std::string oneLine(const dictionary& dict);

} // End namespace magDEMInput
} // End namespace Foam

#endif
