/*---------------------------------------------------------------------------*\
Description
    The settings of the particle output for ParaView (VTK/, magDEMVtk):

    \verbatim
    vtkOutput { contactNetwork on; }   // constant/magDEMProperties; default off
    \endverbatim

    contactNetwork on: also VTK/particlesContacts.vtp.series, the contacts
    as lines with their normal and tangential forces. The agglomerate ids
    of the beads use the bond gap of the case's cakeAnalysis function
    object (agglomerateGap in system/controlDict), the one of its tables.

SourceFiles
    readVtkOutput.C

\*---------------------------------------------------------------------------*/

#ifndef readVtkOutput_H
#define readVtkOutput_H

#include "dictionary.H"
#include "Time.H"

#include "magDEMVtk/VtkSeriesWriter.hpp"

namespace Foam
{
namespace magDEMInput
{

//- From magDEMProperties and the run's system/controlDict
magDEM::VtkOutputSettings readVtkOutputSettings(const dictionary& dict, const Time& runTime);

//- agglomerateGap of a cakeAnalysis function object's dictionary (default 0.01)
magDEM::AgglomerateSettings readAgglomerateSettings(const dictionary& functionDict);

} // End namespace magDEMInput
} // End namespace Foam

#endif
