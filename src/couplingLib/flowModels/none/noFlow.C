#include "noFlow.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace flowModels
{
    defineTypeNameAndDebug(noFlow, 0);
    addToRunTimeSelectionTable(flowModel, noFlow, dictionary);
}
}

Foam::flowModels::noFlow::noFlow(const fvMesh& mesh, const dictionary& dict)
:
    flowModel(mesh, dict)
{}
