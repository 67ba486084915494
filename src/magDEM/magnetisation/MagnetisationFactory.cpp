#include "magDEM/magnetisation/MagnetisationFactory.hpp"

#include <stdexcept>

namespace magDEM {

namespace {
struct Entry {
    const char* name;
    std::unique_ptr<MagnetisationLaw> (*make)(const MagnetisationSettings&);
};

const Entry table[] = {
    {Langevin::name, [](const MagnetisationSettings& s) -> std::unique_ptr<MagnetisationLaw> {
         return std::make_unique<Langevin>(s.langevin);
     }},
    {Tabulated::name, [](const MagnetisationSettings& s) -> std::unique_ptr<MagnetisationLaw> {
         return std::make_unique<Tabulated>(s.tabulated);
     }},
};
} // namespace

std::vector<std::string> magnetisationLawNames()
{
    std::vector<std::string> names;
    for (const Entry& e : table) names.emplace_back(e.name);
    return names;
}

std::unique_ptr<MagnetisationLaw> makeMagnetisationLaw(const std::string& name,
                                                       const MagnetisationSettings& settings)
{
    for (const Entry& e : table)
        if (name == e.name) return e.make(settings);
    std::string valid;
    for (const Entry& e : table) valid += (valid.empty() ? "" : ", ") + std::string(e.name);
    throw std::invalid_argument("unknown magnetisation law '" + name + "'; valid names: " + valid);
}

} // namespace magDEM
