// The particle state file round-trips every value to the last bit, so a
// restart continues from exactly the written state.
#include "magDEM/io/ParticleState.hpp"
#include "magDEM/scene/Insertion.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <fstream>

using namespace magDEM;

TEST(ParticleState, RoundTripIsBitwiseExact)
{
    Domain box;
    box.hi = Vec3(4e-5, 4e-5, 1e-4);
    InsertionSettings in;
    in.diameterSpread = 0.2;
    Particles a = insertRandom(box, in);
    for (Index i = 0; i < a.size(); ++i) {
        a.velocity[i] = Vec3(1e-3 / (i + 1), -2e-4 * i, 3.3e-7);
        a.angularVelocity[i] = Vec3(1.0 / 3.0 * i, -7e4 / (i + 1), 2.5e-3);
    }
    a.permute([&] { std::vector<Index> o(a.size()); for (Index i = 0; i < a.size(); ++i) o[i] = a.size() - 1 - i; return o; }());
    const std::string path = testing::TempDir() + "/state.dat";
    writeParticleState(path, a);
    const Particles b = readParticleState(path, 1400.0);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(std::memcmp(a.position.data(), b.position.data(), a.size() * sizeof(Vec3)), 0);
    EXPECT_EQ(std::memcmp(a.velocity.data(), b.velocity.data(), a.size() * sizeof(Vec3)), 0);
    EXPECT_EQ(std::memcmp(a.angularVelocity.data(), b.angularVelocity.data(), a.size() * sizeof(Vec3)), 0);
    EXPECT_EQ(a.diameter, b.diameter);
    EXPECT_EQ(b.nextId, a.size());
    std::remove(path.c_str());
}

TEST(ParticleState, MalformedRowNamesFileAndLine)
{
    const std::string path = testing::TempDir() + "/bad.dat";
    std::ofstream(path) << "# header\n0 1 2 3 0 0 0 5e-6\n1 1 2 3 0 0\n";
    try {
        readParticleState(path, 1400.0);
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("bad.dat:3"), std::string::npos) << e.what();
    }
    std::remove(path.c_str());
}

TEST(ParticleState, RowsWithoutAngularVelocityReadAsNoSpin)
{
    // files written before rotation existed: id x y z vx vy vz d
    const std::string path = testing::TempDir() + "/noSpin.dat";
    std::ofstream(path) << "# magDEM particle state: id x y z vx vy vz d (SI units)\n"
                        << "4 1 2 3 0.5 0 0 5e-6\n7 1 2 4 0 0 0 5e-6 10 -20 30\n";
    const Particles p = readParticleState(path, 1400.0);
    ASSERT_EQ(p.size(), 2);
    EXPECT_EQ(p.velocity[0], Vec3(0.5, 0.0, 0.0));
    EXPECT_EQ(p.angularVelocity[0], Vec3::Zero());
    EXPECT_EQ(p.angularVelocity[1], Vec3(10.0, -20.0, 30.0));
    std::remove(path.c_str());
}

TEST(ParticleState, IncompleteAngularVelocityIsAnError)
{
    const std::string path = testing::TempDir() + "/badSpin.dat";
    std::ofstream(path) << "0 1 2 3 0 0 0 5e-6 1 2\n";
    EXPECT_THROW(readParticleState(path, 1400.0), std::runtime_error);
    std::remove(path.c_str());
}
