#include "magDEM/io/SeriesIndex.hpp"

#include "magDEM/io/AtomicFile.hpp"

#include <fstream>
#include <iomanip>
#include <sstream>

namespace magDEM {

SeriesIndex::SeriesIndex(std::string path) : path_(std::move(path)) {}

void SeriesIndex::add(const std::string& name, double time)
{
    frames_.emplace_back(name, time);
    write();
}

void SeriesIndex::resume(double t)
{
    frames_.clear();
    std::ifstream in(path_);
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

void SeriesIndex::write() const
{
    std::ostringstream os;
    os << std::setprecision(12) << "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
    for (std::size_t k = 0; k < frames_.size(); ++k)
        os << "    { \"name\" : \"" << frames_[k].first << "\", \"time\" : " << frames_[k].second
           << " }" << (k + 1 < frames_.size() ? "," : "") << "\n";
    os << "  ]\n}\n";
    writeFileAtomically(path_, os.str());
}

} // namespace magDEM
