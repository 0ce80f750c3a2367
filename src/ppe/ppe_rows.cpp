// Building the owned rows of the PPE matrix (see ppe_rows.hpp for the formula): checks, row
// owners and column codes here; the rows themselves in ppe_rows_symmetric.cpp (the usual
// case) or ppe_rows_sorted.cpp (periodic images, or input that is not symmetric).
#include "mpsflow/ppe/ppe_rows.hpp"

#include <algorithm>
#include <cmath>

#include "mpsflow/core/vector_growth.hpp"

#include "mpsflow/ppe/pressure_solver.hpp" // kDirichlet, kExcluded
#include "ppe_rows_detail.hpp"

namespace mpsflow {

using namespace ppe_rows_detail;

namespace {

/// Check that the owned unknowns take exactly the rows [first_row, first_row + n_rows), each
/// once, and fill rows.owner / rows.role for `layout`; "" or an error message.
std::string map_owners(LocalIndex n_owned, const std::vector<std::int64_t>& roles,
                       std::int64_t first_row, std::int64_t n_rows, PpeLayout layout,
                       PpeRows& rows, PpeRowsScratch& s)
{
    std::vector<LocalIndex>& owner = rows.owner;
    owner.assign(static_cast<std::size_t>(n_rows), -1);
    std::int64_t count = 0;
    for (LocalIndex i = 0; i < n_owned; ++i) {
        const std::int64_t role = roles[static_cast<std::size_t>(i)];
        if (role < 0) continue;
        const std::int64_t r = role - first_row;
        if (r < 0 || r >= n_rows)
            return "owned particle " + std::to_string(i) + " has row " + std::to_string(role) +
                   " outside this rank's rows [" + std::to_string(first_row) + ", " +
                   std::to_string(first_row + n_rows) + ")";
        if (owner[static_cast<std::size_t>(r)] >= 0)
            return "row " + std::to_string(role) + " is taken by owned particles " +
                   std::to_string(owner[static_cast<std::size_t>(r)]) + " and " +
                   std::to_string(i);
        owner[static_cast<std::size_t>(r)] = i;
        ++count;
    }
    if (count != n_rows)
        return std::to_string(count) + " owned particles have a row, but n_rows_local is " +
               std::to_string(n_rows);
    if (layout == PpeLayout::unknowns) {
        rows.role.resize(owner.size());
        for (std::size_t r = 0; r < owner.size(); ++r)
            rows.role[r] = first_row + static_cast<std::int64_t>(r);
        return "";
    }
    // Particles layout: a row for every owned unknown or Dirichlet particle, in order.
    s.row_of_role.resize(static_cast<std::size_t>(n_rows));
    owner.clear();
    rows.role.clear();
    for (LocalIndex i = 0; i < n_owned; ++i) {
        const std::int64_t role = roles[static_cast<std::size_t>(i)];
        if (role < 0 && role != kDirichlet) continue;
        if (role >= 0) s.row_of_role[static_cast<std::size_t>(role)] =
            static_cast<std::int32_t>(owner.size());
        owner.push_back(i);
        rows.role.push_back(role);
    }
    return "";
}

/// Particles layout: the column code of every particle is the row of its unknown.
Columns make_particle_codes(const std::vector<std::int64_t>& roles, LocalIndex n_owned,
                            std::int64_t n_unknowns, PpeRowsScratch& s)
{
    Columns out;
    s.ghost_columns.clear();
    s.code.resize(roles.size());
    for (std::size_t j = 0; j < roles.size(); ++j) {
        const std::int64_t role = roles[j];
        s.code[j] = role >= 0 && role < n_unknowns ? s.row_of_role[static_cast<std::size_t>(role)]
                    : role == kDirichlet || role == kDirichletNoRow ? kCodeDirichlet
                    : role == kExcluded            ? kCodeExcluded
                                                   : kCodeInvalid;
        out.shared = out.shared || (role >= 0 && j >= static_cast<std::size_t>(n_owned));
    }
    return out;
}

/// Compact column code of every particle; collects the ghost columns (global columns outside
/// [first, first + n_rows) held by ghost particles).
Columns make_codes(const std::vector<std::int64_t>& roles, LocalIndex n_owned,
                   std::int64_t first, std::int64_t n_rows, std::int64_t n_global,
                   PpeRowsScratch& s)
{
    Columns out;
    const std::int64_t last = first + n_rows;
    s.ghost_columns.clear();
    for (std::size_t j = 0; j < roles.size(); ++j) {
        const std::int64_t role = roles[j];
        if (role >= 0 && role < n_global && (role < first || role >= last))
            s.ghost_columns.push_back(role);
        else if (role >= first && role < last && j >= static_cast<std::size_t>(n_owned))
            out.shared = true; // a ghost image of an owned unknown
    }
    std::sort(s.ghost_columns.begin(), s.ghost_columns.end());
    const std::size_t n_ghost_particles = s.ghost_columns.size();
    s.ghost_columns.erase(std::unique(s.ghost_columns.begin(), s.ghost_columns.end()),
                          s.ghost_columns.end());
    out.shared = out.shared || s.ghost_columns.size() != n_ghost_particles;
    const auto below = static_cast<std::int32_t>(
        std::lower_bound(s.ghost_columns.begin(), s.ghost_columns.end(), first) -
        s.ghost_columns.begin());
    out.below = below;
    s.code.resize(roles.size());
    for (std::size_t j = 0; j < roles.size(); ++j) {
        const std::int64_t role = roles[j];
        std::int32_t code = kCodeInvalid;
        if (role >= first && role < last) {
            code = below + static_cast<std::int32_t>(role - first);
        } else if (role >= 0 && role < n_global) {
            const auto g = static_cast<std::int32_t>(
                std::lower_bound(s.ghost_columns.begin(), s.ghost_columns.end(), role) -
                s.ghost_columns.begin());
            code = g < below ? g : g + static_cast<std::int32_t>(n_rows);
        } else if (role == kDirichlet || role == kDirichletNoRow) {
            code = kCodeDirichlet;
        } else if (role == kExcluded) {
            code = kCodeExcluded;
        }
        s.code[j] = code;
    }
    return out;
}

/// The checks, rows.owner / rows.role / sizes and the column codes shared by both outputs.
/// "" or an error message.
std::string prepare(const NeighborList& list, const std::vector<std::int64_t>& roles,
                    std::int64_t first_row, std::int64_t n_rows, std::int64_t n_global,
                    Real lap_coefficient, const std::vector<Real>& diag_extra, PpeLayout layout,
                    PpeRows& rows, PpeRowsScratch& scratch, Columns& columns)
{
    const LocalIndex n_owned = list.n_rows();
    if (roles.size() < static_cast<std::size_t>(n_owned))
        return "roles has " + std::to_string(roles.size()) + " entries for " +
               std::to_string(n_owned) + " owned particles";
    if (!diag_extra.empty() && diag_extra.size() != static_cast<std::size_t>(n_owned))
        return "diag_extra has " + std::to_string(diag_extra.size()) + " entries for " +
               std::to_string(n_owned) + " owned particles";
    if (list.w_lap.size() != static_cast<std::size_t>(list.n_pairs()) ||
        list.index.size() != static_cast<std::size_t>(list.n_pairs()))
        return "neighbour list has no w_lap for every pair (compute the weights first)";
    if (!(lap_coefficient > 0) || !std::isfinite(lap_coefficient))
        return "Laplacian coefficient " + std::to_string(lap_coefficient) + " is not > 0";

    const bool particles = layout == PpeLayout::particles;
    if (particles && (first_row != 0 || n_rows != n_global))
        return "the particles layout needs every unknown on this rank (rows [" +
               std::to_string(first_row) + ", " + std::to_string(first_row + n_rows) +
               ") of " + std::to_string(n_global) + ")";

    rows.n_isolated = 0;
    if (std::string error =
            map_owners(n_owned, roles, first_row, n_rows, layout, rows, scratch);
        !error.empty())
        return error;
    rows.first_row = particles ? 0 : first_row;
    rows.n_rows = particles ? static_cast<std::int64_t>(rows.owner.size()) : n_rows;
    rows.n_global = particles ? rows.n_rows : n_global;
    columns = particles ? make_particle_codes(roles, n_owned, n_global, scratch)
                        : make_codes(roles, n_owned, first_row, n_rows, n_global, scratch);
    return "";
}

/// rows.column / rows.value from the symmetric path's blocks: per row the off-block entries
/// below the own block, the block (local columns made global), the off-block entries above.
void merge_blocks(const PpeBlocks<std::int64_t>& b, const PpeRowsScratch& s, PpeRows& rows)
{
    const auto n = static_cast<std::size_t>(rows.n_rows);
    resize_for_overwrite(rows.column, static_cast<std::size_t>(rows.offset[n]));
    resize_for_overwrite(rows.value, static_cast<std::size_t>(rows.offset[n]));
    for (std::size_t r = 0; r < n; ++r) {
        auto out = static_cast<std::size_t>(rows.offset[r]);
        const auto off_begin = static_cast<std::size_t>(b.off_offset[r]);
        const auto off_split = off_begin + static_cast<std::size_t>(s.n_below[r]);
        const auto off_end = static_cast<std::size_t>(b.off_offset[r + 1]);
        auto copy_off = [&](std::size_t from, std::size_t to) {
            for (std::size_t e = from; e < to; ++e) {
                rows.column[out] = b.off_column[e];
                rows.value[out++] = b.off_value[e];
            }
        };
        copy_off(off_begin, off_split);
        for (auto e = static_cast<std::size_t>(b.diag_offset[r]);
             e < static_cast<std::size_t>(b.diag_offset[r + 1]); ++e) {
            rows.column[out] = rows.first_row + b.diag_column[e];
            rows.value[out++] = b.diag_value[e];
        }
        copy_off(off_split, off_end);
    }
}

} // namespace

std::string build_ppe_rows(const NeighborList& list, const std::vector<std::int64_t>& roles,
                           std::int64_t first_row, std::int64_t n_rows, std::int64_t n_global,
                           Real lap_coefficient, const std::vector<Real>& diag_extra,
                           PpeRows& rows)
{
    PpeRowsScratch scratch;
    return build_ppe_rows(list, roles, first_row, n_rows, n_global, lap_coefficient, diag_extra,
                          rows, scratch, PpeLayout::unknowns);
}

std::string build_ppe_rows(const NeighborList& list, const std::vector<std::int64_t>& roles,
                           std::int64_t first_row, std::int64_t n_rows, std::int64_t n_global,
                           Real lap_coefficient, const std::vector<Real>& diag_extra,
                           PpeRows& rows, PpeRowsScratch& scratch, PpeLayout layout)
{
    PpeBlocksResult result;
    std::string error =
        build_ppe_blocks<std::int64_t>(list, roles, first_row, n_rows, n_global, lap_coefficient,
                                       diag_extra, layout, nullptr, rows, scratch,
                                       scratch.blocks, result);
    if (error.empty() && result.in_blocks) merge_blocks(scratch.blocks, scratch, rows);
    return error;
}

template <class Index>
std::string build_ppe_blocks(const NeighborList& list, const std::vector<std::int64_t>& roles,
                             std::int64_t first_row, std::int64_t n_rows,
                             std::int64_t n_global, Real lap_coefficient,
                             const std::vector<Real>& diag_extra, PpeLayout layout,
                             const PpePattern<Index>* reference, PpeRows& rows,
                             PpeRowsScratch& scratch, PpeBlocks<Index>& blocks,
                             PpeBlocksResult& result)
{
    result = PpeBlocksResult{};
    Columns columns;
    scratch.symmetric_path = false;
    if (std::string error = prepare(list, roles, first_row, n_rows, n_global, lap_coefficient,
                                    diag_extra, layout, rows, scratch, columns);
        !error.empty())
        return error;
    const RowScan scan{list, roles, diag_extra, scratch.code.data(), scratch.code.size(),
                       lap_coefficient};
    if (!columns.shared) {
        std::string error;
        if (build_blocks_symmetric<Index>(scan, columns, rows, scratch, blocks, reference,
                                          result.same_pattern, error)) {
            if (!error.empty()) return error;
            result.in_blocks = true;
            scratch.symmetric_path = true;
            std::vector<std::int64_t>().swap(rows.column); // left from a sorted build
            std::vector<Real>().swap(rows.value);
            return "";
        }
        result.blocks_touched = true;
        rows.n_isolated = 0; // not symmetric after all: start again, sorting
    }
    return build_rows_sorted(scan, columns, rows, scratch);
}

template std::string build_ppe_blocks<std::int32_t>(
    const NeighborList&, const std::vector<std::int64_t>&, std::int64_t, std::int64_t,
    std::int64_t, Real, const std::vector<Real>&, PpeLayout, const PpePattern<std::int32_t>*,
    PpeRows&, PpeRowsScratch&, PpeBlocks<std::int32_t>&, PpeBlocksResult&);
template std::string build_ppe_blocks<std::int64_t>(
    const NeighborList&, const std::vector<std::int64_t>&, std::int64_t, std::int64_t,
    std::int64_t, Real, const std::vector<Real>&, PpeLayout, const PpePattern<std::int64_t>*,
    PpeRows&, PpeRowsScratch&, PpeBlocks<std::int64_t>&, PpeBlocksResult&);

} // namespace mpsflow
