// Wall sampling: spacing along polylines, arcs and sampled curves; normals and curvature.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry_fixtures.hpp"
#include "mpsflow/core/error.hpp"
#include "mpsflow/geometry/curve_generators.hpp"
#include "mpsflow/geometry/wall_offset.hpp"
#include "mpsflow/geometry/wall_sampling.hpp"

using namespace mpsflow;
using mpsflow::test::v2;

namespace
{

constexpr Real kPi = std::numbers::pi;

void expect_spacing(const std::vector<WallPoint>& pts, Real expected, Real rel_tol)
{
    ASSERT_GE(pts.size(), 2u);
    for (std::size_t k = 1; k < pts.size(); ++k)
        EXPECT_NEAR(norm(pts[k].position - pts[k - 1].position), expected, rel_tol * expected)
            << "between points " << k - 1 << " and " << k;
}

void expect_unit_normals(const std::vector<WallPoint>& pts)
{
    for (const WallPoint& p : pts)
        EXPECT_NEAR(norm(p.normal), 1.0, 1e-12);
}

std::string key_of(const std::function<void()>& f)
{
    try {
        f();
    } catch (const InputError& e) {
        return e.key();
    }
    return "<no InputError>";
}

} // namespace

TEST(WallSampling, PolylineSpacingIsExactWhenLengthsAreMultiples)
{
    const Real l0 = 0.01;
    const auto pts = sample_wall(test::tank_wall(0, 0.2, 0, 0.15), l0);
    // 15 + 20 + 15 intervals, every vertex a particle.
    ASSERT_EQ(pts.size(), 51u);
    expect_spacing(pts, l0, 1e-9);
    EXPECT_NEAR(norm(pts[0].position - v2(0, 0.15)), 0, 1e-15);
    EXPECT_NEAR(norm(pts[15].position - v2(0, 0)), 0, 1e-15);
    EXPECT_NEAR(norm(pts[35].position - v2(0.2, 0)), 0, 1e-15);
    EXPECT_NEAR(norm(pts[50].position - v2(0.2, 0.15)), 0, 1e-15);
}

TEST(WallSampling, PolylineSegmentsBetweenCornersAreDividedIntoEqualIntervals)
{
    const Real l0 = 0.01;
    // Middle segment 10.3 l0 between two corners -> 10 intervals of 1.03 l0. End segments
    // 4.6 l0 -> 5 intervals: 4 of exactly l0 from the corner, 0.6 l0 at the free end.
    const auto pts = sample_wall(
        test::polyline({v2(0, 0.046), v2(0, 0), v2(0.103, 0), v2(0.103, 0.046)}), l0);
    ASSERT_EQ(pts.size(), 21u);
    EXPECT_NEAR(norm(pts[1].position - pts[0].position), 0.006, 1e-12);
    for (std::size_t k = 2; k <= 5; ++k)
        EXPECT_NEAR(norm(pts[k].position - pts[k - 1].position), l0, 1e-12) << k;
    EXPECT_NEAR(norm(pts[5].position - v2(0, 0)), 0, 1e-15);
    for (std::size_t k = 6; k <= 15; ++k)
        EXPECT_NEAR(norm(pts[k].position - pts[k - 1].position), 0.0103, 1e-12) << k;
    EXPECT_NEAR(norm(pts[15].position - v2(0.103, 0)), 0, 1e-15);
    for (std::size_t k = 16; k <= 19; ++k)
        EXPECT_NEAR(norm(pts[k].position - pts[k - 1].position), l0, 1e-12) << k;
    EXPECT_NEAR(norm(pts[20].position - pts[19].position), 0.006, 1e-12);
    EXPECT_NEAR(norm(pts[20].position - v2(0.103, 0.046)), 0, 1e-15);
}

TEST(WallSampling, SingleOpenSegmentIsDividedIntoEqualIntervals)
{
    const Real l0 = 0.01;
    const auto pts = sample_wall(test::polyline({v2(0, 0), v2(0.103, 0)}), l0);
    ASSERT_EQ(pts.size(), 11u);
    expect_spacing(pts, 0.0103, 1e-9);   // two free ends: no corner to measure from
}

TEST(WallSampling, OffsetTankWallStaysOnTheFluidLattice)
{
    // The hydrostatic case: fluid box [0, 0.4] x [0, 0.3] (particles at 0.005 + k l0), walls
    // drawn on its outline up to 0.45 m with offset 0.5. After the offset the side segments
    // are 45.5 l0 long; the side-wall particles must still sit on the fluid's rows, l0 apart.
    const Real l0 = 0.01;
    GeometrySpec g;
    WallSpec w = test::tank_wall(0, 0.4, 0, 0.45);
    w.offset = 0.5;
    g.walls.push_back(w);
    const GeometrySpec resolved = resolve_offsets(g, l0);
    const auto pts = sample_wall(resolved.walls[0], l0);
    std::size_t on_lattice = 0, side = 0;
    for (std::size_t k = 1; k < pts.size(); ++k) {
        const Vec2 p = pts[k].position;
        const bool free_end_interval = k == 1 || k + 1 == pts.size();
        if (!free_end_interval) {
            EXPECT_NEAR(norm(p - pts[k - 1].position), l0, 1e-12) << k;
        }
    }
    for (const WallPoint& q : pts) {
        const Vec2 p = q.position;
        if (std::abs(p[0] + 0.005) > 1e-12 && std::abs(p[0] - 0.405) > 1e-12) continue;
        if (p[1] > 0.44) continue;   // the free ends at 0.45 m
        ++side;
        const Real rows = (p[1] - 0.005) / l0;   // fluid rows at 0.005 + k l0; bed row at -0.005
        if (std::abs(rows - std::round(rows)) < 1e-9) ++on_lattice;
    }
    EXPECT_EQ(side, 2u * 45u);   // y = -0.005 ... 0.435 on each side
    EXPECT_EQ(on_lattice, side);
}

TEST(WallSampling, ClosedPolylineHasNoDoubledSeam)
{
    const Real l0 = 0.01;
    const auto a =
        sample_wall(test::polyline({v2(0, 0), v2(0.05, 0), v2(0.05, 0.05), v2(0, 0.05)}, true), l0);
    ASSERT_EQ(a.size(), 20u);
    expect_spacing(a, l0, 1e-9);
    EXPECT_NEAR(norm(a.back().position - a.front().position), l0, 1e-12);
    // Repeating the first point at the end changes nothing.
    const auto b = sample_wall(
        test::polyline({v2(0, 0), v2(0.05, 0), v2(0.05, 0.05), v2(0, 0.05), v2(0, 0)}, true), l0);
    ASSERT_EQ(b.size(), a.size());
    for (std::size_t k = 0; k < a.size(); ++k)
        EXPECT_NEAR(norm(a[k].position - b[k].position), 0, 1e-15);
    // Counter-clockwise with the fluid on the left: fluid inside, every corner bends around it.
    for (std::size_t k : {0u, 5u, 10u, 15u}) {
        EXPECT_NEAR(a[k].curvature, 0.5 * kPi / l0, 1e-9);
    }
}

TEST(WallSampling, PolylineNormalsPointToTheFluidAndCornersAverage)
{
    const Real l0 = 0.01;
    const auto left = sample_wall(test::polyline({v2(0, 0.1), v2(0, 0), v2(0.1, 0)}), l0);
    ASSERT_EQ(left.size(), 21u);
    expect_unit_normals(left);
    EXPECT_NEAR(norm(left[3].normal - v2(1, 0)), 0, 1e-12);  // left wall: fluid at +x
    EXPECT_NEAR(norm(left[15].normal - v2(0, 1)), 0, 1e-12); // bed: fluid at +y
    EXPECT_NEAR(left[3].curvature, 0, 1e-12);
    const Real h = std::sqrt(0.5);
    EXPECT_NEAR(norm(left[10].normal - v2(h, h)), 0, 1e-12);
    EXPECT_NEAR(left[10].curvature, 0.5 * kPi / l0, 1e-9); // bends around the fluid
    EXPECT_NEAR(left.front().curvature, 0, 1e-12);         // open ends are straight

    WallSpec outside = test::polyline({v2(0, 0.1), v2(0, 0), v2(0.1, 0)}, false, FluidSide::right);
    const auto right = sample_wall(outside, l0);
    EXPECT_NEAR(norm(right[3].normal - v2(-1, 0)), 0, 1e-12);
    EXPECT_NEAR(norm(right[10].normal - v2(-h, -h)), 0, 1e-12);
    EXPECT_NEAR(right[10].curvature, -0.5 * kPi / l0, 1e-9); // convex seen from the fluid
}

TEST(WallSampling, TankNormalsPointInside)
{
    const auto pts = sample_wall(test::tank_wall(0, 0.2, 0, 0.15), 0.01);
    for (const WallPoint& p : pts)
        EXPECT_GT(dot(v2(0.1, 0.075) - p.position, p.normal), 0);
}

TEST(WallSampling, ArcSpacingNormalsAndCurvature)
{
    const Real l0 = 0.01;
    const Real r = 1.0;
    const Vec2 c = v2(0.3, -0.2);
    // Counter-clockwise quarter circle, fluid on the left = inside: +1/R, inward normals.
    const auto ccw = sample_wall(test::arc(c, r, 0, 90), l0);
    ASSERT_EQ(ccw.size(), 158u); // round(157.08) = 157 intervals
    expect_spacing(ccw, l0, 0.01);
    EXPECT_NEAR(norm(ccw.front().position - (c + v2(r, 0))), 0, 1e-12);
    EXPECT_NEAR(norm(ccw.back().position - (c + v2(0, r))), 0, 1e-12);
    expect_unit_normals(ccw);
    for (const WallPoint& p : ccw) {
        EXPECT_NEAR(norm(p.position - c), r, 1e-12);
        EXPECT_NEAR(dot(p.normal, (c - p.position) / r), 1.0, 1e-12);
        EXPECT_NEAR(p.curvature, 1.0 / r, 1e-12);
    }
    // Same arc with the fluid outside: outward normals, -1/R.
    const auto out = sample_wall(test::arc(c, r, 0, 90, FluidSide::right), l0);
    for (const WallPoint& p : out) {
        EXPECT_NEAR(dot(p.normal, (p.position - c) / r), 1.0, 1e-12);
        EXPECT_NEAR(p.curvature, -1.0 / r, 1e-12);
    }
    // Clockwise (end < start), fluid on the left = outside.
    const auto cw = sample_wall(test::arc(c, r, 90, 0), l0);
    EXPECT_NEAR(norm(cw.front().position - (c + v2(0, r))), 0, 1e-12);
    for (const WallPoint& p : cw) {
        EXPECT_NEAR(dot(p.normal, (p.position - c) / r), 1.0, 1e-12);
        EXPECT_NEAR(p.curvature, -1.0 / r, 1e-12);
    }
}

TEST(WallSampling, FullCircleIsClosed)
{
    const Real l0 = 0.01;
    const auto pts = sample_wall(test::arc(v2(0, 0), 0.2, 30, 390), l0);
    const long n = std::lround(2 * kPi * 0.2 / l0);
    ASSERT_EQ(pts.size(), static_cast<std::size_t>(n));
    expect_spacing(pts, l0, 0.01);
    // The seam chord is like every other chord: 2 R sin(pi / n).
    EXPECT_NEAR(norm(pts.back().position - pts.front().position), 0.4 * std::sin(kPi / n), 1e-12);
}

TEST(WallSampling, SampledCurveIsResampledAlongArcLength)
{
    const Real l0 = 0.01;
    const Real r = 0.5;
    WallSpec curve;
    curve.type = WallSpec::Type::points;
    for (int k = 0; k <= 2000; ++k) { // half circle, counter-clockwise, fluid inside
        const Real phi = kPi * k / 2000.0;
        curve.points.push_back(v2(r * std::cos(phi), r * std::sin(phi)));
    }
    const auto pts = sample_wall(curve, l0);
    EXPECT_EQ(pts.size(), static_cast<std::size_t>(std::lround(kPi * r / l0) + 1));
    expect_spacing(pts, l0, 0.01);
    expect_unit_normals(pts);
    for (const WallPoint& p : pts) {
        EXPECT_NEAR(norm(p.position), r, 1e-5);
        EXPECT_NEAR(dot(p.normal, -p.position / norm(p.position)), 1.0, 1e-4);
        EXPECT_NEAR(p.curvature, 1.0 / r, 0.02 / r);
    }
}

TEST(WallSampling, SampledStraightCurveIgnoresInputVertices)
{
    const Real l0 = 0.01;
    WallSpec line;
    line.type = WallSpec::Type::points;
    line.points = {v2(0, 0), v2(0.013, 0), v2(0.0131, 0), v2(0.07, 0), v2(0.1, 0)};
    const auto pts = sample_wall(line, l0);
    ASSERT_EQ(pts.size(), 11u);
    expect_spacing(pts, l0, 1e-9);
    for (const WallPoint& p : pts) {
        EXPECT_NEAR(p.curvature, 0, 1e-9);
        EXPECT_NEAR(norm(p.normal - v2(0, 1)), 0, 1e-12);
    }
}

TEST(WallSampling, GeneratorRegistry)
{
    const Real l0 = 0.01;
    register_curve_generator("test_ramp", [](const WallSpec& s, const std::string&) {
        const Real len = s.params.at("length");
        return std::vector<Vec2>{v2(0, 0), v2(len, len)};
    });
    WallSpec w;
    w.type = WallSpec::Type::generator;
    w.generator = "test_ramp";
    w.params["length"] = 0.5;
    const auto pts = sample_wall(w, l0);
    const long n = std::lround(0.5 * std::sqrt(2.0) / l0); // 71 intervals of 0.9959 l0
    ASSERT_EQ(pts.size(), static_cast<std::size_t>(n + 1));
    expect_spacing(pts, l0, 0.01);
    expect_spacing(pts, 0.5 * std::sqrt(2.0) / n, 1e-9);
    EXPECT_NEAR(norm(pts.back().position - v2(0.5, 0.5)), 0, 1e-15);
    unregister_curve_generator("test_ramp");

    w.generator = "no_such_curve";
    EXPECT_EQ(key_of([&] { sample_wall(w, l0, 3); }), "geometry.walls[3].generator");
    try {
        sample_wall(w, l0, 3);
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no_such_curve"), std::string::npos);
    }
}

TEST(WallSampling, InvalidWallsAreInputErrors)
{
    const Real l0 = 0.01;
    EXPECT_EQ(key_of([&] { sample_wall(test::polyline({v2(0, 0)}), l0, 2); }),
              "geometry.walls[2].points");
    EXPECT_EQ(key_of([&] {
                  sample_wall(test::polyline({v2(0, 0), v2(0, 0)}), l0, 2);
              }),
              "geometry.walls[2].points");
    EXPECT_EQ(key_of([&] {
                  sample_wall(test::polyline({v2(0, 0), v2(1, 0)}, true), l0, 0);
              }),
              "geometry.walls[0].points");
    EXPECT_EQ(key_of([&] { sample_wall(test::arc(v2(0, 0), 0, 0, 90), l0, 1); }),
              "geometry.walls[1].radius");
    EXPECT_EQ(key_of([&] { sample_wall(test::arc(v2(0, 0), 1, 10, 10), l0, 1); }),
              "geometry.walls[1].angle_end");
    EXPECT_EQ(key_of([&] { sample_wall(test::arc(v2(0, 0), 1, 0, 400), l0, 1); }),
              "geometry.walls[1].angle_end");
    try {
        sample_wall(test::arc(v2(0, 0), 0, 0, 90), l0, 1);
    } catch (const InputError& e) {
        EXPECT_EQ(e.where(), "t:2");
    }
}

TEST(WallSampling, MergedTankEqualsTheSinglePolyline)
{
    const Real l0 = 0.01;
    const std::vector<WallSpec> one{test::tank_wall(0, 0.2, 0, 0.15)};
    // The same tank as three walls, the bed drawn right to left with the fluid on its right.
    const std::vector<WallSpec> three{
        test::polyline({v2(0, 0.15), v2(0, 0)}),
        test::polyline({v2(0.2, 0), v2(0, 0)}, false, FluidSide::right),
        test::polyline({v2(0.2, 0), v2(0.2, 0.15)})};
    const auto a = sample_walls(one, l0);
    const auto b = sample_walls(three, l0);
    ASSERT_EQ(a.size(), b.size());
    for (const WallPoint& p : a) {
        std::size_t matches = 0;
        for (const WallPoint& q : b) {
            if (norm(p.position - q.position) > 1e-9)
                continue;
            ++matches;
            EXPECT_NEAR(norm(p.normal - q.normal), 0, 1e-12);
            EXPECT_NEAR(p.curvature, q.curvature, 1e-9);
        }
        EXPECT_EQ(matches, 1u);
    }
    EXPECT_EQ(b[0].wall, 0);
    EXPECT_EQ(b.back().wall, 2);
}
