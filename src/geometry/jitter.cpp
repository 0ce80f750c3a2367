// Random jitter of the initial fluid lattice (geometry/jitter.hpp).
#include "mpsflow/geometry/jitter.hpp"

#include <random>

namespace mpsflow
{

void jitter_fluid(std::vector<ParticleRecord>& records, Real amplitude, std::uint64_t seed)
{
    if (!(amplitude > 0)) return;
    std::mt19937_64 gen(seed);
    // top 53 bits -> [0, 1) -> [-1, 1)
    auto unit = [&gen]() { return 2.0 * static_cast<Real>(gen() >> 11) * 0x1.0p-53 - 1.0; };
    for (ParticleRecord& r : records) {
        if (r.kind != Kind::fluid) continue;
        for (int d = 0; d < kDim; ++d) r.position[d] += amplitude * unit();
    }
}

} // namespace mpsflow
