// magDEM: selection of a magnetisation law by name.
//
// Description
//     makeMagnetisationLaw("langevin" | "tabulated", settings) builds the
//     named law from its part of the settings (the other parts are ignored).
//     An unknown name throws std::invalid_argument listing the valid ones.
//     Adding a law: its files, a member here, one row of the table in
//     MagnetisationFactory.cpp, its doc page.
#pragma once

#include "magDEM/magnetisation/Langevin.hpp"
#include "magDEM/magnetisation/MagnetisationLaw.hpp"
#include "magDEM/magnetisation/Tabulated.hpp"

#include <memory>
#include <string>
#include <vector>

namespace magDEM {

// Parameters of every law; only the selected law's part is read.
struct MagnetisationSettings {
    Langevin::Params langevin;   // "langevin"
    Tabulated::Params tabulated; // "tabulated"
};

std::vector<std::string> magnetisationLawNames();

std::unique_ptr<MagnetisationLaw> makeMagnetisationLaw(const std::string& name,
                                                       const MagnetisationSettings& settings);

} // namespace magDEM
