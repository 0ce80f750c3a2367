// Khayyer & Gotoh's quasi-compressible PPE (eq. 13; src/time/source_quasi_compressible.cpp).
#include <gtest/gtest.h>

#include "mpsflow/core/error.hpp"
#include "mpsflow/time/ppe_source_literature.hpp"
#include "mpsflow/time/supported.hpp"
#include "source_fixture.hpp"

using namespace mpsflow;
using namespace mpsflow_test;

TEST(SourceQuasiCompressible, DiagonalAndSourceByHand)
{
    Particles p = three_pairs();
    p.pressure = {50.0, 20.0, 0.0, 0.0};
    const NeighborList list = make_list(p, 2.1, 4.0);
    LiteratureSourceParams params;
    params.source = SourceScheme::quasi_compressible;
    params.rho = 1000;
    params.dt = 0.01;
    params.n0 = 5.0;
    params.sound_speed = 10.0;
    const std::vector<std::uint8_t> active{1, 1, 0, 0};
    static const std::vector<Real> none;
    std::vector<Real> rhs, diag;
    literature_source(params, list, p, active, LiteratureSourcePnd{none, none, none, none}, rhs,
                      diag);
    // k = 1/(c^2 dt^2) = 1/(100 * 1e-4) = 100 on every owned row.
    ASSERT_EQ(diag.size(), 4u);
    for (Real k : diag) EXPECT_NEAR(k, 100.0, 1e-10);
    // b_0 = k P^k_0 - rho/dt <div u*>_0, <div u*>_0 = 0.4 (-0.55 - 0.1066667) (see the
    // divergence test): 5000 + 1e5 * 0.2626667.
    const Real div0 = 2.0 / 5.0 * (-0.55 - 0.6 / 2.25 * 0.4);
    EXPECT_NEAR(rhs[0], 100.0 * 50.0 - 1000.0 / 0.01 * div0, 1e-7);
    EXPECT_NEAR(rhs[0], 5000.0 + 26266.6666667, 1e-6);
    EXPECT_EQ(rhs[2], 0.0);
}

TEST(SourceQuasiCompressible, AtRestItKeepsThePressure)
{
    // u* = 0: A P = b reads -Lap P + k P = k P^k, solved by P = P^k only where Lap P^k = 0;
    // here just the source: b = k P^k exactly.
    Particles p = three_pairs();
    for (auto& u : p.velocity) u = v(0, 0);
    p.pressure = {123.0, 0.0, 0.0, 7.0};
    const NeighborList list = make_list(p, 2.1, 4.0);
    LiteratureSourceParams params;
    params.rho = 1000;
    params.dt = 0.002;
    params.n0 = 5.0;
    params.sound_speed = 25.0;
    std::vector<Real> rhs, diag;
    quasi_compressible_source(params, list, p, {1, 1, 1, 1}, rhs, diag);
    const Real k = 1.0 / (25.0 * 25.0 * 0.002 * 0.002);
    EXPECT_NEAR(rhs[0], k * 123.0, 1e-9);
    EXPECT_NEAR(rhs[3], k * 7.0, 1e-9);
}

namespace {

/// b and the diagonal of `source` on three_pairs() with P^k = (50, 20, 0, 0), rows 0 and 1
/// active, gamma 0.1 and n^k = (6, 4, 5, 5) for tanaka-masunaga.
void term_case(SourceScheme source, bool term, std::vector<Real>& rhs, std::vector<Real>& diag)
{
    Particles p = three_pairs();
    p.pressure = {50.0, 20.0, 0.0, 0.0};
    const NeighborList list = make_list(p, 2.1, 4.0);
    LiteratureSourceParams params;
    params.source = source;
    params.rho = 1000;
    params.dt = 0.01;
    params.n0 = 5.0;
    params.r_e = 2.1;
    params.gamma = 0.1;
    params.sound_speed = 10.0;
    params.quasi_compressibility = term;
    static const std::vector<Real> none;
    const std::vector<Real> n_start{6.0, 4.0, 5.0, 5.0};
    literature_source(params, list, p, {1, 1, 0, 0},
                      LiteratureSourcePnd{n_start, none, none, none}, rhs, diag);
}

} // namespace

TEST(SourceQuasiCompressible, TermOnHsAndTanakaMasunaga)
{
    // scheme.quasi_compressibility adds k = 1/(c^2 dt^2) = 100 to every diagonal and k P^k to
    // the active rows' b, on top of eq. 14 or eq. 18 unchanged.
    for (SourceScheme s : {SourceScheme::hs, SourceScheme::tanaka_masunaga}) {
        std::vector<Real> plain, with, diag_plain, diag;
        term_case(s, false, plain, diag_plain);
        term_case(s, true, with, diag);
        EXPECT_TRUE(diag_plain.empty()) << to_string(s);
        ASSERT_EQ(diag.size(), 4u) << to_string(s);
        for (Real k : diag) EXPECT_NEAR(k, 100.0, 1e-10) << to_string(s);
        EXPECT_NEAR(with[0] - plain[0], 100.0 * 50.0, 1e-7) << to_string(s);
        EXPECT_NEAR(with[1] - plain[1], 100.0 * 20.0, 1e-7) << to_string(s);
        EXPECT_EQ(with[2], 0.0) << to_string(s);
        EXPECT_NE(plain[0], 0.0) << to_string(s);
    }
    // Eq. 18 by hand, row 0: -rho/dt <div u*>_0 + gamma rho/dt^2 (6 - 5)/5, plus k P^k_0.
    std::vector<Real> rhs, diag;
    term_case(SourceScheme::tanaka_masunaga, true, rhs, diag);
    const Real div0 = 2.0 / 5.0 * (-0.55 - 0.6 / 2.25 * 0.4);
    EXPECT_NEAR(rhs[0], -1e5 * div0 + 0.1 * 1e7 * 0.2 + 5000.0, 1e-6);
}

TEST(SourceQuasiCompressible, TermRefusedOnOtherSources)
{
    std::vector<Real> rhs, diag;
    EXPECT_THROW(term_case(SourceScheme::kondo_koshizuka, true, rhs, diag), InternalError);
    CaseConfig c;
    c.file = "case.yaml";
    c.scheme = scheme_preset("khayyer-gotoh");
    c.scheme.quasi_compressibility = true;
    EXPECT_NO_THROW(require_supported(c));
    c.scheme = scheme_preset("tanaka-masunaga");
    c.scheme.quasi_compressibility = true;
    EXPECT_NO_THROW(require_supported(c));
    for (const char* preset : {"original", "quasi-compressible", "kondo-koshizuka", "wc-mps"}) {
        c.scheme = scheme_preset(preset);
        c.scheme.quasi_compressibility = true;
        try {
            require_supported(c);
            ADD_FAILURE() << preset << ": quasi_compressibility was accepted";
        } catch (const InputError& e) {
            EXPECT_EQ(e.key(), "scheme.quasi_compressibility") << preset;
        }
    }
}
