#pragma once
// The gradient correction of the corrector (scheme.gradient_correction; Khayyer & Gotoh's
// corrective matrix, J. Comput. Phys. 230 (2011) 3093-3118, applied to the pressure gradient).
//
// The MPS gradient d/n0 sum_j (P_j - P^_i) r_ij w_ij / r_ij^2 returns M_i grad P for a linear
// field (less the P^_i term), with the moment matrix
//   M_i = d/n0 sum_j w_ij e_ij e_ij^T,   e_ij = r_ij / |r_ij|,
// which is the identity only where the neighbourhood is full and isotropic. Where it is not, the
// gradient is too weak in the directions with few neighbours: next to the sharp convex bend of
// the spillway's upstream quadrant (radii 0.2 and 0.04 Hd, one to four l0) the pressure force
// gave the first fluid row about a third of the kinetic energy its pressure drop should give,
// and the row lost half its head (cases/spillway/README.md, session 15). The correction replaces the gradient of a non-surface fluid
// particle by M_i^-1 times it, with the virtual dummy columns of single-layer walls
// (bc/wall_columns.hpp) in M_i as they are in the gradient.
//
// Scope (scheme.gradient_correction): `walls` corrects only the particles with a wall particle
// within r_e, `all` every non-surface fluid particle. Below a free surface the uncorrected
// gradient is too weak in the rows under it (M_yy < 1), which makes up for the surface
// particles' Dirichlet P = 0 sitting l0/2 below the true surface; corrected there, the pressure
// settles that much lower (the single-layer tank's probe A: -2.1 % with `all`, -0.8 % with
// `walls`, -0.7 % without).
//
// Near the free surface M_i tends to a rank-one matrix and its inverse would amplify the noise of
// the pressure there: a particle whose smaller eigenvalue of M_i is below `floor` (a full
// neighbourhood gives about 1, a half plane about 0.5) keeps its gradient as it is, and so do
// free-surface particles.
#include <vector>

#include "mpsflow/bc/wall_columns.hpp"
#include "mpsflow/core/sym_tensor.hpp"
#include "mpsflow/neighbor/neighbor_list.hpp"
#include "mpsflow/particles/particles.hpp"

namespace mpsflow {

struct GradientCorrection {
    Real n0 = 0;          ///< the lattice's PND on r_e
    Real floor = 0.4;     ///< smallest eigenvalue of M_i that is corrected
    bool walls_only = false; ///< only particles with a wall particle within r_e
    bool columns = false; ///< count the missing wall's dummy columns (as the gradient does)
    WallColumns wall;     ///< used when columns is set
};

/// M_i of row i of the list (radius >= r_e, weights w on r_e), with the columns if set.
SymTensor2 moment_matrix(const GradientCorrection& c, const NeighborList& list,
                         const Particles& particles, LocalIndex i);

/// grad_i <- M_i^-1 grad_i for every non-surface fluid row whose M_i has its smaller eigenvalue
/// >= floor; returns the number of rows corrected.
long correct_gradient(const GradientCorrection& c, const NeighborList& list,
                      const Particles& particles, std::vector<VecD>& grad);

} // namespace mpsflow
