#pragma once
// The rows of the pressure Poisson matrix owned by one rank: in CSR form with global columns
// (build_ppe_rows, which tests inspect directly), or as PETSc's two CSR blocks written in place
// of the current matrix's (build_ppe_blocks, what pressure_solver uses). Plain C++ (no PETSc).
//
// For local row r (global row first_row + r) of owned particle i = owner[r]:
//     A_ii = c * sum_{j unknown or Dirichlet} w_lap_ij + k_i,     A_ij = -c * w_lap_ij
// (see pressure_solver.hpp). Neighbours with w_lap_ij == 0 (outside r_e,lap but inside the
// list radius) and neighbours with role kExcluded contribute nothing. A neighbour whose role
// equals row i's own (a periodic image of i) contributes nothing either: w (P_i - P_i) = 0.
// Two neighbours with the same role (images of one particle) are merged into one column.
// A row with no contributing neighbour at all gets the diagonal 1 and no off-diagonal entry
// (its k_i is then ignored), so the matrix stays non-singular.
//
// Two layouts. PpeLayout::unknowns (the default): one row per unknown (roles[i] >= 0), row
// index = role. PpeLayout::particles, for one rank holding every unknown: one row per owned
// particle with roles[i] >= 0 or == kDirichlet (not kDirichletNoRow), in particle order, so a
// particle keeps its row
// while it switches between unknown and Dirichlet (this lets a preconditioner built for an
// earlier step stay meaningful). A Dirichlet particle's row is diagonal only, with the
// diagonal it would have as an unknown (so a preconditioner sees the right scale when it
// switches; 1 without contributing neighbours); its right-hand side is 0, so its value solves
// to 0, and its column appears in no other row: the matrix is the unknowns-layout matrix with
// diagonal rows interleaved, symmetric, with the same solution for the unknowns.
#include <cstdint>
#include <string>
#include <vector>

#include "mpsflow/core/types.hpp"
#include "mpsflow/neighbor/neighbor_list.hpp"

namespace mpsflow {

enum class PpeLayout { unknowns, particles };

struct PpeRows {
    std::int64_t first_row = 0;          ///< global index of local row 0
    std::int64_t n_rows = 0;             ///< rows owned by this rank
    std::int64_t n_global = 0;           ///< rows over all ranks
    std::vector<LocalIndex> owner;       ///< owned particle of each local row
    std::vector<std::int64_t> role;      ///< roles[owner[r]] at the build (kDirichlet: a
                                         ///< diagonal-only row, particles layout)
    std::vector<std::int64_t> offset;    ///< n_rows + 1 entries into column / value
    std::vector<std::int64_t> column;    ///< global columns, strictly increasing per row
    std::vector<Real> value;
    /// Per row: columns inside this rank's rows [first_row, first_row + n_rows) (PETSc's
    /// diagonal block) and outside them (the off-diagonal block).
    std::vector<std::int32_t> n_diagonal;
    std::vector<std::int32_t> n_off_diagonal;
    std::int64_t n_isolated = 0;         ///< rows that got the fallback diagonal 1
};

/// The same rows as PETSc's two CSR blocks (MatCreateMPIAIJWithSplitArrays): the diagonal
/// block (columns in [first_row, first_row + n_rows), stored as local columns) and the
/// off-diagonal block (global columns); the columns of every row increasing in both. `Index`
/// is PETSc's PetscInt (std::int32_t or std::int64_t).
template <class Index>
struct PpeBlocks {
    std::vector<Index> diag_offset, diag_column, off_offset, off_column;
    std::vector<Real> diag_value, off_value;
};

/// The pattern of an existing matrix that a new build is compared with. `off_column` holds
/// local indices into `off_global` (PETSc's compacted off-diagonal block and its colmap).
/// The arrays may be the very arrays being written (a matrix that uses its blocks in place):
/// every entry is compared before it is overwritten.
template <class Index>
struct PpePattern {
    std::int64_t first_row = 0, n_rows = 0, n_global = 0;
    const Index* diag_offset = nullptr;
    const Index* diag_column = nullptr;
    const Index* off_offset = nullptr;
    const Index* off_column = nullptr;
    const Index* off_global = nullptr;
};

/// Work space of build_ppe_rows, kept between calls so that a warm build does not allocate.
/// Its contents between calls are unspecified, except `symmetric_path`.
struct PpeRowsScratch {
    bool symmetric_path = false; ///< the last successful build took the symmetric path
    std::vector<std::int32_t> code;          ///< per particle: compact column or a role code
    std::vector<std::int64_t> ghost_columns; ///< sorted global columns outside the own block
    std::vector<std::int64_t> row_offset;    ///< unsorted rows (with duplicate columns)
    std::vector<std::int32_t> row_column;
    std::vector<Real> row_value;
    std::vector<std::int64_t> column_offset; ///< the same entries grouped by column
    std::vector<std::int32_t> column_row;
    std::vector<Real> column_value;
    std::vector<std::int64_t> cursor;
    std::vector<std::int32_t> row_of_role;   ///< particles layout: matrix row of each unknown
    std::vector<Real> diagonal, checksum;    ///< per row (symmetric path)
    std::vector<std::int32_t> n_below;       ///< off-block entries below the block, per row
    std::vector<std::int64_t> off_offset, off_column; ///< the off-block entries of the rows
    std::vector<Real> off_value;
    PpeBlocks<std::int64_t> blocks;          ///< build_ppe_rows: the symmetric path's output
};

/// Fill `rows` for the owned particles [0, list.n_rows()). `roles` covers owned and ghost
/// particles (ghost roles forwarded by the caller); owned particles with roles[i] >= 0 must
/// take exactly the global rows [first_row, first_row + n_rows), each once. `diag_extra` is
/// empty or has one entry (>= 0) per owned particle. `lap_coefficient` is c > 0.
/// Local only (no communication). Returns "" on success, otherwise a description of the
/// first inconsistency found (rows is then unspecified).
std::string build_ppe_rows(const NeighborList& list, const std::vector<std::int64_t>& roles,
                           std::int64_t first_row, std::int64_t n_rows, std::int64_t n_global,
                           Real lap_coefficient, const std::vector<Real>& diag_extra,
                           PpeRows& rows);
/// The same, with caller-owned work space (reuse it across calls to avoid allocations). Cost
/// O(n_total + pairs of the owned rows + ghost columns log ghost columns), no per-row sort:
/// the block part of a symmetric matrix is its own transpose, so the columns of each row come
/// out ordered by scattering every row into the rows of its neighbours (verified on the way;
/// input that is not symmetric, or periodic images, take two stable counting sorts instead).
/// With PpeLayout::particles, first_row, n_rows and n_global still describe the unknowns
/// (roles); they must be 0, n and n (this rank holds every unknown, and every column is a
/// particle of this rank or a periodic image of one), otherwise an error is returned. The
/// rows then number the owned particles with a role >= 0 or kDirichlet (rows.n_rows =
/// rows.n_global = their count, rows.first_row = 0).
std::string build_ppe_rows(const NeighborList& list, const std::vector<std::int64_t>& roles,
                           std::int64_t first_row, std::int64_t n_rows, std::int64_t n_global,
                           Real lap_coefficient, const std::vector<Real>& diag_extra,
                           PpeRows& rows, PpeRowsScratch& scratch,
                           PpeLayout layout = PpeLayout::unknowns);

/// What build_ppe_blocks did.
struct PpeBlocksResult {
    /// The rows are in `blocks` (the symmetric path); otherwise they are in rows.column and
    /// rows.value (the sorted path: periodic images, input that is not symmetric), and
    /// `blocks` is unspecified.
    bool in_blocks = false;
    /// in_blocks, and the pattern (sizes, first row, every row's columns) equals the
    /// reference's. If the blocks are the reference's own arrays and this is false, they no
    /// longer hold the reference's pattern.
    bool same_pattern = false;
    /// The symmetric path wrote into `blocks` before it found the input not symmetric (so an
    /// aliased reference no longer holds its pattern); false when in_blocks.
    bool blocks_touched = false;
};

/// build_ppe_rows writing PETSc's blocks directly (no rows.column / rows.value: one copy of
/// the matrix fewer, issue 6), comparing the pattern with `reference` (null: none) on the
/// way. rows gets everything else (owner, role, offset, n_diagonal, n_off_diagonal,
/// n_isolated, sizes). Arrays of `blocks` are reallocated only when they must grow, which
/// they need not while the pattern equals the reference's. "" or an error (rows and blocks
/// are then unspecified).
template <class Index>
std::string build_ppe_blocks(const NeighborList& list, const std::vector<std::int64_t>& roles,
                             std::int64_t first_row, std::int64_t n_rows,
                             std::int64_t n_global, Real lap_coefficient,
                             const std::vector<Real>& diag_extra, PpeLayout layout,
                             const PpePattern<Index>* reference, PpeRows& rows,
                             PpeRowsScratch& scratch, PpeBlocks<Index>& blocks,
                             PpeBlocksResult& result);

/// The off-diagonal block's global columns, after a build_ppe_blocks that kept an aliased
/// reference's compacted ones (same_pattern) when a new matrix must be made all the same
/// (another rank's pattern changed). Valid until the next build with `scratch`.
template <class Index>
void write_global_off_columns(const PpeRowsScratch& scratch, PpeBlocks<Index>& blocks)
{
    for (std::size_t e = 0; e < scratch.off_column.size(); ++e)
        blocks.off_column[e] = static_cast<Index>(scratch.off_column[e]);
}

} // namespace mpsflow
