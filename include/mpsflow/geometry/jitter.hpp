#pragma once
// Random jitter of the initial fluid lattice (case keys `initial.jitter`, `initial.seed`).
//
// Each fluid particle (Kind::fluid; walls, dummies and inlet rows are left alone) moves by
// (a u, a v), u and v independent and uniform on [-1, 1), a = amplitude. The numbers come from
// a 64-bit Mersenne Twister seeded with `seed`, drawn in the order of `records` (two per fluid
// particle), mapped to [-1, 1) by the top 53 bits: the same seed and scene give the same
// positions on every rank and every standard library.
#include <cstdint>
#include <vector>

#include "mpsflow/core/types.hpp"
#include "mpsflow/particles/particles.hpp"

namespace mpsflow
{

/// Displace the fluid particles of `records` as above. amplitude <= 0 leaves them unchanged.
void jitter_fluid(std::vector<ParticleRecord>& records, Real amplitude, std::uint64_t seed);

} // namespace mpsflow
