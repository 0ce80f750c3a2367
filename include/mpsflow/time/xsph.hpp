#pragma once
// XSPH-like velocity smoothing (Monaghan & Kos 1999; METHOD.md section 4.1, fix B), the MPS
// analogue the paper leaves unspecified:
//     u_i <- u_i + eps sum_j (u_j - u_i) w_ij / n0
// over the fluid neighbours j of every owned fluid particle i (w_ij on r_e). The update is
// Jacobi (all increments from the velocities before smoothing), so the result does not
// depend on the order of particles, and each pair exchanges equal and opposite increments:
// the fluid's total momentum is unchanged (up to pairs with ghosts, which are the same pairs
// seen from the other rank). Positions are not moved. Needs velocities on ghosts.
//
// With a speed cut U_s > 0 (scheme.xsph_speed) the smoothing acts on slow fluid only:
//     eps_ij = eps (f_i + f_j) / 2,   f_i = max(0, 1 - |u_i| / U_s)
// so a pair of particles both faster than U_s is not smoothed, and eps_ij, symmetric in i and
// j, keeps the exchange equal and opposite. Written to test whether XSPH lowers the spillway's
// discharge coefficient by smoothing the fast nappe: it does not, mainly. Smoothing only fluid
// slower than 0.2 m/s (the reservoir; the crest flows at 0.6 m/s) quietens the reservoir's
// pressure as smoothing everywhere does and lowers C as much (cases/spillway/README.md,
// "Measured 2026-12-24"), so cases/spillway does not use it.
#include <vector>

#include "mpsflow/neighbor/neighbor_list.hpp"
#include "mpsflow/particles/particles.hpp"

namespace mpsflow {

/// Smooth the velocities of owned fluid particles; `scratch` is reused storage;
/// speed_cut > 0 limits the smoothing to slow fluid (above), 0 smooths every pair.
void xsph_smooth(const NeighborList& list, Real eps, Real n0, Particles& particles,
                 std::vector<VecD>& scratch, Real speed_cut = 0);

} // namespace mpsflow
