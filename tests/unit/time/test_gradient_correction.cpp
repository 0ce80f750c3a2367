// The gradient correction (time/gradient_correction.hpp): the corrective matrix restores a
// linear pressure field's gradient where the neighbourhood is truncated, leaves a full lattice's
// gradient alone, skips surface particles and those below the floor, counts the virtual dummy
// columns of single-layer walls as the original scheme's dummy rows, and with `walls_only` acts
// only next to a wall.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mpsflow/bc/wall_columns.hpp"
#include "mpsflow/core/sym_tensor.hpp"
#include "mpsflow/geometry/dummy_rows.hpp"
#include "mpsflow/geometry/wall_sampling.hpp"
#include "mpsflow/mps/kernel.hpp"
#include "mpsflow/mps/lattice_constants.hpp"
#include "mpsflow/mps/operators.hpp"
#include "mpsflow/time/gradient_correction.hpp"
#include "mpsflow/time/pressure_gradient.hpp"

namespace mpsflow {
namespace {

constexpr Real kL0 = 0.01;
constexpr Real kRe = 2.1 * kL0;
constexpr Real kRlap = 4.0 * kL0;
constexpr Real kRhoG = 1000.0 * 9.81;

Vec2 v(Real x, Real y)
{
    return Vec2{{x, y}};
}

void push(Particles& p, Kind kind, const Vec2& x, Real pressure, GlobalId id)
{
    ParticleRecord r;
    r.kind = kind;
    r.position = x;
    r.pressure = pressure;
    r.id = id;
    p.push_owned(r);
}

/// Fluid rows y = 0, -l0, ..., -rows l0 over |x| <= 8 l0, hydrostatic below y = 0
/// (p = -rho g y); the particle at the origin is returned in `centre`.
Particles half_lattice(int rows, LocalIndex& centre)
{
    Particles p;
    GlobalId id = 0;
    for (int j = 0; j >= -rows; --j)
        for (int i = -8; i <= 8; ++i) {
            if (i == 0 && j == 0) centre = static_cast<LocalIndex>(id);
            push(p, Kind::fluid, v(i * kL0, j * kL0), -kRhoG * j * kL0, id++);
        }
    return p;
}

NeighborList neighbours(const Particles& p)
{
    NeighborList list;
    list.build(p.position, p.n_local(), kRlap);
    compute_weights(list, KernelType::standard, kRe, kRlap);
    return list;
}

Real lattice_n0()
{
    return lattice_constants(KernelType::standard, kL0, kRe, kRlap).n0;
}

std::vector<VecD> plain_gradient(const NeighborList& list, const Particles& p)
{
    GradientParams gp;
    gp.n0 = lattice_n0();
    std::vector<VecD> grad;
    pressure_gradient(gp, list, p, grad);
    return grad;
}

GradientCorrection correction(Real floor = 0.4)
{
    GradientCorrection c;
    c.n0 = lattice_n0();
    c.floor = floor;
    return c;
}

TEST(SymTensor2, EigenvalueAndSolve)
{
    SymTensor2 m;
    m.xx = 2;
    m.xy = 1;
    m.yy = 2;
    EXPECT_NEAR(m.min_eigenvalue(), 1.0, 1e-15);
    EXPECT_NEAR(m.determinant(), 3.0, 1e-15);
    const Vec2 x = m.solve(v(3.0, 3.0));
    EXPECT_NEAR(x[0], 1.0, 1e-15);
    EXPECT_NEAR(x[1], 1.0, 1e-15);
}

TEST(GradientCorrection, TruncatedNeighbourhoodGetsTheLinearGradientBack)
{
    // The top row of a hydrostatic lattice: its own pressure is its neighbourhood's minimum, so
    // eq. 3 gives M grad P exactly, with M_yy about half: the plain gradient is too weak, the
    // corrected one is -rho g.
    LocalIndex c = 0;
    const Particles p = half_lattice(6, c);
    const NeighborList list = neighbours(p);
    std::vector<VecD> grad = plain_gradient(list, p);
    const SymTensor2 m = moment_matrix(correction(), list, p, c);
    ASSERT_GE(m.min_eigenvalue(), 0.4);   // corrected at the default floor
    ASSERT_LT(m.min_eigenvalue(), 0.9);   // and truncated
    EXPECT_LT(std::abs(grad[c][1]), 0.8 * kRhoG);   // the plain gradient falls short
    correct_gradient(correction(), list, p, grad);
    EXPECT_NEAR(grad[c][0], 0.0, 1e-9 * kRhoG);
    EXPECT_NEAR(grad[c][1], -kRhoG, 1e-9 * kRhoG);
}

TEST(GradientCorrection, FullLatticeIsLeftAsItIs)
{
    // Deep in the lattice M is the identity (square-lattice symmetry, n = n0): correcting
    // changes nothing.
    LocalIndex c = 0;
    Particles p = half_lattice(8, c);
    const auto deep = static_cast<LocalIndex>(c + 4 * 17);   // (0, -4 l0)
    ASSERT_NEAR(p.position[deep][1], -4 * kL0, 1e-12);
    const NeighborList list = neighbours(p);
    const SymTensor2 m = moment_matrix(correction(), list, p, deep);
    EXPECT_NEAR(m.xx, 1.0, 1e-12);
    EXPECT_NEAR(m.yy, 1.0, 1e-12);
    EXPECT_NEAR(m.xy, 0.0, 1e-12);
    const std::vector<VecD> before = plain_gradient(list, p);
    std::vector<VecD> after = before;
    correct_gradient(correction(), list, p, after);
    EXPECT_NEAR(after[deep][0], before[deep][0], 1e-9 * kRhoG);
    EXPECT_NEAR(after[deep][1], before[deep][1], 1e-9 * kRhoG);
}

TEST(GradientCorrection, SurfaceParticlesAndThoseBelowTheFloorAreSkipped)
{
    LocalIndex c = 0;
    Particles p = half_lattice(6, c);
    const NeighborList list = neighbours(p);
    const std::vector<VecD> before = plain_gradient(list, p);

    std::vector<VecD> grad = before;   // a floor above the top row's eigenvalue
    correct_gradient(correction(0.95), list, p, grad);
    EXPECT_EQ(grad[c][1], before[c][1]);

    p.flags[c] |= flag::surface;        // the default floor, but a surface particle
    grad = before;
    correct_gradient(correction(), list, p, grad);
    EXPECT_EQ(grad[c][1], before[c][1]);
}

TEST(GradientCorrection, CountsTheColumnsAsTheDummyRows)
{
    // Fluid over a straight single-layer wall: M with the virtual columns equals M with the
    // original scheme's dummy rows as particles; without the columns it does not.
    WallSpec w;
    w.type = WallSpec::Type::polyline;
    w.points = {v(-0.2, 0.0), v(0.2, 0.0)};
    w.fluid_side = FluidSide::left;
    w.where = "t:1";
    const std::vector<WallPoint> walls = sample_walls({w}, kL0);
    const int rows = 4;

    auto scene = [&](bool with_dummies) {
        Particles p;
        GlobalId id = 0;
        for (const WallPoint& wp : walls) {
            ParticleRecord r;
            r.kind = Kind::wall;
            r.position = wp.position;
            r.normal = wp.normal;
            r.curvature = wp.curvature;
            r.id = id++;
            p.push_owned(r);
        }
        for (int j = 1; j <= 4; ++j)
            for (int i = -6; i <= 6; ++i) push(p, Kind::fluid, v(i * kL0, j * kL0), 0.0, id++);
        if (with_dummies)
            for (const DummyPoint& d : dummy_rows(walls, kL0, rows))
                push(p, Kind::dummy, d.position, 0.0, id++);
        return p;
    };
    const Particles single = scene(false);
    const Particles dummies = scene(true);
    const NeighborList list_single = neighbours(single);
    const NeighborList list_dummies = neighbours(dummies);

    GradientCorrection with_columns = correction();
    with_columns.columns = true;
    with_columns.wall.kernel = KernelType::standard;
    with_columns.wall.l0 = kL0;
    with_columns.wall.r_e = kRe;
    with_columns.wall.r_lap = kRlap;
    with_columns.wall.rows = rows;

    const auto first_fluid = static_cast<LocalIndex>(walls.size());
    int checked = 0;
    for (LocalIndex i = first_fluid; i < first_fluid + 4 * 13; ++i) {
        if (std::abs(single.position[i][0]) > 2 * kL0) continue;   // away from the ends
        const SymTensor2 a = moment_matrix(with_columns, list_single, single, i);
        const SymTensor2 b = moment_matrix(correction(), list_dummies, dummies, i);
        EXPECT_NEAR(a.xx, b.xx, 1e-12) << i;
        EXPECT_NEAR(a.xy, b.xy, 1e-12) << i;
        EXPECT_NEAR(a.yy, b.yy, 1e-12) << i;
        ++checked;
    }
    EXPECT_EQ(checked, 4 * 5);
    // `walls`: only the particles with a wall particle within r_e (the first two rows here),
    // the others as they are; on the half lattice without walls, none.
    std::vector<VecD> grad(single.position.size(), v(1.0, 1.0));
    const long all = correct_gradient(with_columns, list_single, single, grad);
    GradientCorrection walls_only = with_columns;
    walls_only.walls_only = true;
    grad.assign(single.position.size(), v(1.0, 1.0));
    const long near = correct_gradient(walls_only, list_single, single, grad);
    long expected = 0;
    for (LocalIndex i = first_fluid; i < single.n_local(); ++i) {
        Real d = 1e300;
        for (LocalIndex k = 0; k < first_fluid; ++k)
            d = std::min(d, norm(single.position[k] - single.position[i]));
        if (d < kRe && moment_matrix(walls_only, list_single, single, i).min_eigenvalue() >= 0.4)
            ++expected;
    }
    EXPECT_EQ(near, expected);
    EXPECT_GT(near, 0);
    EXPECT_LT(near, all);
    LocalIndex c = 0;
    const Particles half = half_lattice(6, c);
    const NeighborList half_list = neighbours(half);
    std::vector<VecD> half_grad(half.position.size(), v(1.0, 1.0));
    GradientCorrection no_walls = correction();
    no_walls.walls_only = true;
    EXPECT_EQ(correct_gradient(no_walls, half_list, half, half_grad), 0);
    EXPECT_GT(correct_gradient(correction(), half_list, half, half_grad), 0);

    // The first fluid row without its columns: M_yy short of the dummies' value.
    const LocalIndex first_row = first_fluid + 6;   // (0, l0)
    ASSERT_NEAR(single.position[first_row][0], 0.0, 1e-12);
    EXPECT_LT(moment_matrix(correction(), list_single, single, first_row).yy,
              moment_matrix(correction(), list_dummies, dummies, first_row).yy - 0.01);
}

} // namespace
} // namespace mpsflow
