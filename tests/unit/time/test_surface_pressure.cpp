// The free-surface Dirichlet value (time/surface_pressure.hpp): a flat surface under gravity
// gets rho g s l0, a surface that faces down or sideways gets 0, only Dirichlet fluid/inlet
// surface particles get a value, and the value enters the neighbours' rows with the PPE's
// sign: a Laplace problem whose Dirichlet particles all carry P_s solves to P_s everywhere.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "../driver/petsc_environment.hpp"
#include "source_fixture.hpp"
#include "mpsflow/io/case.hpp"
#include "mpsflow/mps/kernel.hpp"
#include "mpsflow/mps/operators.hpp"
#include "mpsflow/ppe/pressure_solver.hpp"
#include "mpsflow/time/surface_pressure.hpp"

namespace mpsflow {
namespace {

constexpr Real kL0 = 0.01;
constexpr Real kRe = 2.1 * kL0;
constexpr Real kRlap = 4.0 * kL0;
constexpr Real kRho = 1000.0;
constexpr Real kG = 9.81;

using mpsflow_test::v;

/// Fluid rows y = 0, -l0, ..., -rows l0 over |x| <= half l0; the top row flagged surface.
/// (With `up`, the rows go upwards from y = 0 instead: the surface row is the underside.)
Particles slab(int rows, int half, bool up = false)
{
    Particles p;
    GlobalId id = 0;
    for (int j = 0; j <= rows; ++j)
        for (int i = -half; i <= half; ++i) {
            ParticleRecord r;
            r.kind = Kind::fluid;
            r.position = v(i * kL0, (up ? j : -j) * kL0);
            r.flags = j == 0 ? flag::surface : 0;
            r.id = id++;
            p.push_owned(r);
        }
    return p;
}

NeighborList neighbours(const Particles& p)
{
    return mpsflow_test::make_list(p, kRe, kRlap);   // source_fixture.hpp
}

/// kDirichlet for surface particles, 0 (an unknown; the numbering does not matter here) else.
std::vector<std::int64_t> surface_roles(const Particles& p)
{
    std::vector<std::int64_t> roles(static_cast<std::size_t>(p.n_total()), 0);
    for (LocalIndex i = 0; i < p.n_total(); ++i)
        if (p.flags[i] & flag::surface) roles[i] = kDirichlet;
    return roles;
}

SurfaceValueParams params(Real s = 0.5)
{
    SurfaceValueParams sp;
    sp.rho = kRho;
    sp.gravity = v(0, -kG);
    sp.depth = s * kL0;
    return sp;
}

LocalIndex at(const Particles& p, Real x, Real y)
{
    for (LocalIndex i = 0; i < p.n_total(); ++i)
        if (std::abs(p.position[i][0] - x) < 1e-12 && std::abs(p.position[i][1] - y) < 1e-12)
            return i;
    ADD_FAILURE() << "no particle at " << x << ", " << y;
    return 0;
}

TEST(SurfaceValues, FlatSurfaceGetsThePressureAtTheDepth)
{
    const Particles p = slab(6, 8);
    const NeighborList list = neighbours(p);
    std::vector<Real> value;
    surface_values(params(), list, p, surface_roles(p), value);
    ASSERT_EQ(value.size(), static_cast<std::size_t>(p.n_total()));
    // In the middle the weighted centre is straight below: m = -y, g.m = g.
    EXPECT_NEAR(value[at(p, 0, 0)], kRho * kG * 0.5 * kL0, 1e-9 * kRho * kG * kL0);
    // At the slab's corner the centre is below and inward: 0 < g.m < g.
    const Real corner = value[at(p, 8 * kL0, 0)];
    EXPECT_GT(corner, 0.1 * kRho * kG * 0.5 * kL0);
    EXPECT_LT(corner, 0.99 * kRho * kG * 0.5 * kL0);
    // Interior particles are no surface particles: 0.
    EXPECT_EQ(value[at(p, 0, -3 * kL0)], 0.0);
    // The value scales with the depth; depth 0 is the printed method.
    std::vector<Real> deeper;
    surface_values(params(1.0), list, p, surface_roles(p), deeper);
    EXPECT_NEAR(deeper[at(p, 0, 0)], 2 * value[at(p, 0, 0)], 1e-9);
    surface_values(params(0.0), list, p, surface_roles(p), deeper);
    for (Real d : deeper) EXPECT_EQ(d, 0.0);
}

TEST(SurfaceValues, UndersideAndSidewaysSurfacesKeepZero)
{
    // The surface row is the underside of a slab (a jet's lower surface): g.m < 0 -> 0.
    const Particles below = slab(6, 8, true);
    std::vector<Real> value;
    surface_values(params(), neighbours(below), below, surface_roles(below), value);
    for (Real d : value) EXPECT_EQ(d, 0.0);
    // Gravity along the surface (a vertical front): g.m = 0 in the middle of the row.
    const Particles flat = slab(6, 8);
    SurfaceValueParams sideways = params();
    sideways.gravity = v(kG, 0);
    surface_values(sideways, neighbours(flat), flat, surface_roles(flat), value);
    EXPECT_NEAR(value[at(flat, 0, 0)], 0.0, 1e-9);
}

TEST(SurfaceValues, OnlyDirichletFluidOrInletSurfaceParticles)
{
    Particles p = slab(6, 8);
    const LocalIndex mid = at(p, 0, 0), wall = at(p, kL0, 0), inlet = at(p, -kL0, 0),
                     unknown = at(p, 2 * kL0, 0);
    p.kind[wall] = Kind::wall;
    p.kind[inlet] = Kind::inlet;
    std::vector<std::int64_t> roles = surface_roles(p);
    roles[unknown] = 5;   // flagged surface, but an unknown (a pinned group's particle is the other way round)
    std::vector<Real> value;
    surface_values(params(), neighbours(p), p, roles, value);
    EXPECT_GT(value[mid], 0.0);
    EXPECT_GT(value[inlet], 0.0);
    EXPECT_EQ(value[wall], 0.0);
    EXPECT_EQ(value[unknown], 0.0);
}

TEST(SurfaceValues, AddedToUnknownRowsOverDirichletNeighboursOnly)
{
    const Particles p = slab(6, 8);
    const NeighborList list = neighbours(p);
    std::vector<std::int64_t> roles = surface_roles(p);
    const LocalIndex excluded = at(p, 0, 0);
    roles[excluded] = kExcluded;   // an excluded neighbour's value must not count
    std::vector<Real> value(static_cast<std::size_t>(p.n_total()));
    for (LocalIndex i = 0; i < p.n_total(); ++i) value[i] = 1.0 + 0.1 * i;
    const Real c = 0.37;
    std::vector<Real> rhs(static_cast<std::size_t>(p.n_local()), 2.0);
    const long changed = add_dirichlet_values(list, roles, value, c, rhs);
    long expected_changed = 0;
    for (LocalIndex i = 0; i < p.n_local(); ++i) {
        Real expected = 2.0;
        if (roles[i] >= 0) {
            Real sum = 0;
            for (LocalIndex j = 0; j < p.n_total(); ++j) {
                const Real r = norm(p.position[j] - p.position[i]);
                if (j == i || r >= kRlap || (roles[j] != kDirichlet && roles[j] != kDirichletNoRow))
                    continue;
                sum += kernel_weight(KernelType::standard, r, kRlap) * value[j];
            }
            expected += c * sum;
            expected_changed += sum != 0;
        }
        EXPECT_NEAR(rhs[i], expected, 1e-12) << "particle " << i;
    }
    EXPECT_EQ(changed, expected_changed);
    EXPECT_GT(changed, 0);
}

TEST(SurfaceValues, LaplaceProblemSolvesToTheDirichletValue)
{
    // No source: c sum_j w (P_i - P_j) = c sum_{j Dirichlet} w P_s. With the same P_s on every
    // Dirichlet particle the solution is P = P_s on every unknown connected to them (with the
    // opposite sign convention it would be -P_s).
    const Particles p = slab(8, 8);
    const NeighborList list = neighbours(p);
    std::vector<std::int64_t> roles = surface_roles(p);
    std::vector<char> active(static_cast<std::size_t>(p.n_local()));
    for (LocalIndex i = 0; i < p.n_local(); ++i) active[i] = roles[i] != kDirichlet;
    const std::int64_t n_rows = number_rows(MPI_COMM_WORLD, active, roles);
    std::vector<Real> value;
    surface_values(params(), list, p, roles, value);
    const Real ps = kRho * kG * 0.5 * kL0;
    for (LocalIndex i = 0; i < p.n_total(); ++i)
        if (roles[i] == kDirichlet) value[i] = ps;   // the same value everywhere
    const Real c = 0.37;
    std::vector<Real> rhs(static_cast<std::size_t>(p.n_local()), 0.0);
    add_dirichlet_values(list, roles, value, c, rhs);

    SolverConfig config;
    config.rtol = 1e-12;
    PressureSolver solver(MPI_COMM_WORLD, config);
    solver.assemble(list, roles, n_rows, c);
    std::vector<Real> pressure(static_cast<std::size_t>(p.n_local()), 0.0);
    const SolveResult result = solver.solve(roles, rhs, pressure);
    ASSERT_TRUE(result.converged) << result.reason_name;
    for (LocalIndex i = 0; i < p.n_local(); ++i)
        if (roles[i] >= 0) EXPECT_NEAR(pressure[i], ps, 1e-6 * ps) << "particle " << i;
}

} // namespace
} // namespace mpsflow
