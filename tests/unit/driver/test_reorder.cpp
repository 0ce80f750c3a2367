// parallel.reorder_interval (Simulation::reorder, particles/spatial_order.hpp): sorting the
// owned particles along a Z-order curve changes where they are stored, not the flow. Against
// the same run without it, every particle (matched by id) ends at the same place with the same
// velocity and pressure, up to rounding (other summation orders) and the PPE solver's
// tolerance (solver.rtol, here 1e-12).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "mpsflow/core/types.hpp"
#include "mpsflow/time/simulation.hpp"

#include "petsc_environment.hpp"
#include "small_case.hpp"

namespace mpsflow {
namespace {

using mpsflow_test::small_dambreak;

TEST(Reorder, MovesTheParticlesInMemoryButNotInSpace)
{
    Simulation plain(small_dambreak({"solver.rtol=1e-12"}), MPI_COMM_WORLD);
    Simulation sorted(small_dambreak({"solver.rtol=1e-12", "parallel.reorder_interval=7"}),
                      MPI_COMM_WORLD);
    plain.initialise();
    sorted.initialise();
    for (int s = 0; s < 30; ++s) { // sorted at steps 0, 7, 14, 21, 28
        plain.step(1e-3);
        sorted.step(1e-3);
    }
    const Particles& a = plain.particles();
    const Particles& b = sorted.particles();
    ASSERT_EQ(a.n_local(), b.n_local());
    std::unordered_map<GlobalId, LocalIndex> where;
    for (LocalIndex i = 0; i < b.n_local(); ++i) where[b.id[i]] = i;
    ASSERT_EQ(where.size(), static_cast<std::size_t>(b.n_local()));
    long moved_in_memory = 0;
    Real dx = 0, du = 0, dp = 0, p_max = 0;
    for (LocalIndex i = 0; i < a.n_local(); ++i) {
        const auto it = where.find(a.id[i]);
        ASSERT_NE(it, where.end()) << "particle " << a.id[i] << " lost";
        const LocalIndex k = it->second;
        moved_in_memory += k != i;
        for (int d = 0; d < kDim; ++d) {
            dx = std::max(dx, std::abs(a.position[i][d] - b.position[k][d]));
            du = std::max(du, std::abs(a.velocity[i][d] - b.velocity[k][d]));
        }
        dp = std::max(dp, std::abs(a.pressure[i] - b.pressure[k]));
        p_max = std::max(p_max, std::abs(a.pressure[i]));
    }
    EXPECT_GT(moved_in_memory, a.n_local() / 2) << "the sort moved most particles";
    EXPECT_LT(dx, 1e-12) << "m (l0 = 0.02 m)";
    EXPECT_LT(du, 1e-9) << "m/s";
    EXPECT_LT(dp, 1e-8 * p_max) << "Pa, of " << p_max;
    char text[96];
    std::snprintf(text, sizeof text, "%.3g m, %.3g m/s, %.3g Pa", dx, du, dp);
    RecordProperty("max_differences", text);
}

} // namespace
} // namespace mpsflow
