// magDEM: the simulation box, periodic in x and y, bounded in z by the
// filter medium (z = lo.z) and the liquid surface (z = hi.z, may move).
#pragma once

#include "magDEM/core/Types.hpp"

#include <cmath>

namespace magDEM {

struct Domain {
    Vec3 lo{0.0, 0.0, 0.0};
    Vec3 hi{1.0, 1.0, 1.0};
    bool periodicX = true;
    bool periodicY = true;

    Vec3 length() const { return hi - lo; }

    // Shortest periodic image of a separation vector d = x_i - x_j.
    Vec3 minimumImage(Vec3 d) const
    {
        const Vec3 L = length();
        if (periodicX) d.x() -= L.x() * std::nearbyint(d.x() / L.x());
        if (periodicY) d.y() -= L.y() * std::nearbyint(d.y() / L.y());
        return d;
    }

    // Map a position back into the primary box along the periodic axes.
    Vec3 wrap(Vec3 x) const
    {
        const Vec3 L = length();
        if (periodicX) x.x() = lo.x() + wrapCoordinate(x.x() - lo.x(), L.x());
        if (periodicY) x.y() = lo.y() + wrapCoordinate(x.y() - lo.y(), L.y());
        return x;
    }

private:
    static double wrapCoordinate(double s, double L)
    {
        s -= L * std::floor(s / L);
        return s >= L ? 0.0 : s; // floor can round s up to exactly L
    }
};

} // namespace magDEM
