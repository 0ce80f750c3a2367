#pragma once
// The pressure gradient of the corrector (METHOD.md sections 2 and 4.3), for owned rows.
//
//   original      eq. 3: d/n0 sum_j (P_j - P'_i) (r_j - r_i) w_ij / r_ij^2,
//                 P'_i = min(P_i, P_j over j within r_e)              (mps/operators.hpp)
//   conservative  d/n0 sum_j (P_i + P_j - 2 Pr_ij) (r_j - r_i) w_ij / r_ij^2,
//                 Pr_ij = min(0, P_i, P_j)
// The conservative form is antisymmetric: the term of the pair (i, j) in i's sum is minus the
// term in j's, so with equal masses the pressure forces conserve linear momentum. It reproduces
// a linear pressure field on the lattice (sum_j (P_i + P_j) r_ij w / r^2 = n0/d grad P there,
// because sum_j r_ij w / r^2 = 0), and every pair term is repulsive, since
// P_i + P_j - 2 Pr_ij >= 0. The reference is per pair and symmetric: Khayyer & Gotoh's
// P^_i + P^_j (each particle's own neighbourhood minimum) would cancel the linear part
// altogether on a lattice (P - P^ is then the same constant for every particle), leaving only
// the repulsion of a distorted lattice; min(0, P_i, P_j) only differs from 0 where the
// pressure is negative (negative_pressure: keep), and keeps those pairs repulsive.
//
// With `columns` set (single-layer walls, scheme.missing_wall = all), every wall neighbour j
// within r_e adds its virtual dummy column (bc/wall_columns.hpp) at j's pressure, as the
// original scheme's dummies carry their wall particle's pressure:
//   original      (P_j - P'_i) column_gradient_weights(j)
//   conservative  (P_i + P_j - 2 Pr_ij) column_gradient_weights(j)
// Inputs: positions and pressures of all columns (ghosts current), kinds and, for columns,
// normals and curvatures. `grad` is resized to at least the list's rows; only fluid rows are
// computed (the corrector moves nothing else), every other row gets a zero gradient.
#include <vector>

#include "mpsflow/bc/wall_columns.hpp"
#include "mpsflow/mps/scheme.hpp"
#include "mpsflow/neighbor/neighbor_list.hpp"
#include "mpsflow/particles/particles.hpp"

namespace mpsflow {

struct GradientParams {
    GradientScheme form = GradientScheme::original;
    Real n0 = 0;
    bool columns = false; ///< add the missing wall's dummy columns
    WallColumns wall;     ///< used when columns is set
};

void pressure_gradient(const GradientParams& params, const NeighborList& list,
                       const Particles& particles, std::vector<VecD>& grad);

} // namespace mpsflow
