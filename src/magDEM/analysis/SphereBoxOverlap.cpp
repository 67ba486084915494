// magDEM: sphere-box overlap volumes and their proration to a grid; the
// method is described in SphereBoxOverlap.hpp and doc/theory/cakeAnalysis.md.
#include "magDEM/analysis/SphereBoxOverlap.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace magDEM {

namespace {

constexpr double pi = constants::pi;
constexpr double unitBallVolume = 4.0 * pi / 3.0;
// Knot value of the "void" term (the axis does not constrain the ball).
constexpr double voidKnot = -1.0;

// Primitive G(z) of the area A(z) of the unit ball's section z beyond the
// lines x = a and y = b (a, b >= 0), (C3); sa = sqrt(1 - a^2 - z^2) and
// sb = sqrt(1 - b^2 - z^2) are passed in so that the endpoint
// z = sqrt(1 - a^2 - b^2) gets them exactly (sa = b, sb = a).
double quadrantAreaPrimitive(double z, double a, double b, double sa, double sb)
{
    const double alpha2 = 1.0 - a * a;
    const double beta2 = 1.0 - b * b;
    const double w = z - z * z * z / 3.0;
    const double asinZa = std::atan2(z, sa); // asin(z / alpha)
    const double asinZb = std::atan2(z, sb); // asin(z / beta)
    const double ja =
        a / 3.0 * ((0.5 * alpha2 - 2.0) * asinZa - 0.5 * z * sa) + 2.0 / 3.0 * std::atan2(a * z, sa);
    const double jb =
        b / 3.0 * ((0.5 * beta2 - 2.0) * asinZb - 0.5 * z * sb) + 2.0 / 3.0 * std::atan2(b * z, sb);
    return 0.25 * pi * w - 0.5 * (w * std::atan2(a, sa) - ja) - 0.5 * (w * std::atan2(b, sb) - jb)
           - 0.25 * b * (z * sb + beta2 * asinZb) - 0.25 * a * (z * sa + alpha2 * asinZa)
           + a * b * z;
}

// W(a, b, c) of the unit ball, a, b, c >= 0 (C2).
double unitOrthant(double a, double b, double c)
{
    // W is symmetric; integrate along the smallest offset. With a >= b >= c,
    // a = 0 is the only case where the primitive is singular (a = b = 0).
    if (a < b) std::swap(a, b);
    if (b < c) std::swap(b, c);
    if (a < b) std::swap(a, b);
    if (a == 0.0) return unitBallVolume / 8.0;
    const double top2 = 1.0 - a * a - b * b;
    if (top2 - c * c <= 0.0) return 0.0;
    const double upper = quadrantAreaPrimitive(std::sqrt(top2), a, b, b, a);
    const double lower =
        c == 0.0 ? 0.0
                 : quadrantAreaPrimitive(c, a, b, std::sqrt(std::max(0.0, 1.0 - a * a - c * c)),
                                         std::sqrt(std::max(0.0, 1.0 - b * b - c * c)));
    return std::max(0.0, upper - lower);
}

// Unit-ball volume beyond a plane at distance 0 <= u < 1: a spherical cap.
double unitCap(double u) { return pi * (1.0 - u) * (1.0 - u) * (2.0 + u) / 3.0; }

// The term 2^(void axes) W(...) of (C4); a negative knot is void.
double unitTerm(double u, double v, double w)
{
    double cut[3];
    int cuts = 0;
    for (double k : {u, v, w})
        if (k >= 0.0) cut[cuts++] = k;
    switch (cuts) {
    case 0: return unitBallVolume;
    case 1: return unitCap(cut[0]);
    case 2: return 2.0 * unitOrthant(cut[0], cut[1], 0.0);
    default: return unitOrthant(u, v, w);
    }
}

// The indicator of one axis interval as at most three terms coeff * knot
// (C4); knot 0 is void.
struct AxisTerms {
    int size = 0;
    int knot[3] = {0, 0, 0};
    double coeff[3] = {0.0, 0.0, 0.0};
    void add(int k, double c)
    {
        knot[size] = k;
        coeff[size] = c;
        ++size;
    }
};

bool inside(double t) { return t > -1.0 && t < 1.0; }

// Terms of [tl, tu] (unit-ball offsets) whose boundaries, where they cut the
// ball, are knots kl and ku; false if the interval misses the ball.
bool intervalTerms(double tl, int kl, double tu, int ku, AxisTerms& out)
{
    out.size = 0;
    if (!(tl < 1.0 && tu > -1.0 && tu > tl)) return false;
    double voidCoeff = 0.0;
    if (tl <= -1.0) {
        voidCoeff += 1.0; // x >= tl holds on the whole ball
    } else if (tl < 0.0) {
        voidCoeff += 1.0; // 1[x >= tl] = 1 - 1[-x > |tl|]
        out.add(kl, -1.0);
    } else {
        out.add(kl, 1.0);
    }
    if (tu >= 1.0) {
        // x <= tu holds on the whole ball
    } else if (tu >= 0.0) {
        out.add(ku, -1.0); // - 1[x > tu]
    } else {
        voidCoeff -= 1.0; // - 1[x > tu] = -(1 - 1[-x >= |tu|])
        out.add(ku, 1.0);
    }
    if (voidCoeff != 0.0) out.add(0, voidCoeff);
    return out.size > 0;
}

// Unit-ball volume of the product of three axis intervals.
double unitBoxVolume(const double tl[3], const double tu[3])
{
    double knots[3][3];
    AxisTerms terms[3];
    for (int a = 0; a < 3; ++a) {
        int n = 0;
        knots[a][n++] = voidKnot;
        const int kl = inside(tl[a]) ? n : 0;
        if (kl) knots[a][n++] = std::abs(tl[a]);
        const int ku = inside(tu[a]) ? n : 0;
        if (ku) knots[a][n++] = std::abs(tu[a]);
        if (!intervalTerms(tl[a], kl, tu[a], ku, terms[a])) return 0.0;
    }
    double sum = 0.0;
    for (int i = 0; i < terms[0].size; ++i)
        for (int j = 0; j < terms[1].size; ++j)
            for (int k = 0; k < terms[2].size; ++k)
                sum += terms[0].coeff[i] * terms[1].coeff[j] * terms[2].coeff[k]
                       * unitTerm(knots[0][terms[0].knot[i]], knots[1][terms[1].knot[j]],
                                  knots[2][terms[2].knot[k]]);
    return std::max(0.0, sum);
}

// The cells of one grid axis that a particle overlaps, with their terms.
struct AxisSpan {
    std::vector<double> knots;  // knots[0] void, then |t| of each cutting boundary
    std::vector<Index> cell;    // grid coordinate (periodic images wrapped)
    std::vector<AxisTerms> terms;
    std::vector<double> boundary;   // scratch: unit offsets of the boundaries
    std::vector<int> boundaryKnot;  // scratch

    // False if the particle does not reach the grid along this axis.
    bool build(double centre, double radius, double lo, double edge, Index count, bool periodic)
    {
        knots.assign(1, voidKnot);
        cell.clear();
        terms.clear();
        if (periodic) {
            const double L = count * edge;
            double s = centre - lo;
            s -= L * std::floor(s / L);
            centre = lo + (s >= L ? 0.0 : s);
        }
        long long first = static_cast<long long>(std::floor((centre - radius - lo) / edge));
        long long last = static_cast<long long>(std::floor((centre + radius - lo) / edge));
        if (!periodic) {
            first = std::max<long long>(first, 0);
            last = std::min<long long>(last, count - 1);
            if (first > last) return false;
        }
        boundary.clear();
        boundaryKnot.clear();
        for (long long k = first; k <= last + 1; ++k) {
            const double t = (lo + static_cast<double>(k) * edge - centre) / radius;
            boundary.push_back(t);
            if (inside(t)) {
                boundaryKnot.push_back(static_cast<int>(knots.size()));
                knots.push_back(std::abs(t));
            } else {
                boundaryKnot.push_back(0);
            }
        }
        AxisTerms t;
        for (long long k = first; k <= last; ++k) {
            const std::size_t b = static_cast<std::size_t>(k - first);
            if (!intervalTerms(boundary[b], boundaryKnot[b], boundary[b + 1], boundaryKnot[b + 1], t))
                continue;
            long long c = k % count;
            if (c < 0) c += count;
            cell.push_back(static_cast<Index>(c));
            terms.push_back(t);
        }
        return !cell.empty();
    }

    bool whole() const { return knots.size() == 1 && cell.size() == 1; }
};

} // namespace

double sphereOrthantVolume(double radius, double a, double b, double c)
{
    if (!(radius > 0.0)) return 0.0;
    const double inf = std::numeric_limits<double>::infinity();
    const double tl[3] = {a / radius, b / radius, c / radius};
    const double tu[3] = {inf, inf, inf};
    return radius * radius * radius * unitBoxVolume(tl, tu);
}

double sphereBoxOverlap(const Vec3& centre, double radius, const Vec3& boxLo, const Vec3& boxHi)
{
    if (!(radius > 0.0)) return 0.0;
    double tl[3], tu[3];
    for (int a = 0; a < 3; ++a) {
        tl[a] = (boxLo[a] - centre[a]) / radius;
        tu[a] = (boxHi[a] - centre[a]) / radius;
    }
    return radius * radius * radius * unitBoxVolume(tl, tu);
}

std::vector<double> solidVolumePerCell(const Particles& particles, const VoxelGrid& grid)
{
    grid.validate();
    std::vector<double> solid(static_cast<std::size_t>(grid.size()), 0.0);
    AxisSpan span[3];
    std::vector<double> table;
    for (Index i = 0; i < particles.size(); ++i) {
        const Vec3& x = particles.position[i];
        const double radius = 0.5 * particles.diameter[i];
        if (!x.allFinite() || !std::isfinite(radius)) {
            std::ostringstream msg;
            msg << "magDEM::solidVolumePerCell: particle " << i << " (id " << particles.id[i]
                << ") has a non-finite position or diameter";
            throw std::invalid_argument(msg.str());
        }
        if (!(radius > 0.0)) continue;
        bool reaches = true;
        for (int a = 0; a < 3 && reaches; ++a)
            reaches = span[a].build(x[a], radius, grid.lo[a], grid.edge[a], grid.count[a],
                                    grid.periodic(a));
        if (!reaches) continue;
        if (span[0].whole() && span[1].whole() && span[2].whole()) {
            solid[grid.index(span[0].cell[0], span[1].cell[0], span[2].cell[0])] +=
                sphereVolume(particles.diameter[i]);
            continue;
        }

        // W of every combination of the particle's knots, shared by its cells.
        const std::size_t kx = span[0].knots.size();
        const std::size_t ky = span[1].knots.size();
        const std::size_t kz = span[2].knots.size();
        table.resize(kx * ky * kz);
        for (std::size_t c = 0; c < kz; ++c)
            for (std::size_t b = 0; b < ky; ++b)
                for (std::size_t a = 0; a < kx; ++a)
                    table[(c * ky + b) * kx + a] =
                        unitTerm(span[0].knots[a], span[1].knots[b], span[2].knots[c]);

        const double r3 = radius * radius * radius;
        for (std::size_t cz = 0; cz < span[2].cell.size(); ++cz) {
            const AxisTerms& tz = span[2].terms[cz];
            for (std::size_t cy = 0; cy < span[1].cell.size(); ++cy) {
                const AxisTerms& ty = span[1].terms[cy];
                for (std::size_t cx = 0; cx < span[0].cell.size(); ++cx) {
                    const AxisTerms& tx = span[0].terms[cx];
                    double sum = 0.0;
                    for (int k = 0; k < tz.size; ++k)
                        for (int j = 0; j < ty.size; ++j) {
                            const double czy = tz.coeff[k] * ty.coeff[j];
                            const std::size_t row = (tz.knot[k] * ky + ty.knot[j]) * kx;
                            for (int m = 0; m < tx.size; ++m)
                                sum += czy * tx.coeff[m] * table[row + tx.knot[m]];
                        }
                    // Added even if round-off makes it a hair negative: the
                    // cells of a particle then sum to its volume.
                    solid[grid.index(span[0].cell[cx], span[1].cell[cy], span[2].cell[cz])] +=
                        r3 * sum;
                }
            }
        }
    }
    return solid;
}

std::vector<double> porosityFromSolidVolume(const std::vector<double>& solidVolume,
                                            const VoxelGrid& grid)
{
    if (solidVolume.size() != static_cast<std::size_t>(grid.size())) {
        std::ostringstream msg;
        msg << "magDEM::porosityFromSolidVolume: " << solidVolume.size()
            << " solid volumes for a grid of " << grid.size() << " cells";
        throw std::invalid_argument(msg.str());
    }
    const double inverseCell = 1.0 / grid.cellVolume();
    std::vector<double> eps(solidVolume.size());
    for (std::size_t c = 0; c < eps.size(); ++c) eps[c] = 1.0 - solidVolume[c] * inverseCell;
    return eps;
}

std::vector<double> porosityPerCell(const Particles& particles, const VoxelGrid& grid)
{
    return porosityFromSolidVolume(solidVolumePerCell(particles, grid), grid);
}

} // namespace magDEM
