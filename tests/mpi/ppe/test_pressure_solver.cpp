// PressureSolver on a manufactured lattice problem: b = A P* from an independent evaluation
// of the formula, solve, compare with P*. Correct at any rank count (run at np 1 and 2), so
// 1-rank and 2-rank solutions agree to the same bound.
#include <gtest/gtest.h>
#include <mpi.h>
#include <petscsys.h>

#include <fstream>

#include "lattice_problem.hpp"
#include "mpsflow/core/error.hpp"
#include "mpsflow/ppe/pressure_solver.hpp"

using namespace mpsflow;
using test::LatticeProblem;
using test::global_max;
using test::LatticeSpec;

namespace {

int world_rank_()
{
    int r = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
}

/// Assemble and solve from a zero initial guess; returns max |P - P*| / max |P*| (global).
Real solve_relative_error(PressureSolver& solver, const LatticeProblem& p, SolveResult& result)
{
    solver.assemble(p.list, p.roles, p.n_rows_local, p.spec().coefficient, p.diag_extra);
    std::vector<Real> pressure(static_cast<std::size_t>(p.n_owned), 0.0);
    result = solver.solve(p.roles, p.rhs, pressure);
    Real scale = 0;
    for (Real v : p.exact) scale = std::max(scale, std::abs(v));
    return global_max(p.max_error(pressure)) / global_max(scale);
}

/// Removes a PETSc option when the test ends (the database is global to the process).
struct ScopedOption {
    explicit ScopedOption(const char* name, const char* value = nullptr) : name_(name)
    {
        if (value) PetscOptionsSetValue(nullptr, name, value);
    }
    ~ScopedOption() { PetscOptionsClearValue(nullptr, name_); }
    const char* name_;
};

} // namespace

TEST(PressureSolver, DescribeShowsTheDefaults)
{
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    EXPECT_EQ(solver.describe(), "KSP cg, PC hypre(boomeramg), rtol 1e-08, max_it 1000");
}

TEST(PressureSolver, SolvesManufacturedLattice)
{
    const LatticeProblem p(MPI_COMM_WORLD, LatticeSpec{});
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    SolveResult result;
    const Real error = solve_relative_error(solver, p, result);
    EXPECT_TRUE(result.converged) << result.reason_name;
    EXPECT_GT(result.reason, 0);
    EXPECT_GT(result.iterations, 0);
    EXPECT_LT(result.iterations, 30); // BoomerAMG on a Laplacian: a handful of iterations
    EXPECT_LT(error, 1e-6);
    // Expected unknowns: every particle not on the top row and not excluded.
    std::int64_t unknowns = 0;
    for (std::int64_t c : p.global_category) unknowns += c == 0;
    EXPECT_EQ(solver.n_global_rows(), unknowns);
    EXPECT_GT(result.setup_seconds, 0.0);
    EXPECT_GT(result.solve_seconds, 0.0);
}

TEST(PressureSolver, DiagonalTermAndWideKernel)
{
    LatticeSpec spec;
    spec.k = 0.05;
    spec.radius = 4.0;
    spec.nx = 24;
    spec.ny = 20;
    const LatticeProblem p(MPI_COMM_WORLD, spec);
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    SolveResult result;
    EXPECT_LT(solve_relative_error(solver, p, result), 1e-6);
    EXPECT_TRUE(result.converged);
}

TEST(PressureSolver, MatrixIsSymmetricAndExactlyPreallocated)
{
    const LatticeProblem p(MPI_COMM_WORLD, LatticeSpec{});
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    solver.assemble(p.list, p.roles, p.n_rows_local, p.spec().coefficient, p.diag_extra);
    const MatrixCheck check = solver.check_matrix(1e-14);
    EXPECT_TRUE(check.symmetric);
    EXPECT_EQ(check.mallocs, 0.0);
    EXPECT_EQ(check.nonzeros, p.expected_nonzeros());
    EXPECT_EQ(check.isolated_rows, 0);
}

TEST(PressureSolver, RanksWithoutRowsTakePart)
{
    // At np >= 2 every row lives on rank 0 and the other ranks own nothing.
    LatticeSpec spec;
    int size = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    spec.column_begin.assign(static_cast<std::size_t>(size) + 1, spec.nx);
    spec.column_begin[0] = 0;
    const LatticeProblem p(MPI_COMM_WORLD, spec);
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    SolveResult result;
    EXPECT_LT(solve_relative_error(solver, p, result), 1e-6);
    EXPECT_TRUE(result.converged);
}

TEST(PressureSolver, PreviousSolutionIsTheInitialGuess)
{
    const LatticeProblem p(MPI_COMM_WORLD, LatticeSpec{});
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    solver.assemble(p.list, p.roles, p.n_rows_local, p.spec().coefficient, p.diag_extra);
    std::vector<Real> pressure(static_cast<std::size_t>(p.n_owned), 0.0);
    const SolveResult first = solver.solve(p.roles, p.rhs, pressure);
    ASSERT_TRUE(first.converged);
    const SolveResult second = solver.solve(p.roles, p.rhs, pressure);
    EXPECT_TRUE(second.converged);
    EXPECT_EQ(second.iterations, 0); // the guess already satisfies the tolerance
    EXPECT_GT(first.iterations, 0);
}

TEST(PressureSolver, ReusesMatrixUntilThePatternChanges)
{
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    SolveResult result;
    LatticeSpec spec;
    const LatticeProblem p1(MPI_COMM_WORLD, spec);
    EXPECT_LT(solve_relative_error(solver, p1, result), 1e-6);
    EXPECT_EQ(solver.matrix_creations(), 1);

    spec.coefficient = 2.5; // new values, same pattern
    spec.k = 0.01;
    const LatticeProblem p2(MPI_COMM_WORLD, spec);
    EXPECT_LT(solve_relative_error(solver, p2, result), 1e-6);
    EXPECT_EQ(solver.matrix_creations(), 1);

    spec.pattern_radius = 2.6; // same rows, fewer nonzeros
    const LatticeProblem p3(MPI_COMM_WORLD, spec);
    EXPECT_LT(solve_relative_error(solver, p3, result), 1e-6);
    EXPECT_EQ(solver.matrix_creations(), 2);
    // The KSP was reset for the new matrix but keeps its configuration.
    EXPECT_EQ(solver.describe(), "KSP cg, PC hypre(boomeramg), rtol 1e-08, max_it 1000");
    EXPECT_LT(result.iterations, 30);
    EXPECT_EQ(solver.check_matrix().mallocs, 0.0);
    EXPECT_EQ(solver.check_matrix().nonzeros, p3.expected_nonzeros());

    spec.exclude_modulus = 11; // different unknowns
    const LatticeProblem p4(MPI_COMM_WORLD, spec);
    EXPECT_LT(solve_relative_error(solver, p4, result), 1e-6);
    EXPECT_EQ(solver.matrix_creations(), 3);
    EXPECT_EQ(solver.n_global_rows(), [&] {
        std::int64_t n = 0;
        for (std::int64_t c : p4.global_category) n += c == 0;
        return n;
    }());
}

TEST(PressureSolver, PatternChangesOnOneRankOnly)
{
    // The rows are written into the matrix's own arrays and compared on the way; a rank whose
    // rows did not change keeps PETSc's compacted off-diagonal columns until it learns that
    // another rank's did, and must then give the new matrix global columns again. On 2 ranks
    // the pairs that lose their entries lie in columns 0-4, all on rank 0 and away from rank
    // 1's ghosts (columns 11-14), so rank 1's rows are unchanged.
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    SolveResult result;
    LatticeSpec spec;
    const LatticeProblem p1(MPI_COMM_WORLD, spec);
    ASSERT_LT(solve_relative_error(solver, p1, result), 1e-6);
    spec.pattern_radius = 2.6;
    spec.pattern_columns = 5;
    const LatticeProblem p2(MPI_COMM_WORLD, spec);
    EXPECT_LT(p2.expected_nonzeros(), p1.expected_nonzeros()) << "the pattern must change";
    EXPECT_LT(solve_relative_error(solver, p2, result), 1e-6);
    EXPECT_EQ(solver.matrix_creations(), 2);
    EXPECT_EQ(solver.check_matrix().nonzeros, p2.expected_nonzeros());
    // Back to p1: rank 1's rows again unchanged.
    EXPECT_LT(solve_relative_error(solver, p1, result), 1e-6);
    EXPECT_EQ(solver.matrix_creations(), 3);
    EXPECT_EQ(solver.check_matrix().nonzeros, p1.expected_nonzeros());
}

TEST(PressureSolver, NewPatternKeepsTheAmgOptions)
{
    // A new pattern resets the KSP (to free the old matrix first); the BoomerAMG options must
    // survive it: the reused solver takes the iterations of a fresh one on the new system.
    // Three smoothing sweeps instead of one change the iteration count, so a lost option
    // would show.
    LatticeSpec spec;
    const LatticeProblem first(MPI_COMM_WORLD, spec);
    spec.pattern_radius = 2.6;
    const LatticeProblem second(MPI_COMM_WORLD, spec);
    SolveResult reused, fresh, plain;
    PressureSolver c(MPI_COMM_WORLD, SolverConfig{}); // before the option is set
    ASSERT_LT(solve_relative_error(c, second, plain), 1e-6);

    const ScopedOption sweeps("-ppe_pc_hypre_boomeramg_grid_sweeps_all", "3");
    PressureSolver a(MPI_COMM_WORLD, SolverConfig{});
    ASSERT_LT(solve_relative_error(a, first, reused), 1e-6);
    ASSERT_LT(solve_relative_error(a, second, reused), 1e-6);
    ASSERT_EQ(a.matrix_creations(), 2);
    PressureSolver b(MPI_COMM_WORLD, SolverConfig{});
    ASSERT_LT(solve_relative_error(b, second, fresh), 1e-6);
    EXPECT_EQ(reused.iterations, fresh.iterations);
    EXPECT_NE(plain.iterations, fresh.iterations) << "the option must matter for this test";
}

TEST(PressureSolver, NoUnknownsAnywhere)
{
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    SolveResult result;
    const LatticeProblem p(MPI_COMM_WORLD, LatticeSpec{});
    EXPECT_LT(solve_relative_error(solver, p, result), 1e-6);

    LatticeSpec top_row_only;
    top_row_only.ny = 1; // every particle is Dirichlet
    const LatticeProblem empty(MPI_COMM_WORLD, top_row_only);
    solver.assemble(empty.list, empty.roles, empty.n_rows_local, 1.0, empty.diag_extra);
    EXPECT_EQ(solver.n_global_rows(), 0);
    std::vector<Real> pressure(static_cast<std::size_t>(empty.n_owned), 3.0);
    result = solver.solve(empty.roles, empty.rhs, pressure);
    EXPECT_TRUE(result.converged);
    EXPECT_EQ(result.reason_name, "NO_UNKNOWNS");
    EXPECT_EQ(result.iterations, 0);
    for (Real v : pressure) EXPECT_EQ(v, 3.0); // nothing written

    EXPECT_LT(solve_relative_error(solver, p, result), 1e-6);
    EXPECT_TRUE(result.converged);
    // The empty system made no matrix; p's matrix is still there with p's pattern (compared
    // with the matrix itself), so only its values are written again.
    EXPECT_EQ(solver.matrix_creations(), 1);
}

TEST(PressureSolver, KspTypeOptionIsHonoured)
{
    const ScopedOption ksp("-ppe_ksp_type", "gmres");
    const ScopedOption pc("-ppe_pc_type", "jacobi");
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    EXPECT_EQ(solver.describe().rfind("KSP gmres, PC jacobi,", 0), 0u) << solver.describe();
    const LatticeProblem p(MPI_COMM_WORLD, LatticeSpec{});
    SolveResult result;
    EXPECT_LT(solve_relative_error(solver, p, result), 1e-5);
    EXPECT_TRUE(result.converged);
    EXPECT_GT(result.iterations, 30); // Jacobi needs far more iterations than BoomerAMG
}

TEST(PressureSolver, OptionsFileRanksBetweenConfigAndCommandLine)
{
    int size = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    const std::string path = std::string(MPSFLOW_BINARY_DIR) + "/tests/ppe_test_np" +
                             std::to_string(size) + ".opts";
    if (world_rank_() == 0) std::ofstream(path) << "-ppe_ksp_type bcgs\n-ppe_ksp_max_it 77\n";
    MPI_Barrier(MPI_COMM_WORLD);
    SolverConfig config;
    config.options_file = path;
    {
        const ScopedOption a("-ppe_ksp_type"), b("-ppe_ksp_max_it"); // clears what the file set
        PressureSolver solver(MPI_COMM_WORLD, config);
        EXPECT_EQ(solver.describe(), "KSP bcgs, PC hypre(boomeramg), rtol 1e-08, max_it 77");
    }
    {
        const ScopedOption a("-ppe_ksp_type", "gmres"), b("-ppe_ksp_max_it");
        PressureSolver solver(MPI_COMM_WORLD, config);
        EXPECT_EQ(solver.describe(), "KSP gmres, PC hypre(boomeramg), rtol 1e-08, max_it 77");
    }
    MPI_Barrier(MPI_COMM_WORLD);
    if (world_rank_() == 0) std::remove(path.c_str());
}

TEST(PressureSolver, BadConfigurationIsAnInputError)
{
    SolverConfig missing;
    missing.options_file = "/nonexistent/ppe.opts";
    EXPECT_THROW(PressureSolver(MPI_COMM_WORLD, missing), InputError);
    SolverConfig bad_ksp;
    bad_ksp.ksp_type = "no_such_ksp";
    EXPECT_THROW(PressureSolver(MPI_COMM_WORLD, bad_ksp), InputError);
    SolverConfig bad_pc;
    bad_pc.pc_type = "no_such_pc";
    EXPECT_THROW(PressureSolver(MPI_COMM_WORLD, bad_pc), InputError);
    SolverConfig bad_it;
    bad_it.max_it = 0;
    EXPECT_THROW(PressureSolver(MPI_COMM_WORLD, bad_it), InputError);
}

TEST(PressureSolver, NonConvergenceIsReportedNotThrown)
{
    SolverConfig config;
    config.max_it = 1;
    config.rtol = 1e-14;
    PressureSolver solver(MPI_COMM_WORLD, config);
    const LatticeProblem p(MPI_COMM_WORLD, LatticeSpec{});
    SolveResult result;
    solve_relative_error(solver, p, result);
    EXPECT_FALSE(result.converged);
    EXPECT_LT(result.reason, 0);
    EXPECT_EQ(result.reason_name, "DIVERGED_ITS");
    EXPECT_EQ(result.iterations, 1);
    EXPECT_GT(result.residual_norm, 0.0);
}

TEST(PressureSolver, InconsistentRowCountThrowsOnEveryRank)
{
    int size = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    const LatticeProblem p(MPI_COMM_WORLD, LatticeSpec{});
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    const std::int64_t n = p.n_rows_local + (world_rank_() == size - 1 ? 1 : 0);
    EXPECT_THROW(solver.assemble(p.list, p.roles, n, 1.0, p.diag_extra), InternalError);
    // The solver stays usable afterwards.
    SolveResult result;
    EXPECT_LT(solve_relative_error(solver, p, result), 1e-6);
}

TEST(PressureSolver, SolveWithStaleRolesThrowsOnEveryRank)
{
    int size = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    const LatticeProblem p(MPI_COMM_WORLD, LatticeSpec{});
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    solver.assemble(p.list, p.roles, p.n_rows_local, p.spec().coefficient, p.diag_extra);
    std::vector<std::int64_t> roles = p.roles;
    if (world_rank_() == size - 1) std::swap(roles[0], roles[1]);
    std::vector<Real> pressure(static_cast<std::size_t>(p.n_owned), 0.0);
    EXPECT_THROW(solver.solve(roles, p.rhs, pressure), InternalError);
}
