// The PND-difference source's density-invariance term and its limit (time/ppe_source.hpp).
#include <gtest/gtest.h>

#include "mpsflow/core/error.hpp"
#include "mpsflow/io/case.hpp"
#include "mpsflow/time/ppe_source.hpp"
#include "mpsflow/time/supported.hpp"
#include "source_fixture.hpp"

using namespace mpsflow;
using namespace mpsflow_test;

TEST(DensityError, ClampedOnlyWithALimit)
{
    EXPECT_DOUBLE_EQ(density_error(6.5, 5.0, 0.0), 0.3);
    EXPECT_DOUBLE_EQ(density_error(6.5, 5.0, 0.05), 0.05);
    EXPECT_DOUBLE_EQ(density_error(3.0, 5.0, 0.05), -0.05);
    EXPECT_NEAR(density_error(5.1, 5.0, 0.05), 0.02, 1e-15);   // inside the limit: as is
    bool hit = false;
    density_error(6.5, 5.0, 0.05, &hit);
    EXPECT_TRUE(hit);
    density_error(5.1, 5.0, 0.05, &hit);
    EXPECT_FALSE(hit);
    density_error(6.5, 5.0, 0.0, &hit);
    EXPECT_FALSE(hit) << "no limit, nothing clamped";
}

namespace {

/// A pnd-difference source: rho 1000, dt 0.01 (scale rho / dt^2 = 1e7), n0 5, gamma 0.1, no
/// limit, gamma_walls off, gamma_surface's mask unset; `relaxation` alpha, and the missing-wall
/// PND in the PND change when `missing_in_difference`.
SourceParams difference_params(Real relaxation, bool missing_in_difference)
{
    SourceParams s;
    s.source = SourceScheme::pnd_difference;
    s.rho = 1000;
    s.dt = 0.01;
    s.n0 = 5.0;
    s.relaxation = relaxation;
    s.gamma = 0.1;
    s.missing_in_difference = missing_in_difference;
    return s;
}

} // namespace

TEST(SourcePndDifference, GammaLimitBoundsOnlyTheDensityInvarianceTerm)
{
    // Two fluid particles, no neighbours needed: the source reads the PNDs only.
    Particles p = make_particles({v(0, 0), v(5, 0)}, {v(0, 0), v(0, 0)});
    p.pnd = {5.2, 5.01};   // n*
    const std::vector<Real> n_start{6.0, 5.0};   // n^t: particle 0 20 % above n0, 1 at n0
    static const std::vector<Real> none;
    SourceParams s = difference_params(0.5, false);
    std::vector<Real> free_rhs, limited_rhs;
    EXPECT_EQ(ppe_source(s, p, {1, 1}, n_start, none, none, free_rhs), 0u);
    s.gamma_limit = 0.05;
    EXPECT_EQ(ppe_source(s, p, {1, 1}, n_start, none, none, limited_rhs), 1u)
        << "particle 0 (20 % over n0) is limited, particle 1 is not";
    const Real scale = 1000 / 1e-4;
    // particle 0: D = 5.2 - 6.0 = -0.8, corrected n0 - D = 5.8; gamma term 0.1 * 0.2 (free)
    // or 0.1 * 0.05 (limited).
    EXPECT_NEAR(free_rhs[0], scale * (0.5 * -0.8 / 5.8 + 0.1 * 0.2), 1e-6);
    EXPECT_NEAR(limited_rhs[0], scale * (0.5 * -0.8 / 5.8 + 0.1 * 0.05), 1e-6);
    // particle 1: within the limit, unchanged.
    EXPECT_NEAR(free_rhs[1], scale * 0.5 * 0.01 / 4.99, 1e-6);
    EXPECT_DOUBLE_EQ(limited_rhs[1], free_rhs[1]);
}

TEST(SourcePndDifference, GammaWallsAddsTheDensityInvarianceTermToWallParticles)
{
    // A fluid and a wall particle with the same PNDs and missing-wall PNDs: without
    // gamma_walls the wall particle gets the PND-change term only, with it the same gamma
    // term as the fluid particle (the missing PND at the start counted in its error).
    Particles p = make_particles({v(0, 0), v(5, 0)}, {v(0, 0), v(0, 0)},
                                 {Kind::fluid, Kind::wall});
    p.pnd = {4.9, 4.9};                          // n*
    const std::vector<Real> n_start{4.0, 4.0};   // n^t
    const std::vector<Real> missing_start{1.2, 1.2}, missing_now{1.1, 1.1};
    SourceParams s = difference_params(0.3, true);
    std::vector<Real> fluid_only, with_walls;
    ppe_source(s, p, {1, 1}, n_start, missing_now, missing_start, fluid_only);
    s.gamma_walls = true;
    ppe_source(s, p, {1, 1}, n_start, missing_now, missing_start, with_walls);
    const Real scale = 1000 / 1e-4;
    // D = (4.9 - 4.0) + (1.1 - 1.2) = 0.8, corrected n0 - D = 4.2; error (4.0 + 1.2 - 5) / 5.
    const Real change = 0.3 * 0.8 / 4.2, level = 0.1 * 0.2 / 5.0;
    EXPECT_NEAR(fluid_only[0], scale * (change + level), 1e-6);
    EXPECT_NEAR(fluid_only[1], scale * change, 1e-6) << "the wall particle: PND change only";
    EXPECT_DOUBLE_EQ(with_walls[0], fluid_only[0]);
    EXPECT_NEAR(with_walls[1], scale * (change + level), 1e-6);
}

namespace {

/// The single-layer preset in a case named case.yaml, which require_supported accepts.
CaseConfig single_layer_case()
{
    CaseConfig c;
    c.file = "case.yaml";
    c.scheme = scheme_preset("single-layer");
    EXPECT_NO_THROW(require_supported(c));
    return c;
}

/// require_supported refuses `bad` naming `key`.
void expect_refused(const CaseConfig& bad, const std::string& key, const std::string& what)
{
    try {
        require_supported(bad);
        ADD_FAILURE() << key << " accepted: " << what;
    } catch (const InputError& e) {
        EXPECT_EQ(e.key(), key) << what;
    }
}

} // namespace

TEST(SourcePndDifference, GammaWallsRefusedWithoutTheTermItExtends)
{
    CaseConfig c = single_layer_case();
    c.scheme.gamma_walls = true;
    EXPECT_NO_THROW(require_supported(c));
    CaseConfig other_source = c;
    other_source.scheme.source = SourceScheme::pnd;
    other_source.scheme.gamma = 0;
    expect_refused(other_source, "scheme.gamma_walls", "source pnd");
    CaseConfig no_gamma = c;
    no_gamma.scheme.gamma = 0;
    expect_refused(no_gamma, "scheme.gamma_walls", "gamma 0");
}

TEST(SourcePndDifference, GammaWallsLeavesOutWallParticlesBeyondTheLimit)
{
    // With gamma_limit 0.05: a wall particle 4 % below n0 gets the term, one 20 % below (a
    // water-line wall particle, fluid on one side only) does not; a fluid particle 20 % below
    // gets the limited term.
    Particles p = make_particles({v(0, 0), v(5, 0), v(10, 0)}, {v(0, 0), v(0, 0), v(0, 0)},
                                 {Kind::wall, Kind::wall, Kind::fluid});
    p.pnd = {4.8, 3.8, 3.8};                          // n*
    const std::vector<Real> n_start{3.8, 3.0, 3.0};   // n^t
    const std::vector<Real> missing{1.0, 1.0, 1.0};   // the same at both times
    SourceParams s = difference_params(0.3, true);
    s.gamma_limit = 0.05;
    s.gamma_walls = true;
    std::vector<Real> rhs;
    EXPECT_EQ(ppe_source(s, p, {1, 1, 1}, n_start, missing, missing, rhs), 1u)
        << "only the fluid particle 20 % below n0 is limited; the wall one is left out";
    const Real scale = 1000 / 1e-4;
    // particle 0: D = 1.0, n0 - D = 4.0, error (3.8 + 1 - 5) / 5 = -0.04, within the limit.
    EXPECT_NEAR(rhs[0], scale * (0.3 * 1.0 / 4.0 + 0.1 * -0.04), 1e-6);
    // particle 1: D = 0.8, n0 - D = 4.2, error (3 + 1 - 5) / 5 = -0.2: beyond, a wall, left out.
    EXPECT_NEAR(rhs[1], scale * 0.3 * 0.8 / 4.2, 1e-6);
    // particle 2: the same PNDs as 1 but fluid: the limited term.
    EXPECT_NEAR(rhs[2], scale * (0.3 * 0.8 / 4.2 + 0.1 * -0.05), 1e-6);
}

TEST(SourcePndDifference, GammaSurfaceFalseLeavesOutFluidNextToTheSurface)
{
    // Two fluid particles with the same PNDs, 2 % below n0 at the start; the second has a
    // free-surface particle within r_e. Without a near-surface mask both get the gamma term;
    // with it only the first, and the second keeps its PND-change term.
    Particles p = make_particles({v(0, 0), v(5, 0)}, {v(0, 0), v(0, 0)},
                                 {Kind::fluid, Kind::fluid});
    p.pnd = {5.0, 5.0};                          // n*
    const std::vector<Real> n_start{4.9, 4.9};   // n^t
    const std::vector<Real> none;
    SourceParams s = difference_params(0.3, false);
    std::vector<Real> all, masked;
    ppe_source(s, p, {1, 1}, n_start, none, none, all);
    const std::vector<std::uint8_t> near{0, 1};
    s.near_surface = &near;
    ppe_source(s, p, {1, 1}, n_start, none, none, masked);
    const Real scale = 1000 / 1e-4;
    // D = 0.1, corrected n0 - D = 4.9; error (4.9 - 5) / 5 = -0.02.
    const Real change = 0.3 * 0.1 / 4.9, level = 0.1 * -0.02;
    EXPECT_NEAR(all[0], scale * (change + level), 1e-6);
    EXPECT_NEAR(all[1], scale * (change + level), 1e-6);
    EXPECT_DOUBLE_EQ(masked[0], all[0]);
    EXPECT_NEAR(masked[1], scale * change, 1e-6) << "next to the surface: PND change only";
}

TEST(SourcePndDifference, GammaSurfaceFalseLeavesOutBothSignsNextToTheSurface)
{
    // Next to the surface the term is left out whatever the sign of the error: a PND 2 % above
    // n0 gets no term either (leaving out only the deficits would turn the noise of the
    // near-surface PND into a mean push outwards: on cases/spillway at Hd/l0 = 10 that form
    // raised the head from 1.041 to 1.058 Hd, C 2.018 against 2.089).
    Particles p = make_particles({v(0, 0), v(5, 0)}, {v(0, 0), v(0, 0)},
                                 {Kind::fluid, Kind::fluid});
    p.pnd = {5.2, 5.0};                          // n*
    const std::vector<Real> n_start{5.1, 4.9};   // n^t: +2 % and -2 %
    const std::vector<Real> none;
    SourceParams s = difference_params(0.3, false);
    const std::vector<std::uint8_t> near{1, 1};
    s.near_surface = &near;
    std::vector<Real> rhs;
    ppe_source(s, p, {1, 1}, n_start, none, none, rhs);
    const Real scale = 1000 / 1e-4;
    // D = 0.1 for both, corrected n0 - D = 4.9: the PND-change term only.
    EXPECT_NEAR(rhs[0], scale * 0.3 * 0.1 / 4.9, 1e-6) << "compressed, next to the surface";
    EXPECT_NEAR(rhs[1], scale * 0.3 * 0.1 / 4.9, 1e-6) << "below n0, next to the surface";
}

TEST(SourcePndDifference, GammaSurfaceFalseRefusedWithoutTheTerm)
{
    CaseConfig c = single_layer_case();
    c.scheme.gamma_surface = false;
    EXPECT_NO_THROW(require_supported(c));
    CaseConfig no_gamma = c;
    no_gamma.scheme.gamma = 0;
    expect_refused(no_gamma, "scheme.gamma_surface", "gamma 0");
}
