#include "filtrationModel.H"
#include "dictionaryChecks.H"

const Foam::dictionary& Foam::filtrationModel::propsOf
(
    const dictionary& dict,
    const word& modelName
)
{
    const word name(modelName + "Props");
    if (!dict.isDict(name))
    {
        FatalIOErrorInFunction(dict)
            << "Missing sub-dictionary '" << name << "' in dictionary " << dict.name()
            << " (flowModel " << modelName << ")" << nl << exit(FatalIOError);
    }
    return dict.subDict(name);
}


Foam::filtrationModel::filtrationModel
(
    const fvMesh& mesh,
    const dictionary& dict,
    const word& modelName,
    bool descendingSurface
)
:
    flowModel(mesh, dict),
    props_(propsOf(dict, modelName)),
    material_(materialProperties::New(mesh, dict)),
    pressureDifference_(magDEMInput::checkedScalar(props_, "pressureDifference", 0, 1e9)),
    mediumResistance_(magDEMInput::checkedScalar(props_, "mediumResistance", 1, 1e16)),
    analysisInterval_
    (
        magDEMInput::checkedScalar(props_, "analysisInterval", 0, 1e3, 1e-4)
    ),
    cakeSettings_(readCakeSettings(dict.subOrEmptyDict("cakeAnalysisProps"))),
    column_(mesh, modelName, descendingSurface),
    velocity_(characteristicSpeed()),
    lastAnalysisTime_(-GREAT),
    finished_(false),
    cake_()
{
    column_.continueFiltration(velocity_, lastAnalysisTime_, cake_);
}


Foam::scalar Foam::filtrationModel::characteristicSpeed() const
{
    return pressureDifference_/(material_.viscosity()*mediumResistance_);
}


bool Foam::filtrationModel::analysisDue(scalar deltaT) const
{
    return
        mesh_.time().value() - lastAnalysisTime_ >= analysisInterval_ - SMALL*deltaT
     || column_.reachesWithin(cake_, velocity_, 2*deltaT);
}


void Foam::filtrationModel::analyseCake(const magDEMCloud& cloud)
{
    cake_ = Foam::analyseCake(cloud, cakeSettings_);
    lastAnalysisTime_ = mesh_.time().value();
}


Foam::scalar Foam::filtrationModel::ruthVelocity() const
{
    return pressureDifference_/(material_.viscosity()*(mediumResistance_ + cake_.resistance));
}


void Foam::filtrationModel::endStep(magDEMCloud& cloud, scalar deltaT)
{
    column_.drain(cloud, velocity_, deltaT);
    writeRow(cloud);
    // the liquid is gone when the surface reaches the deposit (or the medium)
    finished_ = column_.drainedTo(cake_, velocity_, deltaT);
}


void Foam::filtrationModel::writeFilterSettings(dictionary& props) const
{
    props.add("pressureDifference", pressureDifference_);
    props.add("mediumResistance", mediumResistance_);
    props.add("analysisInterval", analysisInterval_);
}
