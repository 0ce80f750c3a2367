// z_order and morton_key (particles/spatial_order.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>

#include "mpsflow/particles/spatial_order.hpp"

namespace mpsflow {
namespace {

TEST(MortonKey, InterleavesTheBitsFirstCoordinateLowest)
{
    EXPECT_EQ(morton_key({0, 0}), 0u);
    EXPECT_EQ(morton_key({1, 0}), 1u);
    EXPECT_EQ(morton_key({0, 1}), 2u);
    EXPECT_EQ(morton_key({1, 1}), 3u);
    EXPECT_EQ(morton_key({2, 0}), 4u);
    EXPECT_EQ(morton_key({0, 2}), 8u);
    EXPECT_EQ(morton_key({3, 3}), 15u);
    EXPECT_EQ(morton_key({5, 6}), 0b111001u); // x = 101, y = 110 -> y2 x2 y1 x1 y0 x0
    EXPECT_EQ(morton_key({-4, 1}), morton_key({0, 1})) << "negative cells clamp to 0";
}

TEST(ZOrder, VisitsTheCellsAlongTheCurve)
{
    // One particle at the centre of each cell of a 4 x 4 grid, given in reverse row-major
    // order; the expected order is by the cells' Morton keys.
    const Real cell = 0.5;
    std::vector<VecD> position;
    std::vector<std::uint64_t> key;
    for (int j = 3; j >= 0; --j)
        for (int i = 3; i >= 0; --i) {
            position.push_back({(i + 0.5) * cell, (j + 0.5) * cell});
            key.push_back(morton_key({i, j}));
        }
    const std::vector<LocalIndex> order =
        z_order(position, static_cast<LocalIndex>(position.size()), cell);
    ASSERT_EQ(order.size(), position.size());
    for (std::size_t k = 0; k < order.size(); ++k)
        EXPECT_EQ(key[static_cast<std::size_t>(order[k])], k) << "position " << k;
}

TEST(ZOrder, IsAStablePermutationWithEachCellContiguous)
{
    // A scrambled lattice of 40 x 30 particles, spacing 1, cells of side 4: the result is a
    // permutation, the particles of a cell are contiguous, and within a cell the input order
    // is kept.
    std::vector<VecD> position;
    for (int k = 0; k < 1200; ++k) {
        const int s = (k * 577) % 1200; // 577 is prime to 1200: a permutation
        position.push_back({static_cast<Real>(s % 40) + 0.25, static_cast<Real>(s / 40) + 0.25});
    }
    const Real cell = 4;
    const std::vector<LocalIndex> order = z_order(position, 1200, cell);
    std::vector<LocalIndex> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    std::vector<LocalIndex> all(1200);
    std::iota(all.begin(), all.end(), 0);
    ASSERT_EQ(sorted, all);
    auto cell_of = [&](LocalIndex i) {
        const VecD& x = position[static_cast<std::size_t>(i)];
        return morton_key({static_cast<std::int64_t>(std::floor((x[0] - 0.25) / cell)),
                           static_cast<std::int64_t>(std::floor((x[1] - 0.25) / cell))});
    };
    std::set<std::uint64_t> finished;
    for (std::size_t k = 1; k < order.size(); ++k) {
        const std::uint64_t a = cell_of(order[k - 1]), b = cell_of(order[k]);
        EXPECT_LE(a, b) << k;
        if (a == b) EXPECT_LT(order[k - 1], order[k]) << "stable within a cell, " << k;
        else EXPECT_TRUE(finished.insert(a).second) << "cell visited twice, " << k;
    }
    EXPECT_EQ(finished.size() + 1, 80u) << "10 x 8 cells of 4 (the last row holds two lattice rows)";
}

TEST(ZOrder, SortsOnlyTheFirstNAndPutsNonFinitePositionsLast)
{
    const Real nan = std::numeric_limits<Real>::quiet_NaN();
    const std::vector<VecD> position = {{3.0, 0.0}, {nan, 0.0}, {0.0, 0.0}, {1.0, 0.0},
                                        {0.0, std::numeric_limits<Real>::infinity()}, {-9.0, 0.0}};
    // The last entry (a ghost, say) is not part of the sort and does not move the anchor.
    const std::vector<LocalIndex> order = z_order(position, 5, 1.0);
    EXPECT_EQ(order, (std::vector<LocalIndex>{2, 3, 0, 1, 4}));
    EXPECT_TRUE(z_order(position, 0, 1.0).empty());
}

} // namespace
} // namespace mpsflow
