#include "mpsflow/bc/wet_walls.hpp"

#include "mpsflow/core/error.hpp"

namespace mpsflow {

LocalIndex mark_wet_walls(const NeighborList& list, Particles& particles)
{
    const LocalIndex n = particles.n_local();
    require(list.n_rows() >= n && list.w_lap.size() == list.index.size(),
            "mark_wet_walls: the list needs a row and w_lap for every owned particle");
    LocalIndex dry = 0;
    for (LocalIndex i = 0; i < n; ++i) {
        particles.flags[i] &= static_cast<std::uint8_t>(~flag::wet);
        if (particles.kind[i] != Kind::wall) continue;
        bool wet = false;
        for (auto k = list.offset[i]; k < list.offset[i + 1] && !wet; ++k) {
            const Kind kj = particles.kind[list.index[k]];
            wet = list.w_lap[k] > 0 && (kj == Kind::fluid || kj == Kind::inlet);
        }
        if (wet) particles.flags[i] |= flag::wet;
        else ++dry;
    }
    return dry;
}

} // namespace mpsflow
