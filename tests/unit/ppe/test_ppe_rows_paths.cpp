// build_ppe_rows on particle clouds: the rows must follow the formula of ppe_rows.hpp whichever
// way the columns are ordered (the symmetric path, or sorting for asymmetric input and
// periodic images), and in both layouts. The reference is evaluated here directly from the
// particle pairs, independently of the neighbour list's CSR: a map column -> value per row.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "mpsflow/neighbor/neighbor_list.hpp"
#include "mpsflow/ppe/ppe_rows.hpp"
#include "mpsflow/ppe/pressure_solver.hpp"
#include "ppe_cloud.hpp"

using namespace mpsflow;
using namespace mpsflow::test;

namespace {

using Row = std::map<std::int64_t, Real>;

/// Reference rows (unknowns layout) from all pairs of owned particles, w from `w_of`.
template <class W>
std::map<std::int64_t, Row> reference(const Cloud& cloud, LocalIndex n_owned, W&& w_of)
{
    std::map<std::int64_t, Row> rows;
    for (LocalIndex i = 0; i < n_owned; ++i) {
        const std::int64_t own = cloud.roles[static_cast<std::size_t>(i)];
        if (own < 0) continue;
        Row& row = rows[own];
        Real sum = 0;
        for (LocalIndex j = 0; j < static_cast<LocalIndex>(cloud.position.size()); ++j) {
            const std::int64_t role = cloud.roles[static_cast<std::size_t>(j)];
            const Real w = w_of(i, j);
            if (j == i || role == kExcluded || w == 0) continue;
            sum += w;
            if (role >= 0) row[role] += -kC * w;
        }
        row[own] += kC * sum;
    }
    return rows;
}

/// Every row of `rows` equals the reference row of its role; columns strictly increasing.
void expect_rows(const PpeRows& rows, const std::map<std::int64_t, Row>& ref)
{
    ASSERT_EQ(rows.offset.size(), static_cast<std::size_t>(rows.n_rows) + 1);
    std::size_t checked = 0;
    for (std::int64_t r = 0; r < rows.n_rows; ++r) {
        const std::int64_t role = rows.role[static_cast<std::size_t>(r)];
        if (role < 0) continue;
        const Row& expect = ref.at(role);
        const auto b = static_cast<std::size_t>(rows.offset[static_cast<std::size_t>(r)]);
        const auto e = static_cast<std::size_t>(rows.offset[static_cast<std::size_t>(r) + 1]);
        ASSERT_EQ(e - b, expect.size()) << "row " << r;
        std::int32_t in_block = 0;
        auto it = expect.begin();
        for (std::size_t k = b; k < e; ++k, ++it) {
            if (k > b) {
                EXPECT_LT(rows.column[k - 1], rows.column[k]);
            }
            EXPECT_EQ(rows.column[k], it->first);
            EXPECT_NEAR(rows.value[k], it->second, 1e-12 * std::abs(expect.at(role)));
            in_block += rows.column[k] >= rows.first_row &&
                        rows.column[k] < rows.first_row + rows.n_rows;
        }
        EXPECT_EQ(rows.n_diagonal[static_cast<std::size_t>(r)], in_block);
        EXPECT_EQ(rows.n_off_diagonal[static_cast<std::size_t>(r)],
                  static_cast<std::int32_t>(e - b) - in_block);
        ++checked;
    }
    EXPECT_GT(checked, 0u);
}

Real pair_weight(const Cloud& c, LocalIndex i, LocalIndex j)
{
    return weight(norm(c.position[static_cast<std::size_t>(j)] - c.position[static_cast<std::size_t>(i)]));
}

} // namespace

TEST(PpeRowsPaths, SymmetricInputTakesTheSymmetricPath)
{
    const Cloud cloud(17, 13, 0, 1);
    PpeRows rows;
    PpeRowsScratch scratch;
    ASSERT_EQ(build_ppe_rows(cloud.list, cloud.roles, 0, cloud.n_unknowns, cloud.n_unknowns, kC,
                             {}, rows, scratch),
              "");
    EXPECT_TRUE(scratch.symmetric_path);
    const auto n = static_cast<LocalIndex>(cloud.position.size());
    expect_rows(rows, reference(cloud, n, [&](LocalIndex i, LocalIndex j) {
                    return pair_weight(cloud, i, j);
                }));
    // A second build with the same scratch gives the same rows.
    PpeRows again;
    ASSERT_EQ(build_ppe_rows(cloud.list, cloud.roles, 0, cloud.n_unknowns, cloud.n_unknowns, kC,
                             {}, again, scratch),
              "");
    EXPECT_EQ(again.offset, rows.offset);
    EXPECT_EQ(again.column, rows.column);
    EXPECT_EQ(again.value, rows.value);
}

TEST(PpeRowsPaths, AsymmetricWeightsFallBackToSorting)
{
    Cloud cloud(11, 9, 0, 2);
    // Scale the weights of particle 20's row only: w_ij != w_ji for its pairs.
    const auto b = static_cast<std::size_t>(cloud.list.offset[20]);
    const auto e = static_cast<std::size_t>(cloud.list.offset[21]);
    for (std::size_t p = b; p < e; ++p) cloud.list.w_lap[p] *= 1.5;
    PpeRows rows;
    PpeRowsScratch scratch;
    ASSERT_EQ(build_ppe_rows(cloud.list, cloud.roles, 0, cloud.n_unknowns, cloud.n_unknowns, kC,
                             {}, rows, scratch),
              "");
    EXPECT_FALSE(scratch.symmetric_path);
    const auto n = static_cast<LocalIndex>(cloud.position.size());
    expect_rows(rows, reference(cloud, n, [&](LocalIndex i, LocalIndex j) {
                    return pair_weight(cloud, i, j) * (i == 20 ? 1.5 : 1.0);
                }));
}

TEST(PpeRowsPaths, AsymmetricPatternFallsBackToSorting)
{
    Cloud cloud(11, 9, 0, 3);
    // Drop one pair from one side: particle 30 no longer sees its first neighbour.
    const auto p = static_cast<std::size_t>(cloud.list.offset[30]);
    const LocalIndex dropped = cloud.list.index[p];
    cloud.list.w_lap[p] = 0;
    PpeRows rows;
    PpeRowsScratch scratch;
    ASSERT_EQ(build_ppe_rows(cloud.list, cloud.roles, 0, cloud.n_unknowns, cloud.n_unknowns, kC,
                             {}, rows, scratch),
              "");
    const bool both_unknown = cloud.roles[30] >= 0 && cloud.roles[static_cast<std::size_t>(dropped)] >= 0;
    EXPECT_EQ(scratch.symmetric_path, !both_unknown);
    const auto n = static_cast<LocalIndex>(cloud.position.size());
    expect_rows(rows, reference(cloud, n, [&](LocalIndex i, LocalIndex j) {
                    return i == 30 && j == dropped ? 0.0 : pair_weight(cloud, i, j);
                }));
}

// A middle rank: the lattice's left and right columns are ghosts with rows of other ranks,
// below and above this rank's block; the middle columns are owned.
TEST(PpeRowsPaths, GhostColumnsBelowAndAboveTheBlock)
{
    // Owned: lattice columns 4..10 of 15.
    const Slab slab(15, 9, 4, 10, 4);
    const Cloud& cloud = slab.cloud;
    const LocalIndex n_owned = slab.n_owned;
    const std::int64_t first = slab.first, n_rows = slab.n_rows, next = slab.n_global;
    PpeRows rows;
    PpeRowsScratch scratch;
    ASSERT_EQ(build_ppe_rows(cloud.list, cloud.roles, first, n_rows, next, kC, {}, rows, scratch),
              "");
    EXPECT_TRUE(scratch.symmetric_path);
    std::int64_t below = 0, above = 0;
    for (std::int64_t col : rows.column) {
        below += col < first;
        above += col >= first + n_rows;
    }
    EXPECT_GT(below, 0);
    EXPECT_GT(above, 0);
    expect_rows(rows, reference(cloud, n_owned, [&](LocalIndex i, LocalIndex j) {
                    return pair_weight(cloud, i, j);
                }));
}

// A periodic image: a ghost copy of owned particle 0 (same role) shifted by the period. Rows
// near both copies meet particle 0's column twice; the two contributions merge.
TEST(PpeRowsPaths, PeriodicImagesMerge)
{
    Cloud cloud(12, 6, 0, 5);
    const auto n_owned = static_cast<LocalIndex>(cloud.position.size());
    const std::size_t target = 2; // an unknown at the bottom of the first lattice column
    ASSERT_GE(cloud.roles[target], 0);
    const VecD shift{0.0, 5.0};
    cloud.position.push_back(cloud.position[target] + shift); // image near the top
    cloud.roles.push_back(cloud.roles[target]);
    cloud.list.build(cloud.position, n_owned, kRadius);
    cloud.weigh();
    PpeRows rows;
    PpeRowsScratch scratch;
    ASSERT_EQ(build_ppe_rows(cloud.list, cloud.roles, 0, cloud.n_unknowns, cloud.n_unknowns, kC,
                             {}, rows, scratch),
              "");
    EXPECT_FALSE(scratch.symmetric_path);
    int both = 0; // rows that meet particle `target` and its image
    for (LocalIndex i = 0; i < n_owned; ++i)
        both += i != static_cast<LocalIndex>(target) && cloud.roles[static_cast<std::size_t>(i)] >= 0 &&
                pair_weight(cloud, i, static_cast<LocalIndex>(target)) > 0 &&
                pair_weight(cloud, i, n_owned) > 0;
    EXPECT_GT(both, 0);
    // Reference: pairs with the image count for particle `target` (merged in its column).
    const auto n_total = static_cast<LocalIndex>(cloud.position.size());
    std::map<std::int64_t, Row> ref;
    for (LocalIndex i = 0; i < n_owned; ++i) {
        const std::int64_t own = cloud.roles[static_cast<std::size_t>(i)];
        if (own < 0) continue;
        Real sum = 0;
        for (LocalIndex j = 0; j < n_total; ++j) {
            const std::int64_t role = cloud.roles[static_cast<std::size_t>(j)];
            const Real w = pair_weight(cloud, i, j);
            if (j == i || role == kExcluded || w == 0 || role == own) continue;
            sum += w;
            if (role >= 0) ref[own][role] += -kC * w;
        }
        ref[own][own] += kC * sum;
    }
    expect_rows(rows, ref);
}

TEST(PpeRowsPaths, ParticlesLayoutInterleavesDiagonalRows)
{
    const Cloud cloud(10, 8, 0, 6);
    const auto n = static_cast<LocalIndex>(cloud.position.size());
    PpeRows unknowns, particles;
    PpeRowsScratch scratch;
    ASSERT_EQ(build_ppe_rows(cloud.list, cloud.roles, 0, cloud.n_unknowns, cloud.n_unknowns, kC,
                             {}, unknowns, scratch),
              "");
    ASSERT_EQ(build_ppe_rows(cloud.list, cloud.roles, 0, cloud.n_unknowns, cloud.n_unknowns, kC,
                             {}, particles, scratch, PpeLayout::particles),
              "");
    EXPECT_TRUE(scratch.symmetric_path);
    // One row per unknown or Dirichlet particle, in particle order.
    std::vector<LocalIndex> expect_owner;
    std::vector<std::int64_t> row_of_particle(static_cast<std::size_t>(n), -1);
    for (LocalIndex i = 0; i < n; ++i)
        if (cloud.roles[static_cast<std::size_t>(i)] != kExcluded) {
            row_of_particle[static_cast<std::size_t>(i)] = static_cast<std::int64_t>(expect_owner.size());
            expect_owner.push_back(i);
        }
    EXPECT_EQ(particles.owner, expect_owner);
    EXPECT_EQ(particles.n_rows, static_cast<std::int64_t>(expect_owner.size()));
    EXPECT_EQ(particles.n_global, particles.n_rows);
    for (std::int64_t r = 0; r < particles.n_rows; ++r) {
        const LocalIndex i = particles.owner[static_cast<std::size_t>(r)];
        const auto b = static_cast<std::size_t>(particles.offset[static_cast<std::size_t>(r)]);
        const auto e = static_cast<std::size_t>(particles.offset[static_cast<std::size_t>(r) + 1]);
        // The would-be diagonal: c * sum of w over unknown and Dirichlet neighbours.
        Real sum = 0;
        for (LocalIndex j = 0; j < n; ++j)
            if (j != i && cloud.roles[static_cast<std::size_t>(j)] != kExcluded)
                sum += pair_weight(cloud, i, j);
        if (particles.role[static_cast<std::size_t>(r)] == kDirichlet) {
            ASSERT_EQ(e - b, 1u);
            EXPECT_EQ(particles.column[b], r);
            EXPECT_NEAR(particles.value[b], kC * sum, 1e-12 * kC * sum);
            continue;
        }
        // An unknown: the unknowns-layout row with columns mapped to particle rows.
        const std::int64_t u = cloud.roles[static_cast<std::size_t>(i)];
        const auto ub = static_cast<std::size_t>(unknowns.offset[static_cast<std::size_t>(u)]);
        const auto ue = static_cast<std::size_t>(unknowns.offset[static_cast<std::size_t>(u) + 1]);
        ASSERT_EQ(e - b, ue - ub);
        for (std::size_t k = 0; k < e - b; ++k) {
            const LocalIndex owner = unknowns.owner[static_cast<std::size_t>(unknowns.column[ub + k])];
            EXPECT_EQ(particles.column[b + k], row_of_particle[static_cast<std::size_t>(owner)]);
            EXPECT_EQ(particles.value[b + k], unknowns.value[ub + k]);
        }
    }
    // The layout needs every unknown on this rank.
    EXPECT_NE(build_ppe_rows(cloud.list, cloud.roles, 0, cloud.n_unknowns, cloud.n_unknowns + 5,
                             kC, {}, particles, scratch, PpeLayout::particles),
              "");
}

TEST(PpeRowsPaths, ErrorsAreReported)
{
    const Cloud cloud(8, 8, 0, 7);
    PpeRows rows;
    PpeRowsScratch scratch;
    std::size_t u = 0; // an unknown
    while (cloud.roles[u] < 0) ++u;
    std::vector<Real> extra(cloud.position.size(), 0.0);
    extra[u] = -1.0;
    EXPECT_NE(build_ppe_rows(cloud.list, cloud.roles, 0, cloud.n_unknowns, cloud.n_unknowns, kC,
                             extra, rows, scratch),
              "");
    // An invalid role on a neighbour of u with a weight.
    std::vector<std::int64_t> bad = cloud.roles;
    for (auto p = static_cast<std::size_t>(cloud.list.offset[u]);; ++p)
        if (cloud.list.w_lap[p] > 0 && cloud.roles[static_cast<std::size_t>(cloud.list.index[p])] < 0) {
            bad[static_cast<std::size_t>(cloud.list.index[p])] = -9;
            break;
        }
    EXPECT_NE(build_ppe_rows(cloud.list, bad, 0, cloud.n_unknowns, cloud.n_unknowns, kC, {},
                             rows, scratch),
              "");
}
