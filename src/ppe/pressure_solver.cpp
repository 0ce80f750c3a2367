// PressureSolver: the KSP solve, preconditioner reuse and the public entry points. The KSP's
// configuration is in solver_options.cpp, matrix assembly in pressure_assembly.cpp. PETSc errors are caught per call with
// PetscCall inside Impl and converted to InternalError at the public boundary.
#include "mpsflow/ppe/pressure_solver_impl.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>
#include <type_traits>
#include <vector>

#include "mpsflow/core/error.hpp"

namespace mpsflow {

static_assert(std::is_same_v<PetscScalar, Real>, "mpsflow needs a real double PETSc build");

void throw_on_petsc_error(PetscErrorCode code, const char* where)
{
    if (code == 0) return;
    const char* text = nullptr;
    PetscErrorMessage(code, &text, nullptr);
    throw InternalError(std::string(where) + ": PETSc error " + std::to_string(code) + " (" +
                        (text ? text : "unknown") + "); PETSc printed the details above");
}

const PpeLogEvents& ppe_log_events()
{
    static const PpeLogEvents events = [] {
        PpeLogEvents e;
        PetscClassId id = 0;
        throw_on_petsc_error(PetscClassIdRegister("MPSFlow PPE", &id), "PetscClassIdRegister");
        throw_on_petsc_error(PetscLogEventRegister("PPEAssemble", id, &e.assemble),
                             "PetscLogEventRegister");
        throw_on_petsc_error(PetscLogEventRegister("PPEAssembleRows", id, &e.rows),
                             "PetscLogEventRegister");
        throw_on_petsc_error(PetscLogEventRegister("PPEAssembleMat", id, &e.matrix),
                             "PetscLogEventRegister");
        throw_on_petsc_error(PetscLogEventRegister("PPESolve", id, &e.solve),
                             "PetscLogEventRegister");
        return e;
    }();
    return events;
}

PressureSolver::Impl::~Impl()
{
    PetscBool finalized = PETSC_TRUE;
    PetscFinalized(&finalized);
    if (finalized) return; // PETSc already freed everything it owns
    MatDestroy(&matrix);
    MatDestroy(&pc_matrix);
    VecDestroy(&solution);
    VecDestroy(&rhs);
    KSPDestroy(&ksp);
}

PetscErrorCode PressureSolver::Impl::load_vectors(const std::vector<Real>& rhs_owned,
                                                  const std::vector<Real>& pressure)
{
    PetscScalar* b = nullptr;
    PetscScalar* x = nullptr;

    PetscFunctionBeginUser;
    PetscCall(VecGetArray(rhs, &b));
    PetscCall(VecGetArray(solution, &x));
    for (std::size_t r = 0; r < rows.owner.size(); ++r) {
        const auto i = static_cast<std::size_t>(rows.owner[r]);
        const bool unknown = rows.role[r] >= 0; // else an identity row (particles layout)
        b[r] = unknown ? rhs_owned[i] : 0.0;
        x[r] = unknown ? pressure[i] : 0.0;
    }
    PetscCall(VecRestoreArray(solution, &x));
    PetscCall(VecRestoreArray(rhs, &b));
    PetscFunctionReturn(0);
}

PetscErrorCode PressureSolver::Impl::solve(const std::vector<Real>& rhs_owned,
                                           std::vector<Real>& pressure, SolveResult& result)
{
    const PetscScalar* xr = nullptr;
    KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
    PetscInt iterations = 0;
    PetscReal residual = 0;

    PetscFunctionBeginUser;
    PetscCall(load_vectors(rhs_owned, pressure));

    // Rebuild the preconditioner every pc_refresh solves; in between keep the hierarchy of
    // an earlier matrix (a valid SPD preconditioner of the new one as long as the sizes agree;
    // after a size change the PC was reset and is rebuilt whatever the flag says).
    const bool rebuild = pc_must_rebuild || solves_since_setup >= pc_refresh;
    const bool sparser = rebuild && pc_drop_below > 0 && pc_drop_applies; // pc_drop_active()
    PetscCall(KSPSetReusePreconditioner(ksp, rebuild ? PETSC_FALSE : PETSC_TRUE));
    const double t0 = MPI_Wtime();
    if (sparser) PetscCall(build_pc_matrix());
    PetscCall(KSPSetUp(ksp)); // PCSetUp: the AMG hierarchy for the new matrix
    const double t1 = MPI_Wtime();
    PetscCall(KSPSolve(ksp, rhs, solution));
    PetscCall(KSPGetConvergedReason(ksp, &reason));
    PetscCall(KSPGetIterationNumber(ksp, &iterations));
    double setup_again = 0;
    if (sparser && reason < 0) {
        // The sparser matrix gave a poor (or, with a group of unknowns cut off from every
        // Dirichlet neighbour, singular) preconditioner: the same solve with A itself. The
        // decision is collective (reason is the same on every rank).
        ++pc_fallbacks;
        const PetscInt first_iterations = iterations;
        PetscCall(KSPSetOperators(ksp, matrix, matrix));
        PetscCall(load_vectors(rhs_owned, pressure));
        const double t_again = MPI_Wtime();
        PetscCall(KSPSetUp(ksp));
        setup_again = MPI_Wtime() - t_again;
        PetscCall(KSPSolve(ksp, rhs, solution));
        PetscCall(KSPGetConvergedReason(ksp, &reason));
        PetscCall(KSPGetIterationNumber(ksp, &iterations));
        iterations += first_iterations; // the cost of the solve is both
    }
    const double t2 = MPI_Wtime();

    PetscCall(KSPGetResidualNorm(ksp, &residual));
    PetscCall(VecGetArrayRead(solution, &xr));
    for (std::size_t r = 0; r < rows.owner.size(); ++r)
        if (rows.role[r] >= 0) pressure[static_cast<std::size_t>(rows.owner[r])] = xr[r];
    PetscCall(VecRestoreArrayRead(solution, &xr));

    result.converged = reason > 0;
    result.reason = static_cast<int>(reason);
    result.reason_name = KSPConvergedReasons[reason];
    result.iterations = static_cast<int>(iterations);
    result.residual_norm = residual;
    if (rebuild) {
        ++pc_setups;
        solves_since_setup = 0;
        pc_must_rebuild = false;
    }
    ++solves_since_setup;
    result.setup_seconds = assembly_seconds + (t1 - t0) + setup_again;
    result.solve_seconds = t2 - t1 - setup_again;
    assembly_seconds = 0; // reported once
    PetscFunctionReturn(0);
}

PetscErrorCode PressureSolver::Impl::build_pc_matrix()
{
    PpePattern<PetscInt> pattern;
    bool available = false;
    Mat diag = nullptr, off = nullptr;
    const PetscScalar* diag_values = nullptr;
    const PetscScalar* off_values = nullptr;

    PetscFunctionBeginUser;
    // Release the old one first: its arrays are rewritten below.
    PetscCall(KSPSetOperators(ksp, matrix, matrix));
    PetscCall(MatDestroy(&pc_matrix));
    PetscCall(get_pattern(pattern, available));
    if (!available) SETERRQ(PETSC_COMM_SELF, PETSC_ERR_PLIB, "no matrix to sparsify");
    PetscCall(MatMPIAIJGetSeqAIJ(matrix, &diag, &off, nullptr));
    PetscCall(MatSeqAIJGetArrayRead(diag, &diag_values));
    PetscCall(MatSeqAIJGetArrayRead(off, &off_values));
    const std::string error = sparsify_blocks<PetscInt>(pattern, diag_values, off_values,
                                                        pc_drop_below, pc_arrays, pc_sparsify);
    PetscCall(MatSeqAIJRestoreArrayRead(off, &off_values));
    PetscCall(MatSeqAIJRestoreArrayRead(diag, &diag_values));
    const auto n = static_cast<PetscInt>(pattern.n_rows);
    const auto n_global = static_cast<PetscInt>(pattern.n_global);
    PetscCall(restore_pattern(pattern));
    if (!error.empty()) SETERRQ(PETSC_COMM_SELF, PETSC_ERR_PLIB, "%s", error.c_str());
    PetscCall(create_split_matrix(comm, n, n_global, pc_arrays, "ppe_pc_", &pc_matrix));
    PetscCall(KSPSetOperators(ksp, matrix, pc_matrix));
    PetscFunctionReturn(0);
}

PetscErrorCode PressureSolver::Impl::describe(std::string& text) const
{
    KSPType ksp_type = nullptr;
    PCType pc_type = nullptr;
    const char* hypre_type = nullptr;
    PC pc = nullptr;
    PetscReal rtol = 0, atol = 0, dtol = 0;
    PetscInt max_it = 0;
    PetscBool is_hypre = PETSC_FALSE;

    PetscFunctionBeginUser;
    PetscCall(KSPGetType(ksp, &ksp_type));
    PetscCall(KSPGetPC(ksp, &pc));
    PetscCall(PCGetType(pc, &pc_type));
    PetscCall(PetscObjectTypeCompare(reinterpret_cast<PetscObject>(pc), PCHYPRE, &is_hypre));
    if (is_hypre) PetscCall(PCHYPREGetType(pc, &hypre_type));
    PetscCall(KSPGetTolerances(ksp, &rtol, &atol, &dtol, &max_it));
    std::string pc_text = pc_type ? pc_type : "none";
    if (hypre_type) pc_text += std::string("(") + hypre_type + ")";
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, "KSP %s, PC %s, rtol %g, max_it %d",
                  ksp_type ? ksp_type : "none", pc_text.c_str(), static_cast<double>(rtol),
                  static_cast<int>(max_it));
    text = buffer;
    PetscFunctionReturn(0);
}

PetscErrorCode PressureSolver::Impl::view(std::string& text) const
{
    char* data = nullptr;
    std::size_t size = 0;
    PetscViewer viewer = nullptr;

    PetscFunctionBeginUser;
    // An ASCII viewer (a string viewer gets no PC details) on a memory stream; rank 0 writes.
    std::FILE* stream = open_memstream(&data, &size);
    if (!stream) SETERRQ(comm, PETSC_ERR_SYS, "open_memstream failed");
    PetscCall(PetscViewerASCIIOpenWithFILE(comm, stream, &viewer));
    PetscCall(KSPView(ksp, viewer));
    PetscCall(PetscViewerDestroy(&viewer));
    std::fclose(stream);
    text.assign(data ? data : "", size);
    std::free(data);
    unsigned long length = text.size();
    MPI_Bcast(&length, 1, MPI_UNSIGNED_LONG, 0, comm);
    text.resize(length);
    MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, 0, comm);
    PetscFunctionReturn(0);
}

PressureSolver::PressureSolver(MPI_Comm comm, const SolverConfig& config) : impl_(new Impl)
{
    try {
        PetscBool initialized = PETSC_FALSE;
        PetscInitialized(&initialized);
        require(initialized == PETSC_TRUE, "PressureSolver: PETSc is not initialised");
        impl_->comm = comm;
        ppe_log_events();
        validate_config(comm, config);
        throw_on_petsc_error(impl_->create_ksp(config), "PressureSolver: KSP setup");
        if (impl_->pc_refresh < 1)
            throw InputError("", "-ppe_pc_refresh", "must be an integer >= 1");
    } catch (...) {
        delete impl_;
        throw;
    }
}

PressureSolver::~PressureSolver() { delete impl_; }

SolveResult PressureSolver::solve(const std::vector<std::int64_t>& roles,
                                  const std::vector<Real>& rhs, std::vector<Real>& pressure)
{
    Impl& s = *impl_;
    require(s.assembled, "PressureSolver::solve called before assemble");
    // The rows must still belong to the particles they were assembled for.
    const std::size_t n_owned = s.n_owned;
    int bad = roles.size() < n_owned || rhs.size() < n_owned || pressure.size() < n_owned;
    std::size_t n_with_row = 0;
    for (std::size_t i = 0; !bad && i < n_owned; ++i) n_with_row += roles[i] >= 0;
    std::size_t n_unknown_rows = 0;
    for (std::size_t r = 0; !bad && r < s.rows.owner.size(); ++r) {
        bad = roles[static_cast<std::size_t>(s.rows.owner[r])] != s.rows.role[r];
        n_unknown_rows += s.rows.role[r] >= 0;
    }
    bad = bad || n_with_row != n_unknown_rows;
    int any_bad = 0;
    MPI_Allreduce(&bad, &any_bad, 1, MPI_INT, MPI_MAX, s.comm);
    if (any_bad)
        throw InternalError("PressureSolver::solve: rhs/pressure/roles do not match the "
                            "assembled rows" + std::string(bad ? "" : " on another rank"));

    SolveResult result;
    if (n_global_rows_ == 0) {
        result.converged = true;
        result.reason_name = "NO_UNKNOWNS";
        result.setup_seconds = s.assembly_seconds;
        s.assembly_seconds = 0;
        return result;
    }
    LogEventScope scope(ppe_log_events().solve);
    throw_on_petsc_error(s.solve(rhs, pressure, result), "PressureSolver::solve");
    return result;
}

std::string PressureSolver::describe() const
{
    std::string text;
    throw_on_petsc_error(impl_->describe(text), "PressureSolver::describe");
    return text;
}

std::string PressureSolver::ksp_view() const
{
    std::string text;
    throw_on_petsc_error(impl_->view(text), "PressureSolver::ksp_view");
    return text;
}

int PressureSolver::matrix_creations() const { return impl_->matrix_creations; }

void PressureSolver::set_pc_refresh(int steps)
{
    require(steps >= 1, "PressureSolver::set_pc_refresh: steps must be >= 1");
    if (!impl_->pc_refresh_from_options) impl_->pc_refresh = steps;
}

void PressureSolver::set_pc_drop(Real drop_below)
{
    require(drop_below >= 0, "PressureSolver::set_pc_drop: drop_below must be >= 0");
    impl_->pc_drop_below = drop_below;
}

bool PressureSolver::pc_drop_active() const
{
    return impl_->pc_drop_below > 0 && impl_->pc_drop_applies;
}

std::int64_t PressureSolver::pc_fallbacks() const { return impl_->pc_fallbacks; }

std::pair<double, double> PressureSolver::pc_entries() const
{
    double local[2] = {0, 0};
    if (impl_->pc_drop_below > 0) {
        local[0] = static_cast<double>(impl_->pc_sparsify.kept);
        local[1] = static_cast<double>(impl_->pc_sparsify.dropped);
    }
    double total[2] = {0, 0};
    MPI_Allreduce(local, total, 2, MPI_DOUBLE, MPI_SUM, impl_->comm);
    return {total[0], total[1]};
}

int PressureSolver::pc_refresh() const { return impl_->pc_refresh; }

int PressureSolver::pc_setups() const { return impl_->pc_setups; }

} // namespace mpsflow
