// Jitter of the initial fluid lattice (geometry/jitter.hpp): bounds, determinism, walls untouched.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mpsflow/geometry/jitter.hpp"

using namespace mpsflow;

namespace
{

/// A 40 x 30 fluid lattice (spacing 1) and a row of 40 wall particles below it.
std::vector<ParticleRecord> lattice()
{
    std::vector<ParticleRecord> r;
    for (int j = 0; j < 30; ++j)
        for (int i = 0; i < 40; ++i) {
            ParticleRecord p;
            p.position = VecD{{i + 0.5, j + 0.5}};
            p.kind = Kind::fluid;
            r.push_back(p);
        }
    for (int i = 0; i < 40; ++i) {
        ParticleRecord p;
        p.position = VecD{{i + 0.5, -0.5}};
        p.kind = Kind::wall;
        r.push_back(p);
    }
    return r;
}

} // namespace

TEST(Jitter, ZeroAmplitudeLeavesTheLatticeUnchanged)
{
    const auto before = lattice();
    auto after = before;
    jitter_fluid(after, 0.0, 7);
    for (std::size_t k = 0; k < before.size(); ++k)
        EXPECT_EQ(after[k].position, before[k].position);
}

TEST(Jitter, FluidMovesWithinTheAmplitudeAndFillsIt)
{
    const Real a = 0.15;
    const auto before = lattice();
    auto after = before;
    jitter_fluid(after, a, 42);
    Real largest = 0, mean_x = 0;
    int moved = 0, fluid = 0;
    for (std::size_t k = 0; k < before.size(); ++k) {
        const VecD d = after[k].position - before[k].position;
        if (before[k].kind != Kind::fluid) {
            EXPECT_EQ(after[k].position, before[k].position) << "wall particle " << k << " moved";
            continue;
        }
        ++fluid;
        for (int c = 0; c < kDim; ++c) {
            EXPECT_GE(d[c], -a);
            EXPECT_LT(d[c], a);
            largest = std::max(largest, std::abs(d[c]));
        }
        mean_x += d[0];
        if (d[0] != 0 || d[1] != 0) ++moved;
    }
    EXPECT_EQ(moved, fluid);
    EXPECT_GT(largest, 0.99 * a);                 // 2400 uniform draws reach the bounds
    EXPECT_LT(std::abs(mean_x / fluid), 0.05 * a); // and are centred (sd of the mean 0.012 a)
}

TEST(Jitter, SameSeedSamePositionsOtherSeedOthers)
{
    auto a = lattice(), b = lattice(), c = lattice();
    jitter_fluid(a, 0.2, 1);
    jitter_fluid(b, 0.2, 1);
    jitter_fluid(c, 0.2, 2);
    int differ = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k].position, b[k].position);
        if (a[k].kind == Kind::fluid && !(a[k].position == c[k].position)) ++differ;
    }
    EXPECT_EQ(differ, 1200);
}
