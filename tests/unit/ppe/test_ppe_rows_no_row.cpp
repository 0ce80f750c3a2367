// The role kDirichletNoRow (a dry wall particle, bc/wet_walls.hpp): P = 0 for its neighbours'
// rows exactly like kDirichlet, unlike kExcluded, but no row of its own in either layout.
#include <gtest/gtest.h>

#include "mpsflow/ppe/ppe_rows.hpp"
#include "mpsflow/ppe/pressure_solver.hpp"

using namespace mpsflow;

namespace {

/// Symmetric pairs of 4 owned particles: 0-1 (w 1), 1-2 (w 2), 0-3 (w 0.5), 2-3 (w 1).
NeighborList four_particles()
{
    const std::vector<std::vector<std::pair<LocalIndex, Real>>> rows = {
        {{1, 1.0}, {3, 0.5}}, {{0, 1.0}, {2, 2.0}}, {{1, 2.0}, {3, 1.0}}, {{0, 0.5}, {2, 1.0}}};
    NeighborList list;
    list.offset.push_back(0);
    for (const auto& row : rows) {
        for (const auto& [j, w] : row) {
            list.index.push_back(j);
            list.distance.push_back(1.0);
            list.w.push_back(w);
            list.w_lap.push_back(w);
        }
        list.offset.push_back(static_cast<std::int64_t>(list.index.size()));
    }
    return list;
}

PpeRows build(std::int64_t role_of_2, PpeLayout layout)
{
    const NeighborList list = four_particles();
    const std::vector<std::int64_t> roles{0, 1, role_of_2, kDirichlet};
    PpeRows rows;
    PpeRowsScratch scratch;
    EXPECT_EQ(build_ppe_rows(list, roles, 0, 2, 2, 2.0, {}, rows, scratch, layout), "");
    return rows;
}

constexpr Real kC = 2.0;

} // namespace

TEST(PpeRowsNoRow, UnknownsLayoutIsTheDirichletOne)
{
    const PpeRows no_row = build(kDirichletNoRow, PpeLayout::unknowns);
    const PpeRows dirichlet = build(kDirichlet, PpeLayout::unknowns);
    const PpeRows excluded = build(kExcluded, PpeLayout::unknowns);
    EXPECT_EQ(no_row.owner, (std::vector<LocalIndex>{0, 1}));
    EXPECT_EQ(no_row.column, dirichlet.column);
    EXPECT_EQ(no_row.value, dirichlet.value);
    // Row 1: c (1 + 2) on the diagonal with particle 2 as a Dirichlet neighbour, c 1 without.
    EXPECT_DOUBLE_EQ(no_row.value[3], kC * 3.0);
    EXPECT_DOUBLE_EQ(excluded.value[3], kC * 1.0);
}

TEST(PpeRowsNoRow, ParticlesLayoutDropsOnlyItsOwnRow)
{
    const PpeRows no_row = build(kDirichletNoRow, PpeLayout::particles);
    const PpeRows dirichlet = build(kDirichlet, PpeLayout::particles);
    EXPECT_EQ(dirichlet.owner, (std::vector<LocalIndex>{0, 1, 2, 3}));
    EXPECT_EQ(no_row.owner, (std::vector<LocalIndex>{0, 1, 3}));
    EXPECT_EQ(no_row.n_rows, 3);
    // The unknowns' rows are the same (columns are particle rows: 0, 1 in both).
    for (std::size_t e = 0; e < 4; ++e) {   // rows 0 and 1: two entries each
        EXPECT_EQ(no_row.column[e], dirichlet.column[e]) << e;
        EXPECT_EQ(no_row.value[e], dirichlet.value[e]) << e;
    }
    EXPECT_DOUBLE_EQ(no_row.value[3], kC * 3.0);
    // Particle 3 (kDirichlet) keeps its diagonal-only row: c (0.5 + 1) with 2 as a neighbour.
    ASSERT_EQ(no_row.offset.back() - no_row.offset[2], 1);
    EXPECT_DOUBLE_EQ(no_row.value.back(), kC * 1.5);
}
