#include "readMagDEMSettings.H"
#include "dictionaryChecks.H"
#include "magDEMAdapter.H"
#include "materialProperties.H"
#include "cyclicPolyPatch.H"
#include "processorCyclicPolyPatch.H"
#include "Switch.H"

#include "magDEM/integrators/Integrator.hpp"
#include "magDEM/scene/ForceAudit.hpp"
#include "magDEM/scene/Insertion.hpp"
#include "magDEM/scene/Simulation.hpp"

#include <algorithm>
#include <array>
#include <sstream>
#include <thread>
#include <type_traits>
#include <vector>

namespace
{

using namespace Foam;
using namespace Foam::magDEMInput;

const scalar great = 1e300;

using magDEMAdapter::toVec3;
using magDEMAdapter::toVector;

wordList toWordList(const std::vector<std::string>& names)
{
    wordList words(label(names.size()));
    forAll(words, i) { words[i] = names[i]; }
    return words;
}

// Periodic axes: a cyclic patch whose normal is along x (or y). In a
// decomposed case the faces of a cyclic patch may all have become
// processorCyclic faces, on some processors or on none: both kinds count,
// and the normals are reduced over the processors.
void readDomain(const fvMesh& mesh, magDEM::Domain& domain)
{
    const boundBox& bb = mesh.bounds();
    domain.lo = toVec3(bb.min());
    domain.hi = toVec3(bb.max());
    vector periodicNormals = Zero;  // largest |normal| component of such patches
    for (const polyPatch& patch : mesh.boundaryMesh())
    {
        const bool periodic =
            isA<cyclicPolyPatch>(patch) || isA<processorCyclicPolyPatch>(patch);
        if (!periodic || patch.empty()) continue;
        const vector n = cmptMag(patch.faceAreas()[0]/mag(patch.faceAreas()[0]));
        periodicNormals = max(periodicNormals, n);
    }
    reduce(periodicNormals, maxOp<vector>());
    domain.periodicX = periodicNormals.x() > 0.99;
    domain.periodicY = periodicNormals.y() > 0.99;
}

// magnetisation/dipoles, inducedSolve, tolerance, maxIterations
// (doc/models/inducedDipoles.md).
void readInducedDipoles(const dictionary& mag, magDEM::InducedDipoleSettings& induced)
{
    const bool on = checkedWord(mag, "dipoles", {"fixed", "induced"}, "fixed") == "induced";
    induced.moments = on ? magDEM::DipoleMoments::induced : magDEM::DipoleMoments::fixed;
    induced.solve =
        checkedWord(mag, "inducedSolve", {"slowCadence", "everyStep"}, "slowCadence") == "everyStep"
      ? magDEM::InducedSolve::everyStep : magDEM::InducedSolve::slowCadence;
    induced.tolerance = checkedScalar(mag, "tolerance", 1e-15, 0.1, induced.tolerance);
    induced.maxIterations = checkedLabel(mag, "maxIterations", 1, 100000, induced.maxIterations);
}

// forceModels auto: every model is a candidate, and the audit keeps those
// the scene needs (magDEM::chooseForceModels, doc/theory/forceAudit.md)
// once the beads and the flow are known; forceModelsAutoThreshold is its
// theta (FA3) and is read only then.
bool readAutomaticForceModels(const dictionary& dict, magDEM::SceneSettings& s)
{
    const word thresholdKey("forceModelsAutoThreshold");
    const bool automatic = dict.lookup("forceModels")[0].isWord();
    if (automatic)
    {
        const word given(dict.get<word>("forceModels"));
        if (given != "auto")
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'forceModels' of dictionary " << dict.name() << " is '" << given
                << "'; expected auto or a list of models, e.g. (gravity drag contact)"
                << exit(FatalIOError);
        }
        s.models.automatic = true;
        s.models.autoThreshold = checkedScalar(dict, thresholdKey, 0.0, 1.0, s.models.autoThreshold);
    }
    else if (dict.found(thresholdKey))
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << thresholdKey << "' of dictionary " << dict.name()
            << " is read only with forceModels auto, but forceModels is the list "
            << dict.get<wordList>("forceModels")
            << "; remove it, or set forceModels auto" << exit(FatalIOError);
    }
    return automatic;
}

// forceModels: the one-body models, contact, and the registry's pair laws,
// or auto (all of them candidates).
void readForceModels(const dictionary& dict, magDEM::SceneSettings& s)
{
    if (readAutomaticForceModels(dict, s)) return;

    auto& m = s.models;
    const std::pair<const char*, bool*> oneBodyAndContact[] =
    {
        {"gravity", &m.gravity}, {"drag", &m.drag}, {"magneticGradient", &m.magneticGradient},
        {"contact", &m.contact}
    };
    wordList valid;
    for (const auto& [name, on] : oneBodyAndContact)
    {
        valid.append(name);
        *on = false;
    }
    for (const char* name : magDEM::pairLawNames()) valid.append(name);
    s.switchOffPairLaws();
    for (const word& name : dict.get<wordList>("forceModels"))
    {
        bool known = false;
        for (const auto& [model, on] : oneBodyAndContact)
        {
            if (name == model) *on = known = true;
        }
        magDEM::forEachLawSetting(s.pairLaws, [&](auto& setting)
        {
            using Law = typename std::decay_t<decltype(setting)>::Law;
            if (name == Law::name) setting.on = known = true;
        });
        if (!known) unknownName(dict, "forceModels", name, valid);
    }
}

// Reads each parameter a pair law visits (PairLaw.hpp) from its dictionary,
// within the law's range; an absent entry keeps the reference scene's value.
struct ParameterReader
{
    const dictionary& dict;
    void operator()(const char* entry, scalar& value, scalar lo, scalar hi) const
    {
        value = checkedScalar(dict, entry, lo, hi, value);
    }
    void operator()(const char* entry, int& value, label lo, label hi) const
    {
        value = int(checkedLabel(dict, entry, lo, hi, value));
    }
};

// The material (read once, materialProperties) and gravity
void readMaterial(const fvMesh& mesh, const dictionary& parent, magDEM::SceneSettings& s)
{
    const materialProperties& material = materialProperties::New(mesh, parent);
    s.solidDensity = material.solidDensity();
    s.liquidDensity = material.liquidDensity();
    s.viscosity = material.viscosity();
    s.gravity = toVec3(parent.getOrDefault<vector>("gravity", toVector(s.gravity)));
}

void readField(const dictionary& parent, magDEM::SceneSettings& s)
{
    const dictionary dict(optionalDict(parent, "magneticField"));
    s.field.fluxDensity = checkedScalar(dict, "B", 0.0, 10.0, 0.0);
    warnImplausible(dict, "B", s.field.fluxDensity, 0, 2, "T");
    s.field.gradient =
        checkedScalar(dict, "gradB", -1e4, 1e4, referenceGradientPerTesla*s.field.fluxDensity);
    const vector direction = dict.getOrDefault<vector>("direction", vector(0, 0, 1));
    if (mag(direction) < SMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'direction' of dictionary " << dict.name()
            << " must be a non-zero vector" << exit(FatalIOError);
    }
    s.field.direction = toVec3(direction/mag(direction));

    const dictionary mag(optionalDict(parent, "magnetisation"));
    s.magnetisationLaw = checkedWord
    (
        mag, "law", toWordList(magDEM::magnetisationLawNames()), "langevin"
    );
    auto& langevin = s.magnetisation.langevin;
    langevin.saturation = checkedScalar(mag, "saturation", 0.0, 1e4, langevin.saturation);
    langevin.initialSusceptibility = checkedScalar
    (
        mag, "initialSusceptibility", 1e-9, 1e6, langevin.initialSusceptibility
    );
    if (s.magnetisationLaw == "tabulated")
    {
        const List<Tuple2<scalar, scalar>> table(mag.get<List<Tuple2<scalar, scalar>>>("table"));
        s.magnetisation.tabulated.points.clear();
        for (const auto& row : table)
        {
            s.magnetisation.tabulated.points.push_back({row.first(), row.second()});
        }
        // above the last point: an error, or the curve saturated there
        s.magnetisation.tabulated.constantAbove =
            checkedWord(mag, "extrapolation", {"none", "constant"}, "none") == "constant";
    }
    s.dipoleMagnetisationFraction =
        checkedScalar(mag, "dipoleFraction", 0.0, 1.0, s.dipoleMagnetisationFraction);
    readInducedDipoles(mag, s.inducedDipoles);
}

void readPairLaws(const dictionary& parent, magDEM::SceneSettings& s)
{
    magDEM::forEachLawSetting(s.pairLaws, [&](auto& setting)
    {
        using Law = typename std::decay_t<decltype(setting)>::Law;
        const dictionary props(optionalDict(parent, propsName(Law::name)));
        Law::visitParameters(setting.params, ParameterReader{props});
    });
    // one Born cut a_0 for van der Waals and the double layer
    s.pairLaw<magDEM::DoubleLayer>().params.minimumGap = s.pairLaw<magDEM::VanDerWaals>().params.minimumGap;
}

// contactProps/rollingResistance { model constantTorque; coefficient mu_r; }
// (doc/models/rollingResistance.md): absent, or model none, is off; on, it
// needs rotation.
void readRollingResistance(const dictionary& contact, magDEM::SceneSettings& s)
{
    if (!contact.found("rollingResistance")) return;
    const dictionary r(optionalDict(contact, "rollingResistance"));
    checkKnownEntries(r, {"model", "coefficient"});
    if (!r.found("model"))
    {
        FatalIOErrorInFunction(r)
            << "Dictionary " << r.name() << " has no entry 'model'; expected"
            << " 'model constantTorque;' (with 'coefficient', in [0, 1]) or 'model none;'"
            << exit(FatalIOError);
    }
    const word model = checkedWord(r, "model", {"none", "constantTorque"}, "none");
    auto& rolling = s.contact.rollingResistance;
    if (model == "none") return;
    rolling.model = magDEM::RollingResistance::Model::constantTorque;
    rolling.coefficient = checkedScalar(r, "coefficient", 1e-6, 1.0);
    if (!s.rotation)
    {
        FatalIOErrorInFunction(r)
            << "Entry 'model' of dictionary " << r.name() << " is " << model
            << ", but entry 'rotation' of " << contact.name() << " is off: the rolling"
            << " resistance acts on the spins; set 'rotation on;' or 'model none;'"
            << exit(FatalIOError);
    }
}

void readContact(const dictionary& parent, magDEM::SceneSettings& s)
{
    const dictionary c(optionalDict(parent, "contactProps"));
    auto& k = s.contact;
    const word stiffness = checkedWord(c, "stiffness", {"forceScale", "youngsModulus"}, "forceScale");
    k.stiffness = stiffness == "forceScale"
        ? magDEM::Contact::Stiffness::forceScale
        : magDEM::Contact::Stiffness::youngsModulus;
    // forceScale 'auto' (or absent): the largest force of the audit (S8)
    if
    (
        c.found("forceScale")
    && !(c.lookup("forceScale")[0].isWord() && c.get<word>("forceScale") == "auto")
    )
    {
        k.forceScale = checkedScalar(c, "forceScale", 1e-30, great);
    }
    else
    {
        k.forceScale = 0;
    }
    k.allowedOverlapFraction = checkedScalar(c, "allowedOverlapFraction", 1e-6, 0.5, k.allowedOverlapFraction);
    k.dampingCoefficient = checkedScalar(c, "dampingCoefficient", 0.0, 10.0, k.dampingCoefficient);
    k.youngsModulus = checkedScalar(c, "youngsModulus", 1.0, 1e13, k.youngsModulus);
    k.poissonRatio = checkedScalar(c, "poissonRatio", 0.0, 0.5, k.poissonRatio);
    k.restitution = checkedScalar(c, "restitution", 1e-6, 1.0, k.restitution);
    k.muStatic = checkedScalar(c, "muStatic", 0.0, 10.0, k.muStatic);
    k.muDynamic = checkedScalar(c, "muDynamic", 0.0, k.muStatic, k.muDynamic);
    // rotation of the spheres (doc/models/rotation.md); off as in the source
    s.rotation = c.getOrDefault<Switch>("rotation", false);
    readRollingResistance(c, s);
}

void readNumerics(const dictionary& parent, magDEM::SceneSettings& s)
{
    const dictionary nb(optionalDict(parent, "neighbourSearch"));
    s.neighbours.cutoffDiameters = checkedScalar(nb, "cutoffDiameters", 1.0, 20.0, s.neighbours.cutoffDiameters);
    s.neighbours.skinDiameters = checkedScalar(nb, "skinDiameters", 0.0, 5.0, s.neighbours.skinDiameters);

    const dictionary in(optionalDict(parent, "integration"));
    auto& i = s.integration;
    i.integrator = checkedWord(in, "integrator", toWordList(magDEM::integratorNames()), i.integrator);
    i.timeStep = checkedScalar(in, "timeStep", 0.0, 1.0, 0.0);
    i.timeStepFactor = checkedScalar(in, "timeStepFactor", 1e-6, 10.0, i.timeStepFactor);
    i.slowInterval = checkedLabel(in, "slowInterval", 1, 1000000, i.slowInterval);
    i.gapStepFraction = checkedScalar(in, "gapStepFraction", 1e-3, 10.0, i.gapStepFraction);
    // threads of the pair loop: more than 1 only in a build with OpenMP
    const label maxThreads =
        magDEM::Simulation::threadsSupported() ? label(std::thread::hardware_concurrency()) : 1;
    s.threads = checkedLabel(in, "threads", 1, max(maxThreads, 1), s.threads);

    const dictionary w(optionalDict(parent, "walls"));
    s.walls.filterMedium = w.getOrDefault<Switch>("filterMedium", true);
    s.walls.liquidSurface = w.getOrDefault<Switch>("liquidSurface", true);
    s.walls.filterMediumSliding = w.getOrDefault<Switch>("filterMediumSliding", false);
}

// Rotation needs an integrator that advances the angular velocities.
void checkRotationIntegrator(const dictionary& dict, const magDEM::SceneSettings& s)
{
    if (!s.rotation) return;
    const word integrator(s.integration.integrator);
    if (!magDEM::integratesRotation(integrator))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'rotation' of dictionary " << dict.name()
            << "/contactProps is on, but entry 'integrator' of "
            << dict.name() << "/integration is " << integrator
            << ", which does not integrate rotation; use exponentialVerlet,"
            << " or rotation off" << exit(FatalIOError);
    }
}

// The entries of magDEMProperties and of every sub-dictionary (the flow
// models' props are read in flowModels/, cakeAnalysisProps in cakeState.C):
// a misspelt entry stops instead of leaving a setting at its default.
void checkEntries(const dictionary& dict)
{
    wordList topLevel
    {
        "FoamFile", "flowModel", "ruth1DProps", "cfd3DProps", "cakeAnalysisProps",
        "forceModels", "forceModelsAutoThreshold", "material", "gravity", "magneticField", "magnetisation",
        "contactProps", "neighbourSearch", "integration", "walls", "particles", "vtkOutput"
    };
    for (const char* name : magDEM::pairLawNames()) topLevel.append(propsName(name));
    checkKnownEntries(dict, topLevel);
    std::vector<std::pair<word, wordList>> subDictionaries =
    {
        {
            "ruth1DProps",
            {"pressureDifference", "mediumResistance", "analysisInterval", "loading", "dragLaw"}
        },
        {
            "cfd3DProps",
            {
                "pressureDifference", "mediumResistance", "smoothing",
                "smoothingLength", "tortuosity", "dragLaw", "liquidSurface", "minFluidFraction",
                "analysisInterval", "mediumPatch", "topPatch", "selfInducedCorrection",
                "nCorrectors" // refused with its new place (fvSolution PISO) by cfd3D
            }
        },
        {
            "cakeAnalysisProps",
            {
                "kozenyConstant", "voxelDiameters", "bulkMarginDiameters", "fluidVoxelPorosity",
                "depositSpeedFraction", "contactTolerance", "resistanceLayerDiameters",
                "resistanceTortuosity",
                "cakeThreshold" // refused with its reason by readCakeSettings
            }
        },
        {"material", {"solidDensity", "liquidDensity", "viscosity"}},
        {"magneticField", {"B", "gradB", "direction"}},
        {
            "magnetisation",
            {
                "law", "saturation", "initialSusceptibility", "table", "extrapolation", "dipoleFraction",
                "dipoles", "inducedSolve", "tolerance", "maxIterations"
            }
        },
        {
            "contactProps",
            {
                "stiffness", "forceScale", "allowedOverlapFraction", "dampingCoefficient",
                "youngsModulus", "poissonRatio", "restitution", "muStatic", "muDynamic", "rotation",
                "rollingResistance"
            }
        },
        {"neighbourSearch", {"cutoffDiameters", "skinDiameters"}},
        {"integration", {"integrator", "timeStep", "timeStepFactor", "slowInterval", "gapStepFraction", "threads"}},
        {"walls", {"filterMedium", "liquidSurface", "filterMediumSliding"}},
        {"vtkOutput", {"contactNetwork"}},
        {
            "particles",
            {
                "insertion", "file", "frozen", "diameter", "diameterSpread", "distribution", "count",
                "solidFraction", "seed", "zMin", "zMax"
            }
        }
    };
    magDEM::forEachPairLaw([&](auto* law)
    {
        using Law = std::remove_pointer_t<decltype(law)>;
        wordList entries;
        typename Law::Params params;
        Law::visitParameters(params, [&](const char* entry, auto&&...) { entries.append(entry); });
        subDictionaries.emplace_back(propsName(Law::name), entries);
    });
    for (const auto& [name, valid] : subDictionaries)
    {
        if (dict.isDict(name)) checkKnownEntries(dict.subDict(name), valid);
    }
}

// The pair laws acting across a gap that are on, by name.
std::string activePairLaws(const magDEM::SceneSettings& s)
{
    std::string names;
    const auto on = magDEM::pairLawsOn(s.pairLaws);
    const auto all = magDEM::pairLawNames();
    for (std::size_t law = 0; law < all.size(); ++law)
    {
        if (on[law]) names += (names.empty() ? "" : " ") + std::string(all[law]);
    }
    return names;
}

// A cut-off of one diameter (centre to centre) keeps only touching pairs:
// every pair force acting across a gap would be dropped.
void checkCutoffReach(const dictionary& dict, const magDEM::SceneSettings& s)
{
    if (!s.anyPairLawOn() || s.neighbours.cutoffDiameters > 1) return;
    FatalIOErrorInFunction(dict)
        << "Entry 'cutoffDiameters' of dictionary " << dict.name() << "/neighbourSearch is "
        << s.neighbours.cutoffDiameters << "; with a pair force acting across a gap ("
        << activePairLaws(s).c_str() << ") on it must exceed 1 (centre distance in diameters): at 1 only touching"
        << " pairs are kept and every force across a gap is dropped (the source: 3)"
        << exit(FatalIOError);
}

} // End anonymous namespace


magDEM::SceneSettings Foam::magDEMInput::readSceneSettings
(
    const dictionary& dict,
    const fvMesh& mesh
)
{
    checkEntries(dict);
    magDEM::SceneSettings s;
    readDomain(mesh, s.domain);
    readForceModels(dict, s);
    readMaterial(mesh, dict, s);
    readField(dict, s);
    readPairLaws(dict, s);
    readContact(dict, s);
    readNumerics(dict, s);
    checkRotationIntegrator(dict, s);
    checkCutoffReach(dict, s);
    return s;
}


void Foam::magDEMInput::resolveAutomaticForceModels
(
    magDEM::SceneSettings& settings,
    const magDEM::Particles& particles
)
{
    if (!settings.models.automatic) return;
    // the whole scene's beads: in a parallel run every processor's, so that
    // all take the same decision
    scalar smallest = GREAT, largest = 0, sum = 0;
    for (const double d : particles.diameter)
    {
        smallest = min(smallest, d);
        largest = max(largest, d);
        sum += d;
    }
    reduce(smallest, minOp<scalar>());
    reduce(largest, maxOp<scalar>());
    reduce(sum, sumOp<scalar>());
    const label count = returnReduce(label(particles.size()), sumOp<label>());
    if (count == 0)
    {
        FatalErrorInFunction
            << "forceModels auto decides on the beads of the scene, but there are none;"
            << " give forceModels as a list" << exit(FatalError);
    }
    const magDEM::ForceModelChoice choice = magDEMAdapter::guarded("choosing the force models", [&]
    {
        return magDEM::chooseForceModels(settings, {smallest, sum/count, largest});
    });
    std::ostringstream log;
    choice.print(log);
    Info<< log.str().c_str() << endl;
    magDEM::applyForceModelChoice(choice, settings);
}

namespace
{

// particles/distribution of type tabulated: the (d F) points of entry
// 'table' or of the file of entry 'file' (relative to the case), one of them.
std::vector<std::array<double, 2>> readTabulatedSizes(const dictionary& r)
{
    if (r.found("table") == r.found("file"))
    {
        FatalIOErrorInFunction(r)
            << "Dictionary " << r.name() << " of type tabulated needs exactly one of the entries"
            << " 'table' ((d F) ...) and 'file' (rows 'd F'); "
            << (r.found("table") ? "both are given" : "neither is given") << exit(FatalIOError);
    }
    if (r.found("file"))
    {
        fileName path(r.get<fileName>("file"));
        if (!path.isAbsolute() && path[0] != '<') path = fileName("<case>")/path;
        path.expand();
        return magDEMAdapter::guarded(r, "read the size table", [&] { return magDEM::readSizeTable(path); });
    }
    std::vector<std::array<double, 2>> table;
    for (const auto& point : r.get<List<Tuple2<scalar, scalar>>>("table"))
    {
        table.push_back({{point.first(), point.second()}});
    }
    return table;
}

// particles/distribution { type lognormal|normal|tabulated; ... }
// (doc/models/polydispersity.md), checked by magDEM::SizeDistribution.
magDEM::SizeDistributionSettings readSizeDistribution(const dictionary& particles)
{
    using Type = magDEM::SizeDistributionSettings::Type;
    const dictionary r(optionalDict(particles, "distribution"));
    if (!r.found("type"))
    {
        FatalIOErrorInFunction(r)
            << "Dictionary " << r.name() << " has no entry 'type'; expected lognormal, normal or tabulated"
            << exit(FatalIOError);
    }
    const word type = checkedWord(r, "type", {"lognormal", "normal", "tabulated"}, "lognormal");
    magDEM::SizeDistributionSettings d;
    if (type == "lognormal")
    {
        checkKnownEntries(r, {"type", "median", "geometricSd", "truncation"});
        d.type = Type::lognormal;
        d.median = checkedScalar(r, "median", 1e-9, 1.0);
        d.geometricSd = checkedScalar(r, "geometricSd", 1.0001, 10.0);
    }
    else if (type == "normal")
    {
        checkKnownEntries(r, {"type", "mean", "sd", "truncation"});
        d.type = Type::normal;
        d.mean = checkedScalar(r, "mean", 1e-9, 1.0);
        d.sd = checkedScalar(r, "sd", 1e-12, 1.0);
    }
    else
    {
        checkKnownEntries(r, {"type", "table", "file"});
        d.type = Type::tabulated;
        d.table = readTabulatedSizes(r);
    }
    d.truncation = checkedScalar(r, "truncation", 0.5, 6.0, d.truncation);
    // the remaining checks (mean - k sd > 0, the table monotone) name the entry
    magDEMAdapter::guarded(r, "check the size distribution", [&] { return magDEM::SizeDistribution(d); });
    return d;
}

// The uniform spread and a distribution exclude each other.
void refuseBesideDistribution(const dictionary& particles, const word& key)
{
    if (!particles.found(key)) return;
    FatalIOErrorInFunction(particles)
        << "Entries 'distribution' and '" << key << "' of dictionary " << particles.name()
        << " are both given; the distribution sets the sizes (doc/models/polydispersity.md):"
        << " give one of them" << exit(FatalIOError);
}

} // End anonymous namespace


magDEM::InsertionSettings Foam::magDEMInput::readInsertionSettings
(
    const dictionary& dict,
    const magDEM::SceneSettings& settings
)
{
    magDEM::InsertionSettings in;
    if (dict.found("distribution"))
    {
        refuseBesideDistribution(dict, "diameterSpread");
        refuseBesideDistribution(dict, "diameter");
        in.distribution = readSizeDistribution(dict);
    }
    else
    {
        in.diameter = checkedScalar(dict, "diameter", 1e-9, 1.0);
        in.diameterSpread = checkedScalar(dict, "diameterSpread", 0.0, 0.99, 0.0);
    }
    in.solidDensity = settings.solidDensity;
    in.count = checkedLabel(dict, "count", 0, labelMax, 0);
    if (in.count == 0)
    {
        in.solidFraction = checkedScalar(dict, "solidFraction", 1e-9, 0.38);
    }
    in.seed = checkedLabel(dict, "seed", 0, labelMax, 1);
    in.zMin = checkedScalar(dict, "zMin", -great, great, settings.domain.lo.z());
    in.zMax = checkedScalar(dict, "zMax", -great, great, settings.domain.hi.z());
    return in;
}


namespace
{

// The particles of particles/insertion: from a file, or inserted at random.
magDEM::Particles createParticles
(
    const dictionary& dict,
    const magDEM::SceneSettings& settings,
    const fileName& caseDir
)
{
    const word insertion = checkedWord(dict, "insertion", {"random", "file"}, "random");
    return magDEMAdapter::guarded(dict, "create the particles", [&]
    {
        if (insertion == "file")
        {
            fileName path(dict.get<fileName>("file"));
            path.expand();
            if (!path.isAbsolute()) path = caseDir/path;
            std::vector<long> lines;
            magDEM::Particles p = magDEM::readPositions(path, settings.solidDensity, &lines);
            magDEM::checkInitialParticles
            (
                p, settings,
                [&](magDEM::Index i) { return path + ":" + std::to_string(lines[i]); }
            );
            return p;
        }
        magDEM::Particles p =
            magDEM::insertRandom(settings.domain, readInsertionSettings(dict, settings));
        magDEM::checkInitialParticles
        (
            p, settings,
            [](magDEM::Index i) { return "inserted particle " + std::to_string(i); }
        );
        return p;
    });
}

} // End anonymous namespace


magDEM::Particles Foam::magDEMInput::readInitialParticles
(
    const dictionary& parent,
    const magDEM::SceneSettings& settings,
    const fileName& caseDir
)
{
    const dictionary& dict = parent.subDict("particles");
    magDEM::Particles p = createParticles(dict, settings, caseDir);
    if (p.size() > 0)
    {
        const magDEM::SizeStatistics d = magDEM::sizeStatistics(p);
        Info<< "Particle sizes (number distribution, m): " << d.count << " beads, smallest "
            << d.smallest << ", d10 " << d.d10 << ", d50 " << d.d50 << ", d90 " << d.d90
            << ", largest " << d.largest << ", mean " << d.mean << ", Sauter d32 " << d.sauter << nl;
        const auto [smallest, largest] = std::minmax_element(p.diameter.begin(), p.diameter.end());
        warnImplausible(dict, "diameter (smallest)", *smallest, 1e-8, 1e-3, "m");
        warnImplausible(dict, "diameter (largest)", *largest, 1e-8, 1e-3, "m");
    }
    return p;
}
