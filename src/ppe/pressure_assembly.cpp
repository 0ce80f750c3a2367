// PressureSolver::assemble: owned rows with global columns into an MPIAIJ matrix that uses
// the solver's own CSR arrays (MatCreateMPIAIJWithSplitArrays: no MatSetValues, no copy, no
// preallocation pass). While the pattern stays the same only the values are rewritten in
// place. A new pattern makes a new matrix; unless a kept preconditioner needs the old matrix
// (pc_refresh > 1), the old matrix and the KSP's hold on it (hypre's copy of it) are released
// first, so that one set of rows and one set of arrays exist at a time (memory, issue 6). The
// pattern is compared with the matrix's own arrays, so no copy of the previous rows is kept.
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

PetscErrorCode PressureSolver::Impl::create_matrix()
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
    // one is built. The decision is collective (KSPReset and MatCreateVecs are): one rank's
    // local size can change while the global size and another rank's do not (three ranks or
    // more).
    int resize = matrix && (old_n != n || old_global != n_global) ? 1 : 0;
    PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &resize, 1, MPI_INT, MPI_MAX, comm));
    if (resize) {
        PetscCall(VecDestroy(&solution));
        PetscCall(VecDestroy(&rhs));
    }
    if (matrix && (resize || !keep_pc)) {
        PetscCall(KSPReset(ksp));
        PetscCall(MatDestroy(&matrix)); // its arrays are free for the new matrix
        pc_must_rebuild = true;
    }
    const int target = matrix ? 1 - active_arrays : active_arrays; // matrix alive: the other set
    SplitArrays& a = arrays[target];
    split_rows(rows, a);
    // The matrix uses the arrays in place (no copy); MatAssemblyEnd turns the off-diagonal
    // columns into local ones, in place.
    PetscCall(MatCreateMPIAIJWithSplitArrays(comm, n, n, n_global, n_global, a.diag_offset.data(),
                                             a.diag_column.data(), a.diag_value.data(),
                                             a.off_offset.data(), a.off_column.data(),
                                             a.off_value.data(), &next));
    PetscCall(MatSetOptionsPrefix(next, "ppe_"));
    PetscCall(MatSetOption(next, MAT_NO_OFF_PROC_ENTRIES, PETSC_TRUE));
    // Symmetric by construction (w_ij = w_ji); SPD by the caller's pinning contract.
    PetscCall(MatSetOption(next, MAT_SYMMETRIC, PETSC_TRUE));
    PetscCall(MatSetOption(next, MAT_SYMMETRY_ETERNAL, PETSC_TRUE));
    PetscCall(MatSetOption(next, MAT_SPD, PETSC_TRUE));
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

PetscErrorCode PressureSolver::Impl::matrix_has_pattern(const PpeRows& next, bool& same) const
{
    PetscInt n = 0, n_global = 0, first = 0;
    Mat blocks[2] = {nullptr, nullptr}; // diagonal (local columns), off-diagonal (via colmap)
    const PetscInt* colmap = nullptr;
    const PetscInt* offset[2] = {nullptr, nullptr};
    const PetscInt* column[2] = {nullptr, nullptr};
    PetscInt block_rows[2] = {0, 0};
    PetscBool done[2] = {PETSC_FALSE, PETSC_FALSE};

    PetscFunctionBeginUser;
    same = false;
    if (!matrix || matrix_stale) PetscFunctionReturn(0);
    PetscCall(MatGetLocalSize(matrix, &n, nullptr));
    PetscCall(MatGetSize(matrix, &n_global, nullptr));
    PetscCall(MatGetOwnershipRange(matrix, &first, nullptr));
    if (n != next.n_rows || n_global != next.n_global || first != next.first_row)
        PetscFunctionReturn(0);
    PetscCall(MatMPIAIJGetSeqAIJ(matrix, &blocks[0], &blocks[1], &colmap));
    for (int b = 0; b < 2; ++b)
        PetscCall(MatGetRowIJ(blocks[b], 0, PETSC_FALSE, PETSC_FALSE, &block_rows[b], &offset[b],
                              &column[b], &done[b]));
    bool equal = done[0] && done[1] && block_rows[0] == n && block_rows[1] == n;
    const std::int64_t last = static_cast<std::int64_t>(first) + n;
    for (PetscInt r = 0; equal && r < n; ++r) {
        PetscInt d = offset[0][r], o = offset[1][r];
        for (auto e = next.offset[static_cast<std::size_t>(r)];
             equal && e < next.offset[static_cast<std::size_t>(r) + 1]; ++e) {
            const std::int64_t col = next.column[static_cast<std::size_t>(e)];
            if (col >= first && col < last)
                equal = d < offset[0][r + 1] && column[0][d++] == col - first;
            else
                equal = o < offset[1][r + 1] && colmap[column[1][o++]] == col;
        }
        equal = equal && d == offset[0][r + 1] && o == offset[1][r + 1];
    }
    for (int b = 0; b < 2; ++b)
        PetscCall(MatRestoreRowIJ(blocks[b], 0, PETSC_FALSE, PETSC_FALSE, &block_rows[b],
                                  &offset[b], &column[b], &done[b]));
    same = equal;
    PetscFunctionReturn(0);
}

PetscErrorCode PressureSolver::Impl::fill_matrix()
{
    Mat diag = nullptr, off = nullptr;
    PetscScalar* diag_values = nullptr;
    PetscScalar* off_values = nullptr;

    PetscFunctionBeginUser;
    PetscCall(MatMPIAIJGetSeqAIJ(matrix, &diag, &off, nullptr));
    PetscCall(MatSeqAIJGetArray(diag, &diag_values));
    PetscCall(MatSeqAIJGetArray(off, &off_values));
    split_values(rows, diag_values, off_values);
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
    bool same = false;
    std::swap(s.previous_owner, s.rows.owner); // build_ppe_rows refills rows.owner
    {
        LogEventScope rows_scope(ppe_log_events().rows);
        // The particles layout keeps a particle's row while it switches between unknown
        // and Dirichlet, which a reused preconditioner needs; it takes one rank.
        const PpeLayout layout = range.n_ranks == 1 && s.pc_refresh > 1 ? PpeLayout::particles
                                                                        : PpeLayout::unknowns;
        error = build_ppe_rows(list, roles, range.first, n_rows_local, range.total,
                               lap_coefficient, diag_extra, s.rows, s.rows_scratch, layout);
        if (error.empty())
            throw_on_petsc_error(s.matrix_has_pattern(s.rows, same),
                                 "PressureSolver::assemble (pattern)");
    }
    // flags: an error; a new pattern (new matrix); rows that now stand for other particles
    // (a kept preconditioner would be meaningless, so the next solve rebuilds it).
    int flags[3] = {error.empty() ? 0 : 1, same ? 0 : 1,
                    s.rows.owner == s.previous_owner ? 0 : 1};
    MPI_Allreduce(MPI_IN_PLACE, flags, 3, MPI_INT, MPI_MAX, s.comm);
    if (flags[0]) {
        s.rows = PpeRows{}; // half-built; the matrix is intact and is compared next time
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
            if (flags[1]) // new pattern: a new matrix, created with its values
                throw_on_petsc_error(s.create_matrix(), "PressureSolver::assemble (create)");
            else          // same pattern: new values in place
                throw_on_petsc_error(s.fill_matrix(), "PressureSolver::assemble (fill)");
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
