// PressureSolver performance options: preconditioner reuse (set_pc_refresh, -ppe_pc_refresh)
// must keep the answers (checked against the manufactured P*), rebuild when it must, and the
// BoomerAMG defaults must apply only where the user set nothing. Run at np 1 (the particles
// layout) and np 2 (the unknowns layout).
#include <gtest/gtest.h>
#include <mpi.h>
#include <petscsys.h>

#include <sstream>

#include "lattice_problem.hpp"
#include "mpsflow/core/error.hpp"
#include "mpsflow/ppe/pressure_solver.hpp"

using namespace mpsflow;
using test::LatticeProblem;
using test::global_max;
using test::LatticeSpec;

namespace {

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

/// Sets a PETSc option for the test's lifetime (the database is global to the process).
struct ScopedOption {
    ScopedOption(const char* name, const char* value) : name_(name)
    {
        PetscOptionsSetValue(nullptr, name, value);
    }
    ~ScopedOption() { PetscOptionsClearValue(nullptr, name_); }
    const char* name_;
};

/// The value KSPView prints after `key` on its line ("" if there is no such line).
std::string view_value(const std::string& view, const std::string& key)
{
    std::istringstream lines(view);
    for (std::string line; std::getline(lines, line);) {
        const auto at = line.find(key);
        if (at == std::string::npos) continue;
        std::string rest = line.substr(at + key.size());
        rest.erase(0, rest.find_first_not_of(' '));
        return rest;
    }
    return "";
}

bool option_set(const char* name)
{
    PetscBool set = PETSC_FALSE;
    PetscOptionsHasName(nullptr, nullptr, name, &set);
    return set == PETSC_TRUE;
}

} // namespace

TEST(PcRefresh, DefaultRebuildsEverySolve)
{
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    EXPECT_EQ(solver.pc_refresh(), 1);
    const LatticeProblem p(MPI_COMM_WORLD, LatticeSpec{});
    SolveResult result;
    for (int k = 0; k < 3; ++k) EXPECT_LT(solve_relative_error(solver, p, result), 1e-6);
    EXPECT_EQ(solver.pc_setups(), 3);
}

TEST(PcRefresh, ReusedHierarchyKeepsTheAnswer)
{
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    solver.set_pc_refresh(3);
    EXPECT_EQ(solver.pc_refresh(), 3);
    LatticeSpec spec;
    const LatticeProblem p1(MPI_COMM_WORLD, spec);
    spec.coefficient = 0.9; // same pattern, other values: the reused hierarchy is stale
    spec.k = 0.02;
    const LatticeProblem p2(MPI_COMM_WORLD, spec);
    SolveResult result;
    for (int k = 0; k < 6; ++k) {
        EXPECT_LT(solve_relative_error(solver, k % 2 ? p2 : p1, result), 1e-6) << "solve " << k;
        EXPECT_TRUE(result.converged);
        EXPECT_LT(result.iterations, 40);
    }
    EXPECT_EQ(solver.pc_setups(), 2); // solves 0 and 3
}

TEST(PcRefresh, NewRowsForceARebuild)
{
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    solver.set_pc_refresh(10);
    LatticeSpec spec;
    const LatticeProblem p1(MPI_COMM_WORLD, spec);
    spec.exclude_modulus = 11; // other unknowns, other row count
    const LatticeProblem p2(MPI_COMM_WORLD, spec);
    SolveResult result;
    EXPECT_LT(solve_relative_error(solver, p1, result), 1e-6);
    EXPECT_LT(solve_relative_error(solver, p1, result), 1e-6); // reused
    EXPECT_EQ(solver.pc_setups(), 1);
    EXPECT_LT(solve_relative_error(solver, p2, result), 1e-6); // new rows: rebuilt
    EXPECT_EQ(solver.pc_setups(), 2);
    EXPECT_LT(solve_relative_error(solver, p1, result), 1e-6);
    EXPECT_EQ(solver.pc_setups(), 3);
}

TEST(PcRefresh, OptionWinsAndIsChecked)
{
    {
        const ScopedOption refresh("-ppe_pc_refresh", "4");
        PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
        solver.set_pc_refresh(2);
        EXPECT_EQ(solver.pc_refresh(), 4);
    }
    {
        const ScopedOption refresh("-ppe_pc_refresh", "0");
        EXPECT_THROW(PressureSolver(MPI_COMM_WORLD, SolverConfig{}), InputError);
    }
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    EXPECT_THROW(solver.set_pc_refresh(0), InternalError);
}

TEST(AmgDefaults, AppliedAndLeaveNoOptionsBehind)
{
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    const std::string view = solver.ksp_view();
    EXPECT_EQ(view_value(view, "Coarsen type"), "HMIS") << view;
    EXPECT_EQ(view_value(view, "Interpolation type"), "direct");
    EXPECT_EQ(view_value(view, "Relax down"), "SOR/Jacobi");
    EXPECT_EQ(view_value(view, "Relax up"), "backward-SOR/Jacobi");
    EXPECT_FALSE(option_set("-ppe_pc_hypre_boomeramg_coarsen_type"));
    EXPECT_FALSE(option_set("-ppe_pc_hypre_boomeramg_relax_type_down"));
    // Still a working solver.
    const LatticeProblem p(MPI_COMM_WORLD, LatticeSpec{});
    SolveResult result;
    EXPECT_LT(solve_relative_error(solver, p, result), 1e-6);
    EXPECT_LT(result.iterations, 30);
}

TEST(AmgDefaults, UserOptionsWin)
{
    const ScopedOption coarsen("-ppe_pc_hypre_boomeramg_coarsen_type", "PMIS");
    const ScopedOption relax("-ppe_pc_hypre_boomeramg_relax_type_all", "Jacobi");
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    const std::string view = solver.ksp_view();
    EXPECT_EQ(view_value(view, "Coarsen type"), "PMIS") << view;
    EXPECT_EQ(view_value(view, "Interpolation type"), "direct"); // not set by the user
    EXPECT_EQ(view_value(view, "Relax down"), "Jacobi");          // relax_type_all wins
    EXPECT_EQ(view_value(view, "Relax up"), "Jacobi");
    EXPECT_TRUE(option_set("-ppe_pc_hypre_boomeramg_coarsen_type")); // the user's stays
}

TEST(AmgDefaults, NotAddedForOtherPreconditioners)
{
    const ScopedOption pc("-ppe_pc_type", "jacobi");
    PressureSolver solver(MPI_COMM_WORLD, SolverConfig{});
    EXPECT_EQ(view_value(solver.ksp_view(), "Coarsen type"), "");
    EXPECT_FALSE(option_set("-ppe_pc_hypre_boomeramg_interp_type"));
}
