// PressureSolver::assemble: owned rows with global columns into an MPIAIJ matrix that uses
// the solver's own CSR arrays (MatCreateMPIAIJWithSplitArrays: no MatSetValues, no copy, no
// preallocation pass). The rows are written straight into those arrays (build_ppe_blocks),
// compared on the way with the current matrix's pattern, which lives in the same arrays:
// while the pattern stays the same only the values change, in place. A new pattern makes a
// new matrix; unless a kept preconditioner needs the old matrix (pc_refresh > 1), the old
// matrix and the KSP's hold on it (hypre's copy of it) are released first, so that one copy
// of the matrix exists besides hypre's (memory, issue 6). Periodic images take the sorted
// path, which builds PpeRows' own arrays and splits them.
#include "mpsflow/ppe/pressure_solver_impl.hpp"

#include <algorithm>
#include <limits>

#include "mpsflow/core/error.hpp"
#include "mpsflow/core/vector_growth.hpp"

namespace mpsflow {

namespace {

/// Split `rows` into PETSc's diagonal block (local columns) and off-diagonal block (global
/// columns), both CSR. The columns of each row stay increasing in both blocks.
void split_rows(const PpeRows& rows, SplitArrays& a)
{
    const auto n = static_cast<std::size_t>(rows.n_rows);
    std::size_t n_diag = 0, n_off = 0;
    for (std::size_t r = 0; r < n; ++r) {
        n_diag += static_cast<std::size_t>(rows.n_diagonal[r]);
        n_off += static_cast<std::size_t>(rows.n_off_diagonal[r]);
    }
    // At least one element each, so that data() is never null for PETSc.
    a.diag_offset.resize(n + 1);
    a.off_offset.resize(n + 1);
    resize_for_overwrite(a.diag_column, std::max<std::size_t>(n_diag, 1));
    resize_for_overwrite(a.diag_value, std::max<std::size_t>(n_diag, 1));
    resize_for_overwrite(a.off_column, std::max<std::size_t>(n_off, 1));
    resize_for_overwrite(a.off_value, std::max<std::size_t>(n_off, 1));
    const std::int64_t first = rows.first_row, last = rows.first_row + rows.n_rows;
    PetscInt d = 0, o = 0;
    a.diag_offset[0] = a.off_offset[0] = 0;
    for (std::size_t r = 0; r < n; ++r) {
        for (auto e = static_cast<std::size_t>(rows.offset[r]);
             e < static_cast<std::size_t>(rows.offset[r + 1]); ++e) {
            const std::int64_t col = rows.column[e];
            if (col >= first && col < last) {
                a.diag_column[static_cast<std::size_t>(d)] = static_cast<PetscInt>(col - first);
                a.diag_value[static_cast<std::size_t>(d++)] = rows.value[e];
            } else {
                a.off_column[static_cast<std::size_t>(o)] = static_cast<PetscInt>(col);
                a.off_value[static_cast<std::size_t>(o++)] = rows.value[e];
            }
        }
        a.diag_offset[r + 1] = d;
        a.off_offset[r + 1] = o;
    }
}

/// Copy the values of `rows` into the blocks' value arrays (pattern unchanged).
void split_values(const PpeRows& rows, PetscScalar* diag, PetscScalar* off)
{
    const std::int64_t first = rows.first_row, last = rows.first_row + rows.n_rows;
    std::size_t d = 0, o = 0;
    for (std::size_t e = 0; e < rows.column.size(); ++e) {
        if (rows.column[e] >= first && rows.column[e] < last) diag[d++] = rows.value[e];
        else off[o++] = rows.value[e];
    }
}

/// This rank's first row and the global row count, from every rank's count.
struct RowRange {
    std::int64_t first = 0, total = 0;
    int n_ranks = 1, rank = 0;
};

RowRange row_range(MPI_Comm comm, std::int64_t n_rows_local)
{
    RowRange range;
    MPI_Comm_size(comm, &range.n_ranks);
    MPI_Comm_rank(comm, &range.rank);
    std::vector<std::int64_t> counts(static_cast<std::size_t>(range.n_ranks));
    MPI_Allgather(&n_rows_local, 1, MPI_INT64_T, counts.data(), 1, MPI_INT64_T, comm);
    for (int q = 0; q < range.n_ranks; ++q) {
        require(counts[static_cast<std::size_t>(q)] >= 0,
                "PressureSolver::assemble: negative row count on rank " + std::to_string(q));
        if (q < range.rank) range.first += counts[static_cast<std::size_t>(q)];
        range.total += counts[static_cast<std::size_t>(q)];
    }
    require(range.total <= std::numeric_limits<PetscInt>::max(),
            "PressureSolver::assemble: " + std::to_string(range.total) +
                " rows exceed PETSc's index range (build PETSc with 64-bit indices)");
    return range;
}

} // namespace

PetscErrorCode create_split_matrix(MPI_Comm comm, PetscInt n, PetscInt n_global, SplitArrays& a,
                                   const char* prefix, Mat* out)
{
    PetscFunctionBeginUser;
    PetscCall(MatCreateMPIAIJWithSplitArrays(comm, n, n, n_global, n_global, a.diag_offset.data(),
                                             a.diag_column.data(), a.diag_value.data(),
                                             a.off_offset.data(), a.off_column.data(),
                                             a.off_value.data(), out));
    PetscCall(MatSetOptionsPrefix(*out, prefix));
    PetscCall(MatSetOption(*out, MAT_NO_OFF_PROC_ENTRIES, PETSC_TRUE));
    PetscCall(MatSetOption(*out, MAT_SYMMETRIC, PETSC_TRUE));
    PetscCall(MatSetOption(*out, MAT_SYMMETRY_ETERNAL, PETSC_TRUE));
    PetscCall(MatSetOption(*out, MAT_SPD, PETSC_TRUE));
    PetscFunctionReturn(0);
}

int PressureSolver::Impl::next_target() const
{
    return matrix && pc_refresh > 1 ? 1 - active_arrays : active_arrays;
}

PetscErrorCode PressureSolver::Impl::create_matrix(int target, bool arrays_written)
{
    const auto n = static_cast<PetscInt>(rows.n_rows);
    const auto n_global = static_cast<PetscInt>(rows.n_global);
    const bool keep_pc = pc_refresh > 1; // the same on every rank (options or case file)
    Mat next = nullptr;
    PetscInt old_n = -1, old_global = -1;

    PetscFunctionBeginUser;
    if (matrix) {
        PetscCall(MatGetLocalSize(matrix, &old_n, nullptr));
        PetscCall(MatGetSize(matrix, &old_global, nullptr));
    }
    // The KSP cannot take operators of another size once used; KSPReset drops its work
    // vectors and PC data (hypre's copy of the matrix) but keeps the type, PC type and
    // options. A new matrix of the same sizes needs no reset when a kept preconditioner must
    // survive it (set_pc_refresh); otherwise the reset frees the old matrix before the new
    // one is built. The decisions are collective (KSPReset and MatCreateVecs are): one rank's
    // local size can change while the global size and another rank's do not (three ranks or
    // more), and target is the same on every rank (next_target).
    int resize = matrix && (old_n != n || old_global != n_global) ? 1 : 0;
    PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &resize, 1, MPI_INT, MPI_MAX, comm));
    if (resize) {
        PetscCall(VecDestroy(&solution));
        PetscCall(VecDestroy(&rhs));
    }
    // A matrix on arrays[target] has had its arrays overwritten already: it only goes.
    if (matrix && (resize || target == active_arrays)) {
        PetscCall(KSPReset(ksp));
        PetscCall(MatDestroy(&matrix)); // its arrays are free for the new matrix
        pc_must_rebuild = true;
    }
    SplitArrays& a = arrays[target];
    if (!arrays_written) split_rows(rows, a);
    // The matrix uses the arrays in place (no copy). Symmetric by construction (w_ij = w_ji);
    // SPD by the caller's pinning contract.
    PetscCall(create_split_matrix(comm, n, n_global, a, "ppe_", &next));
    if (!solution) PetscCall(MatCreateVecs(next, &solution, &rhs));
    PetscCall(KSPSetOperators(ksp, next, next)); // releases the KSP's hold on the old matrix
    PetscCall(MatDestroy(&matrix));              // ... so the old arrays are free now
    matrix = next;
    active_arrays = target;
    matrix_stale = false;
    if (!keep_pc) arrays[1 - target] = SplitArrays{}; // e.g. after a switch from refresh > 1
    ++matrix_creations;
    PetscFunctionReturn(0);
}

PetscErrorCode PressureSolver::Impl::get_pattern(PpePattern<PetscInt>& p, bool& available) const
{
    Mat diag = nullptr, off = nullptr;
    PetscInt n_diag_rows = 0, n_off_rows = 0;
    PetscBool done[2] = {PETSC_FALSE, PETSC_FALSE};

    PetscFunctionBeginUser;
    p = PpePattern<PetscInt>{};
    available = false;
    if (!matrix || matrix_stale) PetscFunctionReturn(0);
    PetscInt n = 0, n_global = 0, first = 0;
    PetscCall(MatGetLocalSize(matrix, &n, nullptr));
    PetscCall(MatGetSize(matrix, &n_global, nullptr));
    PetscCall(MatGetOwnershipRange(matrix, &first, nullptr));
    PetscCall(MatMPIAIJGetSeqAIJ(matrix, &diag, &off, &p.off_global));
    PetscCall(MatGetRowIJ(diag, 0, PETSC_FALSE, PETSC_FALSE, &n_diag_rows, &p.diag_offset,
                          &p.diag_column, &done[0]));
    PetscCall(MatGetRowIJ(off, 0, PETSC_FALSE, PETSC_FALSE, &n_off_rows, &p.off_offset,
                          &p.off_column, &done[1]));
    p.first_row = first;
    p.n_rows = n;
    p.n_global = n_global;
    available = done[0] && done[1] && n_diag_rows == n && n_off_rows == n;
    if (!available) PetscCall(restore_pattern(p));
    PetscFunctionReturn(0);
}

PetscErrorCode PressureSolver::Impl::restore_pattern(PpePattern<PetscInt>& p) const
{
    Mat diag = nullptr, off = nullptr;
    PetscInt n_rows = 0;
    PetscBool done = PETSC_FALSE;

    PetscFunctionBeginUser;
    if (p.diag_offset) {
        PetscCall(MatMPIAIJGetSeqAIJ(matrix, &diag, &off, nullptr));
        PetscCall(MatRestoreRowIJ(diag, 0, PETSC_FALSE, PETSC_FALSE, &n_rows, &p.diag_offset,
                                  &p.diag_column, &done));
        PetscCall(MatRestoreRowIJ(off, 0, PETSC_FALSE, PETSC_FALSE, &n_rows, &p.off_offset,
                                  &p.off_column, &done));
    }
    p = PpePattern<PetscInt>{};
    PetscFunctionReturn(0);
}

PetscErrorCode PressureSolver::Impl::matrix_has_pattern(const PpeRows& next, bool& same) const
{
    PpePattern<PetscInt> p;
    bool available = false;

    PetscFunctionBeginUser;
    same = false;
    PetscCall(get_pattern(p, available));
    if (!available) PetscFunctionReturn(0);
    bool equal = p.n_rows == next.n_rows && p.n_global == next.n_global &&
                 p.first_row == next.first_row;
    const std::int64_t first = p.first_row, last = p.first_row + p.n_rows;
    for (std::int64_t r = 0; equal && r < p.n_rows; ++r) {
        PetscInt d = p.diag_offset[r], o = p.off_offset[r];
        for (auto e = next.offset[static_cast<std::size_t>(r)];
             equal && e < next.offset[static_cast<std::size_t>(r) + 1]; ++e) {
            const std::int64_t col = next.column[static_cast<std::size_t>(e)];
            if (col >= first && col < last)
                equal = d < p.diag_offset[r + 1] && p.diag_column[d++] == col - first;
            else
                equal = o < p.off_offset[r + 1] && p.off_global[p.off_column[o++]] == col;
        }
        equal = equal && d == p.diag_offset[r + 1] && o == p.off_offset[r + 1];
    }
    PetscCall(restore_pattern(p));
    same = equal;
    PetscFunctionReturn(0);
}

PetscErrorCode PressureSolver::Impl::fill_matrix(int source, bool from_rows)
{
    Mat diag = nullptr, off = nullptr;
    PetscScalar* diag_values = nullptr;
    PetscScalar* off_values = nullptr;

    PetscFunctionBeginUser;
    PetscCall(MatMPIAIJGetSeqAIJ(matrix, &diag, &off, nullptr));
    PetscCall(MatSeqAIJGetArray(diag, &diag_values));
    PetscCall(MatSeqAIJGetArray(off, &off_values));
    const SplitArrays& a = arrays[source];
    if (from_rows) {
        split_values(rows, diag_values, off_values);
    } else {   // the values are in place already unless a kept PC's matrix has its own arrays
        const auto n = static_cast<std::size_t>(rows.n_rows);
        if (diag_values != a.diag_value.data())
            std::copy_n(a.diag_value.data(), static_cast<std::size_t>(a.diag_offset[n]),
                        diag_values);
        if (off_values != a.off_value.data())
            std::copy_n(a.off_value.data(), static_cast<std::size_t>(a.off_offset[n]),
                        off_values);
    }
    PetscCall(MatSeqAIJRestoreArray(off, &off_values));
    PetscCall(MatSeqAIJRestoreArray(diag, &diag_values));
    // Marks the new values (object state, cached diagonal) without touching the pattern.
    PetscCall(MatAssemblyBegin(matrix, MAT_FINAL_ASSEMBLY));
    PetscCall(MatAssemblyEnd(matrix, MAT_FINAL_ASSEMBLY));
    PetscCall(KSPSetOperators(ksp, matrix, matrix));
    PetscFunctionReturn(0);
}

void PressureSolver::assemble(const NeighborList& list, const std::vector<std::int64_t>& roles,
                              std::int64_t n_rows_local, Real lap_coefficient,
                              const std::vector<Real>& diag_extra)
{
    Impl& s = *impl_;
    const double t0 = MPI_Wtime();
    LogEventScope scope(ppe_log_events().assemble);

    const RowRange range = row_range(s.comm, n_rows_local);
    std::string error;
    PpeBlocksResult built;
    bool same = false;
    // The same on every rank. An empty system makes no matrix: its (empty) blocks go to the
    // other set, so the current matrix keeps its arrays and is compared next time.
    const int target = range.total == 0 ? 1 - s.active_arrays : s.next_target();
    std::swap(s.previous_owner, s.rows.owner); // the build refills rows.owner
    {
        LogEventScope rows_scope(ppe_log_events().rows);
        // The particles layout keeps a particle's row while it switches between unknown
        // and Dirichlet, which a reused preconditioner needs; it takes one rank.
        const PpeLayout layout = range.n_ranks == 1 && s.pc_refresh > 1 ? PpeLayout::particles
                                                                        : PpeLayout::unknowns;
        PpePattern<PetscInt> pattern;
        bool available = false;
        throw_on_petsc_error(s.get_pattern(pattern, available),
                             "PressureSolver::assemble (pattern)");
        error = build_ppe_blocks<PetscInt>(list, roles, range.first, n_rows_local, range.total,
                                           lap_coefficient, diag_extra, layout,
                                           available ? &pattern : nullptr, s.rows,
                                           s.rows_scratch, s.arrays[target], built);
        throw_on_petsc_error(s.restore_pattern(pattern), "PressureSolver::assemble (pattern)");
        if (error.empty() && built.in_blocks)
            same = built.same_pattern;
        else if (error.empty() && (!built.blocks_touched || target != s.active_arrays))
            throw_on_petsc_error(s.matrix_has_pattern(s.rows, same),
                                 "PressureSolver::assemble (pattern)");
        // Otherwise an aborted symmetric build overwrote the matrix's arrays: a new matrix.
    }
    // flags: an error; a new pattern (new matrix); rows that now stand for other particles
    // (a kept preconditioner would be meaningless, so the next solve rebuilds it).
    int flags[3] = {error.empty() ? 0 : 1, same ? 0 : 1,
                    s.rows.owner == s.previous_owner ? 0 : 1};
    MPI_Allreduce(MPI_IN_PLACE, flags, 3, MPI_INT, MPI_MAX, s.comm);
    if (flags[0] || (flags[1] && target == s.active_arrays)) // the matrix's arrays are rewritten
        s.matrix_stale = s.matrix != nullptr;
    if (flags[0]) {
        s.rows = PpeRows{}; // half-built
        s.assembled = false;
        throw InternalError("PressureSolver::assemble: " +
                            (error.empty() ? std::string("inconsistent input on another rank")
                                           : "rank " + std::to_string(range.rank) + ": " + error));
    }
    if (flags[2]) s.pc_must_rebuild = true;
    s.n_owned = static_cast<std::size_t>(list.n_rows());
    s.assembled = true;
    n_global_rows_ = range.total;

    if (range.total > 0) {
        LogEventScope matrix_scope(ppe_log_events().matrix);
        try {
            // This rank's pattern is the same, another's is not: the blocks still hold the
            // compacted off-diagonal columns of the matrix before.
            if (flags[1] && same && built.in_blocks)
                write_global_off_columns(s.rows_scratch, s.arrays[target]);
            if (flags[1]) // new pattern: a new matrix, created with its values
                throw_on_petsc_error(s.create_matrix(target, built.in_blocks),
                                     "PressureSolver::assemble (create)");
            else          // same pattern: new values in place
                throw_on_petsc_error(s.fill_matrix(target, !built.in_blocks),
                                     "PressureSolver::assemble (fill)");
        } catch (...) {
            s.rows = PpeRows{};
            s.matrix_stale = true; // it may be half-built: recreate it next time
            s.assembled = false;
            throw;
        }
    }
    s.assembly_seconds = MPI_Wtime() - t0;
}

PetscErrorCode PressureSolver::Impl::check(Real tolerance, MatrixCheck& out) const
{
    MatInfo info;
    Mat transpose = nullptr;
    PetscReal norm = 0, difference = 0;

    PetscFunctionBeginUser;
    // Computed, not read back from the MAT_SYMMETRIC flag we set: || A - A^T || <= tol ||A||.
    PetscCall(MatTranspose(matrix, MAT_INITIAL_MATRIX, &transpose));
    PetscCall(MatAXPY(transpose, -1.0, matrix, DIFFERENT_NONZERO_PATTERN));
    PetscCall(MatNorm(transpose, NORM_INFINITY, &difference));
    PetscCall(MatNorm(matrix, NORM_INFINITY, &norm));
    PetscCall(MatDestroy(&transpose));
    out.symmetric = difference <= tolerance * norm;
    PetscCall(MatGetInfo(matrix, MAT_GLOBAL_SUM, &info));
    out.nonzeros = info.nz_used;
    out.mallocs = info.mallocs;
    PetscFunctionReturn(0);
}

MatrixCheck PressureSolver::check_matrix(Real symmetry_tolerance) const
{
    const Impl& s = *impl_;
    require(s.matrix != nullptr && s.assembled && n_global_rows_ > 0,
            "PressureSolver::check_matrix: no assembled matrix");
    MatrixCheck out;
    throw_on_petsc_error(s.check(symmetry_tolerance, out), "PressureSolver::check_matrix");
    std::int64_t isolated = s.rows.n_isolated;
    MPI_Allreduce(&isolated, &out.isolated_rows, 1, MPI_INT64_T, MPI_SUM, s.comm);
    return out;
}

} // namespace mpsflow
