#pragma once
// Internal to the ppe module (src/ppe/*.cpp): the PETSc objects behind PressureSolver.
// Includes PETSc headers, so no other module may include this file.
#include <petscksp.h>

#include <string>
#include <vector>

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
struct SplitArrays {
    std::vector<PetscInt> diag_offset, diag_column, off_offset, off_column;
    std::vector<PetscScalar> diag_value, off_value;
};

struct PressureSolver::Impl {
    MPI_Comm comm = MPI_COMM_NULL;
    KSP ksp = nullptr;
    Mat matrix = nullptr;
    ::Vec solution = nullptr; // ::Vec is PETSc's; mpsflow::Vec is the small vector
    ::Vec rhs = nullptr;
    PpeRows rows;           ///< rows of the current matrix (rebuilt in place by assemble())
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

    ~Impl();
    /// Configure the KSP: config defaults, then the options file, then the options database.
    PetscErrorCode create_ksp(const SolverConfig& config);
    /// Create the matrix for `rows` (pattern and values), vectors if the sizes changed.
    PetscErrorCode create_matrix();
    /// Whether the current matrix has the sizes, ownership range and column pattern of
    /// `rows` (compared with the matrix's own arrays: no second copy of the rows is kept).
    PetscErrorCode matrix_has_pattern(const PpeRows& next, bool& same) const;
    /// Write the values of `rows` into the matrix (same pattern).
    PetscErrorCode fill_matrix();
    PetscErrorCode solve(const std::vector<Real>& rhs_owned, std::vector<Real>& pressure,
                         SolveResult& result);
    PetscErrorCode describe(std::string& text) const;
    PetscErrorCode view(std::string& text) const;
    PetscErrorCode check(Real tolerance, MatrixCheck& out) const;
};

} // namespace mpsflow
