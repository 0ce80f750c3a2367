// MPS operators (METHOD.md section 2) on a square lattice, where they are exact for low-order
// fields, and on hand-computed small configurations.
//
// Why the lattice results are exact. Let s = r_j - r_i run over the lattice sites around an
// interior particle i (all sites within the radius present). The square lattice is symmetric
// under s -> -s, under swapping the axes and under s_x -> -s_x; w depends on |s| only. Hence
//   sum s w = 0,   sum s_x s_y w / |s|^2 = 0,   sum s_x^2 w / |s|^2 = sum s_y^2 w / |s|^2 = n0 / d,
//   sum s_x^2 w_lap = sum s_y^2 w_lap = (1/d) sum |s|^2 w_lap = lambda n0_lap / d.
// Gradient (eq. 3) of phi = a.x + c: phi_j - phi'_i = a.s + (phi_i - phi'_i). The first part
//   gives d/n0 sum (a.s) s w / |s|^2 = d/n0 (n0/d) a = a; the constant (phi_i - phi'_i)
//   multiplies sum s w / |s|^2 = 0. So the minimum correction does not spoil exactness.
// Laplacian (eq. 4) of phi = |x|^2: phi_j - phi_i = 2 x_i.s + |s|^2, so
//   2d/(n0_lap lambda) [2 x_i . sum s w_lap + sum |s|^2 w_lap] = 2d/(n0_lap lambda) lambda n0_lap
//   = 2d, the exact Laplacian, provided lambda and n0_lap come from the same lattice (eq. 5).
//   Likewise phi = x^2 gives 2d/(n0_lap lambda) (lambda n0_lap / d) = 2 and phi = x y gives 0.
// PND (eq. 7) of an interior particle is by definition n0 (and n0_lap).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mpsflow/core/error.hpp"
#include "mpsflow/mps/kernel.hpp"
#include "mpsflow/mps/operators.hpp"

namespace mpsflow {
namespace {

constexpr Real kL0 = 0.01;
constexpr int kSide = 31;

struct Lattice {
    std::vector<VecD> position;
    std::vector<char> interior;  // all sites within 4 l0 present
};

// kSide x kSide sites, spacing kL0, offset so that coordinates are not symmetric about 0.
Lattice make_lattice()
{
    Lattice lat;
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) {
            lat.position.push_back(VecD{{0.37 + x * kL0, -0.21 + y * kL0}});
            const int edge = std::min(std::min(x, y), std::min(kSide - 1 - x, kSide - 1 - y));
            lat.interior.push_back(edge >= 5 ? 1 : 0);
        }
    return lat;
}

class LatticeOperators : public ::testing::TestWithParam<KernelType> {
  protected:
    void SetUp() override
    {
        lat_ = make_lattice();
        c_ = lattice_constants(GetParam(), kL0, 2.1 * kL0, 4.0 * kL0);
        list_.build(lat_.position, static_cast<LocalIndex>(lat_.position.size()), 4.0 * kL0);
        compute_weights(list_, GetParam(), 2.1 * kL0, 4.0 * kL0);
    }
    std::size_t n() const { return lat_.position.size(); }
    Lattice lat_;
    LatticeConstants c_;
    NeighborList list_;
};

TEST_P(LatticeOperators, WeightsFollowTheKernelAndVanishOutsideEachRadius)
{
    ASSERT_EQ(list_.w.size(), static_cast<std::size_t>(list_.n_pairs()));
    for (std::size_t k = 0; k < list_.w.size(); ++k) {
        const Real r = list_.distance[k];
        EXPECT_NEAR(list_.w[k], kernel_weight(GetParam(), r, 2.1 * kL0), 1e-12);
        EXPECT_NEAR(list_.w_lap[k], kernel_weight(GetParam(), r, 4.0 * kL0), 1e-12);
        if (r >= 2.1 * kL0) EXPECT_EQ(list_.w[k], 0.0);
        else EXPECT_GT(list_.w[k], 0.0);
        EXPECT_GT(list_.w_lap[k], 0.0);  // all pairs are closer than 4 l0
    }
}

TEST_P(LatticeOperators, InteriorNumberDensityEqualsN0)
{
    std::vector<Real> pnd, pnd_lap;
    number_density(list_, pnd, pnd_lap);
    ASSERT_EQ(pnd.size(), n());
    int checked = 0;
    for (std::size_t i = 0; i < n(); ++i) {
        if (!lat_.interior[i]) {
            EXPECT_LT(pnd_lap[i], c_.n0_lap * (1 + 1e-12));
            continue;
        }
        EXPECT_NEAR(pnd[i], c_.n0, 1e-12 * c_.n0);
        EXPECT_NEAR(pnd_lap[i], c_.n0_lap, 1e-12 * c_.n0_lap);
        ++checked;
    }
    EXPECT_EQ(checked, (kSide - 10) * (kSide - 10));
    EXPECT_LT(pnd[0], 0.5 * c_.n0);  // a corner particle misses three quarters
}

TEST_P(LatticeOperators, GradientOfLinearFieldIsExact)
{
    const VecD a{{3.0, -1.7}};
    std::vector<Real> phi(n());
    for (std::size_t i = 0; i < n(); ++i) phi[i] = 5.0 + dot(a, lat_.position[i]);
    std::vector<VecD> grad;
    gradient(list_, lat_.position, phi, c_.n0, grad);
    for (std::size_t i = 0; i < n(); ++i) {
        if (!lat_.interior[i]) continue;
        EXPECT_NEAR(grad[i][0], a[0], 1e-10);
        EXPECT_NEAR(grad[i][1], a[1], 1e-10);
    }
}

TEST_P(LatticeOperators, LaplacianOfQuadraticsIsExact)
{
    std::vector<Real> r2(n()), x2(n()), xy(n());
    std::vector<VecD> u(n());
    for (std::size_t i = 0; i < n(); ++i) {
        const VecD p = lat_.position[i];
        r2[i] = norm2(p);
        x2[i] = p[0] * p[0];
        xy[i] = p[0] * p[1];
        u[i] = VecD{{x2[i] + 4.0 * p[1], 3.0 * r2[i]}};
    }
    std::vector<Real> lap_r2, lap_x2, lap_xy;
    std::vector<VecD> lap_u;
    laplacian(list_, r2, c_.n0_lap, c_.lambda, lap_r2);
    laplacian(list_, x2, c_.n0_lap, c_.lambda, lap_x2);
    laplacian(list_, xy, c_.n0_lap, c_.lambda, lap_xy);
    laplacian(list_, u, c_.n0_lap, c_.lambda, lap_u);
    // Rounding: terms 2 x_i.s ~ 0.05 cancel in the sum, then scale by 2d/(n0_lap lambda) ~ 300;
    // the observed error is ~1e-12.
    const Real tol = 1e-9;
    for (std::size_t i = 0; i < n(); ++i) {
        if (!lat_.interior[i]) continue;
        EXPECT_NEAR(lap_r2[i], 2.0 * kDim, tol);
        EXPECT_NEAR(lap_x2[i], 2.0, tol);
        EXPECT_NEAR(lap_xy[i], 0.0, tol);
        EXPECT_NEAR(lap_u[i][0], 2.0, tol);
        EXPECT_NEAR(lap_u[i][1], 3.0 * 2.0 * kDim, 3 * tol);
    }
}

INSTANTIATE_TEST_SUITE_P(Kernels, LatticeOperators,
                         ::testing::Values(KernelType::standard, KernelType::wendland));

// Particle 0 at the origin; 1 at (+l0, 0) with phi = 1; 2 at (-l0, 0) with phi = -1; phi_0 = 0.
struct Three {
    std::vector<VecD> position{VecD{{0, 0}}, VecD{{kL0, 0}}, VecD{{-kL0, 0}}};
    std::vector<Real> phi{0.0, 1.0, -1.0};
    NeighborList list;
    Three()
    {
        list.build(position, 3, 4.0 * kL0);
        compute_weights(list, KernelType::standard, 2.1 * kL0, 4.0 * kL0);
    }
};

TEST(Operators, GradientMinimumCorrectionAndUseMask)
{
    Three t;
    const Real n0 = 6.5;
    const Real w1 = 2.1 - 1.0;  // standard kernel at r = l0
    std::vector<VecD> grad;
    // phi' = -1: (1 - (-1))/l0^2 * l0 w1 + (-1 - (-1)) * ... = 2 w1 / l0 along x.
    gradient(t.list, t.position, t.phi, n0, grad);
    EXPECT_NEAR(grad[0][0], kDim / n0 * 2.0 * w1 / kL0, 1e-9);
    EXPECT_NEAR(grad[0][1], 0.0, 1e-12);
    // Particle 2 skipped: it neither lowers phi' (now phi_0 = 0) nor adds to the sum.
    const std::vector<char> use{1, 1, 0};
    gradient(t.list, t.position, t.phi, n0, grad, use);
    EXPECT_NEAR(grad[0][0], kDim / n0 * 1.0 * w1 / kL0, 1e-9);
    // Particle 1's view: neighbours 0 (phi 0, r = l0) and 2 (phi -1, r = 2 l0, w = 0.05).
    gradient(t.list, t.position, t.phi, n0, grad);
    const Real w2 = 2.1 / 2.0 - 1.0;
    const Real expected = kDim / n0 * ((0.0 + 1.0) / kL0 * -w1 + (-1.0 + 1.0) * w2);
    EXPECT_NEAR(grad[1][0], expected, 1e-9);
}

TEST(Operators, GradientRowMaskZeroesSkippedRowsOnly)
{
    Three t;
    const Real n0 = 6.5;
    std::vector<VecD> all, masked(3, VecD{7.0, 7.0});
    gradient(t.list, t.position, t.phi, n0, all);
    gradient(t.list, t.position, t.phi, n0, masked, {}, {1, 0, 1});
    ASSERT_NE(all[1][0], 0.0);  // the skipped row would have a gradient
    EXPECT_EQ(masked[1][0], 0.0);
    EXPECT_EQ(masked[1][1], 0.0);
    for (int i : {0, 2})
        for (int d = 0; d < kDim; ++d) EXPECT_EQ(masked[i][d], all[i][d]);
    EXPECT_THROW(gradient(t.list, t.position, t.phi, n0, masked, {}, {1, 0}), InternalError);
}

TEST(Operators, LaplacianUseMaskAndRowSubset)
{
    Three t;
    t.list.build(t.position, 1, 4.0 * kL0);  // only row 0
    compute_weights(t.list, KernelType::standard, 2.1 * kL0, 4.0 * kL0);
    const Real w1 = 4.0 - 1.0;  // w_lap at r = l0
    std::vector<Real> lap(3, -7.0);
    laplacian(t.list, t.phi, 10.0, 2e-4, lap);
    EXPECT_NEAR(lap[0], 0.0, 1e-9);  // (1 - 0) w1 + (-1 - 0) w1 = 0
    EXPECT_EQ(lap[1], -7.0);         // rows >= n_rows untouched
    EXPECT_EQ(lap[2], -7.0);
    laplacian(t.list, t.phi, 10.0, 2e-4, lap, std::vector<char>{1, 1, 0});
    EXPECT_NEAR(lap[0], 2.0 * kDim / (10.0 * 2e-4) * w1, 1e-9);
    std::vector<Real> pnd(3, -7.0), pnd_lap;
    number_density(t.list, pnd, pnd_lap);
    EXPECT_NEAR(pnd[0], 2 * (2.1 - 1.0), 1e-12);
    EXPECT_EQ(pnd[1], -7.0);
    ASSERT_EQ(pnd_lap.size(), 1u);
    EXPECT_NEAR(pnd_lap[0], 2 * w1, 1e-12);
}

TEST(Operators, ConstantFieldsOnIrregularPositions)
{
    std::vector<VecD> pos;
    for (int k = 0; k < 200; ++k)
        pos.push_back(VecD{{kL0 * (k % 15 + 0.3 * std::sin(k)), kL0 * (k / 15 + 0.3 * std::cos(3 * k))}});
    pos.push_back(pos[17]);  // a coincident pair
    NeighborList list;
    list.build(pos, static_cast<LocalIndex>(pos.size()), 3.1 * kL0);
    compute_weights(list, KernelType::standard, 2.1 * kL0, 3.1 * kL0);
    const std::vector<Real> phi(pos.size(), 2.5);
    const std::vector<VecD> u(pos.size(), VecD{{1.0, -2.0}});
    std::vector<VecD> grad, lap_u;
    std::vector<Real> lap;
    gradient(list, pos, phi, 6.5, grad);
    laplacian(list, phi, 10.0, 1e-4, lap);
    laplacian(list, u, 10.0, 1e-4, lap_u);
    for (std::size_t i = 0; i < pos.size(); ++i) {
        EXPECT_NEAR(grad[i][0], 0.0, 1e-12);
        EXPECT_NEAR(grad[i][1], 0.0, 1e-12);
        EXPECT_NEAR(lap[i], 0.0, 1e-12);
        EXPECT_NEAR(lap_u[i][0], 0.0, 1e-12);
        EXPECT_NEAR(lap_u[i][1], 0.0, 1e-12);
    }
}

TEST(Operators, RejectMissingWeightsAndShortFields)
{
    Three t;
    std::vector<Real> pnd, pnd_lap, lap;
    std::vector<VecD> grad;
    t.list.build(t.position, 3, 4.0 * kL0);  // weights cleared
    EXPECT_THROW(number_density(t.list, pnd, pnd_lap), InternalError);
    EXPECT_THROW(compute_weights(t.list, KernelType::standard, 2.1 * kL0, 5.0 * kL0), InternalError);
    compute_weights(t.list, KernelType::standard, 2.1 * kL0, 4.0 * kL0);
    EXPECT_THROW(gradient(t.list, t.position, {0.0, 1.0}, 6.5, grad), InternalError);
    EXPECT_THROW(laplacian(t.list, t.phi, 10.0, 1e-4, lap, std::vector<char>{1}), InternalError);
}

} // namespace
} // namespace mpsflow
