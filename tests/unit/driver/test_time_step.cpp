// Simulation::next_dt (src/time/simulation_setup.cpp): the schemes with a sound speed (wc-mps,
// quasi-compressible, scheme.quasi_compressibility on hs or tanaka-masunaga) also obey
// c dt / l0 <= scheme.acoustic_courant, with a fixed time.dt and with time.courant; the others
// keep the step they are given.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mpsflow/time/eos_pressure.hpp"
#include "mpsflow/time/simulation.hpp"

#include "petsc_environment.hpp"
#include "small_case.hpp"

namespace mpsflow {
namespace {

using mpsflow_test::small_dambreak;

/// next_dt at t = 0 of the small dam break (l0 = 0.02 m, column 0.292 m: c = 10 sqrt(2 g 0.292)
/// = 23.94 m/s) with `sets`.
Real first_dt(const std::vector<std::string>& sets)
{
    Simulation sim(small_dambreak(sets), MPI_COMM_WORLD);
    sim.initialise();
    return sim.next_dt();
}

TEST(TimeStep, AcousticLimitForTheSchemesWithASoundSpeed)
{
    const Real c = 10.0 * std::sqrt(2.0 * 9.81 * 0.292);
    const CaseConfig qc = small_dambreak({"scheme=quasi-compressible"});
    ASSERT_NEAR(resolved_sound_speed(qc), c, 1e-9);
    ASSERT_EQ(qc.scheme.acoustic_courant, 0.5);
    const Real limit = 0.5 * 0.02 / c;   // 4.18e-4 s, below the case's fixed 1 ms
    EXPECT_EQ(first_dt({}), 1e-3);
    EXPECT_NEAR(first_dt({"scheme=quasi-compressible"}), limit, 1e-15);
    EXPECT_EQ(first_dt({"scheme=khayyer-gotoh"}), 1e-3);
    EXPECT_NEAR(first_dt({"scheme=khayyer-gotoh", "scheme.quasi_compressibility=true"}), limit,
                1e-15);
    EXPECT_NEAR(first_dt({"scheme=tanaka-masunaga", "scheme.quasi_compressibility=true",
                          "scheme.acoustic_courant=0.25"}),
                0.5 * limit, 1e-15);
    EXPECT_NEAR(first_dt({"scheme=wc-mps"}), 0.2 * 0.02 / c, 1e-15);
}

TEST(TimeStep, AcousticLimitWithAnAdaptiveStep)
{
    // At rest the adaptive step is dt_max; the acoustic limit is smaller.
    const std::vector<std::string> adaptive{"time.dt=null", "time.courant=0.2",
                                            "time.dt_max=0.001"};
    std::vector<std::string> sets = adaptive;
    EXPECT_EQ(first_dt(sets), 1e-3);
    sets.push_back("scheme=quasi-compressible");
    EXPECT_NEAR(first_dt(sets), 0.5 * 0.02 / (10.0 * std::sqrt(2.0 * 9.81 * 0.292)), 1e-15);
}

} // namespace
} // namespace mpsflow
