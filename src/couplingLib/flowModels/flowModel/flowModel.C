#include "flowModel.H"
#include "magDEMCloud.H"

namespace Foam
{
    defineTypeNameAndDebug(flowModel, 0);
    defineRunTimeSelectionTable(flowModel, dictionary);
}

Foam::flowModel::flowModel(const fvMesh& mesh, const dictionary& dict)
:
    demStage_(-1),
    startTimeName_(mesh.time().timeName()),
    mesh_(mesh),
    dict_(dict)
{
    demStage_ = cost_.add("DEM");
}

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


void Foam::flowModel::writeSettings(dictionary& dict) const
{
    dict.add("flowModel", type());
}


void Foam::flowModel::advance(magDEMCloud& cloud, scalar deltaT)
{
    evolve(cloud, deltaT);
    cost_.time(demStage_, [&] { cloud.evolve(deltaT); });
    writeCostRow();
}


void Foam::flowModel::writeCostRow()
{
    if (!costTable_.isOpen())
    {
        // opened at the first step: the stages of the model are known then
        costTable_.open(mesh_.time(), fileName(type())/startTimeName_, "timing.dat");
        costTable_ << "# wall time cumulated since the start, s" << nl << "# time_s";
        for (label stage = 0; stage < cost_.size(); ++stage)
        {
            costTable_ << ' ' << cost_.name(stage) << "_s";
        }
        costTable_ << " total_s" << nl;
    }
    costTable_ << mesh_.time().value();
    for (label stage = 0; stage < cost_.size(); ++stage)
    {
        costTable_ << ' ' << cost_.seconds(stage);
    }
    costTable_ << ' ' << cost_.total() << endl;
}


void Foam::flowModel::write() const
{
    // All digits, whatever writePrecision: a restart continues from exactly
    // this state. Set while the state is made: a dictionary entry of a
    // list takes the precision when it is added.
    const unsigned precision = IOstream::defaultPrecision();
    IOstream::defaultPrecision(17);
    writeState();
    IOstream::defaultPrecision(precision);
    costTable_.flush();
}


void Foam::flowModel::reportCost() const
{
    Info<< "Wall time of the coupling steps (" << type() << "): ";
    cost_.summarise(Info);
    Info<< endl;
}
