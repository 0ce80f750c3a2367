#pragma once
// Particles next to the free surface: those with a free-surface particle within r_e.
//
// Their PND lacks the fluid beyond the surface (a truncated neighbourhood), so n^t_i < n0 there
// says nothing about expansion. The pnd-difference source's density-invariance term can leave
// them out (scheme.gamma_surface: false, time/ppe_source.hpp).
#include <cstdint>
#include <vector>

#include "mpsflow/neighbor/neighbor_list.hpp"
#include "mpsflow/particles/particles.hpp"

namespace mpsflow {

/// near[i] = 1 for every owned particle i (the list's rows) with a neighbour j inside r_e
/// (w_ij > 0) whose flag::surface is set, 0 otherwise. Needs the list's kernel values and the
/// flags of ghosts (forwarded by the caller). `near` is resized to the list's rows.
void mark_near_surface(const NeighborList& list, const Particles& particles,
                       std::vector<std::uint8_t>& near);

} // namespace mpsflow
