#include "magDEM/core/Domain.hpp"

#include <gtest/gtest.h>

using magDEM::Domain;
using magDEM::Vec3;

namespace {
Domain unitBox()
{
    Domain box;
    box.lo = Vec3(-1.0, 0.0, 0.0);
    box.hi = Vec3(1.0, 4.0, 10.0);
    return box;
}
} // namespace

TEST(Domain, MinimumImageIsShortestPeriodicSeparation)
{
    const Domain box = unitBox();
    // Brute force over the 3x3 lateral images.
    const Vec3 d(1.7, -3.1, 2.5);
    double best = 1e300;
    for (int ix = -1; ix <= 1; ++ix)
        for (int iy = -1; iy <= 1; ++iy)
            best = std::min(best, (d + Vec3(2.0 * ix, 4.0 * iy, 0.0)).norm());
    EXPECT_NEAR(box.minimumImage(d).norm(), best, 1e-14);
    EXPECT_DOUBLE_EQ(box.minimumImage(d).z(), 2.5); // z is not periodic
}

TEST(Domain, WrapMapsIntoPrimaryBoxAndKeepsImageClass)
{
    const Domain box = unitBox();
    const Vec3 x(3.5, -0.5, 7.0);
    const Vec3 w = box.wrap(x);
    EXPECT_GE(w.x(), box.lo.x());
    EXPECT_LT(w.x(), box.hi.x());
    EXPECT_GE(w.y(), box.lo.y());
    EXPECT_LT(w.y(), box.hi.y());
    EXPECT_NEAR(box.minimumImage(w - x).norm(), 0.0, 1e-14);
    EXPECT_DOUBLE_EQ(w.z(), 7.0);
}

TEST(Domain, WrapOfValueJustBelowLowerFaceStaysInside)
{
    const Domain box = unitBox();
    const Vec3 w = box.wrap(Vec3(-1.0 - 1e-17, -1e-300, 0.0));
    EXPECT_LT(w.x(), box.hi.x());
    EXPECT_LT(w.y(), box.hi.y());
}
