// Khayyer & Gotoh's higher-order source (eq. 14; src/time/source_hs.cpp) against hand-computed
// values, the numerical time derivative of the PND (eq. 7), and the kernel refusal.
#include <gtest/gtest.h>

#include <cmath>

#include "mpsflow/core/error.hpp"
#include "mpsflow/mps/kernel.hpp"
#include "mpsflow/time/ppe_source_literature.hpp"
#include "mpsflow/time/supported.hpp"
#include "source_fixture.hpp"

using namespace mpsflow;
using namespace mpsflow_test;

namespace {

constexpr Real kRe = 2.1;

/// Standard-kernel PND of particle i with every particle moved by t u (eq. 7, computed here).
Real pnd_at(const Particles& p, LocalIndex i, Real t)
{
    Real n = 0;
    for (LocalIndex j = 0; j < p.n_local(); ++j) {
        if (j == i) continue;
        const VecD d = (p.position[j] + t * p.velocity[j]) - (p.position[i] + t * p.velocity[i]);
        n += standard_weight(norm(d), kRe);
    }
    return n;
}

} // namespace

TEST(SourceHs, PndRateByHand)
{
    // Pair (0,1): r = 1, (u1 - u0).(r1 - r0) = -0.5: -r_e/1 * -0.5 = 1.05.
    // Pair (0,2): r = 1.5, (0.2, -0.4).(0, 1.5) = -0.6: -2.1/3.375 * -0.6 = 0.3733333.
    // Particle 3 is 3 away (beyond r_e = 2.1, inside the list radius 4): nothing.
    const Particles p = three_pairs();
    const NeighborList list = make_list(p, kRe, 4.0);
    std::vector<Real> rate;
    pnd_rate_standard(list, p.position, p.velocity, kRe, rate);
    EXPECT_NEAR(rate[0], 1.05 + 2.1 / 3.375 * 0.6, 1e-12);
    // Particle 1: pairs (1,0) with the same 1.05, (1,2): r = sqrt(1 + 2.25) = 1.802776,
    // (u2 - u1).(r2 - r1) = (0.7, -0.4).(-1, 1.5) = -1.3; (1,3): r = 2, (1.5, 1).(2, 0) = 3.
    const Real r12 = std::sqrt(3.25);
    EXPECT_NEAR(rate[1], 1.05 + 2.1 / (r12 * r12 * r12) * 1.3 - 2.1 / 8.0 * 3.0, 1e-12);
}

TEST(SourceHs, RateIsTheTimeDerivativeOfThePnd)
{
    const Particles p = three_pairs();
    const NeighborList list = make_list(p, kRe, 4.0);
    std::vector<Real> rate;
    pnd_rate_standard(list, p.position, p.velocity, kRe, rate);
    const Real h = 1e-6;
    for (LocalIndex i = 0; i < p.n_local(); ++i) {
        const Real fd = (pnd_at(p, i, h) - pnd_at(p, i, -h)) / (2 * h);
        EXPECT_NEAR(rate[i], fd, 1e-6) << "particle " << i;
    }
}

TEST(SourceHs, UniformContractionOnTheLattice)
{
    // u = -a r shrinks every distance at the rate a r: Dn/Dt = a sum_j r_e / r_ij, with the
    // neighbours within 2.1 on the unit lattice at 1 (4), sqrt 2 (4) and 2 (4).
    const Real a = 0.3;
    const Particles p = lattice(3, -a, 0, 0, -a);
    const NeighborList list = make_list(p, kRe, 4.0);
    std::vector<Real> rate;
    pnd_rate_standard(list, p.position, p.velocity, kRe, rate);
    EXPECT_NEAR(rate[0], a * 2.1 * (4.0 + 4.0 / std::sqrt(2.0) + 2.0), 1e-12);
}

TEST(SourceHs, RateOverN0IsRTimesTheDivergenceOnTheLattice)
{
    // For any linear field u = G r on the lattice, (Dn/Dt)/n0 = -R <div u> with
    // R = sum_j (r_e / r_ij) / (d n0) = 1.4175 (r_e = 2.1): eq. 14 asks the pressure to remove
    // 1.42 times the divergence that eq. 13 and 18 remove (docs/case-format.md).
    const Particles p = lattice(3, 0.3, 0.1, -0.2, -0.5);
    const NeighborList list = make_list(p, kRe, 4.0);
    std::vector<Real> rate, div;
    Real n0 = 0, sum_re_r = 0;
    for (LocalIndex j = 1; j < p.n_local(); ++j) {
        const Real r = norm(p.position[j]);
        n0 += standard_weight(r, kRe);
        if (r < kRe) sum_re_r += kRe / r;
    }
    pnd_rate_standard(list, p.position, p.velocity, kRe, rate);
    velocity_divergence(list, p.position, p.velocity, n0, div);
    EXPECT_NEAR(div[0], 0.3 - 0.5, 1e-12);
    const Real R = sum_re_r / (2.0 * n0);
    EXPECT_NEAR(R, 1.4175, 1e-4);
    EXPECT_NEAR(rate[0] / n0, -R * div[0], 1e-12);
}

TEST(SourceHs, SourceScalesTheRateAndSkipsInactiveRows)
{
    const Particles p = three_pairs();
    const NeighborList list = make_list(p, kRe, 4.0);
    LiteratureSourceParams params;
    params.source = SourceScheme::hs;
    params.rho = 1000;
    params.dt = 0.01;
    params.n0 = 5.0;
    params.r_e = kRe;
    const std::vector<std::uint8_t> active{1, 0, 1, 1};
    static const std::vector<Real> none;
    std::vector<Real> rhs, diag{1.0};
    literature_source(params, list, p, active, LiteratureSourcePnd{none, none, none, none}, rhs,
                      diag);
    // b = rho/(n0 dt) Dn/Dt: compression (Dn/Dt > 0) gives b > 0, i.e. a pressure peak.
    EXPECT_NEAR(rhs[0], 1000.0 / (5.0 * 0.01) * (1.05 + 2.1 / 3.375 * 0.6), 1e-8);
    EXPECT_EQ(rhs[1], 0.0);
    EXPECT_TRUE(diag.empty());
}

TEST(SourceHs, RefusedWithAnotherKernel)
{
    CaseConfig c;
    c.file = "case.yaml";
    c.scheme = scheme_preset("khayyer-gotoh");
    EXPECT_NO_THROW(require_supported(c));
    c.scheme.kernel = KernelType::wendland;
    try {
        require_supported(c);
        ADD_FAILURE() << "hs with the Wendland kernel was accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(e.key(), "scheme.kernel");
        EXPECT_NE(std::string(e.what()).find("'hs'"), std::string::npos) << e.what();
    }
}
