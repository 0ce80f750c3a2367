// XSPH-like velocity smoothing and its speed cut (time/xsph.hpp), on two particles by hand.
#include <gtest/gtest.h>

#include "mpsflow/time/xsph.hpp"
#include "source_fixture.hpp"

using namespace mpsflow;
using namespace mpsflow_test;

namespace {

constexpr Real kRe = 2.1, kN0 = 5.0, kEps = 0.1;
// Standard kernel at r = 1 on r_e = 2.1: w = r_e / r - 1.
constexpr Real kW = 1.1;

/// Two particles 1 apart with velocities a and b, smoothed once; returns their new velocities.
std::pair<VecD, VecD> smoothed(VecD a, VecD b, Real speed_cut, Kind second = Kind::fluid)
{
    Particles p = make_particles({v(0, 0), v(1, 0)}, {a, b}, {Kind::fluid, second});
    const NeighborList list = make_list(p, kRe, kRe);
    std::vector<VecD> scratch;
    xsph_smooth(list, kEps, kN0, p, scratch, speed_cut);
    return {p.velocity[0], p.velocity[1]};
}

} // namespace

TEST(Xsph, EveryPairWithoutACut)
{
    const auto [a, b] = smoothed(v(1, 0), v(0, 0), 0);
    const Real du = kEps * kW / kN0;   // eps w (u_j - u_i) / n0 with |u_j - u_i| = 1
    EXPECT_NEAR(a[0], 1 - du, 1e-15);
    EXPECT_NEAR(b[0], du, 1e-15);
    EXPECT_NEAR(a[0] + b[0], 1.0, 1e-15) << "momentum";
}

TEST(Xsph, SpeedCutWeightsEachPairByTheMeanSlowness)
{
    // f = max(0, 1 - |u| / 2): 0.5 for |u| = 1, 1 at rest, so the pair weighs 0.75.
    const auto [a, b] = smoothed(v(1, 0), v(0, 0), 2.0);
    const Real du = 0.75 * kEps * kW / kN0;
    EXPECT_NEAR(a[0], 1 - du, 1e-15);
    EXPECT_NEAR(b[0], du, 1e-15);
    EXPECT_NEAR(a[0] + b[0], 1.0, 1e-15) << "the pair weight is symmetric: momentum kept";
}

TEST(Xsph, SpeedCutLeavesFastPairsAlone)
{
    // Both at or above the cut: f = 0 for both, nothing changes.
    const auto [a, b] = smoothed(v(3, 0), v(0, -2), 2.0);
    EXPECT_EQ(a, v(3, 0));
    EXPECT_EQ(b, v(0, -2));
    // One fast (f = 0) and one at rest (f = 1): half the uncut exchange.
    const auto [c, d] = smoothed(v(3, 0), v(0, 0), 2.0);
    EXPECT_NEAR(c[0], 3 - 0.5 * kEps * kW * 3 / kN0, 1e-15);
    EXPECT_NEAR(d[0], 0.5 * kEps * kW * 3 / kN0, 1e-15);
}

TEST(Xsph, OnlyFluidPairs)
{
    const auto [a, b] = smoothed(v(1, 0), v(0, 0), 0, Kind::wall);
    EXPECT_EQ(a, v(1, 0)) << "a wall neighbour does not smooth the fluid";
    EXPECT_EQ(b, v(0, 0)) << "wall particles are not smoothed";
}
