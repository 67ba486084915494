// The VTK-library particle and contact output (magDEMVtk/VtkSeriesWriter):
// a small scene written and read back with VTK's own XML reader, checked
// against the scene itself (positions and fields bit for bit, agglomerate
// ids), the contacts found by testing every pair (brute force, minimum
// image) and their forces from the Contact law evaluated here on each pair
// with its spring from the contact history; the file is binary, zlib-
// compressed and appended; the series index lists the frames and resumes.
#include "magDEM/analysis/Agglomerates.hpp"
#include "magDEM/scene/Simulation.hpp"
#include "magDEMVtk/VtkSeriesWriter.hpp"

#include <gtest/gtest.h>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include <unistd.h>

using namespace magDEM;

namespace {

constexpr double d = 5e-6;

// Contact only, no walls, periodic x: a touching pair, a chain of three,
// a pair across the periodic x faces and a lone bead, all moving.
std::unique_ptr<Simulation> smallScene(bool contact = true)
{
    SceneSettings s;
    s.domain.lo = Vec3::Zero();
    s.domain.hi = Vec3(20 * d, 20 * d, 20 * d);
    s.domain.periodicX = true;
    s.domain.periodicY = false;
    s.models = ModelSelection{};
    s.models.gravity = s.models.drag = s.models.magneticGradient = false;
    s.switchOffPairLaws();
    s.models.contact = contact;
    s.walls.filterMedium = s.walls.liquidSurface = false;
    s.neighbours.cutoffDiameters = 1.0;
    s.integration.timeStep = 1e-9;
    s.rotation = true;
    Particles p;
    const double rho = 1400.0;
    p.add(Vec3(5 * d, 5 * d, 5 * d), d, rho, Vec3(1e-4, 2e-4, 0.0));
    p.add(Vec3(5.99 * d, 5 * d, 5 * d), d, rho, Vec3(-1e-4, 0.0, 3e-4));
    p.add(Vec3(5 * d, 10 * d, 10 * d), d, rho, Vec3(0.0, 1e-4, 0.0));
    p.add(Vec3(5 * d, 10.99 * d, 10 * d), 1.02 * d, rho, Vec3(0.0, -1e-4, 1e-4));
    p.add(Vec3(5 * d, 11.99 * d, 10 * d), d, rho, Vec3(2e-4, 0.0, 0.0));
    p.add(Vec3(0.2 * d, 15 * d, 5 * d), d, rho, Vec3(0.0, 0.0, 1e-4));
    p.add(Vec3(19.21 * d, 15 * d, 5 * d), d, rho, Vec3(0.0, 1e-4, 0.0));
    p.add(Vec3(15 * d, 5 * d, 15 * d), d, rho);
    for (Index i = 0; i < p.size(); ++i) p.angularVelocity[i] = Vec3(1e3 * i, -2e3, 5e2);
    auto sim = std::make_unique<Simulation>(s, std::move(p));
    for (int k = 0; k < 3; ++k) sim->step(); // forces and tangential springs of a run
    return sim;
}

// A folder of this process (tests of other builds may run at the same
// time), removed at the end of the test.
class Scratch {
public:
    explicit Scratch(const std::string& name)
        : path_((std::filesystem::temp_directory_path()
                 / ("magDEMVtkTest_" + name + "_" + std::to_string(::getpid()))).string())
    {
        std::filesystem::remove_all(path_);
    }
    ~Scratch() { std::filesystem::remove_all(path_); }
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

vtkSmartPointer<vtkPolyData> readBack(const std::string& path)
{
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    EXPECT_EQ(reader->GetErrorCode(), 0u) << path;
    return reader->GetOutput();
}

void expectVectorsEqual(vtkDataArray* a, const std::vector<Vec3>& v, const char* name)
{
    ASSERT_NE(a, nullptr) << name;
    ASSERT_EQ(a->GetNumberOfTuples(), vtkIdType(v.size())) << name;
    ASSERT_EQ(a->GetNumberOfComponents(), 3) << name;
    for (std::size_t i = 0; i < v.size(); ++i)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(a->GetComponent(vtkIdType(i), c), v[i][c]) << name << " " << i;
}

std::string text(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// The contact force of pair (i, j) from the law itself (physics.md S7-S11)
// with the pair's spring from the history's public view (springs()).
Contact::Parts referenceForce(const Simulation& sim, Index i, Index j)
{
    const Particles& p = sim.particles();
    const Contact law(sim.settings().contact);
    const Vec3 rij = sim.domain().minimumImage(p.position[i] - p.position[j]);
    const double ai = 0.5 * p.diameter[i], aj = 0.5 * p.diameter[j];
    const double overlap = ai + aj - rij.norm();
    const Vec3 n = rij.normalized();
    const Vec3 vContact = p.velocity[i] - p.velocity[j]
                          - ((ai - 0.5 * overlap) * p.angularVelocity[i]
                             + (aj - 0.5 * overlap) * p.angularVelocity[j]).cross(n);
    Vec3 spring = Vec3::Zero();
    for (const PairSpring& s : sim.neighbourList().springs())
        if ((s.first == p.id[i] && s.second == p.id[j]) || (s.first == p.id[j] && s.second == p.id[i]))
            spring = s.first == p.id[i] ? s.value : Vec3(-s.value);
    const double meff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
    return law.forceParts(law.coefficients(ai, aj, meff), n, overlap, vContact, spring, 0.0);
}

} // namespace

TEST(VtkSeriesWriter, ParticlesReadBackAsWritten)
{
    const auto sim = smallScene();
    const Particles& p = sim->particles();
    const Scratch scratch("particles");
    const std::string& dir = scratch.path();
    VtkSeriesWriter writer(dir, "particles");
    const std::string path = writer.write(*sim, 0.5);
    const auto data = readBack(path);
    ASSERT_EQ(data->GetNumberOfPoints(), p.size());
    EXPECT_EQ(data->GetNumberOfVerts(), p.size());
    std::vector<Vec3> points(p.size());
    for (Index i = 0; i < p.size(); ++i) data->GetPoint(i, points[i].data());
    for (Index i = 0; i < p.size(); ++i) EXPECT_EQ(points[i], p.position[i]) << i;
    vtkPointData* fields = data->GetPointData();
    expectVectorsEqual(fields->GetArray("velocity"), p.velocity, "velocity");
    expectVectorsEqual(fields->GetArray("force"), p.force, "force");
    expectVectorsEqual(fields->GetArray("angularVelocity"), p.angularVelocity, "angularVelocity");
    const Agglomerates agglomerates = findAgglomerates(p, sim->domain());
    EXPECT_EQ(agglomerates.count, 4); // the pair, the chain, the periodic pair, the lone bead
    for (Index i = 0; i < p.size(); ++i) {
        EXPECT_EQ(fields->GetArray("id")->GetTuple1(i), double(p.id[i]));
        EXPECT_EQ(fields->GetArray("diameter")->GetTuple1(i), p.diameter[i]);
        EXPECT_EQ(fields->GetArray("agglomerate")->GetTuple1(i), double(agglomerates.label[i]));
    }
    const std::string file = text(path);
    EXPECT_NE(file.find("format=\"appended\""), std::string::npos);
    EXPECT_NE(file.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    EXPECT_NE(file.find("<AppendedData encoding=\"raw\">"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(dir + "/particlesContacts_0.vtp")); // contactNetwork off
}

TEST(VtkSeriesWriter, ContactLinesCarryTheContactLawForces)
{
    const auto sim = smallScene();
    const Particles& p = sim->particles();
    const Scratch scratch("contacts");
    const std::string& dir = scratch.path();
    VtkSeriesWriter writer(dir, "particles", VtkOutputSettings{true, {}});
    writer.write(*sim, 0.5);
    const auto data = readBack(dir + "/particlesContacts_0.vtp");

    std::map<std::pair<ParticleId, ParticleId>, std::pair<Index, Index>> touching; // by ids
    for (Index i = 0; i < p.size(); ++i)
        for (Index j = i + 1; j < p.size(); ++j)
            if (sim->domain().minimumImage(p.position[i] - p.position[j]).norm()
                < 0.5 * (p.diameter[i] + p.diameter[j]))
                touching[{p.id[i], p.id[j]}] = {i, j};
    ASSERT_EQ(touching.size(), 4u); // the pair, two in the chain, the periodic pair
    ASSERT_EQ(data->GetNumberOfLines(), vtkIdType(touching.size()));

    vtkCellData* fields = data->GetCellData();
    vtkNew<vtkIdList> ends;
    for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c) {
        auto first = ParticleId(fields->GetArray("first")->GetTuple1(c));
        auto second = ParticleId(fields->GetArray("second")->GetTuple1(c));
        const bool swapped = !touching.count({first, second});
        if (swapped) std::swap(first, second);
        ASSERT_TRUE(touching.count({first, second})) << "line " << c << " is no contact";
        auto [i, j] = touching[{first, second}];
        if (swapped) std::swap(i, j);
        const Contact::Parts f = referenceForce(*sim, i, j);
        Vec3 normal, tangential;
        fields->GetArray("normalForce")->GetTuple(c, normal.data());
        fields->GetArray("tangentialForce")->GetTuple(c, tangential.data());
        // same law and state; only the summation order may differ
        EXPECT_LE((normal - f.normal).norm(), 1e-12 * f.normal.norm()) << c;
        EXPECT_LE((tangential - f.tangential).norm(), 1e-12 * f.normal.norm()) << c;
        EXPECT_GT(f.tangential.norm(), 0.0) << c; // a spring and a slip velocity act
        EXPECT_NEAR(fields->GetArray("normalForceMagnitude")->GetTuple1(c), f.normal.norm(),
                    1e-12 * f.normal.norm());
        EXPECT_NEAR(fields->GetArray("tangentialForceMagnitude")->GetTuple1(c), f.tangential.norm(),
                    1e-12 * f.normal.norm());
        // the line joins the centres, the second by minimum image
        data->GetCellPoints(c, ends);
        ASSERT_EQ(ends->GetNumberOfIds(), 2);
        Vec3 a, b;
        data->GetPoint(ends->GetId(0), a.data());
        data->GetPoint(ends->GetId(1), b.data());
        EXPECT_EQ(a, p.position[i]);
        EXPECT_NEAR((a - b).norm(), sim->domain().minimumImage(p.position[i] - p.position[j]).norm(),
                    1e-12 * d);
    }
}

TEST(VtkSeriesWriter, SeriesListsFramesAndResumes)
{
    const auto sim = smallScene();
    const Scratch scratch("series");
    const std::string& dir = scratch.path();
    {
        VtkSeriesWriter writer(dir, "particles", VtkOutputSettings{true, {}});
        for (double t : {0.0, 0.1, 0.2}) writer.write(*sim, t);
    }
    const std::string series = text(dir + "/particles.vtp.series");
    EXPECT_NE(series.find("\"name\" : \"particles_2.vtp\", \"time\" : 0.2"), std::string::npos);
    EXPECT_NE(text(dir + "/particlesContacts.vtp.series").find("\"particlesContacts_1.vtp\", \"time\" : 0.1"),
              std::string::npos);
    VtkSeriesWriter continued(dir, "particles", VtkOutputSettings{true, {}});
    continued.resume(0.1);
    EXPECT_EQ(continued.write(*sim, 0.15), dir + "/particles_2.vtp");
    const std::string resumed = text(dir + "/particles.vtp.series");
    EXPECT_NE(resumed.find("\"time\" : 0.15"), std::string::npos);
    EXPECT_EQ(resumed.find("\"time\" : 0.2"), std::string::npos);
}

TEST(VtkSeriesWriter, NoContactModelNoContactLines)
{
    const auto sim = smallScene(false);
    const Scratch scratch("noContact");
    const std::string& dir = scratch.path();
    VtkSeriesWriter writer(dir, "particles", VtkOutputSettings{true, {}});
    writer.write(*sim, 0.0);
    EXPECT_EQ(readBack(dir + "/particlesContacts_0.vtp")->GetNumberOfLines(), 0);
}

// The frame from particles alone (a distributed scene gathered on one
// processor) is the frame of the simulation that holds them: the same
// bytes; and it refuses the contact network, which needs the simulation.
TEST(VtkSeriesWriter, ParticlesAloneWriteTheSimulationsFrame)
{
    const auto sim = smallScene();
    const Scratch scratch("particlesAlone");
    VtkSeriesWriter fromSimulation(scratch.path() + "/simulation", "particles");
    VtkSeriesWriter fromParticles(scratch.path() + "/particles", "particles");
    const std::string a = fromSimulation.write(*sim, 0.5);
    const std::string b = fromParticles.write(sim->particles(), sim->domain(), sim->settings().rotation, 0.5);
    EXPECT_EQ(text(a), text(b));
    EXPECT_EQ(text(scratch.path() + "/simulation/particles.vtp.series"),
              text(scratch.path() + "/particles/particles.vtp.series"));

    VtkOutputSettings withContacts;
    withContacts.contactNetwork = true;
    VtkSeriesWriter contacts(scratch.path() + "/contacts", "particles", withContacts);
    EXPECT_THROW(contacts.write(sim->particles(), sim->domain(), true, 0.5), std::invalid_argument);
}
