#pragma once
// The pressure Poisson equation on PETSc (METHOD.md eq. 11 and section 6).
//
// Rows: one per active owned particle (roles[i] >= 0 gives its global row, numbered
// contiguously per rank by prefix sum; the caller forwards roles to ghosts). For row i,
//     c * sum_j w_lap_ij (P_i - P_j) + k_i P_i = b_i,      c = 2d / (n0_lap lambda)
// over the neighbours j of i within r_e,lap with roles[j] >= 0 (unknown) or == kDirichlet or
// kDirichletNoRow (P_j = 0, contributes to the diagonal only); neighbours with roles[j] == kExcluded are
// ignored. k_i >= 0 is an optional artificial-compressibility diagonal term. With the sign so
// chosen the matrix is symmetric positive definite when every connected group of unknowns
// touches a Dirichlet neighbour (the caller pins groups that do not, see bc/activity).
//
// Neighbours with w_lap_ij == 0 are ignored; a row with no contributing neighbour at all gets
// the diagonal 1 (P_i = b_i; the caller should not produce such rows). Details: ppe_rows.hpp.
//
// The matrix is an MPIAIJ with exact diagonal / off-diagonal blocks, flagged symmetric (and
// SPD, by the contract above). It is reused while the sizes and the nonzero pattern stay the
// same and recreated otherwise. The KSP lives as long as the solver, uses the options
// prefix "ppe_", starts from the SolverConfig (default CG + hypre BoomerAMG), then takes the
// solver.options_file and finally the command line / options database (KSPSetFromOptions):
// precedence config < options file < command line. The previous solution is the initial
// guess. PETSc log events "PPEAssemble" (with its parts "PPEAssembleRows" and
// "PPEAssembleMat") and "PPESolve" appear in -log_view.
//
// Defaults for BoomerAMG, used when the PC is hypre/boomeramg and neither the options file nor
// the command line sets the option (both still override them; a user's relax_type_all
// suppresses the relaxation defaults): -pc_hypre_boomeramg_coarsen_type HMIS, _interp_type
// direct, _relax_type_down SOR/Jacobi and _relax_type_up backward-SOR/Jacobi (forward Gauss-
// Seidel down, backward up: the V-cycle stays symmetric for CG at half the cost of symmetric
// sweeps). On the dense MPS stencil (r_e,lap = 4 l0, ~45 nonzeros per row) this about halves
// set-up + solve time against PETSc's Falgout / classical / symmetric-SOR at the same
// tolerance. They enter the options database only while the KSP reads it.
//
// The matrix uses the solver's own CSR arrays (no MatSetValues); a same-size new matrix keeps
// the KSP (no KSPReset). See set_pc_refresh for reusing the preconditioner across solves.
//
// Errors: inconsistent input is detected on every rank alike (the ranks agree before
// throwing InternalError); a PETSc error becomes an InternalError on the rank that saw it
// (PETSc prints its own message first). A solve that does not converge is not an error: see
// SolveResult. Requires PETSc to be initialised (PetscInitialize) for the solver's lifetime.
#include <mpi.h>
#include <string>
#include <utility>
#include <vector>

#include "mpsflow/core/types.hpp"
#include "mpsflow/io/case.hpp" // SolverConfig
#include "mpsflow/neighbor/neighbor_list.hpp"

namespace mpsflow {

/// roles[] values besides a global row index.
constexpr std::int64_t kDirichlet = -1;
constexpr std::int64_t kExcluded = -2;
/// Dirichlet (P = 0) for its neighbours' rows like kDirichlet, but without a row of its own in
/// either layout (a dry wall particle, bc/wet_walls.hpp). In the unknowns layout the two are
/// the same; in the particles layout kDirichlet keeps a diagonal-only row.
constexpr std::int64_t kDirichletNoRow = -3;

struct SolveResult {
    bool converged = false;
    int iterations = 0;
    int reason = 0;             ///< KSPConvergedReason (> 0 converged, < 0 diverged)
    std::string reason_name;    ///< e.g. "CONVERGED_RTOL", "DIVERGED_ITS"; "NO_UNKNOWNS" if
                                ///< there are no rows on any rank (then converged, reason 0)
    Real residual_norm = 0;     ///< the norm KSP tested (preconditioned for CG by default)
    double setup_seconds = 0;   ///< matrix assembly + PCSetUp (assembly counted by the first
                                ///< solve after assemble() only); this rank's wall time
    double solve_seconds = 0;   ///< KSPSolve, this rank's wall time
};

/// Diagnostics of the assembled matrix (collective; for tests and debugging).
struct MatrixCheck {
    bool symmetric = false;     ///< MatIsSymmetric within the tolerance given
    double nonzeros = 0;        ///< stored entries, all ranks
    double mallocs = 0;         ///< mallocs during assembly, all ranks (0 = exact preallocation)
    std::int64_t isolated_rows = 0; ///< rows that got the fallback diagonal 1, all ranks
};

class PressureSolver {
  public:
    /// Collective. Reads solver.options_file on rank 0 (InputError on every rank if it cannot
    /// be read) and validates ksp_type / pc_type / tolerances (InputError, key "solver.*").
    PressureSolver(MPI_Comm comm, const SolverConfig& config);
    ~PressureSolver();
    PressureSolver(const PressureSolver&) = delete;
    PressureSolver& operator=(const PressureSolver&) = delete;

    /// Assemble the system for the n_rows_local owned unknowns (the rows of the owned
    /// particles [0, list.n_rows()) with roles[i] >= 0, which must be exactly this rank's
    /// contiguous block, as number_rows() makes it). `roles` has n_total entries (ghost roles
    /// forwarded by the caller); `list` must carry w_lap; `diag_extra` (may be empty) has one
    /// entry >= 0 per owned particle. Collective.
    void assemble(const NeighborList& list, const std::vector<std::int64_t>& roles,
                  std::int64_t n_rows_local, Real lap_coefficient,
                  const std::vector<Real>& diag_extra = {});

    /// Solve A P = b. `rhs` and `pressure` are indexed by owned particle; only entries with
    /// roles[i] >= 0 are read / written. `pressure` also supplies the initial guess; it is
    /// overwritten with the last iterate even when the solve did not converge. `roles` must
    /// be the owned roles of the last assemble(). Collective.
    SolveResult solve(const std::vector<std::int64_t>& roles, const std::vector<Real>& rhs,
                      std::vector<Real>& pressure);

    std::int64_t n_global_rows() const { return n_global_rows_; }
    /// Human-readable KSP/PC description (ksp type, pc type, tolerances) for the log, as the
    /// KSP is actually configured (after the options database), e.g.
    /// "KSP cg, PC hypre(boomeramg), rtol 1e-08, max_it 1000".
    std::string describe() const;
    /// The KSP and PC as PETSc's KSPView prints them (every BoomerAMG setting), for tests and
    /// logs. Collective.
    std::string ksp_view() const;

    /// How many times the matrix was created (first assembly, then every change of size or
    /// nonzero pattern).
    int matrix_creations() const;

    /// Rebuild the preconditioner (the AMG hierarchy) on every `steps`-th solve only and
    /// reuse it for the solves in between (PCSetReusePreconditioner): CG then runs on the new
    /// matrix preconditioned by an earlier one's hierarchy, which stays a valid SPD
    /// preconditioner, so the answer is unchanged and only the iteration count may grow. The
    /// hierarchy is rebuilt anyway when a row stands for another particle than at the last
    /// assembly (or the sizes change): that is every step in the unknowns layout of several
    /// ranks, where rows follow the unknowns. On one rank with steps > 1 the rows follow the
    /// particles instead (PpeLayout::particles: Dirichlet particles keep a diagonal-only row),
    /// so reuse survives particles switching between unknown and Dirichlet. steps >= 1
    /// (InternalError otherwise); default 1 = rebuild every solve. The option
    /// -ppe_pc_refresh N, if given, wins over this call. Local, no communication.
    void set_pc_refresh(int steps);
    /// The current refresh interval (see set_pc_refresh).
    int pc_refresh() const;
    /// How many solves built the preconditioner (the others reused an earlier one).
    int pc_setups() const;
    /// Build the preconditioner (the AMG hierarchy) from a sparser matrix than A: A without
    /// its off-diagonal entries |a_ij| < drop_below, which are added to the diagonal so that
    /// the row sums stay (pc_sparsify.hpp). CG still iterates on A to the same tolerance, so
    /// the answer does not change; the set-up and each V-cycle get cheaper, the iterations may
    /// grow. A solve that fails with the sparser preconditioner is repeated with A itself
    /// (counted by pc_fallbacks). drop_below >= 0 (InternalError otherwise); 0 = A itself, the
    /// default. Used only when the PC is BoomerAMG and the KSP is not preonly (another PC, or
    /// preonly, gets A itself). The same value on every rank. Local, no communication.
    void set_pc_drop(Real drop_below);
    /// Whether the preconditioner is built from the sparser matrix (set_pc_drop > 0 and the PC
    /// is BoomerAMG under a Krylov method).
    bool pc_drop_active() const;
    /// Solves that failed with the sparser preconditioner and were repeated with A (the same
    /// on every rank).
    std::int64_t pc_fallbacks() const;
    /// Entries of the last preconditioning matrix and off-diagonal entries dropped from A for
    /// it, all ranks (both 0 without set_pc_drop). Collective.
    std::pair<double, double> pc_entries() const;
    /// Diagnostics of the last assembled matrix. Collective; InternalError if none.
    MatrixCheck check_matrix(Real symmetry_tolerance = 0) const;

  private:
    struct Impl;
    Impl* impl_;
    std::int64_t n_global_rows_ = 0;
};

/// Number the active owned particles: roles[i] = first_row + k for the k-th owned particle
/// with active[i]; other owned entries keep their current (negative) role. Collective.
/// Returns the local row count.
std::int64_t number_rows(MPI_Comm comm, const std::vector<char>& active,
                         std::vector<std::int64_t>& roles);

} // namespace mpsflow
