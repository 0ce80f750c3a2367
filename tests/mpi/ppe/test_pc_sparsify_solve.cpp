// PressureSolver::set_pc_drop: BoomerAMG built from the matrix without its weak pairs. CG
// still solves the full matrix, so the answer is the manufactured one to the same bound and
// the same as without the option; a preconditioner too poor to converge in max_it is
// replaced by the full matrix's for that solve. Run at np 1 and 2 (off-diagonal blocks).
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>

#include "lattice_problem.hpp"
#include "mpsflow/ppe/pressure_solver.hpp"

using namespace mpsflow;
using test::LatticeProblem;
using test::global_max;
using test::LatticeSpec;

namespace {

LatticeSpec wide_kernel()
{
    LatticeSpec spec;
    spec.radius = 4.0; // r_e,lap = 4 l0, as the original scheme: ~45 entries per row
    return spec;
}

std::vector<Real> solve(PressureSolver& solver, const LatticeProblem& p, SolveResult& result)
{
    solver.assemble(p.list, p.roles, p.n_rows_local, p.spec().coefficient, p.diag_extra);
    std::vector<Real> pressure(static_cast<std::size_t>(p.n_owned), 0.0);
    result = solver.solve(p.roles, p.rhs, pressure);
    return pressure;
}

Real relative_error(const LatticeProblem& p, const std::vector<Real>& pressure)
{
    Real scale = 0;
    for (Real v : p.exact) scale = std::max(scale, std::abs(v));
    return global_max(p.max_error(pressure)) / global_max(scale);
}

} // namespace

TEST(PcSparsifySolve, SameAnswerFromASparserPreconditioner)
{
    const LatticeProblem p(MPI_COMM_WORLD, wide_kernel());
    const Real c = p.spec().coefficient;
    PressureSolver full(MPI_COMM_WORLD, SolverConfig{});
    PressureSolver sparse(MPI_COMM_WORLD, SolverConfig{});
    sparse.set_pc_drop(c * test::kernel(2.5, p.spec().radius));
    SolveResult r_full, r_sparse;
    const std::vector<Real> a = solve(full, p, r_full);
    const std::vector<Real> b = solve(sparse, p, r_sparse);
    ASSERT_TRUE(r_full.converged);
    ASSERT_TRUE(r_sparse.converged) << r_sparse.reason_name;
    EXPECT_LT(relative_error(p, b), 1e-6);
    Real difference = 0, scale = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        difference = std::max(difference, std::abs(a[i] - b[i]));
        scale = std::max(scale, std::abs(a[i]));
    }
    EXPECT_LT(global_max(difference) / global_max(scale), 1e-6);
    EXPECT_EQ(sparse.pc_fallbacks(), 0);
    EXPECT_TRUE(sparse.pc_drop_active());
    EXPECT_FALSE(full.pc_drop_active());
    const auto [kept, dropped] = sparse.pc_entries();
    const double nonzeros = sparse.check_matrix().nonzeros;
    EXPECT_GT(dropped, 0.3 * nonzeros);  // pairs between 2.5 and 4 l0: about half
    EXPECT_DOUBLE_EQ(kept + dropped, nonzeros);
    EXPECT_EQ(full.pc_entries().first, 0.0);
    // A second assembly (same pattern) rebuilds the sparser matrix from the new values.
    SolveResult again;
    const std::vector<Real> c2 = solve(sparse, p, again);
    EXPECT_TRUE(again.converged);
    EXPECT_LT(relative_error(p, c2), 1e-6);
    EXPECT_EQ(sparse.pc_setups(), 2);
}

TEST(PcSparsifySolve, PoorPreconditionerFallsBackToTheFullMatrix)
{
    // Dropping every off-diagonal entry leaves the row sums: zero on interior rows, where the
    // safety net keeps a_ii, so AMG gets (nearly) the diagonal and CG cannot reach 1e-8 in 25
    // iterations; the full matrix's AMG can.
    const LatticeProblem p(MPI_COMM_WORLD, wide_kernel());
    SolverConfig config;
    config.max_it = 25;
    PressureSolver solver(MPI_COMM_WORLD, config);
    solver.set_pc_drop(1e30);
    SolveResult result;
    const std::vector<Real> pressure = solve(solver, p, result);
    EXPECT_TRUE(result.converged) << result.reason_name;
    EXPECT_EQ(solver.pc_fallbacks(), 1);
    EXPECT_GT(result.iterations, 25); // both attempts counted
    EXPECT_LT(relative_error(p, pressure), 1e-6);
}

TEST(PcSparsifySolve, NegativeThresholdIsRejected)
{
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    EXPECT_ANY_THROW(solver.set_pc_drop(-1.0));
}

TEST(PcSparsifySolve, KeptHierarchyOfTheSparserMatrixIsReused)
{
    // -ppe_pc_refresh 3: the first solve builds the hierarchy from the sparser matrix, the two
    // after it reuse that hierarchy while CG solves the full (re-assembled) matrix.
    const LatticeProblem p(MPI_COMM_WORLD, wide_kernel());
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    solver.set_pc_drop(p.spec().coefficient * test::kernel(2.5, p.spec().radius));
    solver.set_pc_refresh(3);
    for (int k = 0; k < 3; ++k) {
        SolveResult result;
        const std::vector<Real> pressure = solve(solver, p, result);
        EXPECT_TRUE(result.converged) << "solve " << k << ": " << result.reason_name;
        EXPECT_LT(relative_error(p, pressure), 1e-6) << "solve " << k;
    }
    EXPECT_EQ(solver.pc_setups(), 1);
    EXPECT_EQ(solver.pc_fallbacks(), 0);
}

TEST(PcSparsifySolve, OtherPreconditionersGetTheFullMatrix)
{
    // A PC other than BoomerAMG (here Jacobi) is the user's choice for A itself: nothing is
    // dropped, whatever set_pc_drop says.
    const LatticeProblem p(MPI_COMM_WORLD, wide_kernel());
    SolverConfig config;
    config.pc_type = "jacobi";
    PressureSolver solver(MPI_COMM_WORLD, config);
    solver.set_pc_drop(p.spec().coefficient * test::kernel(2.5, p.spec().radius));
    SolveResult result;
    const std::vector<Real> pressure = solve(solver, p, result);
    EXPECT_TRUE(result.converged) << result.reason_name;
    EXPECT_LT(relative_error(p, pressure), 1e-6);
    EXPECT_EQ(solver.pc_entries().second, 0.0);
    EXPECT_EQ(solver.pc_fallbacks(), 0);
    EXPECT_FALSE(solver.pc_drop_active());
}
