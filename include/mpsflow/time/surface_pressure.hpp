#pragma once
// The free-surface Dirichlet value (scheme.surface_depth).
//
// MPS gives the surface particles P = 0 (METHOD.md section 3, step 3). On a lattice their
// centres sit about l0/2 below the true free surface, so the pressure field carries P = 0 half
// a spacing too deep: the hydrostatic pressure comes out short by about rho g l0 / 2. The uncorrected
// gradient hides this (its moment matrix is short of the identity under a surface), the
// corrected one (scheme.gradient_correction) does not (cases/spillway/README.md, "Measured
// 2026-12-25 (session 15)").
//
// With surface_depth = s > 0 a surface particle i gets, instead of 0,
//     P_s,i = rho (s l0) max(0, g . m_i),   m_i = unit vector along sum_j w_ij (r_j - r_i),
// the pressure at depth s l0 of a still fluid whose surface faces away from the weighted
// centre of i's neighbours (every neighbour within r_e: fluid, wall, inlet, dummy). A surface
// that faces sideways or down (a front, the underside of a jet) keeps 0; so does a particle
// with no neighbour. Only gravity enters: the flow's own acceleration at the surface is
// ignored. s = 0 is the printed method.
//
// The value enters the neighbours' PPE rows as a known P_j: with the row convention of
// ppe/pressure_solver.hpp, c sum_j w_lap_ij (P_i - P_j) = b_i, a Dirichlet neighbour adds
// c w_lap_ij P_s,j to b_i; after the solve the surface particle carries P_s.
#include <cstdint>
#include <vector>

#include "mpsflow/core/types.hpp"
#include "mpsflow/core/vec.hpp"
#include "mpsflow/neighbor/neighbor_list.hpp"
#include "mpsflow/particles/particles.hpp"

namespace mpsflow {

struct SurfaceValueParams {
    Real rho = 1000;   ///< density [kg/m^3]
    VecD gravity{};    ///< [m/s^2]
    Real depth = 0;    ///< s l0 [m]; 0 = every value 0
};

/// value[i] = P_s,i for the owned fluid and inlet particles i (the list's rows) that are
/// Dirichlet in `roles` (kDirichlet or kDirichletNoRow) and carry flag::surface; 0 for every
/// other particle. `value` gets the size of particles' n_total (ghost entries 0: the caller
/// forwards them). Needs the list's kernel values w.
void surface_values(const SurfaceValueParams& p, const NeighborList& list,
                    const Particles& particles, const std::vector<std::int64_t>& roles,
                    std::vector<Real>& value);

/// rhs[i] += c sum_j w_lap_ij value[j] over the Dirichlet neighbours j (kDirichlet or
/// kDirichletNoRow) of every owned unknown i (roles[i] >= 0). `value` covers owned and ghost
/// particles (forwarded); `rhs` the owned ones. Returns the number of rows changed.
long add_dirichlet_values(const NeighborList& list, const std::vector<std::int64_t>& roles,
                          const std::vector<Real>& value, Real c, std::vector<Real>& rhs);

} // namespace mpsflow
