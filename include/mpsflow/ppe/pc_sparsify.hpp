#pragma once
// A sparser matrix to build the preconditioner from (issue 6): the PPE matrix A with its weak
// off-diagonal entries dropped. CG still iterates on A, to A's tolerance; only BoomerAMG sees
// the sparser matrix P, whose set-up and V-cycle cost scale with its entries.
//
// An off-diagonal entry a_ij with |a_ij| < drop_below is removed and added to the diagonal
// (p_ii = a_ii + sum of the dropped a_ij of row i), so P keeps A's row sums: A minus the
// dropped pairs' positive semi-definite parts c w_ij (e_i - e_j)(e_i - e_j)^T. P is therefore
// symmetric when A is, and positive definite as long as every group of unknowns that the kept
// entries connect still touches a Dirichlet neighbour, which holds for a drop radius at or
// above the free-surface test's (an unknown has a full neighbourhood there). A row whose
// diagonal would fall below 1e-12 of a_ii keeps a_ii (a safety net, counted).
//
// For the MPS Laplacian a_ij = -c w_lap(r_ij), with w_lap decreasing in r, so dropping
// |a_ij| < c w_lap(r_pc) removes the pairs farther apart than r_pc (solver.pc_radius).
// Plain C++ (no PETSc).
#include <cmath>
#include <cstdint>
#include <string>

#include "mpsflow/core/vector_growth.hpp"
#include "mpsflow/ppe/ppe_rows.hpp"

namespace mpsflow {

/// What sparsify_blocks did.
struct PcSparsifyResult {
    std::int64_t kept = 0;          ///< entries of P (diagonals included)
    std::int64_t dropped = 0;       ///< off-diagonal entries of A left out
    std::int64_t diagonal_kept = 0; ///< rows whose diagonal hit the safety net
};

/// P from A, given as its pattern (off-diagonal columns local into `a.off_global`, or global
/// if `a.off_global` is null) and its values. `p` gets global off-diagonal columns, ready for
/// MatCreateMPIAIJWithSplitArrays. Every row of A's diagonal block must hold its diagonal
/// entry (local column == row); returns "" or a description of the first row without one.
template <class Index>
std::string sparsify_blocks(const PpePattern<Index>& a, const Real* diag_value,
                            const Real* off_value, Real drop_below, PpeBlocks<Index>& p,
                            PcSparsifyResult& result)
{
    const auto n = static_cast<std::size_t>(a.n_rows);
    // Counted first, so that P's arrays hold its own entries and no more (memory, issue 6).
    std::size_t n_diag = 0, n_off = 0;
    for (std::size_t r = 0; r < n; ++r) {
        for (auto e = static_cast<std::size_t>(a.diag_offset[r]);
             e < static_cast<std::size_t>(a.diag_offset[r + 1]); ++e)
            n_diag += static_cast<std::size_t>(a.diag_column[e]) == r ||
                      !(std::abs(diag_value[e]) < drop_below);
        for (auto e = static_cast<std::size_t>(a.off_offset[r]);
             e < static_cast<std::size_t>(a.off_offset[r + 1]); ++e)
            n_off += !(std::abs(off_value[e]) < drop_below);
    }
    resize_for_overwrite(p.diag_offset, n + 1);
    resize_for_overwrite(p.off_offset, n + 1);
    // At least one entry each, so that data() is never null for PETSc.
    resize_for_overwrite(p.diag_column, n_diag > 0 ? n_diag : 1);
    resize_for_overwrite(p.diag_value, n_diag > 0 ? n_diag : 1);
    resize_for_overwrite(p.off_column, n_off > 0 ? n_off : 1);
    resize_for_overwrite(p.off_value, n_off > 0 ? n_off : 1);
    result = PcSparsifyResult{};
    Index d_out = 0, o_out = 0;
    p.diag_offset[0] = p.off_offset[0] = 0;
    for (std::size_t r = 0; r < n; ++r) {
        Real dropped_sum = 0;
        std::int64_t diagonal_at = -1;
        for (auto e = static_cast<std::size_t>(a.diag_offset[r]);
             e < static_cast<std::size_t>(a.diag_offset[r + 1]); ++e) {
            const Real v = diag_value[e];
            if (static_cast<std::size_t>(a.diag_column[e]) == r) {
                diagonal_at = d_out;
            } else if (std::abs(v) < drop_below) {
                dropped_sum += v;
                ++result.dropped;
                continue;
            }
            p.diag_column[static_cast<std::size_t>(d_out)] = a.diag_column[e];
            p.diag_value[static_cast<std::size_t>(d_out++)] = v;
        }
        for (auto e = static_cast<std::size_t>(a.off_offset[r]);
             e < static_cast<std::size_t>(a.off_offset[r + 1]); ++e) {
            const Real v = off_value[e];
            if (std::abs(v) < drop_below) {
                dropped_sum += v;
                ++result.dropped;
                continue;
            }
            const Index col = a.off_global ? a.off_global[a.off_column[e]] : a.off_column[e];
            p.off_column[static_cast<std::size_t>(o_out)] = col;
            p.off_value[static_cast<std::size_t>(o_out++)] = v;
        }
        if (diagonal_at < 0)
            return "row " + std::to_string(a.first_row + static_cast<std::int64_t>(r)) +
                   " has no diagonal entry";
        Real& diagonal = p.diag_value[static_cast<std::size_t>(diagonal_at)];
        const Real full = diagonal;
        diagonal += dropped_sum;
        if (!(diagonal > 1e-12 * std::abs(full))) {
            diagonal = full;
            ++result.diagonal_kept;
        }
        p.diag_offset[r + 1] = d_out;
        p.off_offset[r + 1] = o_out;
    }
    result.kept = static_cast<std::int64_t>(d_out) + static_cast<std::int64_t>(o_out);
    return "";
}

} // namespace mpsflow
