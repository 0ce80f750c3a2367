// NeighborList::build against a brute-force O(N^2) search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "mpsflow/core/error.hpp"
#include "mpsflow/neighbor/neighbor_list.hpp"

namespace mpsflow {
namespace {

using Row = std::vector<std::pair<LocalIndex, Real>>;  // (j, r_ij), sorted by j

std::vector<Row> brute_force(const std::vector<VecD>& pos, LocalIndex n_rows, Real radius)
{
    std::vector<Row> rows(static_cast<std::size_t>(n_rows));
    for (LocalIndex i = 0; i < n_rows; ++i)
        for (std::size_t j = 0; j < pos.size(); ++j) {
            if (static_cast<LocalIndex>(j) == i) continue;
            const Real r = std::sqrt(norm2(pos[j] - pos[static_cast<std::size_t>(i)]));
            if (r < radius) rows[static_cast<std::size_t>(i)].emplace_back(static_cast<LocalIndex>(j), r);
        }
    return rows;
}

Row row_of(const NeighborList& list, LocalIndex i)
{
    Row row;
    for (auto k = list.offset[static_cast<std::size_t>(i)]; k < list.offset[static_cast<std::size_t>(i) + 1]; ++k)
        row.emplace_back(list.index[static_cast<std::size_t>(k)], list.distance[static_cast<std::size_t>(k)]);
    return row;
}

void expect_matches(const NeighborList& list, const std::vector<VecD>& pos, LocalIndex n_rows,
                    Real radius)
{
    const auto ref = brute_force(pos, n_rows, radius);
    ASSERT_EQ(list.n_rows(), n_rows);
    ASSERT_EQ(list.offset.size(), static_cast<std::size_t>(n_rows) + 1);
    std::int64_t total = 0;
    for (LocalIndex i = 0; i < n_rows; ++i) {
        Row row = row_of(list, i);
        std::sort(row.begin(), row.end());
        const Row& want = ref[static_cast<std::size_t>(i)];
        ASSERT_EQ(row.size(), want.size()) << "row " << i << " radius " << radius;
        for (std::size_t k = 0; k < row.size(); ++k) {
            EXPECT_EQ(row[k].first, want[k].first) << "row " << i;
            EXPECT_NEAR(row[k].second, want[k].second, 1e-14 * radius) << "row " << i;
        }
        total += static_cast<std::int64_t>(want.size());
    }
    EXPECT_EQ(list.n_pairs(), total);
    EXPECT_EQ(list.index.size(), static_cast<std::size_t>(total));
    EXPECT_EQ(list.distance.size(), static_cast<std::size_t>(total));
}

std::vector<VecD> random_positions(std::size_t n, unsigned seed, Real lx, Real ly)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<Real> ux(-0.3 * lx, 0.7 * lx), uy(0.2, 0.2 + ly);
    std::vector<VecD> pos(n);
    for (auto& p : pos) p = VecD{{ux(rng), uy(rng)}};
    return pos;
}

TEST(NeighborList, MatchesBruteForceOnRandomPositions)
{
    const auto pos = random_positions(1500, 7, 1.0, 0.5);
    NeighborList list;  // reused across builds on purpose
    for (Real radius : {0.004, 0.03, 0.0777, 0.25, 3.0}) {
        const auto n = static_cast<LocalIndex>(pos.size());
        for (LocalIndex n_rows : {n, n / 3, LocalIndex{0}}) {
            list.build(pos, n_rows, radius);
            expect_matches(list, pos, n_rows, radius);
            EXPECT_EQ(list.radius(), radius);
            EXPECT_EQ(list.n_columns(), n);
        }
    }
}

TEST(NeighborList, SortByIdOrdersRowsAndKeepsTheSet)
{
    const auto pos = random_positions(800, 11, 0.6, 0.6);
    std::vector<GlobalId> id(pos.size());
    std::iota(id.begin(), id.end(), GlobalId{1000});
    std::shuffle(id.begin(), id.end(), std::mt19937_64(3));
    NeighborList list;
    for (Real radius : {0.02, 0.09}) {
        const LocalIndex n_rows = 500;
        list.build(pos, n_rows, radius, id);
        expect_matches(list, pos, n_rows, radius);
        for (LocalIndex i = 0; i < n_rows; ++i) {
            const Row row = row_of(list, i);
            for (std::size_t k = 1; k < row.size(); ++k)
                EXPECT_LT(id[static_cast<std::size_t>(row[k - 1].first)],
                          id[static_cast<std::size_t>(row[k].first)]);
        }
    }
}

TEST(NeighborList, SortByIdBreaksTiesByDistance)
{
    // Two copies of one particle (same id, like a periodic image) seen from particle 0.
    const std::vector<VecD> pos = {VecD{{0.0, 0.0}}, VecD{{0.5, 0.0}}, VecD{{-0.2, 0.0}}};
    const std::vector<GlobalId> id = {1, 7, 7};
    NeighborList list;
    list.build(pos, 1, 1.0, id);
    ASSERT_EQ(list.n_pairs(), 2);
    EXPECT_EQ(list.index[0], 2);
    EXPECT_EQ(list.index[1], 1);
}

TEST(NeighborList, IntegerLatticeExcludesPairsAtExactlyTheRadius)
{
    // Spacing 1 and radius 2: many particles on cell boundaries, pairs at r == 2 exactly.
    std::vector<VecD> pos;
    for (int y = 0; y < 9; ++y)
        for (int x = 0; x < 13; ++x) pos.push_back(VecD{{Real(x), Real(y)}});
    NeighborList list;
    list.build(pos, static_cast<LocalIndex>(pos.size()), 2.0);
    expect_matches(list, pos, static_cast<LocalIndex>(pos.size()), 2.0);
    // Interior particle (6, 4): neighbours at r = 1 (4) and sqrt 2 (4); r = 2 excluded.
    EXPECT_EQ(row_of(list, 4 * 13 + 6).size(), 8u);
}

TEST(NeighborList, CoincidentParticlesAreNeighboursAtDistanceZero)
{
    const std::vector<VecD> pos = {VecD{{0.1, 0.1}}, VecD{{0.1, 0.1}}, VecD{{0.5, 0.1}}};
    NeighborList list;
    list.build(pos, 3, 0.2);
    ASSERT_EQ(list.n_pairs(), 2);
    EXPECT_EQ(list.index[0], 1);
    EXPECT_EQ(list.distance[0], 0.0);
    EXPECT_EQ(list.index[1], 0);
}

TEST(NeighborList, FarOutlierAndNonFiniteParticles)
{
    auto pos = random_positions(600, 5, 0.3, 0.3);
    pos.push_back(VecD{{1e7, -1e7}});                                       // stray particle
    pos.push_back(VecD{{1e7 + 0.01, -1e7}});                                // and its neighbour
    pos.push_back(VecD{{std::numeric_limits<Real>::quiet_NaN(), 0.3}});     // broken particle
    pos.push_back(VecD{{std::numeric_limits<Real>::infinity(), 0.3}});
    const auto n = static_cast<LocalIndex>(pos.size());
    NeighborList list;
    list.build(pos, n, 0.02);
    expect_matches(list, pos, n, 0.02);
    EXPECT_EQ(row_of(list, n - 4).size(), 1u);  // the outlier pair still finds itself
    EXPECT_TRUE(row_of(list, n - 2).empty());
    EXPECT_TRUE(row_of(list, n - 1).empty());
}

TEST(NeighborList, NoRowLeavesThoseRowsEmptyAndTheOthersUnchanged)
{
    const auto pos = random_positions(900, 3, 0.5, 0.5);
    NeighborList full, masked;
    full.build(pos, 800, 0.06);
    std::vector<char> no_row(800, 0);
    for (std::size_t i = 0; i < no_row.size(); i += 3) no_row[i] = 1;
    masked.build(pos, 800, 0.06, {}, no_row);
    ASSERT_EQ(masked.n_rows(), 800);
    std::size_t skipped_pairs = 0;
    for (LocalIndex i = 0; i < 800; ++i) {
        const Row want = row_of(full, i);
        if (no_row[static_cast<std::size_t>(i)]) {
            EXPECT_TRUE(row_of(masked, i).empty()) << "row " << i;
            skipped_pairs += want.size();
        } else {
            // The same entries in the same order: sums over a row do not change.
            EXPECT_EQ(row_of(masked, i), want) << "row " << i;
        }
    }
    EXPECT_GT(skipped_pairs, 0u);
    EXPECT_EQ(masked.n_pairs() + static_cast<std::int64_t>(skipped_pairs), full.n_pairs());
    EXPECT_THROW(masked.build(pos, 800, 0.06, {}, std::vector<char>(799, 0)), InternalError);
}

TEST(NeighborList, RebuildWithFewerParticlesLeavesNoStaleData)
{
    NeighborList list;
    const auto big = random_positions(2000, 1, 1.0, 1.0);
    list.build(big, 2000, 0.05);
    list.w.assign(static_cast<std::size_t>(list.n_pairs()), 1.0);
    const auto small = random_positions(50, 2, 0.2, 0.2);
    list.build(small, 40, 0.05);
    expect_matches(list, small, 40, 0.05);
    EXPECT_TRUE(list.w.empty());
    EXPECT_TRUE(list.w_lap.empty());
    list.build({}, 0, 0.05);
    EXPECT_EQ(list.n_rows(), 0);
    EXPECT_EQ(list.n_pairs(), 0);
}

TEST(NeighborList, RejectsInvalidArguments)
{
    const auto pos = random_positions(10, 4, 1.0, 1.0);
    NeighborList list;
    EXPECT_THROW(list.build(pos, 10, 0.0), InternalError);
    EXPECT_THROW(list.build(pos, 11, 0.1), InternalError);
    EXPECT_THROW(list.build(pos, 10, 0.1, std::vector<GlobalId>(5, 0)), InternalError);
}

} // namespace
} // namespace mpsflow
