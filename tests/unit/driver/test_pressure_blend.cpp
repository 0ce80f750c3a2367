// scheme.pressure_blend (src/time/simulation_step.cpp): on the particles with a PPE row the
// pressure kept after a step is blend P_solved + (1 - blend) P of the step before; the other
// particles (dummies aside, which copy their wall particle's) keep what the unblended step gives.
// scheme.clamp_floor: with the clamp, the stored pressure is max(P, floor).
#include <gtest/gtest.h>

#include <algorithm>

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

TEST(ClampFloor, RaisesThePressuresBelowTheFloorToItAndKeepsTheRest)
{
    // scheme.clamp_floor F < 0 with negative_pressure clamp: the first step's stored pressure
    // is max(P, F) of the unclamped run's (the solve is the same: same start, same guess).
    // The column's first step, pressures kept, has about 100 negative ones, -5500 to -900 Pa.
    const Real floor = -2000.0;
    Simulation kept(small_dambreak({"scheme.negative_pressure=keep"}), MPI_COMM_WORLD);
    Simulation floored(small_dambreak({"scheme.negative_pressure=clamp",
                                       "scheme.clamp_floor=-2000"}),
                       MPI_COMM_WORLD);
    kept.initialise();
    floored.initialise();
    kept.step(1e-3);
    floored.step(1e-3);
    const Particles& a = kept.particles();
    const Particles& b = floored.particles();
    ASSERT_EQ(a.n_local(), b.n_local());
    long below = 0, negative_kept = 0;
    for (LocalIndex i = 0; i < a.n_local(); ++i) {
        ASSERT_EQ(a.id[i], b.id[i]);
        if (a.kind[i] == Kind::dummy) continue; // copies its wall particle's
        EXPECT_EQ(b.pressure[i], std::max(a.pressure[i], floor)) << i;
        below += a.pressure[i] < floor;
        negative_kept += a.pressure[i] < 0 && a.pressure[i] >= floor;
    }
    EXPECT_GT(below, 0) << "some pressure of the first step lies below the floor";
    EXPECT_GT(negative_kept, 0) << "some negative pressure lies between the floor and 0";
}

} // namespace
} // namespace mpsflow
