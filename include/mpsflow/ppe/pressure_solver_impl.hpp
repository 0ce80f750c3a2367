#pragma once
// Internal to the ppe module (src/ppe/*.cpp): the PETSc objects behind PressureSolver.
// Includes PETSc headers, so no other module may include this file.
#include <petscksp.h>

#include <string>
#include <type_traits>
#include <vector>

#include "mpsflow/ppe/pc_sparsify.hpp"
#include "mpsflow/ppe/ppe_rows.hpp"
#include "mpsflow/ppe/pressure_solver.hpp"

namespace mpsflow {

/// Throw InternalError("<where>: PETSc error ...") unless `code` is 0.
void throw_on_petsc_error(PetscErrorCode code, const char* where);

/// Input errors in the solver configuration (InputError, identical on every rank).
void validate_config(MPI_Comm comm, const SolverConfig& config);

/// The PETSc log events of the module, registered once per process.
struct PpeLogEvents {
    PetscLogEvent assemble = 0;
    PetscLogEvent rows = 0;   ///< inside assemble: build_ppe_rows
    PetscLogEvent matrix = 0; ///< inside assemble: matrix creation or value update
    PetscLogEvent solve = 0;
};
const PpeLogEvents& ppe_log_events();

/// RAII: a PETSc log event open for the scope's lifetime (also when an exception leaves it).
class LogEventScope {
  public:
    explicit LogEventScope(PetscLogEvent event) : event_(event)
    {
        (void)PetscLogEventBegin(event_, 0, 0, 0, 0);
    }
    ~LogEventScope() { (void)PetscLogEventEnd(event_, 0, 0, 0, 0); }
    LogEventScope(const LogEventScope&) = delete;
    LogEventScope& operator=(const LogEventScope&) = delete;

  private:
    PetscLogEvent event_;
};

/// CSR arrays of PETSc's diagonal (local columns) and off-diagonal (global columns) blocks;
/// a matrix made by MatCreateMPIAIJWithSplitArrays uses them in place for its lifetime.
using SplitArrays = PpeBlocks<PetscInt>;
static_assert(std::is_same_v<PetscScalar, Real>, "the PPE blocks hold PetscScalar values");

/// An MPIAIJ on `a` in place (MatCreateMPIAIJWithSplitArrays; its assembly compacts the
/// off-diagonal columns in place), flagged symmetric, SPD and without off-process entries.
PetscErrorCode create_split_matrix(MPI_Comm comm, PetscInt n, PetscInt n_global, SplitArrays& a,
                                   const char* prefix, Mat* out);

struct PressureSolver::Impl {
    MPI_Comm comm = MPI_COMM_NULL;
    KSP ksp = nullptr;
    Mat matrix = nullptr;
    ::Vec solution = nullptr; // ::Vec is PETSc's; mpsflow::Vec is the small vector
    ::Vec rhs = nullptr;
    /// The current matrix's rows: owners, roles, sizes and counts; their entries are in
    /// arrays[active_arrays] (rows.column and rows.value stay empty) unless the sorted path
    /// built them (periodic images).
    PpeRows rows;
    std::vector<LocalIndex> previous_owner; ///< rows.owner of the assembly before
    int matrix_creations = 0;
    bool matrix_stale = false;      ///< a create or fill failed: the next assembly makes a new matrix
    bool assembled = false;         ///< assemble() succeeded at least once
    std::size_t n_owned = 0;        ///< owned particles of the last assemble()
    double assembly_seconds = 0;    ///< of the last assemble(), reported by the next solve
    PpeRowsScratch rows_scratch;
    /// The current matrix's arrays and, only while a kept preconditioner needs the old
    /// matrix alive (pc_refresh > 1), the next one's; otherwise arrays[1] stays empty.
    SplitArrays arrays[2];
    int active_arrays = 0;          ///< which of arrays[] the current matrix uses
    bool pc_must_rebuild = true;    ///< no PC yet, KSPReset, or rows of other particles since
    int pc_refresh = 1;             ///< rebuild the PC every pc_refresh solves
    bool pc_refresh_from_options = false; ///< -ppe_pc_refresh given (wins over the setter)
    int solves_since_setup = 0;
    int pc_setups = 0;
    /// The preconditioner's own matrix (set_pc_drop): A without its off-diagonal entries below
    /// pc_drop_below, built from the current matrix before each PCSetUp; 0 = A itself.
    Real pc_drop_below = 0;
    bool pc_drop_applies = false;   ///< the PC is BoomerAMG under a Krylov method (create_ksp)
    Mat pc_matrix = nullptr;
    SplitArrays pc_arrays;          ///< pc_matrix's blocks, used in place
    PcSparsifyResult pc_sparsify;   ///< of the last pc_matrix, this rank
    std::int64_t pc_fallbacks = 0;  ///< solves repeated with A itself (see solve())

    ~Impl();
    /// Configure the KSP: config defaults, then the options file, then the options database.
    PetscErrorCode create_ksp(const SolverConfig& config);
    /// Create the matrix from arrays[target] (split from `rows` first unless
    /// `arrays_written`), vectors if the sizes changed. A matrix that uses arrays[target] is
    /// released first; one that uses the other set stays alive until the KSP takes the new one.
    PetscErrorCode create_matrix(int target, bool arrays_written);
    /// Which array set the next assembly writes: the current matrix's own, unless a kept
    /// preconditioner needs that matrix alive (pc_refresh > 1).
    int next_target() const;
    /// The current matrix's pattern (its blocks' arrays and colmap, no copy); `available` is
    /// false without a usable matrix. Give it back with restore_pattern.
    PetscErrorCode get_pattern(PpePattern<PetscInt>& pattern, bool& available) const;
    PetscErrorCode restore_pattern(PpePattern<PetscInt>& pattern) const;
    /// Whether the current matrix has the sizes, ownership range and column pattern of
    /// `rows` (rows.column, the sorted path; compared with the matrix's own arrays).
    PetscErrorCode matrix_has_pattern(const PpeRows& next, bool& same) const;
    /// The values of the current pattern into the matrix: from arrays[source] (copied unless
    /// they are the matrix's own), or from `rows` (the sorted path).
    PetscErrorCode fill_matrix(int source, bool from_rows);
    /// pc_matrix from the current matrix (pc_sparsify.hpp), set as the KSP's Pmat.
    PetscErrorCode build_pc_matrix();
    /// The right-hand side and the initial guess into rhs and solution.
    PetscErrorCode load_vectors(const std::vector<Real>& rhs_owned,
                                const std::vector<Real>& pressure);
    PetscErrorCode solve(const std::vector<Real>& rhs_owned, std::vector<Real>& pressure,
                         SolveResult& result);
    PetscErrorCode describe(std::string& text) const;
    PetscErrorCode view(std::string& text) const;
    PetscErrorCode check(Real tolerance, MatrixCheck& out) const;
};

} // namespace mpsflow
