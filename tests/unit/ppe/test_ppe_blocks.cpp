// build_ppe_blocks: PETSc's two blocks written straight from the neighbour list must hold the
// rows build_ppe_rows gives, and the pattern comparison must be exact, also when the
// reference is the blocks' own arrays with the off-diagonal columns compacted the way
// PETSc's MatAssemblyEnd leaves them (local indices into a sorted colmap).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

#include "mpsflow/ppe/ppe_rows.hpp"
#include "ppe_cloud.hpp"

using namespace mpsflow;
using namespace mpsflow::test;

namespace {

/// What PETSc does to the off-diagonal block of a matrix made from `b`: columns become
/// indices into the sorted distinct global columns (returned, the colmap).
template <class Index>
std::vector<Index> compact_off_columns(PpeBlocks<Index>& b, std::size_t n_off)
{
    std::vector<Index> colmap(b.off_column.begin(),
                              b.off_column.begin() + static_cast<std::ptrdiff_t>(n_off));
    std::sort(colmap.begin(), colmap.end());
    colmap.erase(std::unique(colmap.begin(), colmap.end()), colmap.end());
    for (std::size_t e = 0; e < n_off; ++e)
        b.off_column[e] = static_cast<Index>(
            std::lower_bound(colmap.begin(), colmap.end(), b.off_column[e]) - colmap.begin());
    return colmap;
}

/// build_ppe_blocks on a slab (unknowns layout, no diag_extra) with coefficient c.
template <class Index>
std::string build(const Slab& slab, Real c, const PpePattern<Index>* ref, PpeRows& meta,
                  PpeRowsScratch& scratch, PpeBlocks<Index>& blocks, PpeBlocksResult& result,
                  std::int64_t extra_global = 0)
{
    return build_ppe_blocks<Index>(slab.cloud.list, slab.cloud.roles, slab.first, slab.n_rows,
                                   slab.n_global + extra_global, c, {}, PpeLayout::unknowns, ref,
                                   meta, scratch, blocks, result);
}

/// build_ppe_rows on a slab with coefficient c.
std::string build_rows(const Slab& slab, Real c, PpeRows& rows)
{
    return build_ppe_rows(slab.cloud.list, slab.cloud.roles, slab.first, slab.n_rows,
                          slab.n_global, c, {}, rows);
}

/// The blocks hold exactly the rows of build_ppe_rows (global columns in the off block).
template <class Index>
void expect_blocks_equal_rows(const PpeBlocks<Index>& b, const PpeRows& rows)
{
    const auto n = static_cast<std::size_t>(rows.n_rows);
    ASSERT_EQ(b.diag_offset.size(), n + 1);
    ASSERT_EQ(b.off_offset.size(), n + 1);
    for (std::size_t r = 0; r < n; ++r) {
        std::vector<std::int64_t> column;
        std::vector<Real> value;
        for (auto e = b.off_offset[r]; e < b.off_offset[r + 1]; ++e) {
            column.push_back(b.off_column[static_cast<std::size_t>(e)]);
            value.push_back(b.off_value[static_cast<std::size_t>(e)]);
        }
        for (auto e = b.diag_offset[r]; e < b.diag_offset[r + 1]; ++e) {
            column.push_back(rows.first_row + b.diag_column[static_cast<std::size_t>(e)]);
            value.push_back(b.diag_value[static_cast<std::size_t>(e)]);
        }
        // Merge by column: the row of build_ppe_rows has them increasing.
        std::vector<std::size_t> order(column.size());
        for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
        std::sort(order.begin(), order.end(),
                  [&](std::size_t x, std::size_t y) { return column[x] < column[y]; });
        const auto begin = static_cast<std::size_t>(rows.offset[r]);
        ASSERT_EQ(static_cast<std::size_t>(rows.offset[r + 1]) - begin, order.size()) << "row " << r;
        for (std::size_t k = 0; k < order.size(); ++k) {
            EXPECT_EQ(column[order[k]], rows.column[begin + k]) << "row " << r;
            EXPECT_EQ(value[order[k]], rows.value[begin + k]) << "row " << r;
        }
    }
}

template <class Index>
void blocks_equal_rows()
{
    const Slab slab(15, 9, 4, 10, 4);
    const Cloud& c = slab.cloud;
    PpeRows rows, meta;
    PpeRowsScratch scratch;
    ASSERT_EQ(build_ppe_rows(c.list, c.roles, slab.first, slab.n_rows, slab.n_global, kC, {},
                             rows, scratch),
              "");
    PpeBlocks<Index> blocks;
    PpeBlocksResult result;
    ASSERT_EQ(build<Index>(slab, kC, nullptr, meta, scratch, blocks, result), "");
    EXPECT_TRUE(result.in_blocks);
    EXPECT_FALSE(result.same_pattern); // no reference
    EXPECT_TRUE(meta.column.empty());  // one copy of the matrix: the blocks
    EXPECT_GT(blocks.off_offset.back(), 0);
    EXPECT_EQ(meta.offset, rows.offset);
    EXPECT_EQ(meta.n_diagonal, rows.n_diagonal);
    EXPECT_EQ(meta.n_off_diagonal, rows.n_off_diagonal);
    expect_blocks_equal_rows(blocks, rows);
}

/// Build, compact like PETSc, rebuild against the aliased blocks: new values in place, the
/// compacted columns untouched, same_pattern.
template <class Index>
void aliased_reference_same_pattern()
{
    const Slab slab(15, 9, 4, 10, 5);
    PpeRows meta, rows;
    PpeRowsScratch scratch;
    PpeBlocks<Index> blocks;
    PpeBlocksResult result;
    ASSERT_EQ(build<Index>(slab, kC, nullptr, meta, scratch, blocks, result), "");
    const auto n_off = static_cast<std::size_t>(blocks.off_offset.back());
    const std::vector<Index> colmap = compact_off_columns(blocks, n_off);
    const std::vector<Index> compacted(blocks.off_column.begin(), blocks.off_column.end());
    const Real* diag_before = blocks.diag_value.data();
    const PpePattern<Index> ref = pattern_of(meta, blocks, colmap.data());
    ASSERT_EQ(build<Index>(slab, 2 * kC, &ref, meta, scratch, blocks, result), "");
    EXPECT_TRUE(result.in_blocks);
    EXPECT_TRUE(result.same_pattern);
    EXPECT_EQ(blocks.diag_value.data(), diag_before); // in place, not reallocated
    EXPECT_EQ(blocks.off_column, compacted);            // PETSc's columns left alone
    // The values are those of a fresh build with 2 kC.
    ASSERT_EQ(build_rows(slab, 2 * kC, rows), "");
    write_global_off_columns(scratch, blocks); // what the solver does if another rank changed
    expect_blocks_equal_rows(blocks, rows);
}

/// The same against a changed pattern (one pair's weight 0, or other positions): detected
/// whichever entry differs, and the blocks then hold the new rows with global columns.
template <class Index>
void aliased_reference_new_pattern(bool other_positions)
{
    const Slab slab(15, 9, 4, 10, 6);
    Slab changed(15, 9, 4, 10, other_positions ? 7 : 6);
    if (!other_positions) { // drop the pair (k, j) symmetrically, deep in the owned block
        Cloud& c = changed.cloud;
        const LocalIndex k = changed.n_owned / 2;
        const auto b = static_cast<std::size_t>(c.list.offset[static_cast<std::size_t>(k)]);
        const LocalIndex j = c.list.index[b];
        c.list.w_lap[b] = 0;
        for (auto p = c.list.offset[static_cast<std::size_t>(j)];
             p < c.list.offset[static_cast<std::size_t>(j) + 1]; ++p)
            if (c.list.index[static_cast<std::size_t>(p)] == k) c.list.w_lap[static_cast<std::size_t>(p)] = 0;
        ASSERT_LT(j, changed.n_owned);
        ASSERT_GE(c.roles[static_cast<std::size_t>(k)], 0);
        ASSERT_GE(c.roles[static_cast<std::size_t>(j)], 0);
    }
    PpeRows meta, rows;
    PpeRowsScratch scratch;
    PpeBlocks<Index> blocks;
    PpeBlocksResult result;
    ASSERT_EQ(build<Index>(slab, kC, nullptr, meta, scratch, blocks, result), "");
    const std::vector<Index> colmap =
        compact_off_columns(blocks, static_cast<std::size_t>(blocks.off_offset.back()));
    const PpePattern<Index> ref = pattern_of(meta, blocks, colmap.data());
    ASSERT_EQ(build<Index>(changed, kC, &ref, meta, scratch, blocks, result), "");
    EXPECT_TRUE(result.in_blocks);
    EXPECT_FALSE(result.same_pattern);
    ASSERT_EQ(build_rows(changed, kC, rows), "");
    expect_blocks_equal_rows(blocks, rows);
}

} // namespace

TEST(PpeBlocks, EqualTheRows32) { blocks_equal_rows<std::int32_t>(); }
TEST(PpeBlocks, EqualTheRows64) { blocks_equal_rows<std::int64_t>(); }
TEST(PpeBlocks, AliasedReferenceSamePattern32) { aliased_reference_same_pattern<std::int32_t>(); }
TEST(PpeBlocks, AliasedReferenceSamePattern64) { aliased_reference_same_pattern<std::int64_t>(); }
TEST(PpeBlocks, AliasedReferenceOnePairFewer) { aliased_reference_new_pattern<std::int32_t>(false); }
TEST(PpeBlocks, AliasedReferenceOtherPositions) { aliased_reference_new_pattern<std::int32_t>(true); }

TEST(PpeBlocks, CopiedReferenceIsComparedToo)
{
    // A reference in other arrays (a kept preconditioner's matrix): same and new pattern.
    const Slab slab(15, 9, 4, 10, 8);
    PpeRows meta;
    PpeRowsScratch scratch;
    PpeBlocks<std::int32_t> first, second;
    PpeBlocksResult result;
    ASSERT_EQ(build<std::int32_t>(slab, kC, nullptr, meta, scratch, first, result), "");
    const std::vector<std::int32_t> colmap =
        compact_off_columns(first, static_cast<std::size_t>(first.off_offset.back()));
    const PpePattern<std::int32_t> ref = pattern_of(meta, first, colmap.data());
    ASSERT_EQ(build<std::int32_t>(slab, kC, &ref, meta, scratch, second, result), "");
    EXPECT_TRUE(result.same_pattern);
    PpeRows rows;
    ASSERT_EQ(build_rows(slab, kC, rows), "");
    expect_blocks_equal_rows(second, rows); // global columns: the arrays are not the reference's
    // One more unknown row count: not the same.
    ASSERT_EQ(build<std::int32_t>(slab, kC, &ref, meta, scratch, second, result, 1), "");
    EXPECT_FALSE(result.same_pattern);
}
