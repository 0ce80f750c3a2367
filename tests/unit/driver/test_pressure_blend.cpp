// scheme.pressure_blend (src/time/simulation_step.cpp): on the particles with a PPE row the
// pressure kept after a step is blend P_solved + (1 - blend) P of the step before; the other
// particles (dummies aside, which copy their wall particle's) keep what the unblended step gives.
#include <gtest/gtest.h>

#include "mpsflow/core/types.hpp"
#include "mpsflow/time/simulation.hpp"

#include "petsc_environment.hpp"
#include "small_case.hpp"

namespace mpsflow {
namespace {

using mpsflow_test::small_dambreak;

TEST(PressureBlend, KeepsTheBlendOfTheSolvedAndThePreviousPressureOnPpeRows)
{
    // Negative pressures kept, so the solved pressure is what the unblended run stores.
    Simulation solved(small_dambreak({"scheme.negative_pressure=keep"}), MPI_COMM_WORLD);
    Simulation blended(small_dambreak({"scheme.negative_pressure=keep",
                                       "scheme.pressure_blend=0.25"}),
                       MPI_COMM_WORLD);
    solved.initialise();
    blended.initialise();
    const std::vector<Real> before(blended.particles().pressure.begin(),
                                   blended.particles().pressure.begin() +
                                       blended.particles().n_local());
    solved.step(1e-3);
    blended.step(1e-3);
    const Particles& a = solved.particles();
    const Particles& b = blended.particles();
    ASSERT_EQ(a.n_local(), b.n_local());
    long rows = 0, changed = 0;
    for (LocalIndex i = 0; i < a.n_local(); ++i) {
        ASSERT_EQ(a.id[i], b.id[i]);
        // The step's velocities use the kept pressure, so compare the first step's pressures.
        if (a.flags[i] & flag::active) {
            ++rows;
            EXPECT_EQ(b.pressure[i], 0.25 * a.pressure[i] + 0.75 * before[i]) << i;
            changed += a.pressure[i] != b.pressure[i];
        } else if (a.kind[i] != Kind::dummy) {   // a dummy copies its wall particle's
            EXPECT_EQ(b.pressure[i], a.pressure[i]) << i;
        }
    }
    EXPECT_GT(rows, 50) << "the dam break's interior has PPE rows";
    EXPECT_GT(changed, rows / 2) << "the first step's pressure differs from the hydrostatic start";
}

} // namespace
} // namespace mpsflow
