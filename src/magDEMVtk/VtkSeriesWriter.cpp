#include "magDEMVtk/VtkSeriesWriter.hpp"

#include "magDEM/analysis/ContactNetwork.hpp"
#include "magDEM/scene/Simulation.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataWriter.h>

#include <filesystem>
#include <numeric>
#include <stdexcept>

namespace magDEM {

namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are read as packed x y z triples");

// VTK arrays that view the caller's storage (no copy; VTK never frees it).
// The writer only reads them, hence the const_cast.
vtkNew<vtkDoubleArray> viewOf(const char* name, const std::vector<Vec3>& values)
{
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(3);
    a->SetArray(const_cast<double*>(reinterpret_cast<const double*>(values.data())),
                3 * vtkIdType(values.size()), 1);
    return a;
}

vtkNew<vtkDoubleArray> viewOf(const char* name, const std::vector<double>& values)
{
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetArray(const_cast<double*>(values.data()), vtkIdType(values.size()), 1);
    return a;
}

template <class VtkArray, class T>
vtkNew<VtkArray> integerViewOf(const char* name, const std::vector<T>& values)
{
    static_assert(sizeof(typename VtkArray::ValueType) == sizeof(T), "same integer width");
    vtkNew<VtkArray> a;
    a->SetName(name);
    a->SetArray(reinterpret_cast<typename VtkArray::ValueType*>(const_cast<T*>(values.data())),
                vtkIdType(values.size()), 1);
    return a;
}

// Cells of `size` consecutive points each: 0 1 2 ... (verts: 1, lines: 2).
vtkNew<vtkCellArray> consecutiveCells(vtkIdType cellCount, vtkIdType size)
{
    vtkNew<vtkIdTypeArray> connectivity;
    connectivity->SetNumberOfValues(cellCount * size);
    std::iota(connectivity->GetPointer(0), connectivity->GetPointer(0) + cellCount * size, vtkIdType(0));
    vtkNew<vtkCellArray> cells;
    cells->SetData(size, connectivity);
    return cells;
}

void writePolyData(vtkPolyData* data, const std::string& path)
{
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(data);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff(); // raw bytes, not base64
    writer->SetCompressorTypeToZLib();
    writer->SetHeaderTypeToUInt64();
    if (writer->Write() != 1 || writer->GetErrorCode() != 0)
        throw std::runtime_error("cannot write VTK file '" + path + "'");
}

void writeParticles(const Particles& p, const Domain& domain, bool rotation,
                    const AgglomerateSettings& bonds, const std::string& path)
{
    const Index n = p.size();
    const std::vector<Index> agglomerate = findAgglomerates(p, domain, bonds).label;

    vtkNew<vtkPoints> points;
    points->SetData(viewOf("position", p.position));
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetVerts(consecutiveCells(n, 1));
    vtkPointData* fields = data->GetPointData();
    fields->AddArray(integerViewOf<vtkTypeInt64Array>("id", p.id));
    fields->AddArray(viewOf("diameter", p.diameter));
    fields->AddArray(viewOf("velocity", p.velocity));
    fields->AddArray(viewOf("force", p.force));
    fields->AddArray(integerViewOf<vtkTypeInt32Array>("agglomerate", agglomerate));
    if (rotation) fields->AddArray(viewOf("angularVelocity", p.angularVelocity));
    fields->SetActiveScalars("diameter");
    writePolyData(data, path);
}

std::vector<double> magnitudes(const std::vector<Vec3>& vectors)
{
    std::vector<double> m(vectors.size());
    for (std::size_t c = 0; c < vectors.size(); ++c) m[c] = vectors[c].norm();
    return m;
}

void writeContacts(const Simulation& sim, const std::string& path)
{
    const ContactNetwork net = contactNetwork(sim);
    const Particles& p = sim.particles();
    std::vector<Vec3> ends(2 * std::size_t(net.size()));
    std::vector<ParticleId> first(net.size()), second(net.size());
    for (Index c = 0; c < net.size(); ++c) {
        const Vec3& xi = p.position[net.first[c]];
        ends[2 * c] = xi;
        ends[2 * c + 1] = xi - sim.domain().minimumImage(xi - p.position[net.second[c]]);
        first[c] = p.id[net.first[c]];
        second[c] = p.id[net.second[c]];
    }
    const std::vector<double> normalMagnitude = magnitudes(net.normal);
    const std::vector<double> tangentialMagnitude = magnitudes(net.tangential);

    vtkNew<vtkPoints> points;
    points->SetData(viewOf("position", ends));
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetLines(consecutiveCells(net.size(), 2));
    vtkCellData* fields = data->GetCellData();
    fields->AddArray(integerViewOf<vtkTypeInt64Array>("first", first));
    fields->AddArray(integerViewOf<vtkTypeInt64Array>("second", second));
    fields->AddArray(viewOf("normalForce", net.normal));
    fields->AddArray(viewOf("tangentialForce", net.tangential));
    fields->AddArray(viewOf("normalForceMagnitude", normalMagnitude));
    fields->AddArray(viewOf("tangentialForceMagnitude", tangentialMagnitude));
    fields->SetActiveScalars("normalForceMagnitude");
    writePolyData(data, path);
}

} // namespace

VtkSeriesWriter::VtkSeriesWriter(std::string directory, std::string stem, VtkOutputSettings settings)
    : directory_(std::move(directory)),
      stem_(std::move(stem)),
      settings_(settings),
      particleIndex_(directory_ + "/" + stem_ + ".vtp.series"),
      contactIndex_(directory_ + "/" + stem_ + "Contacts.vtp.series")
{
    std::filesystem::create_directories(directory_);
}

std::string VtkSeriesWriter::write(const Simulation& simulation, double time)
{
    const std::string frame = "_" + std::to_string(particleIndex_.frameCount()) + ".vtp";
    const std::string particles = stem_ + frame;
    writeParticles(simulation.particles(), simulation.domain(), simulation.settings().rotation,
                   settings_.agglomerates, directory_ + "/" + particles);
    particleIndex_.add(particles, time);
    if (settings_.contactNetwork) {
        const std::string contacts = stem_ + "Contacts" + frame;
        writeContacts(simulation, directory_ + "/" + contacts);
        contactIndex_.add(contacts, time);
    }
    return directory_ + "/" + particles;
}

std::string VtkSeriesWriter::write(const Particles& particles, const Domain& domain, bool rotation,
                                   double time)
{
    if (settings_.contactNetwork)
        throw std::invalid_argument("magDEM: the contact network is written from a simulation,"
                                    " not from particles alone");
    const std::string name = stem_ + "_" + std::to_string(particleIndex_.frameCount()) + ".vtp";
    writeParticles(particles, domain, rotation, settings_.agglomerates, directory_ + "/" + name);
    particleIndex_.add(name, time);
    return directory_ + "/" + name;
}

void VtkSeriesWriter::resume(double t)
{
    particleIndex_.resume(t);
    contactIndex_.resume(t);
}

} // namespace magDEM
