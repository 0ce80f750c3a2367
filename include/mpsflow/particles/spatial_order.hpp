#pragma once
// An order of the owned particles along a Z-order (Morton) curve of square cells: particles
// that are near in space end up near in memory, so that the neighbour loops, the PPE rows and
// the matrix product can touch fewer cache lines once the flow has scrambled the initial order
// (fluid particles overtake each other, inlet particles are appended at the end). Simulation
// applies it every parallel.reorder_interval steps (Particles::permute_owned); what it gains is
// measured in docs/performance.md, "Reordering the particles" (nothing, on the cases there).
#include <array>
#include <cstdint>
#include <vector>

#include "mpsflow/core/types.hpp"
#include "mpsflow/core/vec.hpp"

namespace mpsflow {

/// Morton key of integer cell coordinates (each clamped to [0, 2^(64/kDim) - 2]): their bits
/// interleaved, the first coordinate in the lowest bit.
std::uint64_t morton_key(const std::array<std::int64_t, kDim>& cell);

/// The order of position[0, n) along the Z-order curve of cells of side `cell` (> 0) anchored
/// at the smallest coordinates among them: entry k is the index of the k-th particle. Stable:
/// particles in one cell keep their relative order, so the result depends only on the input.
/// Non-finite positions go last, in their input order. Local, no communication.
std::vector<LocalIndex> z_order(const std::vector<VecD>& position, LocalIndex n, Real cell);

} // namespace mpsflow
