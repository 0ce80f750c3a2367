#pragma once
// Basic scalar and index types shared by every module.
#include <cstdint>

namespace mpsflow {

using Real = double;

/// Spatial dimension of the build. The code loops over dimensions where it costs nothing,
/// but geometry generation and the Wendland normalisation are 2-D.
constexpr int kDim = 2;

/// Index of a particle in this rank's arrays: owned particles first [0, n_local), ghosts after.
using LocalIndex = std::int32_t;
/// A particle's permanent tag, unique over all ranks and the whole run.
using GlobalId = std::int64_t;

/// What a particle is. Values are written to output files (`kind` field): do not renumber.
enum class Kind : std::uint8_t {
    fluid = 0,  ///< moves, has a pressure
    wall = 1,   ///< fixed wall row; takes part in the PPE when active
    dummy = 2,  ///< fixed row behind a wall; supplies PND only (original scheme)
    inlet = 3,  ///< moves at the inlet velocity; innermost row in the PPE
};

/// Bits of the per-particle `flags` field. Values are written to output files.
namespace flag {
constexpr std::uint8_t surface = 1u << 0;   ///< free-surface particle: Dirichlet P = 0
constexpr std::uint8_t active = 1u << 1;    ///< has a PPE unknown this step
constexpr std::uint8_t near_fluid = 1u << 2;///< wall particle with fluid within r_e (f(i) = 1)
constexpr std::uint8_t inlet_ppe = 1u << 3; ///< innermost inlet row (enters the PPE)
constexpr std::uint8_t penetrated = 1u << 4;///< fluid particle that was once found behind a wall
constexpr std::uint8_t wet = 1u << 5;       ///< dummy-rows wall particle with fluid within r_e,lap
/// Bits recomputed every step by the free-surface / activity classification.
constexpr std::uint8_t per_step = surface | active | near_fluid | wet;
} // namespace flag

} // namespace mpsflow
