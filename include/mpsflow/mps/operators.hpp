#pragma once
// MPS operators over a NeighborList (METHOD.md section 2). i is a row particle, j its neighbour,
// r_ij = |r_j - r_i|, w_ij = list.w (radius r_e), w_lap_ij = list.w_lap (radius r_e,lap).
//
// Common contract:
// - All write rows [0, list.n_rows()) only. An output vector shorter than n_rows is grown to
//   n_rows; a longer one (e.g. a field sized owned + ghosts) keeps its size and its entries
//   beyond n_rows are left untouched.
// - Operands and `use` are indexed by column: they must have at least list.n_columns() entries,
//   and ghosts must hold current values (positions and the operand).
// - `use[j] == 0` drops neighbour j from the sums (empty `use` = all neighbours count). The row
//   particle's own value always takes part (phi_i in the Laplacian and in the minimum phi'_i).
// - The list must carry weights from compute_weights (else InternalError).
// Violated size preconditions throw InternalError.
#include <vector>

#include "mpsflow/core/vec.hpp"
#include "mpsflow/mps/lattice_constants.hpp"
#include "mpsflow/mps/scheme.hpp"
#include "mpsflow/neighbor/neighbor_list.hpp"

namespace mpsflow {

/// Fill list.w and list.w_lap from list.distance: w = kernel on r_e, w_lap = kernel on r_lap,
/// zero at and beyond each radius. r_e, r_lap absolute [m], positive and not larger than the
/// list's radius (InternalError otherwise: pairs would be missing).
void compute_weights(NeighborList& list, KernelType type, Real r_e, Real r_lap);

/// PND on both radii, eq. 7: n_i = sum_j w_ij and n_lap_i = sum_j w_lap_ij (all neighbours).
void number_density(const NeighborList& list, std::vector<Real>& pnd, std::vector<Real>& pnd_lap);

/// Gradient, eq. 3: d/n0 sum_j (phi_j - phi'_i) / r_ij^2 (r_j - r_i) w_ij, with the minimum
/// correction phi'_i = min(phi_i, min_j phi_j) over the used neighbours within r_e (w_ij > 0).
/// Neighbours with use[j] == 0 are skipped in the minimum and in the sum (empty = all).
/// Directions and r_ij^2 come from `position`, which must be the positions the list was built
/// from. A coincident neighbour (r_ij = 0, no direction) contributes nothing. Requires n0 > 0.
/// Rows with rows[i] == 0 are not computed and get a zero gradient (empty = every row).
void gradient(const NeighborList& list, const std::vector<VecD>& position,
              const std::vector<Real>& phi, Real n0, std::vector<VecD>& grad,
              const std::vector<char>& use = {}, const std::vector<char>& rows = {});

/// Laplacian of a scalar, eq. 4: 2d/(n0_lap lambda) sum_j (phi_j - phi_i) w_lap_ij, with n0_lap
/// and lambda from lattice_constants (exact for quadratic fields on the lattice). Requires
/// n0_lap > 0 and lambda > 0.
void laplacian(const NeighborList& list, const std::vector<Real>& phi, Real n0_lap, Real lambda,
               std::vector<Real>& lap, const std::vector<char>& use = {});

/// Laplacian of a vector field, component by component (same contract as the scalar one).
void laplacian(const NeighborList& list, const std::vector<VecD>& u, Real n0_lap, Real lambda,
               std::vector<VecD>& lap, const std::vector<char>& use = {});

} // namespace mpsflow
