#include "mpsflow/bc/near_surface.hpp"

namespace mpsflow {

void mark_near_surface(const NeighborList& list, const Particles& particles,
                       std::vector<std::uint8_t>& near)
{
    const LocalIndex n = list.n_rows();
    near.assign(static_cast<std::size_t>(n), 0);
    for (LocalIndex i = 0; i < n; ++i) {
        for (std::int64_t k = list.offset[i]; k < list.offset[i + 1]; ++k) {
            const LocalIndex j = list.index[static_cast<std::size_t>(k)];
            if (list.w[static_cast<std::size_t>(k)] > 0 &&
                (particles.flags[static_cast<std::size_t>(j)] & flag::surface)) {
                near[static_cast<std::size_t>(i)] = 1;
                break;
            }
        }
    }
}

} // namespace mpsflow
