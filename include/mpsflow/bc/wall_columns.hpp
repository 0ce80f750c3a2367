#pragma once
// The missing wall of the single-layer scheme (METHOD.md sections 6 and 9): virtual dummy columns.
//
// With single-layer walls only the wall row exists; the dummy rows the original scheme puts
// behind it are absent, so a fluid particle near a wall lacks their PND (and their push in the
// pressure gradient, and their drag in the viscous term). This module estimates that missing
// part from the wall particles themselves, without storing any dummy particle:
//
//   every wall particle w (position x_w, unit normal n_w towards the fluid, curvature kappa_w)
//   stands for a column of virtual dummies  x_w - k l0 n_w,  k = 1 .. rows,
//   the k-th one weighted by c_k = clamp(1 + kappa_w k l0, 0, 2) on smooth bends
//   (|kappa_w| l0 < kCornerAngle) and by 1 at corners and on straight walls.
//
// On a straight wall the columns are exactly the original scheme's dummy rows
// (geometry/dummy_rows.hpp: w - k l0 n), so the estimate is exact there. Behind a bend of
// radius R the rows of a solid are longer (concave seen from the fluid, kappa > 0) or shorter
// (convex) by the factor 1 + kappa k l0, which the weight restores to first order. At a corner
// (a polyline vertex) the column of the vertex runs along the bisector and replaces the corner
// block of the original scheme: on the r_e radius it misses nothing for the usual r_e <= 2.1 l0
// (the block is out of reach), on r_e,lap the fluid particle in a right-angled corner gets
// about 0.95 n0_lap instead of n0_lap (see tests/unit/bc/test_wall_columns.cpp).
//
// Columns only count for particles in front of them: the sums run over the wall neighbours of a
// particle in a neighbour list; since a column lies behind its wall particle, every virtual
// dummy within r of a particle in front of the wall belongs to a wall particle within r. So the
// r_e part is complete for a list of radius >= r_e, the r_e,lap part for radius >= r_e,lap.
#include <vector>

#include "mpsflow/core/sym_tensor.hpp"
#include "mpsflow/core/vec.hpp"
#include "mpsflow/mps/scheme.hpp"
#include "mpsflow/neighbor/neighbor_list.hpp"
#include "mpsflow/particles/particles.hpp"

namespace mpsflow {

struct WallColumns {
    KernelType kernel = KernelType::standard;
    Real l0 = 0;    ///< [m]
    Real r_e = 0;   ///< absolute [m]
    Real r_lap = 0; ///< absolute [m]
    int rows = 0;   ///< virtual dummies per column (the original scheme's dummy rows)
};

/// The PND the virtual dummies give a point, on both radii.
struct MissingPnd {
    Real e = 0;   ///< on r_e
    Real lap = 0; ///< on r_e,lap
};

/// Weight of the k-th virtual dummy (k >= 1) behind a wall particle of curvature `curvature`.
Real column_weight(Real curvature, Real l0, int k);

/// PND at x from the column of one wall particle (position, normal, curvature).
MissingPnd column_pnd(const WallColumns& c, const VecD& x, const VecD& wall_position,
                      const VecD& wall_normal, Real wall_curvature);

/// Gradient weights of one wall particle's column at x (radius r_e):
///   sum_k c_k (d_k - x) w(|d_k - x|) / |d_k - x|^2,   d_k = wall_position - k l0 wall_normal,
/// so that a pressure factor phi (the same for the whole column: the wall particle's pressure
/// less the reference of the gradient) contributes phi times this vector to the gradient sum of
/// eq. 3 (before its factor d / n0). A coincident point contributes nothing.
VecD column_gradient_weights(const WallColumns& c, const VecD& x, const VecD& wall_position,
                             const VecD& wall_normal, Real wall_curvature);

/// Moment of one wall particle's column at x (radius r_e), the columns' part of the gradient
/// correction's matrix (time/gradient_correction.hpp):
///   sum_k c_k w(|d_k - x|) e_k e_k^T,   e_k = (d_k - x) / |d_k - x|,
/// before its factor d / n0. A coincident point contributes nothing.
SymTensor2 column_moment(const WallColumns& c, const VecD& x, const VecD& wall_position,
                         const VecD& wall_normal, Real wall_curvature);

/// The straight-wall table: PND from the absent dummy rows of an infinite straight wall row
/// (particles at m l0, m integer, on the line y = 0; dummies at (m l0, -k l0)) at a point
/// (a l0, s l0), s > 0 the distance from the row and a the offset along it, in units of l0.
MissingPnd straight_wall_missing_pnd(const WallColumns& c, Real s, Real a = 0);

/// Missing PND of every owned fluid and wall particle [0, n_local): the sum of column_pnd over
/// its wall neighbours in `list` (a wall particle adds its own column too); zero for other
/// kinds. Reads positions, normals, curvatures and kinds of columns (ghosts current); `list`
/// rows are the owned particles. Outputs are resized to n_local.
void missing_wall_pnd(const WallColumns& c, const NeighborList& list, const Particles& particles,
                      std::vector<Real>& missing_e, std::vector<Real>& missing_lap);

} // namespace mpsflow
