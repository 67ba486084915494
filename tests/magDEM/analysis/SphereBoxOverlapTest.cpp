// Sphere-box overlap (C1)-(C5): closed-form cases (whole ball, cap,
// hemisphere, quarter, octant) to 1e-12 relative; off-centre cuts by two and
// three planes and general boxes against an independent quadrature to 1e-9
// relative; proration to a periodic grid conserving the particle volume to
// 1e-12 and agreeing cell by cell with box overlaps summed over images.
#include "magDEM/analysis/SphereBoxOverlap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

using namespace magDEM;

namespace {

constexpr double pi = constants::pi;
constexpr double big = 1e30; // a box face that no sphere reaches

double ballVolume(double R) { return 4.0 * pi * R * R * R / 3.0; }

// Spherical cap of height h = R - u (plane at distance u from the centre).
double capVolume(double R, double u) { return pi * (R - u) * (R - u) * (2.0 * R + u) / 3.0; }

// ---- Independent reference: z integral of the exact disc-rectangle area ----

// Area of the disc of radius rho (centre 0) inside [x0, x1] x [y0, y1]:
// integral over x of the chord length inside [y0, y1], exact piece by piece
// (pieces split where the circle crosses y = y0 or y = y1).
double discRectangleArea(double rho, double x0, double x1, double y0, double y1)
{
    if (!(rho > 0.0)) return 0.0;
    const double a = std::max(x0, -rho);
    const double b = std::min(x1, rho);
    if (!(b > a)) return 0.0;
    std::vector<double> cuts = {a, b};
    for (double y : {y0, y1})
        if (std::abs(y) < rho) {
            const double x = std::sqrt(rho * rho - y * y);
            for (double c : {-x, x})
                if (c > a && c < b) cuts.push_back(c);
        }
    std::sort(cuts.begin(), cuts.end());
    auto s = [&](double x) { return std::sqrt(std::max(0.0, rho * rho - x * x)); };
    // Primitive of s(x).
    auto S = [&](double x) {
        return 0.5 * (x * s(x) + rho * rho * std::asin(std::clamp(x / rho, -1.0, 1.0)));
    };
    double area = 0.0;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const double u = cuts[k];
        const double v = cuts[k + 1];
        if (!(v > u)) continue;
        const double sm = s(0.5 * (u + v));
        const bool upperIsLine = y1 < sm;  // top of the chord: y1 or +s
        const bool lowerIsLine = y0 > -sm; // bottom of the chord: y0 or -s
        if ((upperIsLine ? y1 : sm) <= (lowerIsLine ? y0 : -sm)) continue;
        const double top = upperIsLine ? y1 * (v - u) : S(v) - S(u);
        const double bottom = lowerIsLine ? y0 * (v - u) : -(S(v) - S(u));
        area += top - bottom;
    }
    return area;
}

// Integral of f over [a, b] by tanh-sinh (double-exponential) quadrature,
// which converges exponentially also for the (z - z_b)^(1/2) and
// (z - z_b)^(3/2) behaviour of the section area at the ends of each piece:
// the step is halved until two levels agree to 1e-15 relative.
double tanhSinh(const std::function<double(double)>& f, double a, double b)
{
    const double half = 0.5 * (b - a);
    auto term = [&](double t) {
        const double s = 0.5 * pi * std::sinh(t);
        const double w = 0.5 * pi * std::cosh(t) / (std::cosh(s) * std::cosh(s));
        const double x = std::tanh(s);
        // Distance to the nearer end, computed without cancellation.
        const double e = 2.0 / (std::exp(2.0 * std::abs(s)) + 1.0); // 1 - |x|
        if (e <= 0.0) return 0.0;
        const double u = x >= 0.0 ? b - half * e : a + half * e;
        return w * f(u);
    };
    const double tMax = 3.2; // weights below 1e-18 beyond
    double h = 0.5;
    double sum = term(0.0);
    for (double t = h; t <= tMax; t += h) sum += term(t) + term(-t);
    double estimate = half * h * sum;
    for (int level = 0; level < 12; ++level) {
        h *= 0.5;
        for (double t = h; t <= tMax; t += 2.0 * h) sum += term(t) + term(-t);
        const double next = half * h * sum;
        if (std::abs(next - estimate) <= 1e-15 * std::abs(next)) return next;
        estimate = next;
    }
    return estimate;
}

// Volume of the ball (centre c, radius R) inside the box [lo, hi]: adaptive
// tanh-sinh quadrature over z of the section area, split where the section changes shape.
double quadratureOverlap(const Vec3& c, double R, const Vec3& lo, const Vec3& hi)
{
    const Vec3 l = lo - c;
    const Vec3 h = hi - c;
    const double za = std::max(l.z(), -R);
    const double zb = std::min(h.z(), R);
    if (!(zb > za)) return 0.0;
    std::vector<double> cuts = {za, zb};
    std::vector<double> q;
    for (double x : {l.x(), h.x()}) {
        q.push_back(x * x);
        for (double y : {l.y(), h.y()}) q.push_back(x * x + y * y);
    }
    for (double y : {l.y(), h.y()}) q.push_back(y * y);
    for (double qq : q)
        if (qq < R * R) {
            const double z = std::sqrt(R * R - qq);
            for (double zc : {-z, z})
                if (zc > za && zc < zb) cuts.push_back(zc);
        }
    std::sort(cuts.begin(), cuts.end());
    auto section = [&](double z) {
        return discRectangleArea(std::sqrt(std::max(0.0, R * R - z * z)), l.x(), h.x(), l.y(),
                                 h.y());
    };
    double volume = 0.0;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
        if (cuts[k + 1] > cuts[k]) volume += tanhSinh(section, cuts[k], cuts[k + 1]);
    return volume;
}

void expectRelative(double value, double reference, double tolerance)
{
    EXPECT_NEAR(value, reference, tolerance * std::abs(reference))
        << "relative error " << (value - reference) / reference;
}

} // namespace

TEST(SphereBoxOverlap, QuadratureReproducesClosedForms)
{
    // The reference itself, on the closed forms, before it judges anything.
    const Vec3 c(0.3, -0.2, 0.1);
    const double R = 0.7;
    expectRelative(quadratureOverlap(c, R, Vec3::Constant(-big), Vec3::Constant(big)),
                   ballVolume(R), 1e-12);
    expectRelative(quadratureOverlap(c, R, c + Vec3(0.25, -big, -big), Vec3::Constant(big)),
                   capVolume(R, 0.25), 1e-11);
    expectRelative(quadratureOverlap(c, R, c, Vec3::Constant(big)), ballVolume(R) / 8.0, 1e-11);
}

TEST(SphereBoxOverlap, WholeSphereInsideBox)
{
    const Vec3 c(1.0, 2.0, -3.0);
    for (double R : {1e-6, 0.5, 3.0}) {
        expectRelative(sphereBoxOverlap(c, R, c - Vec3::Constant(2 * R), c + Vec3::Constant(5 * R)),
                       ballVolume(R), 1e-12);
        // Faces tangent to the sphere: still the whole ball.
        expectRelative(sphereBoxOverlap(c, R, c - Vec3::Constant(R), c + Vec3::Constant(R)),
                       ballVolume(R), 1e-12);
    }
    EXPECT_EQ(sphereBoxOverlap(c, 1.0, c + Vec3(1.0, -5, -5), c + Vec3(3.0, 5, 5)), 0.0);
    EXPECT_EQ(sphereBoxOverlap(c, 0.0, c - Vec3::Ones(), c + Vec3::Ones()), 0.0);
}

TEST(SphereBoxOverlap, OnePlaneGivesSphericalCap)
{
    const Vec3 c(0.2, 0.1, -0.4);
    const double R = 2.5;
    for (int axis = 0; axis < 3; ++axis)
        for (double u : {0.0, 0.3, 1.1, 2.0, 2.49, -0.7, -2.2}) {
            // Beyond the plane at c + u along the axis, and on the near side.
            Vec3 lo = Vec3::Constant(-big), hi = Vec3::Constant(big);
            lo[axis] = c[axis] + u;
            const double far = u >= 0 ? capVolume(R, u) : ballVolume(R) - capVolume(R, -u);
            expectRelative(sphereBoxOverlap(c, R, lo, hi), far, 1e-12);
            lo[axis] = -big;
            hi[axis] = c[axis] + u;
            expectRelative(sphereBoxOverlap(c, R, lo, hi), ballVolume(R) - far, 1e-12);
        }
}

TEST(SphereBoxOverlap, PlanesThroughCentreGiveHalfQuarterOctant)
{
    const Vec3 c(-0.3, 0.8, 0.05);
    const double R = 1.7;
    const double V = ballVolume(R);
    for (int sx = -1; sx <= 1; sx += 2)
        for (int sy = -1; sy <= 1; sy += 2)
            for (int sz = -1; sz <= 1; sz += 2) {
                const Vec3 s(sx, sy, sz);
                auto box = [&](bool x, bool y, bool z) {
                    // Half-space s_a (x_a - c_a) >= 0 along each selected axis.
                    Vec3 lo = Vec3::Constant(-big), hi = Vec3::Constant(big);
                    const bool cut[3] = {x, y, z};
                    for (int a = 0; a < 3; ++a)
                        if (cut[a]) (s[a] > 0 ? lo[a] : hi[a]) = c[a];
                    return sphereBoxOverlap(c, R, lo, hi);
                };
                expectRelative(box(true, false, false), V / 2, 1e-12);
                expectRelative(box(false, true, false), V / 2, 1e-12);
                expectRelative(box(true, true, false), V / 4, 1e-12);
                expectRelative(box(false, true, true), V / 4, 1e-12);
                expectRelative(box(true, false, true), V / 4, 1e-12);
                expectRelative(box(true, true, true), V / 8, 1e-12);
            }
    expectRelative(sphereOrthantVolume(R, 0.0, 0.0, 0.0), V / 8, 1e-12);
    expectRelative(sphereOrthantVolume(R, -big, 0.0, 0.0), V / 4, 1e-12);
}

TEST(SphereBoxOverlap, OffCentreCutsMatchQuadrature)
{
    const Vec3 c(0.1, -0.2, 0.3);
    const double R = 1.0;
    struct Case {
        Vec3 lo, hi;
    };
    const std::vector<Case> cases = {
        // two perpendicular planes off the centre (wedges), all sign cases
        {c + Vec3(0.3, 0.2, -big), Vec3::Constant(big)},
        {c + Vec3(-0.4, 0.5, -big), Vec3::Constant(big)},
        {c + Vec3(-0.6, -0.1, -big), Vec3::Constant(big)},
        {Vec3::Constant(-big), c + Vec3(0.35, big, -0.45)},
        // three planes (orthant corners), all sign cases
        {c + Vec3(0.3, 0.2, 0.1), Vec3::Constant(big)},
        {c + Vec3(0.1, 0.5, 0.6), Vec3::Constant(big)},
        {c + Vec3(-0.3, 0.2, 0.4), Vec3::Constant(big)},
        {c + Vec3(-0.3, -0.6, 0.2), Vec3::Constant(big)},
        {c + Vec3(-0.25, -0.15, -0.35), Vec3::Constant(big)},
        {c + Vec3(0.0, 0.7, 0.0), Vec3::Constant(big)},
        // bounded boxes: slabs, bars and small boxes inside and across the ball
        {c + Vec3(-0.2, -big, -big), c + Vec3(0.4, big, big)},
        {c + Vec3(-0.2, -0.9, -big), c + Vec3(0.4, 0.1, big)},
        {c + Vec3(-0.2, -0.5, -0.3), c + Vec3(0.4, 0.1, 0.6)},
        {c + Vec3(0.5, 0.4, -0.2), c + Vec3(0.9, 0.8, 0.3)},
        {c + Vec3(-1.2, -0.3, 0.55), c + Vec3(-0.1, 0.35, 0.95)},
        {c + Vec3(-0.7, -0.7, -0.7), c + Vec3(0.7, 0.7, 0.7)},
    };
    for (const Case& k : cases) {
        const double v = sphereBoxOverlap(c, R, k.lo, k.hi);
        const double ref = quadratureOverlap(c, R, k.lo, k.hi);
        ASSERT_GT(ref, 1e-3);
        expectRelative(v, ref, 1e-9);
    }
    // Random boxes, scaled to a sphere of another size.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.3, 1.3);
    const double r = 2.5e-6;
    const Vec3 x(1e-5, 2e-5, 3e-6);
    int compared = 0;
    for (int n = 0; n < 300; ++n) {
        Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
        const Vec3 lo = x + r * a.cwiseMin(b), hi = x + r * a.cwiseMax(b);
        const double ref = quadratureOverlap(x, r, lo, hi);
        if (ref < 1e-3 * ballVolume(r)) {
            EXPECT_NEAR(sphereBoxOverlap(x, r, lo, hi), ref, 1e-12 * ballVolume(r));
            continue;
        }
        expectRelative(sphereBoxOverlap(x, r, lo, hi), ref, 1e-9);
        ++compared;
    }
    EXPECT_GT(compared, 50);
}

TEST(SphereBoxOverlap, OrthantIsSymmetricAndComplementary)
{
    const double R = 1.3;
    const double a = 0.2, b = -0.5, c = 0.7;
    const double w = sphereOrthantVolume(R, a, b, c);
    for (double v : {sphereOrthantVolume(R, b, a, c), sphereOrthantVolume(R, c, b, a),
                     sphereOrthantVolume(R, a, c, b)})
        expectRelative(v, w, 1e-12);
    // {x >= a} + {x < a} = {all x}, at fixed y, z constraints.
    const double all = sphereOrthantVolume(R, -big, b, c);
    expectRelative(w + sphereOrthantVolume(R, -a, b, c), all, 1e-12);
    EXPECT_EQ(sphereOrthantVolume(R, 0.8, 0.8, 0.8), 0.0);
}

namespace {

Domain periodicBox(const Vec3& lo, const Vec3& length)
{
    Domain box;
    box.lo = lo;
    box.hi = lo + length;
    return box;
}

// Polydisperse particles wholly inside the z range of the box.
Particles randomParticles(const Domain& box, Index n, double dMin, double dMax, unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Vec3 L = box.length();
    Particles p;
    p.reserve(n);
    for (Index i = 0; i < n; ++i) {
        const double d = dMin + (dMax - dMin) * u(rng);
        // x, y anywhere, even outside the primary box (periodic images).
        const Vec3 x(box.lo.x() + (2.0 * u(rng) - 0.5) * L.x(),
                     box.lo.y() + (2.0 * u(rng) - 0.5) * L.y(),
                     box.lo.z() + 0.5 * d + (L.z() - d) * u(rng));
        p.add(x, d, 1400.0);
    }
    return p;
}

double sum(const std::vector<double>& v);

double totalSphereVolume(const Particles& p)
{
    std::vector<double> v;
    for (double d : p.diameter) v.push_back(sphereVolume(d));
    return sum(v);
}

// Compensated (Neumaier) sum: the reference must not carry the 1e-12
// drift of a naive sum of 1e5 equal terms.
double sum(const std::vector<double>& v)
{
    double s = 0.0, c = 0.0;
    for (double x : v) {
        const double t = s + x;
        c += std::abs(s) >= std::abs(x) ? (s - t) + x : (x - t) + s;
        s = t;
    }
    return s + c;
}

} // namespace

TEST(Porosity, ProratedVolumeIsConserved)
{
    const double d = 5e-6;
    const Domain box = periodicBox(Vec3(-1e-5, 3e-6, 0.0), Vec3(4e-5, 4e-5, 1.2e-4));
    const Particles p = randomParticles(box, 3000, 0.6 * d, 1.4 * d, 11);
    // Coarse (l > d, as in the function object), near d, and fine (l < d).
    for (const std::array<Index, 3>& n :
         {std::array<Index, 3>{{4, 5, 12}}, std::array<Index, 3>{{6, 6, 20}},
          std::array<Index, 3>{{16, 20, 50}}, std::array<Index, 3>{{1, 1, 3}}}) {
        const VoxelGrid grid = VoxelGrid::covering(box, n);
        const std::vector<double> solid = solidVolumePerCell(p, grid);
        expectRelative(sum(solid), totalSphereVolume(p), 1e-12);
        for (double v : solid) EXPECT_GE(v, -1e-15 * sphereVolume(d));
    }
}

TEST(Porosity, CellsMatchBoxOverlapsOverPeriodicImages)
{
    const double d = 5e-6;
    const Domain box = periodicBox(Vec3(0.0, 0.0, 0.0), Vec3(2e-5, 1.5e-5, 3e-5));
    const Particles p = randomParticles(box, 40, 0.5 * d, 1.5 * d, 5);
    const VoxelGrid grid = VoxelGrid::covering(box, {{3, 2, 5}});
    const std::vector<double> solid = solidVolumePerCell(p, grid);
    const Vec3 L = grid.length();
    for (Index iz = 0; iz < grid.count[2]; ++iz)
        for (Index iy = 0; iy < grid.count[1]; ++iy)
            for (Index ix = 0; ix < grid.count[0]; ++ix) {
                const Vec3 lo = grid.lo + Vec3(ix, iy, iz).cwiseProduct(grid.edge);
                const Vec3 hi = lo + grid.edge;
                double ref = 0.0;
                for (Index i = 0; i < p.size(); ++i)
                    for (int sx = -3; sx <= 3; ++sx)
                        for (int sy = -3; sy <= 3; ++sy)
                            ref += sphereBoxOverlap(
                                p.position[i] + Vec3(sx * L.x(), sy * L.y(), 0.0),
                                0.5 * p.diameter[i], lo, hi);
                EXPECT_NEAR(solid[grid.index(ix, iy, iz)], ref, 1e-12 * sphereVolume(d));
            }
}

TEST(Porosity, ClippedAtTheZEndsAndBoundedSides)
{
    const double d = 5e-6;
    Domain box = periodicBox(Vec3::Zero(), Vec3(1e-5, 1e-5, 2e-5));
    box.periodicY = false;
    const VoxelGrid grid = VoxelGrid::covering(box, {{2, 2, 4}});
    Particles p;
    p.add(Vec3(3e-6, 4e-6, 0.4 * d), d, 1400.0);        // into the filter medium
    p.add(Vec3(9.5e-6, 9e-6, 2e-5 + 0.1 * d), d, 1400.0); // above the surface, past y = hi
    const std::vector<double> solid = solidVolumePerCell(p, grid);
    const Vec3 L = grid.length();
    double expected = 0.0;
    for (Index i = 0; i < p.size(); ++i)
        for (int sx = -1; sx <= 1; ++sx)
            expected += sphereBoxOverlap(p.position[i] + Vec3(sx * L.x(), 0.0, 0.0),
                                         0.5 * d, grid.lo, grid.hi());
    expectRelative(sum(solid), expected, 1e-12);
    EXPECT_LT(expected, 2.0 * sphereVolume(d));
    const std::vector<double> eps = porosityPerCell(p, grid);
    for (std::size_t c = 0; c < eps.size(); ++c)
        EXPECT_NEAR(eps[c], 1.0 - solid[c] / grid.cellVolume(), 1e-15);
}

TEST(Porosity, HundredThousandParticlesTiming)
{
    // Reference bead, cells of edge 2 d: conservation, and the cost recorded.
    const double d = 5e-6;
    const Domain box = periodicBox(Vec3::Zero(), Vec3(4e-4, 4e-4, 1.5e-4));
    const Particles p = randomParticles(box, 100000, d, d, 3);
    const VoxelGrid grid = VoxelGrid::withEdge(box, 2.0 * d);
    const auto start = std::chrono::steady_clock::now();
    const std::vector<double> solid = solidVolumePerCell(p, grid);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    RecordProperty("seconds", std::to_string(seconds));
    std::printf("solidVolumePerCell: 1e5 particles, %d cells: %.3f s\n", grid.size(), seconds);
    expectRelative(sum(solid), totalSphereVolume(p), 1e-12);
}
