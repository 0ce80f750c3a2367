#pragma once
// Wall sampling: one row of wall particles along each declared wall (METHOD.md §6,
// INTERFACES.md "Particle lattice"), with the normal and the signed curvature the single-layer
// wall treatment needs.
//
// Sampling rule: a piece of length L gets n = max(1, round(L / l0)) intervals. They are equal
// (spacing L / n, exactly l0 when L is a multiple of l0, within l0 / (2 n) of it otherwise),
// except on the end segments of an open polyline (below). The first particle is at the start.
//   polyline  every segment is one piece, so every vertex is a particle; `closed` joins the
//             last vertex to the first (the seam is not doubled). On an open polyline of two
//             or more segments, an end segment (a free end and a corner) is sampled at exactly
//             l0 from its corner and the interval at the free end takes the remainder,
//             L - (n - 1) l0 in [0.5, 1.5] l0. Why: a tank drawn around its fluid box,
//             [[0, H], [0, 0], [W, 0], [W, H]] with offset 0.5, has side segments of
//             H + 0.5 l0 after the offset; equal intervals would put the side-wall particles
//             off the fluid's rows at a spacing of H / (H + 0.5 l0) l0 (0.989 l0 for the
//             0.45 m tank at l0 = 10 mm), raising their PND 1.2 % above n0 and, through the
//             PND source, the pressure of the first step by 5.2e-3 Pa s^2 / dt^2 at the bed
//             (docs/stability.md, "The tank's start-up pulse").
//   arc       one piece along the circle, angle_start -> angle_end in degrees (counter-clockwise
//             if end > start, clockwise if end < start; |end - start| <= 360, a full circle is
//             closed).
//   points    a sampled curve: the piecewise-linear curve through the points is one piece and is
//             resampled along its arc length (input vertices are not kept).
//   generator a named generator (curve_generators.hpp) returns a point list, resampled as
//             `points`.
// normal: unit, towards the fluid (WallSpec::fluid_side of the direction of travel); at a
// polyline vertex the normalised average of the two segment normals; on an arc radial; on a
// sampled curve the normalised average of the normals of the two adjacent chords.
// curvature: signed, > 0 where the wall bends around the fluid (concave seen from the fluid,
// e.g. +1/R inside a circular basin), < 0 where it is convex; 0 on straight parts and at open
// ends of polylines. At a polyline vertex it is the turning angle divided by l0 (so the angle is
// curvature * l0); on an arc ±1/R exactly; on a sampled curve the turning angle between the
// adjacent chords divided by their mean length (open ends copy their neighbour's value).
// A point closer than 0.5 l0 (less 1e-9 l0) to one already placed on the same wall is dropped
// (a closed curve's seam, a segment shorter than half a spacing).
#include <string>
#include <vector>

#include "mpsflow/core/vec.hpp"
#include "mpsflow/geometry/spec.hpp"

namespace mpsflow
{

struct WallPoint {
    Vec2 position{};
    Vec2 normal{};      ///< unit, towards the fluid
    Real curvature = 0; ///< [1/m], > 0 where the wall bends around the fluid
    int wall = 0;       ///< index of the wall in GeometrySpec::walls
};

/// Distance below which two scene points count as the same place: 0.5 l0 - 1e-9 l0.
inline Real min_separation(Real l0)
{
    return (0.5 - 1e-9) * l0;
}

/// Sample one wall at spacing l0 (rules above), points in the direction of travel.
/// `index` is the wall's position in GeometrySpec::walls: it is stored in WallPoint::wall and
/// names the wall ("geometry.walls[index]") in errors. Throws InputError (where = spec.where)
/// for a polyline or point list with fewer than 2 distinct points (3 if closed), an arc with
/// radius <= 0, equal angles or a span over 360 degrees, and an unknown generator
/// ("geometry.walls[index].generator"). Requires l0 > 0.
std::vector<WallPoint> sample_wall(const WallSpec& spec, Real l0, int index = 0);

/// Join separately sampled walls (per_wall[i] from sample_wall(walls[i], l0, i)) into one list,
/// in wall order. A point closer than min_separation(l0) to one already placed is dropped
/// (walls that join). Where an open end of one wall meets an open end of an earlier one, the
/// kept point becomes a corner like a polyline vertex: its normal is the normalised sum of the
/// two end normals and its curvature the angle between them divided by l0, positive if the
/// walls bend around the fluid. So a tank given as three walls equals the tank as one polyline.
std::vector<WallPoint> merge_walls(const std::vector<std::vector<WallPoint>>& per_wall,
                                   const std::vector<WallSpec>& walls, Real l0);

/// sample_wall on every wall, then merge_walls.
std::vector<WallPoint> sample_walls(const std::vector<WallSpec>& walls, Real l0);

/// The key naming wall `index` in errors: "geometry.walls[index]".
std::string wall_key(std::size_t index);

/// True if the wall's sampled points form a closed loop (closed polylines and point lists,
/// full-circle arcs).
bool wall_is_closed(const WallSpec& spec);

} // namespace mpsflow
