// Wet and dry wall particles of dummy-rows walls (bc/wet_walls.hpp): a wall particle is wet when
// a fluid or inlet particle lies within r_e,lap (w_lap > 0), whatever else is near.
#include <gtest/gtest.h>

#include "mpsflow/bc/wet_walls.hpp"
#include "mpsflow/mps/operators.hpp"

namespace mpsflow {
namespace {

constexpr Real kRe = 2.1, kRlap = 4.0, kListRadius = 5.0;

ParticleRecord record(Kind k, Real x, Real y, GlobalId id, std::uint8_t flags = 0)
{
    ParticleRecord r;
    r.kind = k;
    r.position = Vec2{{x, y}};
    r.id = id;
    r.flags = flags;
    return r;
}

bool wet(const Particles& p, LocalIndex i) { return (p.flags[i] & flag::wet) != 0; }

TEST(WetWalls, FluidWithinTheLaplacianRadiusWetsAWallParticle)
{
    // Wall row y = 0, x = 0..12; one fluid particle at (2, 1), one inlet particle at (12, 3.9).
    // The list radius 5 exceeds r_e,lap = 4, so pairs 4 <= r < 5 are listed with w_lap = 0 and
    // must not wet: wall x = 6 is at sqrt(17) = 4.12 from the fluid, x = 5 at sqrt(10) = 3.16.
    Particles p;
    GlobalId id = 0;
    for (int i = 0; i <= 12; ++i)   // stale wet bits on every wall particle must be cleared
        p.push_owned(record(Kind::wall, i, 0, id++, flag::wet | flag::surface));
    p.push_owned(record(Kind::fluid, 2, 1, id++, flag::wet));
    p.push_owned(record(Kind::inlet, 12, 3.9, id++));
    p.push_owned(record(Kind::dummy, 8, -1, id++));   // dummies wet nothing
    NeighborList list;
    list.build(p.position, p.n_local(), kListRadius);
    compute_weights(list, KernelType::standard, kRe, kRlap);
    const LocalIndex dry = mark_wet_walls(list, p);
    for (int i = 0; i <= 12; ++i) {
        const bool by_fluid = i <= 5;          // |x - 2|^2 + 1 < 16
        const bool by_inlet = i == 12;         // 3.9 < 4; x = 11 is at sqrt(1 + 15.21) = 4.03
        EXPECT_EQ(wet(p, i), by_fluid || by_inlet) << "wall x = " << i;
        EXPECT_TRUE(p.flags[i] & flag::surface) << "other bits are kept";
    }
    EXPECT_EQ(dry, 13 - 7);
    EXPECT_FALSE(wet(p, 13)) << "only wall particles are marked";
}

TEST(WetWalls, GhostFluidCountsButGhostFlagsAreLeftAlone)
{
    Particles p;
    p.push_owned(record(Kind::wall, 0, 0, 1));
    p.push_ghost(record(Kind::fluid, 3, 0, 2));
    p.push_ghost(record(Kind::wall, 3, -1, 3));
    NeighborList list;
    list.build(p.position, p.n_local(), kListRadius);
    compute_weights(list, KernelType::standard, kRe, kRlap);
    EXPECT_EQ(mark_wet_walls(list, p), 0);
    EXPECT_TRUE(wet(p, 0));
    EXPECT_FALSE(wet(p, 2)) << "a ghost's flags come from its owner";
}

} // namespace
} // namespace mpsflow
