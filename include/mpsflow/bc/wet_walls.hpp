#pragma once
// Which wall particles of a dummy-rows wall the fluid's PPE rows can reach (issue 7, "no wall
// rows in the PPE away from the fluid").
//
// A fluid particle's Laplacian row couples to every particle within r_e,lap (w_lap > 0), so a
// wall particle with a fluid (or inlet) particle within r_e,lap enters a fluid row and keeps its
// PPE role: it is *wet* (flag::wet). A wall particle with none is *dry*: it appears in no fluid
// row, only in the rows of wet wall unknowns next to it, where it counts as a Dirichlet
// neighbour (P = 0). The step (Simulation::mark_unknowns, solver.dry_wall_rows: skip) gives a
// dry wall particle the role kDirichletNoRow: P = 0 for its neighbours, as the free-surface test
// already makes it almost always (measured on the dam break: with its dummy rows and no fluid
// a wall particle has n = 0.68 n0 on a straight wall, 0.93 n0 in the concave corner, both below
// beta1 n0 = 0.97 n0), but
// no row of its own, also in the particles layout of a reused preconditioner, which otherwise
// keeps a diagonal-only row for every Dirichlet particle. Measured (docs/benchmarks_skips.md):
// no saving in the default layout (the matrix is the same), and with a reused preconditioner a
// loss, because a wall particle that turns wet gains a row and forces an AMG rebuild.
#include "mpsflow/neighbor/neighbor_list.hpp"
#include "mpsflow/particles/particles.hpp"

namespace mpsflow {

/// Set flag::wet on the owned wall particles with a fluid or inlet neighbour at w_lap > 0 in
/// `list` (its rows: the owned particles; ghosts count as neighbours, so kinds of ghosts must be
/// current), clear it on every other owned particle. Ghost flags are not touched: the caller
/// forwards them. Returns the number of owned dry wall particles. Needs the list's w_lap.
LocalIndex mark_wet_walls(const NeighborList& list, Particles& particles);

} // namespace mpsflow
