#include "AsciiVtkWriter.hpp"

#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace bench {

namespace {

void writeVectorArray(std::ostream& os, const char* name, const std::vector<magDEM::Vec3>& values)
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

void writeAsciiParticles(const magDEM::Particles& p, const std::string& path, bool rotation)
{
    std::ofstream os(path);
    if (!os) throw std::runtime_error("cannot write particle file '" + path + "'");
    os << std::setprecision(10);
    const magDEM::Index n = p.size();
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
    for (magDEM::Index i = 0; i < n; ++i) os << "          " << i << '\n';
    os << "        </DataArray>\n"
       << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
    for (magDEM::Index i = 1; i <= n; ++i) os << "          " << i << '\n';
    os << "        </DataArray>\n      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
    if (!os) throw std::runtime_error("error writing particle file '" + path + "'");
}

} // namespace bench
