// mark_near_surface: a particle is next to the free surface when a surface particle lies inside
// r_e (w > 0), not merely inside the list's (Laplacian) radius.
#include <gtest/gtest.h>

#include <vector>

#include "mpsflow/bc/near_surface.hpp"
#include "mpsflow/mps/operators.hpp"

namespace mpsflow {
namespace {

TEST(NearSurface, SurfaceParticleWithinReOnly)
{
    // Five particles on a line 1 apart; particle 0 is a surface particle. With r_e = 2.1 and
    // a list radius (r_e,lap) of 4: particles 1 and 2 are within r_e of it, 3 and 4 only within
    // the list radius; particle 0 itself has no other surface particle near.
    Particles p;
    for (int k = 0; k < 5; ++k) {
        ParticleRecord r;
        r.kind = Kind::fluid;
        r.position = VecD{{static_cast<Real>(k), 0.0}};
        r.id = k;
        r.flags = k == 0 ? flag::surface : 0;
        p.push_owned(r);
    }
    NeighborList list;
    list.build(p.position, p.n_local(), 4.0);
    compute_weights(list, KernelType::wendland, 2.1, 4.0);
    std::vector<std::uint8_t> near;
    mark_near_surface(list, p, near);
    EXPECT_EQ(near, (std::vector<std::uint8_t>{0, 1, 1, 0, 0}));
}

} // namespace
} // namespace mpsflow
