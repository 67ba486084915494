// magDEM: the size distribution of randomly inserted beads.
//
// Description
//     doc/models/polydispersity.md (P1)-(P5). Every distribution is
//     number-weighted: F(d) is the fraction of the beads (not of their
//     volume) with a diameter below d. A diameter is drawn by inversion,
//     d = F^-1(u) with one uniform u of the insertion's random stream, so
//     that the same seed gives the same beads.
//         uniform    d = d_0 (1 + s (2u - 1))                          (P1)
//         lognormal  ln d normal about ln d_50 with sd ln sigma_g,
//                    truncated at d_50 sigma_g^(+-k)                   (P2)
//         normal     d normal about mean with sd, truncated at mean +- k sd,
//                    mean - k sd > 0 (no negative diameters)           (P3)
//         tabulated  F linear between the points (d_k, F_k) of a table,
//                    d_k increasing, F_k non-decreasing from 0 to 1    (P4)
//     with k = truncation (default 3).
//
// Usage
//     const SizeDistribution sizes(settings);   // throws on a bad entry
//     const double d = sizes.diameter(random.uniform());
//
// Documentation: doc/models/polydispersity.md
// SourceFiles: SizeDistribution.cpp
#pragma once

#include "magDEM/core/Particles.hpp"

#include <array>
#include <string>
#include <vector>

namespace magDEM {

struct SizeDistributionSettings {
    enum class Type { uniform, lognormal, normal, tabulated };
    Type type = Type::uniform;
    double diameter = 5e-6;      // uniform: d_0 [m]
    double spread = 0.0;         // uniform: s, [0, 1)
    double median = 0.0;         // lognormal: d_50 [m]
    double geometricSd = 1.0;    // lognormal: sigma_g, > 1
    double mean = 0.0;           // normal: [m]
    double sd = 0.0;             // normal: [m], > 0
    double truncation = 3.0;     // lognormal, normal: k, in standard deviations
    std::vector<std::array<double, 2>> table; // tabulated: (d [m], F)
};

class SizeDistribution {
public:
    // Throws std::invalid_argument naming the entry, its value and the range.
    explicit SizeDistribution(const SizeDistributionSettings& settings);

    // F^-1(u), u in [0, 1): the diameter [m] of the draw u.
    double diameter(double u) const;
    double largest() const { return largest_; }
    // The mean bead volume pi/6 <d^3> [m^3] (P5), for the count of a solid fraction.
    double meanVolume() const { return meanVolume_; }

private:
    double standardQuantile(double u) const; // of the truncated standard normal
    double standardCumulative(double z) const;

    SizeDistributionSettings s_;
    double lowTail_ = 0.0, highTail_ = 1.0; // Phi(-k), Phi(k)
    double largest_ = 0.0;
    double meanVolume_ = 0.0;
};

// Reads a table of "d F" rows (m, cumulative number fraction), '#' comments
// allowed; throws std::runtime_error naming the file and the line of a bad row.
std::vector<std::array<double, 2>> readSizeTable(const std::string& path);

// The measured size distribution of the particles: quantiles of their
// number distribution (linear between the order statistics), the mean and
// the Sauter mean d_32 of the cake analysis (CakeAnalysis.hpp).
struct SizeStatistics {
    long count = 0;
    double smallest = 0.0, d10 = 0.0, d50 = 0.0, d90 = 0.0, largest = 0.0; // m
    double mean = 0.0;   // arithmetic, m
    double sauter = 0.0; // d_32 = sum d^3 / sum d^2, m
};
SizeStatistics sizeStatistics(const Particles& particles);

} // namespace magDEM
