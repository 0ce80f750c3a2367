// Valid cases parse into the expected structs; the resolved YAML reads back identically.
#include <cmath>
#include <cstdio>
#include <fstream>

#include "case_text.hpp"

namespace mpsflow
{
namespace
{

using test::kDamBreak;

void expect_vec(const Vec2& v, Real x, Real y)
{
    EXPECT_NEAR(v[0], x, 1e-15);
    EXPECT_NEAR(v[1], y, 1e-15);
}

TEST(CaseValid, DamBreakFillsEveryStruct)
{
    const CaseConfig c = parse_case(kDamBreak, "dam.yaml", {});
    EXPECT_EQ(c.file, "dam.yaml");
    EXPECT_EQ(c.name, "dam_break");
    EXPECT_NEAR(c.spacing, 0.004, 1e-18);
    EXPECT_NEAR(c.physics.density, 998.2, 1e-12);
    EXPECT_NEAR(c.physics.viscosity, 1e-6, 1e-20);
    expect_vec(c.physics.gravity, 0, -9.81);

    const SchemeConfig sl = scheme_preset("single-layer");
    EXPECT_EQ(c.scheme.preset, "single-layer");
    EXPECT_EQ(c.scheme.wall, WallTreatment::single_layer);
    EXPECT_EQ(c.scheme.source, sl.source);
    EXPECT_NEAR(c.scheme.xsph_eps, sl.xsph_eps, 1e-15);

    EXPECT_NEAR(c.time.end, 1.5, 1e-15);
    EXPECT_EQ(c.time.dt, 0.0);
    EXPECT_NEAR(c.time.courant, 0.2, 1e-15);
    EXPECT_NEAR(c.time.dt_max, 1e-3, 1e-18);
    EXPECT_NEAR(c.time.dt_min, 1e-8, 1e-22); // default
    EXPECT_NEAR(c.time.viscous_number, 0.25, 1e-15);

    ASSERT_EQ(c.geometry.fluid.size(), 1u);
    EXPECT_EQ(c.geometry.fluid[0].type, FluidRegionSpec::Type::box);
    expect_vec(c.geometry.fluid[0].min, 0, 0);
    expect_vec(c.geometry.fluid[0].max, 0.146, 0.292);
    expect_vec(c.geometry.fluid[0].velocity, 0, 0);
    EXPECT_EQ(c.geometry.fluid[0].where,
              "dam.yaml:" + std::to_string(test::line_containing(kDamBreak, "- type: box")));
    ASSERT_EQ(c.geometry.walls.size(), 1u);
    const WallSpec& w = c.geometry.walls[0];
    EXPECT_EQ(w.name, "tank");
    EXPECT_EQ(w.type, WallSpec::Type::polyline);
    ASSERT_EQ(w.points.size(), 4u);
    expect_vec(w.points[0], 0, 0.6);
    expect_vec(w.points[3], 0.584, 0.6);
    EXPECT_FALSE(w.closed);
    EXPECT_EQ(w.fluid_side, FluidSide::left);
    EXPECT_TRUE(c.geometry.inlets.empty());
    EXPECT_TRUE(c.geometry.outlets.empty());

    EXPECT_EQ(c.initial.pressure, InitialConfig::Pressure::hydrostatic);
    EXPECT_NEAR(c.output.interval, 0.01, 1e-16);
    // Stored in the declared order whatever order the file uses.
    EXPECT_EQ(c.output.fields, (std::vector<std::string>{"position", "velocity", "pressure"}));
    EXPECT_EQ(c.output.dir, "runs/dam_break");
    EXPECT_TRUE(c.output.dir_is_default);

    EXPECT_EQ(c.probes_every, 2);
    ASSERT_EQ(c.probes.size(), 3u);
    EXPECT_EQ(c.probes[0].name, "p_low");
    EXPECT_EQ(c.probes[0].type, ProbeSpec::Type::pressure);
    ASSERT_EQ(c.probes[0].points.size(), 1u);
    expect_vec(c.probes[0].points[0], 0.584, 0.003);
    EXPECT_EQ(c.probes[1].name, "p_high");
    expect_vec(c.probes[1].points.at(0), 0.584, 0.015);
    EXPECT_EQ(c.probes[1].where,
              "dam.yaml:" + std::to_string(test::line_containing(kDamBreak, "name: p_high")));
    EXPECT_EQ(c.probes[2].type, ProbeSpec::Type::front);
    expect_vec(c.probes[2].origin, 0, 0);
    expect_vec(c.probes[2].direction, 1, 0);

    EXPECT_NEAR(c.solver.rtol, 1e-9, 1e-24);
    EXPECT_EQ(c.solver.ksp_type, "cg");
    EXPECT_EQ(c.guards.leak, GuardsConfig::Leak::stop);
}

/// Every shape and probe type, the list form of probes, a scheme map.
const std::string kAllShapes = R"(name: shapes
spacing: 0.01
scheme: {preset: original, xsph_eps: 0.05}
time: {end: 0.5, dt: 1.0e-4, dt_min: 1.0e-6}
geometry:
  fluid:
    - {type: polygon, points: [[0, 0], [1, 0], [0, 1]], velocity: [0.5, 0]}
  walls:
    - {type: arc, center: [0, 0], radius: 2, start: 180, end: 360, fluid_side: right, offset: 0.5}
    - {type: points, points: [[0, 0], [1, 0], [1, 1]], closed: true}
    - {type: generator, generator: wes_ogee, params: {design_head: 0.1, height: 0.5}}
  inlets:
    - {a: [0, 1], b: [0, 0], discharge: 0.02}
    - {a: [0, 2], b: [0, 1], velocity: 0.3, rows: 3}
  outlets:
    - {type: segment, a: [3, 0], b: [3, 1]}
    - {type: box, min: [4, -1], max: [5, 0]}
output: {dir: out/here, fields: [position, id]}
probes:
  - {name: p, type: pressure, points: [[0.1, 0.1], [0.2, 0.2]]}
  - {name: d, type: depth, x: [1.0, 2.0], bed: -0.25}
  - {name: h, type: head, x: 0.5, datum: 0.1}
  - {name: q, type: discharge, a: [2, 0], b: [2, 1], window: 0.1}
  - {name: f, type: force, a: [1, 0], b: [1, 1]}
  - {name: fr, type: front, origin: [0, 0.5], direction: [0, 2]}
solver: {options_file: petsc.opts, max_it: 200}
)";

TEST(CaseValid, AllShapesAndProbeTypes)
{
    const CaseConfig c = parse_case(kAllShapes, "s.yaml", {});
    EXPECT_NEAR(c.scheme.xsph_eps, 0.05, 1e-15);
    EXPECT_EQ(c.scheme.source, SourceScheme::pnd);
    EXPECT_NEAR(c.time.dt, 1e-4, 1e-19);
    EXPECT_EQ(c.time.courant, 0.0);
    const auto& g = c.geometry;
    ASSERT_EQ(g.fluid.size(), 1u);
    EXPECT_EQ(g.fluid[0].type, FluidRegionSpec::Type::polygon);
    EXPECT_EQ(g.fluid[0].points.size(), 3u);
    expect_vec(g.fluid[0].velocity, 0.5, 0);
    ASSERT_EQ(g.walls.size(), 3u);
    EXPECT_EQ(g.walls[0].type, WallSpec::Type::arc);
    EXPECT_NEAR(g.walls[0].radius, 2, 1e-15);
    EXPECT_NEAR(g.walls[0].angle_start, 180, 1e-13);
    EXPECT_NEAR(g.walls[0].angle_end, 360, 1e-13);
    EXPECT_EQ(g.walls[0].fluid_side, FluidSide::right);
    EXPECT_NEAR(g.walls[0].offset, 0.5, 1e-15);
    EXPECT_EQ(g.walls[1].offset, 0.0);
    EXPECT_EQ(g.walls[1].type, WallSpec::Type::points);
    EXPECT_TRUE(g.walls[1].closed);
    EXPECT_EQ(g.walls[2].generator, "wes_ogee");
    ASSERT_EQ(g.walls[2].params.size(), 2u);
    EXPECT_NEAR(g.walls[2].params.at("design_head"), 0.1, 1e-15);
    ASSERT_EQ(g.inlets.size(), 2u);
    EXPECT_NEAR(g.inlets[0].discharge, 0.02, 1e-16);
    EXPECT_EQ(g.inlets[0].velocity, 0.0);
    EXPECT_EQ(g.inlets[0].rows, 4);
    EXPECT_NEAR(g.inlets[1].velocity, 0.3, 1e-15);
    EXPECT_EQ(g.inlets[1].rows, 3);
    ASSERT_EQ(g.outlets.size(), 2u);
    EXPECT_EQ(g.outlets[1].type, OutletSpec::Type::box);
    expect_vec(g.outlets[1].a, 4, -1);
    expect_vec(g.outlets[1].b, 5, 0);
    EXPECT_EQ(c.output.dir, "out/here");
    EXPECT_FALSE(c.output.dir_is_default);
    EXPECT_EQ(c.solver.options_file, "petsc.opts");
    EXPECT_EQ(c.solver.max_it, 200);

    ASSERT_EQ(c.probes.size(), 6u);
    EXPECT_EQ(c.probes_every, 1);
    EXPECT_EQ(c.probes[0].points.size(), 2u);
    // depth/head: stations stored as points on the bed/datum level, level in origin[1].
    ASSERT_EQ(c.probes[1].points.size(), 2u);
    expect_vec(c.probes[1].points[1], 2.0, -0.25);
    EXPECT_NEAR(c.probes[1].origin[1], -0.25, 1e-15);
    ASSERT_EQ(c.probes[2].points.size(), 1u);
    expect_vec(c.probes[2].points[0], 0.5, 0.1);
    EXPECT_NEAR(c.probes[2].origin[1], 0.1, 1e-15);
    EXPECT_NEAR(c.probes[3].window, 0.1, 1e-15);
    expect_vec(c.probes[4].b, 1, 1);
    expect_vec(c.probes[5].direction, 0, 1); // normalised
    expect_vec(c.probes[5].origin, 0, 0.5);
}

void expect_same(const CaseConfig& a, const CaseConfig& b)
{
    // The emitted YAML is canonical: equal configurations emit equal text.
    EXPECT_EQ(emit_case_yaml(a), emit_case_yaml(b));
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.spacing, b.spacing); // exact: numbers are written in round-trip form
    EXPECT_EQ(a.physics.gravity, b.physics.gravity);
    EXPECT_EQ(a.scheme.xsph_eps, b.scheme.xsph_eps);
    EXPECT_EQ(a.time.dt, b.time.dt);
    EXPECT_EQ(a.time.dt_max, b.time.dt_max);
    ASSERT_EQ(a.geometry.walls.size(), b.geometry.walls.size());
    for (std::size_t i = 0; i < a.geometry.walls.size(); ++i) {
        EXPECT_EQ(a.geometry.walls[i].points, b.geometry.walls[i].points);
        EXPECT_EQ(a.geometry.walls[i].params, b.geometry.walls[i].params);
        EXPECT_EQ(a.geometry.walls[i].offset, b.geometry.walls[i].offset);
    }
    ASSERT_EQ(a.probes.size(), b.probes.size());
    for (std::size_t i = 0; i < a.probes.size(); ++i) {
        EXPECT_EQ(a.probes[i].points, b.probes[i].points);
        EXPECT_EQ(a.probes[i].origin, b.probes[i].origin);
        EXPECT_EQ(a.probes[i].direction, b.probes[i].direction);
    }
    EXPECT_EQ(a.output.fields, b.output.fields);
    EXPECT_EQ(a.output.dir, b.output.dir);
    EXPECT_EQ(a.guards.max_particles, b.guards.max_particles);
}

TEST(CaseValid, ResolvedYamlReadsBackIdentically)
{
    for (const std::string* text : {&kDamBreak, &kAllShapes}) {
        const CaseConfig a = parse_case(*text, "a.yaml", {});
        const CaseConfig b = parse_case(a.resolved_yaml, "resolved.yaml", {});
        expect_same(a, b);
        // Every section and defaults are written out.
        for (const char* key :
             {"viscous_number:", "dt_min:", "checkpoint_interval:", "progress_interval:",
              "max_particles:", "collision_distance:", "sound_speed:", "ksp_type:", "every:"})
            EXPECT_NE(a.resolved_yaml.find(key), std::string::npos) << key;
    }
}

TEST(CaseValid, ResolvedYamlKeepsEverySchemeOverride)
{
    // A restart continues with the case read back from the checkpoint's resolved YAML
    // (driver/restart.cpp): a component missing from it would silently fall back to the
    // preset's value (acoustic_courant and kk_beta once did).
    const CaseConfig a = parse_case(kDamBreak, "a.yaml",
                                    {"scheme=tanaka-masunaga", "scheme.acoustic_courant=0.3",
                                     "scheme.kk_beta=0.7", "scheme.quasi_compressibility=true"});
    ASSERT_EQ(a.scheme.acoustic_courant, 0.3);
    ASSERT_EQ(a.scheme.kk_beta, 0.7);
    ASSERT_TRUE(a.scheme.quasi_compressibility);
    const CaseConfig b = parse_case(a.resolved_yaml, "resolved.yaml", {});
    EXPECT_EQ(b.scheme.preset, "tanaka-masunaga");
    EXPECT_EQ(b.scheme.acoustic_courant, 0.3);
    EXPECT_EQ(b.scheme.kk_beta, 0.7);
    EXPECT_TRUE(b.scheme.quasi_compressibility);
    EXPECT_EQ(emit_case_yaml(a), emit_case_yaml(b));
}

TEST(CaseValid, ReadCaseFileReadsAndReportsMissingFiles)
{
    const std::string path = std::string(MPSFLOW_BINARY_DIR) + "/io_test_dam.yaml";
    {
        std::ofstream out(path);
        out << kDamBreak;
    }
    const CaseConfig c = read_case_file(path, {"spacing=0.002"});
    EXPECT_EQ(c.file, path);
    EXPECT_NEAR(c.spacing, 0.002, 1e-18);
    std::remove(path.c_str());
    try {
        read_case_file(path, {});
        ADD_FAILURE() << "no error for a missing file";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where(), path);
        EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos);
    }
    EXPECT_THROW(read_case_file(MPSFLOW_BINARY_DIR, {}), InputError); // a directory
}

} // namespace
} // namespace mpsflow
