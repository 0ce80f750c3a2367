#pragma once
// Internal to build_ppe_rows (src/ppe/ppe_rows*.cpp): column codes and the per-row scan shared
// by the two ways of ordering the columns (ppe_rows_symmetric.cpp, ppe_rows_sorted.cpp).
#include <cstdint>
#include <string>
#include <vector>

#include "mpsflow/ppe/ppe_rows.hpp"
#include "mpsflow/ppe/pressure_solver.hpp" // kDirichlet

namespace mpsflow::ppe_rows_detail {

// Codes of particles without a column (compact columns are >= 0).
constexpr std::int32_t kCodeDirichlet = -1;
constexpr std::int32_t kCodeExcluded = -2;
constexpr std::int32_t kCodeInvalid = -3;

/// Grow `v` to at least n elements; never shrinks, so a warm buffer is not re-initialised.
template <class T>
void ensure_size(std::vector<T>& v, std::size_t n)
{
    if (v.size() < n) v.resize(n);
}

/// How the compact columns (scratch.code) are laid out: ghost columns below this rank's
/// block [0, below), the block [below, below + n_rows), ghost columns above.
struct Columns {
    std::int32_t below = 0;
    bool shared = false; ///< some column is held by two particles (periodic images)

    /// The global column of compact column `col`.
    std::int64_t global(std::size_t col, const PpeRows& rows,
                        const std::vector<std::int64_t>& ghost_columns) const
    {
        const auto b = static_cast<std::size_t>(below);
        const auto n = static_cast<std::size_t>(rows.n_rows);
        if (col >= b && col < b + n) return rows.first_row + static_cast<std::int64_t>(col - b);
        return ghost_columns[col < b ? col : col - n];
    }
};

/// What a row scan needs.
struct RowScan {
    const NeighborList& list;
    const std::vector<std::int64_t>& roles;
    const std::vector<Real>& diag_extra;
    const std::int32_t* code;
    std::size_t n_codes;
    Real c;
};

/// Scan the neighbours of row r (particle rows.owner[r], compact column `own`): checks them,
/// calls emit(column, value) for every off-diagonal entry (unknown neighbours, in neighbour
/// order, duplicates kept) and sets `diagonal`. Counts rows.n_isolated. "" or an error.
template <class Emit>
std::string scan_row(const RowScan& scan, PpeRows& rows, std::size_t r, std::int32_t own,
                     Real& diagonal, Emit&& emit)
{
    const auto i = static_cast<std::size_t>(rows.owner[r]);
    // Particles layout: a Dirichlet particle's row is diagonal only.
    const bool diagonal_only = rows.role[r] == kDirichlet;
    const NeighborList& list = scan.list;
    Real weight_sum = 0;
    bool coupled = false;
    const auto end = static_cast<std::size_t>(list.offset[i + 1]);
    for (auto p = static_cast<std::size_t>(list.offset[i]); p < end; ++p) {
        const LocalIndex j = list.index[p];
        if (j < 0 || static_cast<std::size_t>(j) >= scan.n_codes)
            return "neighbour " + std::to_string(j) + " of particle " + std::to_string(i) +
                   " has no role (roles has " + std::to_string(scan.roles.size()) + " entries)";
        const std::int32_t cj = scan.code[j];
        const Real w = list.w_lap[p];
        if (cj == kCodeExcluded || w == 0) continue;
        if (cj == kCodeInvalid)
            return "particle " + std::to_string(j) + " has invalid role " +
                   std::to_string(scan.roles[static_cast<std::size_t>(j)]);
        if (cj == own) continue; // periodic image of i itself: w (P_i - P_i) = 0
        coupled = true;
        weight_sum += w;
        if (cj >= 0 && !diagonal_only) emit(cj, -scan.c * w);
    }
    const Real extra = scan.diag_extra.empty() ? 0.0 : scan.diag_extra[i];
    if (coupled && !(extra >= 0))
        return "diag_extra of particle " + std::to_string(i) + " is " + std::to_string(extra) +
               " (must be >= 0)";
    if (!coupled && !diagonal_only) ++rows.n_isolated;
    diagonal = coupled ? scan.c * weight_sum + extra : 1.0;
    return "";
}

/// Rows with increasing columns by transposing the block part, which equals the block part
/// itself when the pattern and the weights are symmetric (w_lap of (i, j) equal to that of
/// (j, i), as NeighborList + compute_weights give), written as PETSc's two blocks into `out`
/// (rows gets the rest: offset, n_diagonal, n_off_diagonal). `same` tells whether the pattern
/// equals `ref`'s (null: false); `ref` may alias `out` (ppe_rows.hpp, PpePattern). Returns
/// false, with `out` unspecified, if the input turns out not to be symmetric (the caller
/// then orders the rows by sorting); `error` is set (and true returned) on invalid input.
template <class Index>
bool build_blocks_symmetric(const RowScan& scan, const Columns& columns, PpeRows& rows,
                            PpeRowsScratch& s, PpeBlocks<Index>& out,
                            const PpePattern<Index>* ref, bool& same, std::string& error);

/// Rows with increasing columns by two stable counting sorts (any input). "" or an error.
std::string build_rows_sorted(const RowScan& scan, const Columns& columns, PpeRows& rows,
                              PpeRowsScratch& s);

} // namespace mpsflow::ppe_rows_detail
