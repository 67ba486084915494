#include "magDEM/io/EngineState.hpp"

#include "magDEM/io/AtomicFile.hpp"

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace magDEM {

namespace {

constexpr int version = 1;

void put(std::string& text, double v)
{
    char s[32];
    std::snprintf(s, sizeof s, " %.17g", v);
    text += s;
}

void put(std::string& text, const Vec3& v)
{
    put(text, v.x());
    put(text, v.y());
    put(text, v.z());
}

void putEntry(std::string& text, const char* key, double v)
{
    text += key;
    put(text, v);
    text += '\n';
}

void putEntry(std::string& text, const char* key, long long v)
{
    text += std::string(key) + ' ' + std::to_string(v) + '\n';
}

// The per-particle vectors of a state, in the order of the file's columns.
template <class State>
auto particleVectors(State& s)
{
    return std::array{&s.force, &s.torque, &s.wallSpring, &s.listPosition, &s.liquidVelocity};
}

void putParticles(std::string& text, const SimulationState& s)
{
    const bool drag = !s.dragCoefficient.empty();
    putEntry(text, "drag", static_cast<long long>(drag));
    putEntry(text, "particles", static_cast<long long>(s.id.size()));
    for (std::size_t i = 0; i < s.id.size(); ++i) {
        text += std::to_string(s.id[i]);
        for (const auto* v : particleVectors(s)) put(text, (*v)[i]);
        if (drag) put(text, s.dragCoefficient[i]);
        text += '\n';
    }
}

void putIntegrator(std::string& text, const SimulationState& s)
{
    const auto& arrays = s.integrator.arrays;
    text += "integrator " + std::to_string(s.integrator.stepsKnown) + ' '
            + std::to_string(arrays.size()) + '\n';
    if (arrays.empty()) return;
    for (std::size_t i = 0; i < s.id.size(); ++i) {
        text += std::to_string(s.id[i]);
        for (const auto& a : arrays) put(text, a[i]);
        text += '\n';
    }
}

void putSprings(std::string& text, const SimulationState& s)
{
    putEntry(text, "pairSprings", static_cast<long long>(s.pairSprings.size()));
    for (const PairSpring& p : s.pairSprings) {
        text += std::to_string(p.first) + ' ' + std::to_string(p.second);
        put(text, p.value);
        text += '\n';
    }
}

// The rows of a state file, read in order; errors name the file and line.
class Rows {
public:
    explicit Rows(const std::string& path) : path_(path), in_(path)
    {
        if (!in_) throw std::runtime_error("cannot open engine state '" + path + "'");
    }

    // The next non-comment row, as its fields.
    std::vector<std::string> next(const char* expected)
    {
        std::string line;
        while (std::getline(in_, line)) {
            ++line_;
            if (line.empty() || line[0] == '#') continue;
            std::istringstream in(line);
            std::vector<std::string> fields;
            for (std::string f; in >> f;) fields.push_back(f);
            return fields;
        }
        fail(std::string("unexpected end of file; expected ") + expected);
    }

    // The value of the row "key value".
    std::string entry(const char* key)
    {
        const auto f = next(key);
        if (f.size() != 2 || f[0] != key) fail(std::string("expected '") + key + " <value>'");
        return f[1];
    }

    double number(const std::string& text)
    {
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || errno == ERANGE)
            fail("'" + text + "' is not a number");
        return v;
    }

    long long integer(const std::string& text)
    {
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        if (end == text.c_str() || *end != '\0' || errno == ERANGE)
            fail("'" + text + "' is not an integer");
        return v;
    }

    Vec3 vec(const std::vector<std::string>& f, std::size_t at)
    {
        return Vec3(number(f[at]), number(f[at + 1]), number(f[at + 2]));
    }

    [[noreturn]] void fail(const std::string& what) const
    {
        throw std::runtime_error(path_ + ":" + std::to_string(line_) + ": " + what);
    }

private:
    std::string path_;
    std::ifstream in_;
    long line_ = 0;
};

void readScalars(Rows& rows, SimulationState& s)
{
    if (rows.integer(rows.entry("version")) != version)
        rows.fail("engine state version " + std::to_string(version) + " expected");
    s.time = rows.number(rows.entry("time"));
    s.steps = rows.integer(rows.entry("steps"));
    s.timeStep = rows.number(rows.entry("timeStep"));
    s.proposedStep = rows.number(rows.entry("proposedStep"));
    s.rejectedSteps = rows.integer(rows.entry("rejectedSteps"));
    s.solverIterations = rows.integer(rows.entry("solverIterations"));
    s.largestOverlapRatio = rows.number(rows.entry("largestOverlapRatio"));
    s.surfaceHeight = rows.number(rows.entry("surfaceHeight"));
    s.surfaceVelocity = rows.number(rows.entry("surfaceVelocity"));
    s.listSurfaceHeight = rows.number(rows.entry("listSurfaceHeight"));
    s.listBuilds = rows.integer(rows.entry("listBuilds"));
}

void readParticles(Rows& rows, SimulationState& s)
{
    const bool drag = rows.integer(rows.entry("drag")) != 0;
    const long long n = rows.integer(rows.entry("particles"));
    const std::size_t columns = drag ? 17 : 16;
    for (long long i = 0; i < n; ++i) {
        const auto f = rows.next("a particle row");
        if (f.size() != columns)
            rows.fail("expected " + std::to_string(columns) + " columns: id, 5 vectors"
                      + (drag ? ", beta" : ""));
        s.id.push_back(rows.integer(f[0]));
        const auto vectors = particleVectors(s);
        for (std::size_t k = 0; k < vectors.size(); ++k)
            vectors[k]->push_back(rows.vec(f, 1 + 3 * k));
        if (drag) s.dragCoefficient.push_back(rows.number(f[16]));
    }
}

void readIntegrator(Rows& rows, SimulationState& s)
{
    const auto head = rows.next("integrator");
    if (head.size() != 3 || head[0] != "integrator")
        rows.fail("expected 'integrator <steps> <arrays>'");
    s.integrator.stepsKnown = static_cast<int>(rows.integer(head[1]));
    const long long arrays = rows.integer(head[2]);
    if (arrays < 0 || arrays > 64) rows.fail("a count of 0 to 64 arrays expected");
    s.integrator.arrays.assign(arrays, {});
    if (arrays == 0) return;
    for (std::size_t i = 0; i < s.id.size(); ++i) {
        const auto f = rows.next("an integrator row");
        if (f.size() != 1 + 3 * std::size_t(arrays) || rows.integer(f[0]) != s.id[i])
            rows.fail("expected the id " + std::to_string(s.id[i]) + " (the particle rows' order)"
                      " and 3 values per array");
        for (long long a = 0; a < arrays; ++a)
            s.integrator.arrays[a].push_back(rows.vec(f, 1 + 3 * a));
    }
}

void readSprings(Rows& rows, SimulationState& s)
{
    const long long n = rows.integer(rows.entry("pairSprings"));
    for (long long k = 0; k < n; ++k) {
        const auto f = rows.next("a pair spring row");
        if (f.size() != 5) rows.fail("expected 'id id sx sy sz'");
        s.pairSprings.push_back({rows.integer(f[0]), rows.integer(f[1]), rows.vec(f, 2)});
    }
}

} // namespace

void writeEngineState(const std::string& path, const SimulationState& s)
{
    std::string text = "# magDEM engine state (magDEM/io/EngineState.hpp)\n";
    putEntry(text, "version", static_cast<long long>(version));
    putEntry(text, "time", s.time);
    putEntry(text, "steps", static_cast<long long>(s.steps));
    putEntry(text, "timeStep", s.timeStep);
    putEntry(text, "proposedStep", s.proposedStep);
    putEntry(text, "rejectedSteps", static_cast<long long>(s.rejectedSteps));
    putEntry(text, "solverIterations", static_cast<long long>(s.solverIterations));
    putEntry(text, "largestOverlapRatio", s.largestOverlapRatio);
    putEntry(text, "surfaceHeight", s.surfaceHeight);
    putEntry(text, "surfaceVelocity", s.surfaceVelocity);
    putEntry(text, "listSurfaceHeight", s.listSurfaceHeight);
    putEntry(text, "listBuilds", static_cast<long long>(s.listBuilds));
    putParticles(text, s);
    putIntegrator(text, s);
    putSprings(text, s);
    text += "end\n";
    writeFileAtomically(path, text);
}

SimulationState readEngineState(const std::string& path)
{
    Rows rows(path);
    SimulationState s;
    readScalars(rows, s);
    readParticles(rows, s);
    readIntegrator(rows, s);
    readSprings(rows, s);
    if (rows.next("end") != std::vector<std::string>{"end"}) rows.fail("expected 'end'");
    return s;
}

} // namespace magDEM
