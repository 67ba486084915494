#include "magDEM/scene/SizeDistribution.hpp"

#include "magDEM/analysis/CakeAnalysis.hpp"
#include "magDEM/core/Types.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace magDEM {

namespace {

std::string text(double value)
{
    std::ostringstream out;
    out << value;
    return out.str();
}

// A bad entry of particles/distribution (uniform: of particles).
[[noreturn]] void refuse(const std::string& entry, double value, const std::string& expected,
                         const char* dictionary = "particles/distribution")
{
    std::ostringstream msg;
    msg << dictionary << ": entry '" << entry << "' is " << value << "; expected " << expected;
    throw std::invalid_argument(msg.str());
}

void checkTable(const std::vector<std::array<double, 2>>& table)
{
    if (table.size() < 2)
        refuse("table (points)", double(table.size()), "at least two points (d F)");
    if (table.front()[1] != 0.0) refuse("table (first F)", table.front()[1], "0: F starts at 0");
    if (table.back()[1] != 1.0) refuse("table (last F)", table.back()[1], "1: F ends at 1");
    for (std::size_t k = 0; k < table.size(); ++k) {
        const double d = table[k][0], F = table[k][1];
        if (!(d > 0.0) || !std::isfinite(d)) refuse("table (d of point " + std::to_string(k + 1) + ")", d, "> 0 [m]");
        if (k == 0) continue;
        if (!(d > table[k - 1][0]))
            refuse("table (d of point " + std::to_string(k + 1) + ")", d,
                   "more than the previous point's " + text(table[k - 1][0]) + ": d strictly increasing");
        if (!(F >= table[k - 1][1]))
            refuse("table (F of point " + std::to_string(k + 1) + ")", F,
                   "at least the previous point's " + text(table[k - 1][1]) + ": F is monotone");
    }
}

// The quadrature points in u of the mean volume (P5): the midpoint rule.
constexpr int volumePoints = 1 << 14;

} // namespace

SizeDistribution::SizeDistribution(const SizeDistributionSettings& settings) : s_(settings)
{
    using Type = SizeDistributionSettings::Type;
    const bool truncated = s_.type == Type::lognormal || s_.type == Type::normal;
    if (truncated && !(s_.truncation >= 0.5 && s_.truncation <= 6.0))
        refuse("truncation", s_.truncation, "a value in [0.5, 6]");
    switch (s_.type) {
    case Type::uniform:
        if (!(s_.diameter > 0.0)) refuse("diameter", s_.diameter, "> 0 [m]", "particles");
        if (!(s_.spread >= 0.0 && s_.spread < 1.0))
            refuse("diameterSpread", s_.spread, "a value in [0, 1)", "particles");
        break;
    case Type::lognormal:
        if (!(s_.median > 0.0)) refuse("median", s_.median, "> 0 [m]");
        if (!(s_.geometricSd > 1.0 && s_.geometricSd < 10.0)) refuse("geometricSd", s_.geometricSd, "a value in (1, 10)");
        break;
    case Type::normal:
        if (!(s_.mean > 0.0)) refuse("mean", s_.mean, "> 0 [m]");
        if (!(s_.sd > 0.0)) refuse("sd", s_.sd, "> 0 [m]");
        if (!(s_.mean - s_.truncation * s_.sd > 0.0))
            refuse("sd", s_.sd, "below mean/truncation = " + text(s_.mean / s_.truncation)
                                    + " m: the truncated normal has no negative diameters");
        break;
    case Type::tabulated:
        checkTable(s_.table);
        break;
    }
    if (truncated) {
        lowTail_ = standardCumulative(-s_.truncation);
        highTail_ = standardCumulative(s_.truncation);
    }
    largest_ = diameter(1.0);
    if (s_.type == Type::uniform) { // exactly: <(1 + s X)^3> = 1 + s^2 for X uniform on [-1, 1]
        meanVolume_ = sphereVolume(s_.diameter) * (1.0 + s_.spread * s_.spread);
        return;
    }
    double volume = 0.0;
    for (int k = 0; k < volumePoints; ++k) {
        const double d = diameter((k + 0.5) / volumePoints);
        volume += d * d * d;
    }
    meanVolume_ = constants::pi / 6.0 * volume / volumePoints;
}

double SizeDistribution::standardCumulative(double z) const { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

double SizeDistribution::standardQuantile(double u) const
{
    // Phi(z) = Phi(-k) + u (Phi(k) - Phi(-k)) on [-k, k], by bisection: Phi
    // is increasing, 64 halvings reach the resolution of a double.
    const double target = lowTail_ + u * (highTail_ - lowTail_);
    double lo = -s_.truncation, hi = s_.truncation;
    for (int k = 0; k < 64; ++k) {
        const double mid = 0.5 * (lo + hi);
        (standardCumulative(mid) < target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

double SizeDistribution::diameter(double u) const
{
    using Type = SizeDistributionSettings::Type;
    switch (s_.type) {
    case Type::uniform:
        return s_.diameter * (1.0 + s_.spread * (2.0 * u - 1.0)); // (P1)
    case Type::lognormal:
        return s_.median * std::pow(s_.geometricSd, standardQuantile(u)); // (P2)
    case Type::normal:
        return s_.mean + s_.sd * standardQuantile(u); // (P3)
    case Type::tabulated: {
        // (P4): the first point with F above u, linear from the one before
        const auto& t = s_.table;
        const auto above = std::upper_bound(t.begin(), t.end(), u,
                                            [](double value, const std::array<double, 2>& p) { return value < p[1]; });
        if (above == t.end()) return t.back()[0];
        const auto& p = *(above - 1);
        const auto& q = *above;
        return p[0] + (u - p[1]) / (q[1] - p[1]) * (q[0] - p[0]);
    }
    }
    return 0.0;
}

std::vector<std::array<double, 2>> readSizeTable(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open size table '" + path + "'");
    std::vector<std::array<double, 2>> table;
    std::string line;
    long lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        std::istringstream row(line.substr(0, line.find('#')));
        std::array<double, 2> point{};
        std::string rest;
        if (!(row >> point[0])) {
            if (row.eof()) continue; // blank or comment
        } else if ((row >> point[1]) && !(row >> rest) && std::isfinite(point[0]) && std::isfinite(point[1])) {
            table.push_back(point);
            continue;
        }
        throw std::runtime_error(path + ":" + std::to_string(lineNumber) + ": '" + line
                                 + "': expected two finite numbers 'd F' (m, cumulative number fraction)"
                                   " and nothing else");
    }
    return table;
}

SizeStatistics sizeStatistics(const Particles& particles)
{
    SizeStatistics s;
    std::vector<double> d = particles.diameter;
    if (d.empty()) return s;
    std::sort(d.begin(), d.end());
    const auto quantile = [&](double q) {
        const double at = q * double(d.size() - 1);
        const std::size_t k = std::min(d.size() - 1, static_cast<std::size_t>(at));
        const std::size_t next = std::min(d.size() - 1, k + 1);
        return d[k] + (at - double(k)) * (d[next] - d[k]);
    };
    s.count = static_cast<long>(d.size());
    s.smallest = d.front();
    s.largest = d.back();
    s.d10 = quantile(0.1);
    s.d50 = quantile(0.5);
    s.d90 = quantile(0.9);
    s.mean = particles.meanDiameter();
    const double inf = std::numeric_limits<double>::infinity();
    s.sauter = sauterMeanDiameter(particles, -inf, inf);
    return s;
}

} // namespace magDEM
