// sparsify_blocks: the preconditioner's matrix is the PPE matrix without its weak pairs, their
// values moved onto the diagonal. Checked against the rows of build_ppe_rows (global columns,
// one CSR) entry by entry, for row sums, symmetry and positive definiteness, and with the
// off-diagonal columns compacted the way PETSc leaves them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>

#include "mpsflow/ppe/pc_sparsify.hpp"
#include "mpsflow/ppe/ppe_rows.hpp"
#include "ppe_cloud.hpp"

using namespace mpsflow;
using namespace mpsflow::test;

namespace {

using Index = std::int32_t;

/// The blocks of a slab's rows and their pattern (off-diagonal columns global).
struct Built {
    PpeRows meta;
    PpeRowsScratch scratch;
    PpeBlocks<Index> blocks;
    PpeRows reference; ///< build_ppe_rows: global columns in one CSR

    explicit Built(const Slab& slab)
    {
        PpeBlocksResult result;
        EXPECT_EQ(build_ppe_blocks<Index>(slab.cloud.list, slab.cloud.roles, slab.first,
                                          slab.n_rows, slab.n_global, kC, {},
                                          PpeLayout::unknowns, nullptr, meta, scratch, blocks,
                                          result),
                  "");
        EXPECT_TRUE(result.in_blocks);
        EXPECT_EQ(build_ppe_rows(slab.cloud.list, slab.cloud.roles, slab.first, slab.n_rows,
                                 slab.n_global, kC, {}, reference),
                  "");
    }
    /// sparsify_blocks on these blocks (off-diagonal columns local into off_global if given).
    std::string sparsify(Real drop_below, PpeBlocks<Index>& p, PcSparsifyResult& result,
                         const Index* off_global = nullptr) const
    {
        return sparsify_blocks<Index>(pattern_of(meta, blocks, off_global),
                                      blocks.diag_value.data(), blocks.off_value.data(),
                                      drop_below, p, result);
    }
};

/// Row r of the sparsified blocks as global column -> value.
std::map<std::int64_t, Real> row_of(const PpeBlocks<Index>& p, std::int64_t first, std::size_t r)
{
    std::map<std::int64_t, Real> row;
    for (auto e = static_cast<std::size_t>(p.diag_offset[r]);
         e < static_cast<std::size_t>(p.diag_offset[r + 1]); ++e)
        row[first + p.diag_column[e]] += p.diag_value[e];
    for (auto e = static_cast<std::size_t>(p.off_offset[r]);
         e < static_cast<std::size_t>(p.off_offset[r + 1]); ++e)
        row[p.off_column[e]] += p.off_value[e];
    return row;
}

/// The threshold that drops the pairs farther apart than `radius` (the cloud's kernel).
Real drop_beyond(Real radius) { return kC * weight(radius); }

} // namespace

TEST(PcSparsify, KeepsStrongEntriesAndMovesWeakOnesOntoTheDiagonal)
{
    const Slab slab(12, 9, 4, 7, 11u);
    const Built b(slab);
    const Real drop = drop_beyond(1.6);
    PpeBlocks<Index> p;
    PcSparsifyResult result;
    ASSERT_EQ(b.sparsify(drop, p, result),
              "");
    std::int64_t kept = 0, dropped = 0;
    const PpeRows& a = b.reference;
    for (std::size_t r = 0; r < static_cast<std::size_t>(a.n_rows); ++r) {
        const std::int64_t self = a.first_row + static_cast<std::int64_t>(r);
        std::map<std::int64_t, Real> expected;
        Real moved = 0;
        for (auto e = static_cast<std::size_t>(a.offset[r]);
             e < static_cast<std::size_t>(a.offset[r + 1]); ++e) {
            const Real v = a.value[e];
            if (a.column[e] != self && std::abs(v) < drop) {
                moved += v;
                ++dropped;
            } else {
                expected[a.column[e]] = v;
            }
        }
        expected[self] += moved;
        kept += static_cast<std::int64_t>(expected.size());
        const auto got = row_of(p, a.first_row, r);
        ASSERT_EQ(got.size(), expected.size()) << "row " << self;
        for (const auto& [col, v] : expected) {
            ASSERT_EQ(got.count(col), 1u) << "row " << self << " column " << col;
            EXPECT_NEAR(got.at(col), v, 1e-13 * std::abs(v) + 1e-15)
                << "row " << self << " column " << col;
        }
    }
    EXPECT_GT(dropped, 0);  // the radius cuts pairs of this cloud
    EXPECT_GT(kept, a.n_rows);
    EXPECT_EQ(result.kept, kept);
    EXPECT_EQ(result.dropped, dropped);
    EXPECT_EQ(result.diagonal_kept, 0);
}

TEST(PcSparsify, KeepsRowSums)
{
    const Slab slab(12, 9, 3, 8, 5u);
    const Built b(slab);
    PpeBlocks<Index> p;
    PcSparsifyResult result;
    ASSERT_EQ(b.sparsify(drop_beyond(2.2), p, result),
              "");
    const PpeRows& a = b.reference;
    for (std::size_t r = 0; r < static_cast<std::size_t>(a.n_rows); ++r) {
        Real sum_a = 0, scale = 0, sum_p = 0;
        for (auto e = static_cast<std::size_t>(a.offset[r]);
             e < static_cast<std::size_t>(a.offset[r + 1]); ++e) {
            sum_a += a.value[e];
            scale += std::abs(a.value[e]);
        }
        for (const auto& [col, v] : row_of(p, a.first_row, r)) sum_p += v;
        EXPECT_NEAR(sum_p, sum_a, 1e-13 * scale) << "row " << r;
    }
}

TEST(PcSparsify, CompactedOffDiagonalColumnsGiveGlobalColumns)
{
    const Slab slab(12, 9, 4, 7, 23u);
    Built b(slab);
    PpeBlocks<Index> plain, compacted;
    PcSparsifyResult r1, r2;
    ASSERT_EQ(b.sparsify(drop_beyond(1.9), plain, r1),
              "");
    // What PETSc's MatAssemblyEnd does: local indices into the sorted distinct columns.
    const auto n_off = static_cast<std::size_t>(b.blocks.off_offset[b.meta.n_rows]);
    ASSERT_GT(n_off, 0u);
    std::vector<Index> colmap(b.blocks.off_column.begin(),
                              b.blocks.off_column.begin() + static_cast<std::ptrdiff_t>(n_off));
    std::sort(colmap.begin(), colmap.end());
    colmap.erase(std::unique(colmap.begin(), colmap.end()), colmap.end());
    for (std::size_t e = 0; e < n_off; ++e)
        b.blocks.off_column[e] = static_cast<Index>(
            std::lower_bound(colmap.begin(), colmap.end(), b.blocks.off_column[e]) -
            colmap.begin());
    ASSERT_EQ(b.sparsify(drop_beyond(1.9), compacted, r2, colmap.data()),
              "");
    const auto n = static_cast<std::size_t>(b.meta.n_rows);
    ASSERT_EQ(plain.off_offset[n], compacted.off_offset[n]);
    EXPECT_TRUE(std::equal(plain.off_column.begin(),
                           plain.off_column.begin() + plain.off_offset[n],
                           compacted.off_column.begin()));
    EXPECT_TRUE(std::equal(plain.diag_value.begin(),
                           plain.diag_value.begin() + plain.diag_offset[n],
                           compacted.diag_value.begin()));
    // The off-diagonal columns of every row stay increasing (PETSc's split arrays need it).
    for (std::size_t r = 0; r < n; ++r)
        for (auto e = compacted.off_offset[r] + 1; e < compacted.off_offset[r + 1]; ++e)
            EXPECT_LT(compacted.off_column[static_cast<std::size_t>(e - 1)],
                      compacted.off_column[static_cast<std::size_t>(e)]);
}

TEST(PcSparsify, OneRankMatrixStaysSymmetricPositiveDefinite)
{
    // Every particle owned: P as a dense matrix, then a Cholesky factorisation.
    const Cloud cloud(10, 8, 0, 3u);
    PpeRows meta;
    PpeRowsScratch scratch;
    PpeBlocks<Index> blocks, p;
    PpeBlocksResult built;
    ASSERT_EQ(build_ppe_blocks<Index>(cloud.list, cloud.roles, 0, cloud.n_unknowns,
                                      cloud.n_unknowns, kC, {}, PpeLayout::unknowns, nullptr,
                                      meta, scratch, blocks, built),
              "");
    PcSparsifyResult result;
    ASSERT_EQ(sparsify_blocks<Index>(pattern_of<Index>(meta, blocks, nullptr),
                                     blocks.diag_value.data(), blocks.off_value.data(),
                                     drop_beyond(1.5), p, result),
              "");
    EXPECT_GT(result.dropped, 0);
    const auto n = static_cast<std::size_t>(meta.n_rows);
    std::vector<Real> dense(n * n, 0.0);
    for (std::size_t r = 0; r < n; ++r) {
        EXPECT_EQ(p.off_offset[r + 1], 0);
        for (auto e = static_cast<std::size_t>(p.diag_offset[r]);
             e < static_cast<std::size_t>(p.diag_offset[r + 1]); ++e)
            dense[r * n + static_cast<std::size_t>(p.diag_column[e])] = p.diag_value[e];
    }
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < i; ++j)
            ASSERT_NEAR(dense[i * n + j], dense[j * n + i], 1e-14) << i << ", " << j;
    for (std::size_t k = 0; k < n; ++k) {   // in-place Cholesky: every pivot > 0
        for (std::size_t m = 0; m < k; ++m) dense[k * n + k] -= dense[k * n + m] * dense[k * n + m];
        ASSERT_GT(dense[k * n + k], 0.0) << "pivot " << k;
        dense[k * n + k] = std::sqrt(dense[k * n + k]);
        for (std::size_t i = k + 1; i < n; ++i) {
            for (std::size_t m = 0; m < k; ++m) dense[i * n + k] -= dense[i * n + m] * dense[k * n + m];
            dense[i * n + k] /= dense[k * n + k];
        }
    }
}

TEST(PcSparsify, ZeroThresholdCopiesTheMatrix)
{
    const Slab slab(10, 7, 3, 6, 9u);
    const Built b(slab);
    PpeBlocks<Index> p;
    PcSparsifyResult result;
    ASSERT_EQ(b.sparsify(0.0, p, result),
              "");
    const auto n = static_cast<std::size_t>(b.meta.n_rows);
    EXPECT_EQ(result.dropped, 0);
    EXPECT_TRUE(std::equal(b.blocks.diag_offset.begin(), b.blocks.diag_offset.end(),
                           p.diag_offset.begin()));
    EXPECT_TRUE(std::equal(b.blocks.diag_value.begin(),
                           b.blocks.diag_value.begin() + b.blocks.diag_offset[n],
                           p.diag_value.begin()));
    EXPECT_TRUE(std::equal(b.blocks.off_column.begin(),
                           b.blocks.off_column.begin() + b.blocks.off_offset[n],
                           p.off_column.begin()));
}

TEST(PcSparsify, SafetyNetAndMissingDiagonal)
{
    // Row 0: diagonal 1, one off-diagonal -1 (row sum 0): dropping it leaves 0 on the
    // diagonal, so the diagonal is kept. Row 1 has no diagonal entry: an error.
    const std::vector<Index> diag_offset = {0, 2, 3}, diag_column = {0, 1, 0};
    const std::vector<Real> diag_value = {1.0, -1.0, -1.0};
    const std::vector<Index> off_offset = {0, 0, 0}, off_column = {0};
    const std::vector<Real> off_value = {0.0};
    PpePattern<Index> a;
    a.n_rows = a.n_global = 2;
    a.diag_offset = diag_offset.data();
    a.diag_column = diag_column.data();
    a.off_offset = off_offset.data();
    a.off_column = off_column.data();
    PpeBlocks<Index> p;
    PcSparsifyResult result;
    const std::string error =
        sparsify_blocks<Index>(a, diag_value.data(), off_value.data(), 2.0, p, result);
    EXPECT_EQ(error, "row 1 has no diagonal entry");
    EXPECT_EQ(result.diagonal_kept, 1);
    EXPECT_EQ(p.diag_offset[1], 1);
    EXPECT_EQ(p.diag_value[0], 1.0);
}
