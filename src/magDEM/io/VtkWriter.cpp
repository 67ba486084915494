#include "magDEM/io/VtkWriter.hpp"

#include "magDEM/io/AtomicFile.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace magDEM {

namespace {

void writeVectorArray(std::ostream& os, const char* name, const std::vector<Vec3>& values)
{
    os << "        <DataArray type=\"Float64\" Name=\"" << name
       << "\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    for (const auto& v : values) os << "          " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    os << "        </DataArray>\n";
}

template <class T>
void writeScalarArray(std::ostream& os, const char* name, const char* type, const std::vector<T>& values)
{
    os << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (const auto& v : values) os << "          " << v << '\n';
    os << "        </DataArray>\n";
}

} // namespace

VtkSeriesWriter::VtkSeriesWriter(std::string directory, std::string stem)
    : directory_(std::move(directory)), stem_(std::move(stem))
{
    std::filesystem::create_directories(directory_);
}

std::string VtkSeriesWriter::write(const Particles& p, double time, bool rotation)
{
    const std::string name = stem_ + "_" + std::to_string(frames_.size()) + ".vtp";
    const std::string path = directory_ + "/" + name;
    std::ofstream os(path);
    if (!os) throw std::runtime_error("cannot write particle file '" + path + "'");
    os << std::setprecision(10);
    const Index n = p.size();
    os << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       << "  <PolyData>\n"
       << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
       << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
       << "      <PointData Scalars=\"diameter\" Vectors=\"velocity\">\n";
    writeScalarArray(os, "id", "Int64", p.id);
    writeScalarArray(os, "diameter", "Float64", p.diameter);
    writeVectorArray(os, "velocity", p.velocity);
    writeVectorArray(os, "force", p.force);
    if (rotation) writeVectorArray(os, "angularVelocity", p.angularVelocity);
    os << "      </PointData>\n      <Points>\n";
    writeVectorArray(os, "position", p.position);
    os << "      </Points>\n      <Verts>\n"
       << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
    for (Index i = 0; i < n; ++i) os << "          " << i << '\n';
    os << "        </DataArray>\n"
       << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (Index i = 1; i <= n; ++i) os << "          " << i << '\n';
    os << "        </DataArray>\n      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
    if (!os) throw std::runtime_error("error writing particle file '" + path + "'");
    frames_.emplace_back(name, time);
    writeSeriesIndex();
    return path;
}

void VtkSeriesWriter::resume(double t)
{
    frames_.clear();
    std::ifstream in(directory_ + "/" + stem_ + ".vtp.series");
    std::string line;
    while (std::getline(in, line)) {
        // one frame per line: { "name" : "<file>", "time" : <t> }
        const auto nameKey = line.find("\"name\"");
        const auto timeKey = line.find("\"time\"");
        if (nameKey == std::string::npos || timeKey == std::string::npos) continue;
        const auto open = line.find('"', line.find(':', nameKey) + 1);
        const auto close = line.find('"', open + 1);
        const double time = std::stod(line.substr(line.find(':', timeKey) + 1));
        if (time <= t) frames_.emplace_back(line.substr(open + 1, close - open - 1), time);
    }
}

void VtkSeriesWriter::writeSeriesIndex() const
{
    std::ostringstream os;
    os << std::setprecision(12) << "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
    for (std::size_t k = 0; k < frames_.size(); ++k)
        os << "    { \"name\" : \"" << frames_[k].first << "\", \"time\" : " << frames_[k].second
           << " }" << (k + 1 < frames_.size() ? "," : "") << "\n";
    os << "  ]\n}\n";
    // never leaves a half-written index
    writeFileAtomically(directory_ + "/" + stem_ + ".vtp.series", os.str());
}

} // namespace magDEM
