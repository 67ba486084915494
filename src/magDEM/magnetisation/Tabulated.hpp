// magDEM: magnetisation curve tabulated from measurements.
//
// Description
//     Points (B_k, M_k), B in T strictly increasing, M in A m^2/kg:
//     piecewise-linear interpolation between the points, constant M_0 below
//     B_0 and M_last above B_last. A single point gives a constant M.
#pragma once

#include "magDEM/magnetisation/MagnetisationLaw.hpp"

#include <vector>

namespace magDEM {

class Tabulated final : public MagnetisationLaw {
public:
    static constexpr const char* name = "tabulated";

    struct Point {
        double B; // flux density, T
        double M; // mass magnetisation, A m^2/kg
    };

    struct Params {
        std::vector<Point> points; // B strictly increasing, at least one point
    };

    // Throws std::invalid_argument on an empty table, a non-finite value or
    // B not strictly increasing (the message names the offending point).
    explicit Tabulated(Params params);

    const Params& params() const { return p_; }
    double massMagnetisation(double B) const override;
    const char* typeName() const override { return name; }

private:
    Params p_;
};

} // namespace magDEM
