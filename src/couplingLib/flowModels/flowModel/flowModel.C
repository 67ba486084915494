#include "flowModel.H"

namespace Foam
{
    defineTypeNameAndDebug(flowModel, 0);
    defineRunTimeSelectionTable(flowModel, dictionary);
}

Foam::flowModel::flowModel(const fvMesh& mesh, const dictionary& dict)
:
    mesh_(mesh),
    dict_(dict)
{}

Foam::autoPtr<Foam::flowModel> Foam::flowModel::New
(
    const fvMesh& mesh,
    const dictionary& dict
)
{
    const word modelType(dict.get<word>("flowModel"));

    Info<< "Selecting flowModel " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "flowModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return autoPtr<flowModel>(cstrIter()(mesh, dict));
}
