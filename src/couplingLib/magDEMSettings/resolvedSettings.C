#include "resolvedSettings.H"
#include "readMagDEMSettings.H"
#include "flowModel.H"
#include "OStringStream.H"
#include "IStringStream.H"
#include "primitiveEntry.H"
#include "Switch.H"
#include "Tuple2.H"
#include "magDEMAdapter.H"

#include <charconv>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace
{

using namespace Foam;

using magDEMAdapter::toVector;

// forceModels (gravity drag ...); as written in magDEMProperties
void addForceModels(dictionary& d, const magDEM::SceneSettings& s)
{
    const auto& m = s.models;
    std::vector<std::pair<bool, std::string>> models =
    {
        {m.gravity, "gravity"}, {m.drag, "drag"}, {m.magneticGradient, "magneticGradient"}
    };
    const auto on = magDEM::pairLawsOn(s.pairLaws);
    const auto names = magDEM::pairLawNames();
    for (std::size_t law = 0; law < names.size(); ++law) models.emplace_back(on[law], names[law]);
    models.emplace_back(m.contact, "contact");
    std::string list("(");
    for (const auto& [active, name] : models)
    {
        if (active) list += std::string(list.size() > 1 ? " " : "") + name;
    }
    IStringStream is(list + ");");
    d.add(new primitiveEntry("forceModels", static_cast<Istream&>(is)));
}

void addMaterial(dictionary& d, const magDEM::SceneSettings& s)
{
    dictionary material;
    material.add("solidDensity", s.solidDensity);
    material.add("liquidDensity", s.liquidDensity);
    material.add("viscosity", s.viscosity);
    d.add("material", material);
    d.add("gravity", toVector(s.gravity));
}

void addField(dictionary& d, const magDEM::SceneSettings& s)
{
    dictionary field;
    field.add("B", s.field.fluxDensity);
    field.add("gradB", s.field.gradient);
    field.add("direction", toVector(s.field.direction));
    d.add("magneticField", field);

    dictionary mag;
    mag.add("law", word(s.magnetisationLaw));
    mag.add("saturation", s.magnetisation.langevin.saturation);
    mag.add("initialSusceptibility", s.magnetisation.langevin.initialSusceptibility);
    if (s.magnetisationLaw == "tabulated")
    {
        const auto& t = s.magnetisation.tabulated;
        List<Tuple2<scalar, scalar>> table;
        for (const auto& point : t.points) table.append({point.B, point.M});
        mag.add("table", table);
        mag.add("extrapolation", word(t.constantAbove ? "constant" : "none"));
    }
    mag.add("dipoleFraction", s.dipoleMagnetisationFraction);
    const auto& induced = s.inducedDipoles;
    const bool on = induced.moments == magDEM::DipoleMoments::induced;
    mag.add("dipoles", word(on ? "induced" : "fixed"));
    if (on)
    {
        mag.add("inducedSolve", word(induced.solve == magDEM::InducedSolve::everyStep ? "everyStep" : "slowCadence"));
        mag.add("tolerance", induced.tolerance);
        mag.add("maxIterations", label(induced.maxIterations));
    }
    d.add("magnetisation", mag);
}

// Adds a parameter a pair law visits (PairLaw.hpp) to its dictionary.
struct ParameterWriter
{
    dictionary& dict;
    void operator()(const char* entry, scalar value, scalar, scalar) const { dict.add(entry, value); }
    void operator()(const char* entry, int value, label, label) const { dict.add(entry, label(value)); }
};

// <name>Props of every pair law of the registry, as read
void addPairLaws(dictionary& d, const magDEM::SceneSettings& s)
{
    magDEM::forEachLawSetting(s.pairLaws, [&](const auto& setting)
    {
        using Law = typename std::decay_t<decltype(setting)>::Law;
        dictionary props;
        Law::visitParameters(setting.params, ParameterWriter{props});
        if (!props.empty()) d.add(magDEMInput::propsName(Law::name), props);
    });
}

void addContact(dictionary& d, const magDEM::SceneSettings& s)
{
    const auto& k = s.contact;
    const bool youngs = k.stiffness == magDEM::Contact::Stiffness::youngsModulus;
    dictionary c;
    c.add("stiffness", word(youngs ? "youngsModulus" : "forceScale"));
    c.add("forceScale", k.forceScale);
    c.add("allowedOverlapFraction", k.allowedOverlapFraction);
    c.add("dampingCoefficient", k.dampingCoefficient);
    c.add("youngsModulus", k.youngsModulus);
    c.add("poissonRatio", k.poissonRatio);
    c.add("restitution", k.restitution);
    c.add("muStatic", k.muStatic);
    c.add("muDynamic", k.muDynamic);
    c.add("rotation", Switch(s.rotation));
    const bool rolling = k.rollingResistance.model != magDEM::RollingResistance::Model::none;
    dictionary r;
    r.add("model", word(rolling ? "constantTorque" : "none"));
    if (rolling) r.add("coefficient", k.rollingResistance.coefficient);
    c.add("rollingResistance", r);
    d.add("contactProps", c);
}

void addNumerics(dictionary& d, const magDEM::Simulation& sim)
{
    const magDEM::SceneSettings& s = sim.settings();
    dictionary nb;
    nb.add("cutoffDiameters", s.neighbours.cutoffDiameters);
    nb.add("skinDiameters", s.neighbours.skinDiameters);
    d.add("neighbourSearch", nb);

    const auto& i = s.integration;
    dictionary in;
    in.add("integrator", word(i.integrator));
    // explicit: the step in use; overdampedImplicit: its bound as set (0:
    // none), since its steps follow the motion (doc/theory/integrators.md O5)
    in.add("timeStep", magDEM::isOverdamped(i.integrator) ? i.timeStep : sim.stepBound());
    in.add("timeStepFactor", i.timeStepFactor);
    in.add("slowInterval", label(i.slowInterval));
    in.add("gapStepFraction", i.gapStepFraction);
    in.add("threads", label(s.threads));
    d.add("integration", in);

    dictionary w;
    w.add("filterMedium", Switch(s.walls.filterMedium));
    w.add("liquidSurface", Switch(s.walls.liquidSurface));
    w.add("filterMediumSliding", Switch(s.walls.filterMediumSliding));
    d.add("walls", w);
}

// particles/distribution as used; a table file by its name
dictionary sizeDistribution(const dictionary& given, const magDEM::SizeDistributionSettings& d)
{
    using Type = magDEM::SizeDistributionSettings::Type;
    dictionary r;
    switch (d.type)
    {
        case Type::lognormal:
            r.add("type", word("lognormal"));
            r.add("median", d.median);
            r.add("geometricSd", d.geometricSd);
            r.add("truncation", d.truncation);
            break;
        case Type::normal:
            r.add("type", word("normal"));
            r.add("mean", d.mean);
            r.add("sd", d.sd);
            r.add("truncation", d.truncation);
            break;
        default:
            r.add("type", word("tabulated"));
            if (given.found("file")) r.add("file", given.get<fileName>("file"));
            else r.add("table", given.get<List<Tuple2<scalar, scalar>>>("table"));
    }
    return r;
}

// particles: a file as given; a random insertion with its defaults
dictionary particles(const dictionary& input, const magDEM::SceneSettings& s)
{
    const dictionary& given = input.subDict("particles");
    dictionary p;
    p.add("frozen", given.getOrDefault<Switch>("frozen", false));
    if (given.getOrDefault<word>("insertion", "random") == "file")
    {
        p.add("insertion", word("file"));
        p.add("file", given.get<fileName>("file"));
        return p;
    }
    const magDEM::InsertionSettings in = magDEMInput::readInsertionSettings(given, s);
    p.add("insertion", word("random"));
    if (given.isDict("distribution"))
    {
        p.add("distribution", sizeDistribution(given.subDict("distribution"), in.distribution));
    }
    else
    {
        p.add("diameter", in.diameter);
        p.add("diameterSpread", in.diameterSpread);
    }
    if (in.count > 0) p.add("count", label(in.count));
    else p.add("solidFraction", in.solidFraction);
    p.add("seed", label(in.seed));
    p.add("zMin", in.zMin);
    p.add("zMax", in.zMax);
    return p;
}

// While it lives, the values added to a dictionary keep every digit
struct allDigits
{
    const unsigned previous = IOstream::defaultPrecision(17);
    ~allDigits() { IOstream::defaultPrecision(previous); }
};

// A number in the fewest digits that read back to the same double
std::string numberText(double x)
{
    char text[32];
    return std::string(text, std::to_chars(text, text + sizeof text, x).ptr);
}

std::string tokenText(const token& t)
{
    if (t.isScalar()) return numberText(t.scalarToken());
    OStringStream os;
    os << t;
    return os.str();
}

void writeEntries(std::string& text, const dictionary& dict, const std::string& indent)
{
    for (const entry& e : dict)
    {
        text += indent + e.keyword();
        if (e.isDict())
        {
            text += '\n' + indent + "{\n";
            writeEntries(text, e.dict(), indent + "    ");
            text += indent + "}\n";
            continue;
        }
        for (const token& t : e.stream()) text += ' ' + tokenText(t);
        text += ";\n";
    }
}

} // End anonymous namespace


Foam::dictionary Foam::magDEMInput::resolvedSettings
(
    const dictionary& input,
    const magDEM::Simulation& sim,
    const flowModel& flow
)
{
    const magDEM::SceneSettings& s = sim.settings();
    const allDigits digits;
    dictionary d;
    flow.writeSettings(d);
    addForceModels(d, s);
    addMaterial(d, s);
    addField(d, s);
    addPairLaws(d, s);
    addContact(d, s);
    addNumerics(d, sim);
    // a continued run may leave out the particles (they are read from its state)
    if (input.isDict("particles")) d.add("particles", particles(input, s));
    return d;
}


std::string Foam::magDEMInput::settingsText(const dictionary& dict)
{
    std::string text;
    writeEntries(text, dict, "");
    return text;
}


std::string Foam::magDEMInput::oneLine(const dictionary& dict)
{
    const std::string text(settingsText(dict));
    std::string line;
    bool blank = true;
    for (const char c : text)
    {
        const bool space = std::isspace(static_cast<unsigned char>(c));
        if (space && !blank) line += ' ';
        if (!space) line += c;
        blank = space;
    }
    if (!line.empty() && line.back() == ' ') line.pop_back();
    return line;
}
