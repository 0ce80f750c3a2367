#include "mpsflow/geometry/wall_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mpsflow/core/error.hpp"
#include "mpsflow/geometry/curve_generators.hpp"
#include "mpsflow/geometry/point_grid.hpp"
#include "mpsflow/geometry/polygon.hpp"

namespace mpsflow
{

namespace
{

/// +1 if the fluid is on the left of the direction of travel, -1 if on the right.
Real side_sign(FluidSide side)
{
    return side == FluidSide::left ? 1.0 : -1.0;
}

/// Number of equal intervals for a piece of length `length`: max(1, round(length / l0)).
long intervals(Real length, Real l0)
{
    const Real ratio = length / l0;
    require(std::isfinite(ratio) && ratio < 1e12, "wall sampling: length / l0 out of range");
    return std::max(1L, std::lround(ratio));
}

/// Signed turning angle from direction a to direction b (counter-clockwise > 0).
Real turning_angle(const Vec2& a, const Vec2& b)
{
    return std::atan2(cross(a, b), dot(a, b));
}

/// A point where the wall turns from chord/segment direction t_prev to t_next.
WallPoint turning_point(const Vec2& position, const Vec2& t_prev, const Vec2& t_next, Real s,
                        Real length, int wall)
{
    const Vec2 n_prev = left_normal(unit(t_prev)) * s;
    const Vec2 n_next = left_normal(unit(t_next)) * s;
    const Vec2 sum = n_prev + n_next;
    const Vec2 normal = norm(sum) > 1e-12 ? unit(sum) : n_prev; // a fold-back keeps n_prev
    return {position, normal, s * turning_angle(t_prev, t_next) / length, wall};
}

WallPoint straight_point(const Vec2& position, const Vec2& t, Real s, int wall)
{
    return {position, left_normal(unit(t)) * s, 0, wall};
}

std::vector<Vec2> distinct_points(const std::vector<Vec2>& points, bool closed, Real l0,
                                  const WallSpec& spec, const std::string& key)
{
    std::vector<Vec2> pts = remove_repeated_points(points, closed, 1e-9 * l0);
    const std::size_t needed = closed ? 3 : 2;
    if (pts.size() < needed)
        throw InputError(spec.where, key + ".points",
                         "a " + std::string(closed ? "closed " : "") + "wall needs at least " +
                             std::to_string(needed) + " distinct points");
    return pts;
}

std::vector<WallPoint> sample_polyline(const WallSpec& spec, Real l0, int wall,
                                       const std::string& key)
{
    const std::vector<Vec2> pts = distinct_points(spec.points, spec.closed, l0, spec, key);
    const Real s = side_sign(spec.fluid_side);
    const std::size_t m = pts.size();
    const std::size_t nseg = spec.closed ? m : m - 1;
    auto direction = [&](std::size_t k) { return pts[(k + 1) % m] - pts[k]; };
    // An end segment of an open polyline with a corner at its other end is sampled at exactly
    // l0 from that corner (the free end takes the remainder), so that a wall drawn around a
    // fluid lattice stays on it after an offset lengthened the segment (see the header).
    const bool ends_from_corner = !spec.closed && nseg >= 2;
    std::vector<WallPoint> out;
    for (std::size_t k = 0; k < nseg; ++k) {
        const Vec2 d = direction(k);
        const long n = intervals(norm(d), l0);
        if (spec.closed || k > 0)
            out.push_back(turning_point(pts[k], direction((k + nseg - 1) % nseg), d, s, l0, wall));
        else
            out.push_back(straight_point(pts[k], d, s, wall));
        const Vec2 step = unit(d) * l0;
        for (long q = 1; q < n; ++q) {
            Vec2 at = pts[k] + d * (Real(q) / Real(n));
            if (ends_from_corner && k == 0)
                at = pts[1] - step * Real(n - q);   // from the corner back to the free start
            else if (ends_from_corner && k + 1 == nseg)
                at = pts[k] + step * Real(q);       // from the corner out to the free end
            out.push_back(straight_point(at, d, s, wall));
        }
    }
    if (!spec.closed)
        out.push_back(straight_point(pts[m - 1], direction(m - 2), s, wall));
    return out;
}

std::vector<WallPoint> sample_arc(const WallSpec& spec, Real l0, int wall, const std::string& key)
{
    if (!(spec.radius > 0))
        throw InputError(spec.where, key + ".radius", "an arc needs a radius > 0");
    const Real span = spec.angle_end - spec.angle_start;
    if (span == 0 || std::abs(span) > 360 + 1e-9)
        throw InputError(spec.where, key + ".angle_end",
                         "an arc needs angle_end != angle_start and |angle_end - angle_start| "
                         "<= 360 degrees");
    const bool full = std::abs(span) >= 360 - 1e-9;
    const Real deg = std::numbers::pi / 180;
    const long n = intervals(spec.radius * std::abs(span) * deg, l0);
    const Real dir = span > 0 ? 1.0 : -1.0; // counter-clockwise travel when +1
    const Real s = side_sign(spec.fluid_side);
    std::vector<WallPoint> out;
    for (long q = 0; q <= (full ? n - 1 : n); ++q) {
        const Real phi = (spec.angle_start + span * (Real(q) / Real(n))) * deg;
        const Vec2 radial{{std::cos(phi), std::sin(phi)}};
        const Vec2 tangent = left_normal(radial) * dir;
        out.push_back({spec.center + radial * spec.radius, left_normal(tangent) * s,
                       s * dir / spec.radius, wall});
    }
    return out;
}

/// Points at equal arc-length steps along the piecewise-linear curve through `pts`.
std::vector<Vec2> resample(const std::vector<Vec2>& pts, bool closed, Real l0)
{
    const Real length = polyline_length(pts, closed);
    const long n = intervals(length, l0);
    const std::size_t m = pts.size();
    const std::size_t nseg = closed ? m : m - 1;
    std::vector<Vec2> out;
    std::size_t seg = 0;
    Real start = 0; // arc length at the start of segment `seg`
    for (long q = 0; q < (closed ? n : n + 1); ++q) {
        const Real target = length * (Real(q) / Real(n));
        while (seg + 1 < nseg && start + norm(pts[(seg + 1) % m] - pts[seg]) < target) {
            start += norm(pts[(seg + 1) % m] - pts[seg]);
            ++seg;
        }
        const Vec2 a = pts[seg];
        const Vec2 d = pts[(seg + 1) % m] - a;
        const Real len = norm(d);
        out.push_back(a + d * std::clamp((target - start) / len, Real(0), Real(1)));
    }
    if (!closed)
        out.back() = pts.back();
    return out;
}

std::vector<WallPoint> sample_curve(const WallSpec& spec, const std::vector<Vec2>& input, Real l0,
                                    int wall, const std::string& key)
{
    const std::vector<Vec2> pts = distinct_points(input, spec.closed, l0, spec, key);
    const std::vector<Vec2> q = resample(pts, spec.closed, l0);
    if (spec.closed && q.size() < 3)
        throw InputError(spec.where, key, "closed curve too short to sample at this spacing");
    const Real s = side_sign(spec.fluid_side);
    const std::size_t m = q.size();
    std::vector<WallPoint> out;
    for (std::size_t k = 0; k < m; ++k) {
        const bool has_prev = spec.closed || k > 0;
        const bool has_next = spec.closed || k + 1 < m;
        const Vec2 prev = has_prev ? q[k] - q[(k + m - 1) % m] : Vec2{};
        const Vec2 next = has_next ? q[(k + 1) % m] - q[k] : Vec2{};
        if (has_prev && has_next)
            out.push_back(
                turning_point(q[k], prev, next, s, 0.5 * (norm(prev) + norm(next)), wall));
        else
            out.push_back(straight_point(q[k], has_prev ? prev : next, s, wall));
    }
    if (!spec.closed && m >= 3) { // open ends take their neighbour's curvature
        out.front().curvature = out[1].curvature;
        out.back().curvature = out[m - 2].curvature;
    }
    return out;
}

/// Drop points closer than min_separation to an earlier kept point of the same list.
std::vector<WallPoint> drop_close(const std::vector<WallPoint>& raw, Real l0)
{
    PointGrid grid(l0);
    std::vector<WallPoint> out;
    for (const WallPoint& p : raw) {
        if (grid.any_closer_than(p.position, min_separation(l0)))
            continue;
        grid.insert(p.position);
        out.push_back(p);
    }
    return out;
}

} // namespace

std::string wall_key(std::size_t index)
{
    return "geometry.walls[" + std::to_string(index) + "]";
}

bool wall_is_closed(const WallSpec& spec)
{
    if (spec.type == WallSpec::Type::arc)
        return std::abs(spec.angle_end - spec.angle_start) >= 360 - 1e-9;
    return spec.closed;
}

std::vector<WallPoint> sample_wall(const WallSpec& spec, Real l0, int index)
{
    require(l0 > 0 && std::isfinite(l0), "sample_wall: spacing must be positive");
    const std::string key = wall_key(static_cast<std::size_t>(index));
    switch (spec.type) {
    case WallSpec::Type::polyline:
        return drop_close(sample_polyline(spec, l0, index, key), l0);
    case WallSpec::Type::arc:
        return drop_close(sample_arc(spec, l0, index, key), l0);
    case WallSpec::Type::points:
        return drop_close(sample_curve(spec, spec.points, l0, index, key), l0);
    case WallSpec::Type::generator:
        return drop_close(sample_curve(spec, generate_curve(spec, key), l0, index, key), l0);
    }
    throw InternalError("sample_wall: unknown wall type");
}

} // namespace mpsflow
