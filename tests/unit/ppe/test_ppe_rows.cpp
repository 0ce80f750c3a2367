// PPE row assembly (no PETSc): hand-built neighbour lists, entries checked against the formula
// c * sum_j w_ij (P_i - P_j) + k_i P_i written out by hand.
#include <gtest/gtest.h>

#include "mpsflow/ppe/ppe_rows.hpp"
#include "mpsflow/ppe/pressure_solver.hpp"

using namespace mpsflow;

namespace {

struct Pair {
    LocalIndex i, j;
    Real w;
};

/// CSR for rows [0, n_rows) from (i, j, w) pairs given in row order.
NeighborList make_list(LocalIndex n_rows, const std::vector<Pair>& pairs)
{
    NeighborList list;
    list.offset.assign(static_cast<std::size_t>(n_rows) + 1, 0);
    for (const Pair& p : pairs) ++list.offset[static_cast<std::size_t>(p.i) + 1];
    for (LocalIndex r = 0; r < n_rows; ++r)
        list.offset[static_cast<std::size_t>(r) + 1] += list.offset[static_cast<std::size_t>(r)];
    for (const Pair& p : pairs) {
        list.index.push_back(p.j);
        list.distance.push_back(1.0);
        list.w.push_back(p.w);
        list.w_lap.push_back(p.w);
    }
    return list;
}

} // namespace

// Rank owning global rows [10, 13): owned 0,1,2 (unknowns), 3 Dirichlet (owned),
// ghosts 4 (unknown, row 20: off-diagonal block), 5 (Dirichlet), 6 (excluded), 7 (row 5).
TEST(PpeRows, EntriesFollowTheFormula)
{
    const NeighborList list = make_list(4, {{0, 1, 0.5}, {0, 4, 0.25}, {0, 5, 2.0}, {0, 6, 9.0},
                                            {1, 0, 0.5}, {1, 2, 1.5}, {1, 7, 0.75},
                                            {2, 1, 1.5}, {2, 3, 1.0}, {3, 2, 1.0}});
    const std::vector<std::int64_t> roles{10, 11, 12, kDirichlet, 20, kDirichlet, kExcluded, 5};
    const Real c = 2.0;
    const std::vector<Real> k{0.1, 0.0, 0.3, 0.0};
    PpeRows rows;
    ASSERT_EQ(build_ppe_rows(list, roles, 10, 3, 30, c, k, rows), "");
    ASSERT_EQ(rows.offset, (std::vector<std::int64_t>{0, 3, 7, 9}));
    // Row 10: neighbours 11 (0.5), 20 (0.25), Dirichlet (2.0); excluded ignored.
    EXPECT_EQ(rows.column[0], 10);
    EXPECT_EQ(rows.column[1], 11);
    EXPECT_EQ(rows.column[2], 20);
    EXPECT_NEAR(rows.value[0], c * (0.5 + 0.25 + 2.0) + 0.1, 1e-14);
    EXPECT_NEAR(rows.value[1], -c * 0.5, 1e-14);
    EXPECT_NEAR(rows.value[2], -c * 0.25, 1e-14);
    // Row 11: columns sorted 5 (ghost, other rank), 10, 11 (diagonal), 12.
    EXPECT_EQ(rows.column[3], 5);
    EXPECT_EQ(rows.column[4], 10);
    EXPECT_EQ(rows.column[5], 11);
    EXPECT_NEAR(rows.value[3], -c * 0.75, 1e-14);
    EXPECT_NEAR(rows.value[5], c * (0.5 + 1.5 + 0.75), 1e-14);
    EXPECT_EQ(rows.column[6], 12);
    EXPECT_NEAR(rows.value[6], -c * 1.5, 1e-14);
    // Row 12 has only columns 11, 12 (3 is Dirichlet).
    EXPECT_EQ(rows.column[7], 11);
    EXPECT_EQ(rows.column[8], 12);
    EXPECT_NEAR(rows.value[8], c * (1.5 + 1.0) + 0.3, 1e-14);
    EXPECT_EQ(rows.n_diagonal, (std::vector<std::int32_t>{2, 3, 2}));
    EXPECT_EQ(rows.n_off_diagonal, (std::vector<std::int32_t>{1, 1, 0}));
    EXPECT_EQ(rows.owner, (std::vector<LocalIndex>{0, 1, 2}));
    EXPECT_EQ(rows.n_isolated, 0);
}

TEST(PpeRows, RowsFollowRolesNotParticleOrder)
{
    // Owned particle 0 has row 1, particle 1 has row 0.
    const NeighborList list = make_list(2, {{0, 1, 1.0}, {1, 0, 1.0}, {1, 2, 3.0}});
    const std::vector<std::int64_t> roles{1, 0, kDirichlet};
    PpeRows rows;
    ASSERT_EQ(build_ppe_rows(list, roles, 0, 2, 2, 1.0, {}, rows), "");
    EXPECT_EQ(rows.owner, (std::vector<LocalIndex>{1, 0}));
    EXPECT_EQ(rows.column, (std::vector<std::int64_t>{0, 1, 0, 1}));
    EXPECT_NEAR(rows.value[0], 4.0, 1e-14); // row 0 = particle 1: 1 + 3
    EXPECT_NEAR(rows.value[3], 1.0, 1e-14);
}

TEST(PpeRows, IsolatedRowGetsUnitDiagonal)
{
    // Particle 0 sees only an excluded particle and one beyond r_e,lap (w_lap = 0).
    const NeighborList list = make_list(2, {{0, 2, 1.0}, {0, 1, 0.0}, {1, 0, 0.0}, {1, 3, 1.0}});
    const std::vector<std::int64_t> roles{0, 1, kExcluded, kDirichlet};
    PpeRows rows;
    ASSERT_EQ(build_ppe_rows(list, roles, 0, 2, 2, 3.0, {5.0, 0.5}, rows), "");
    EXPECT_EQ(rows.n_isolated, 1);
    EXPECT_EQ(rows.column, (std::vector<std::int64_t>{0, 1}));
    EXPECT_NEAR(rows.value[0], 1.0, 1e-14);      // k ignored for the isolated row
    EXPECT_NEAR(rows.value[1], 3.0 + 0.5, 1e-14); // c * 1 + k
}

TEST(PpeRows, ImagesOfOneParticleMerge)
{
    // Ghosts 2 and 3 are two images of row 1; ghost 4 is an image of row 0 itself.
    const NeighborList list = make_list(2, {{0, 2, 1.0}, {0, 3, 0.5}, {0, 4, 7.0}, {1, 0, 1.5}});
    const std::vector<std::int64_t> roles{0, 1, 1, 1, 0};
    PpeRows rows;
    ASSERT_EQ(build_ppe_rows(list, roles, 0, 2, 2, 1.0, {}, rows), "");
    EXPECT_EQ(rows.offset, (std::vector<std::int64_t>{0, 2, 4}));
    EXPECT_NEAR(rows.value[0], 1.5, 1e-14); // self image contributes nothing
    EXPECT_NEAR(rows.value[1], -1.5, 1e-14);
}

TEST(PpeRows, InconsistentInputIsReported)
{
    const NeighborList list = make_list(2, {{0, 1, 1.0}, {1, 0, 1.0}, {1, 2, 1.0}});
    PpeRows rows;
    // Row outside the rank's range.
    EXPECT_NE(build_ppe_rows(list, {0, 5, kDirichlet}, 0, 2, 6, 1.0, {}, rows), "");
    // Two particles on one row.
    EXPECT_NE(build_ppe_rows(list, {0, 0, kDirichlet}, 0, 2, 2, 1.0, {}, rows), "");
    // Count differs from n_rows.
    EXPECT_NE(build_ppe_rows(list, {0, kDirichlet, kDirichlet}, 0, 2, 2, 1.0, {}, rows), "");
    // Neighbour without a role.
    EXPECT_NE(build_ppe_rows(list, {0, 1}, 0, 2, 2, 1.0, {}, rows), "");
    // Neighbour with an invalid role / beyond the global size.
    EXPECT_NE(build_ppe_rows(list, {0, 1, -7}, 0, 2, 2, 1.0, {}, rows), "");
    EXPECT_NE(build_ppe_rows(list, {0, 1, 2}, 0, 2, 2, 1.0, {}, rows), "");
    // Negative k, wrong diag_extra size, bad coefficient.
    EXPECT_NE(build_ppe_rows(list, {0, 1, kDirichlet}, 0, 2, 2, 1.0, {-1.0, 0.0}, rows), "");
    EXPECT_NE(build_ppe_rows(list, {0, 1, kDirichlet}, 0, 2, 2, 1.0, {0.0}, rows), "");
    EXPECT_NE(build_ppe_rows(list, {0, 1, kDirichlet}, 0, 2, 2, 0.0, {}, rows), "");
}
