// The declared-key table: its documentation, its defaults, its choices, its helpers.
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "case_text.hpp"
#include "mpsflow/io/schema.hpp"

namespace mpsflow
{
namespace
{

std::string read_doc()
{
    std::ifstream in(std::string(MPSFLOW_SOURCE_DIR) + "/docs/case-format.md");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(Schema, EveryDeclaredKeyIsDocumented)
{
    const std::string doc = read_doc();
    ASSERT_FALSE(doc.empty()) << "docs/case-format.md is missing";
    for (const KeyDecl& k : declared_keys())
        EXPECT_NE(doc.find("`" + k.path + "`"), std::string::npos)
            << "docs/case-format.md does not mention `" << k.path << "`";
}

TEST(Schema, DocumentReproducesTheGeneratedTable)
{
    // Each row of the table carries the key's type, default, unit, range and doc line, so the
    // document cannot drift from the code. On failure, the current table is written to the
    // build directory to be pasted into docs/case-format.md.
    const std::string doc = read_doc();
    const std::string table = format_declared_keys_markdown();
    std::istringstream rows(table);
    std::string row;
    bool all = true;
    while (std::getline(rows, row)) {
        const bool found = doc.find(row + "\n") != std::string::npos;
        EXPECT_TRUE(found) << "row not in docs/case-format.md: " << row;
        all = all && found;
    }
    if (!all) {
        std::ofstream(std::string(MPSFLOW_BINARY_DIR) + "/case-format-table.md") << table;
    }
}

TEST(Schema, PlainTableListsEveryKeyOnce)
{
    const std::string text = format_declared_keys();
    std::set<std::string> seen;
    for (const KeyDecl& k : declared_keys()) {
        EXPECT_TRUE(seen.insert(k.path).second) << "declared twice: " << k.path;
        EXPECT_NE(text.find("\n" + k.path + " "), std::string::npos) << k.path;
        EXPECT_FALSE(k.doc.empty()) << k.path;
        if (k.type == KeyType::choice || k.type == KeyType::choice_list) {
            EXPECT_FALSE(k.choices.empty()) << k.path;
        }
    }
}

TEST(Schema, DefaultsAreValidYamlInTheirOwnRange)
{
    for (const KeyDecl& k : declared_keys()) {
        if (k.default_value.empty())
            continue;
        EXPECT_FALSE(k.required) << k.path;
        YAML::Node n;
        ASSERT_NO_THROW(n = YAML::Load(k.default_value)) << k.path;
        if (k.type == KeyType::real || k.type == KeyType::integer) {
            EXPECT_TRUE(k.range.contains(n.as<double>())) << k.path;
        }
        if (k.type == KeyType::choice) {
            EXPECT_NE(std::find(k.choices.begin(), k.choices.end(), n.Scalar()), k.choices.end())
                << k.path;
        }
    }
}

/// The smallest valid case, plus one entry of each kind with only its required keys.
const std::string kMinimal = R"(name: m
spacing: 0.01
time: {end: 1, dt: 0.001}
geometry:
  fluid: [{type: box, min: [0, 0], max: [1, 1]}]
  walls: [{type: polyline, points: [[0, 0], [1, 0]]}]
  inlets: [{a: [0, 0], b: [0, 1], velocity: 1}]
probes:
  - {name: fr, type: front, origin: [0, 0]}
  - {name: q, type: discharge, a: [0, 0], b: [0, 1]}
)";

TEST(Schema, DefaultsEqualTheStructDefaults)
{
    const CaseConfig c = parse_case(kMinimal, "m.yaml", {});
    const CaseConfig d;
    EXPECT_EQ(c.physics.density, d.physics.density);
    EXPECT_EQ(c.physics.viscosity, d.physics.viscosity);
    EXPECT_EQ(c.physics.gravity, d.physics.gravity);
    EXPECT_EQ(c.time.dt_min, d.time.dt_min);
    EXPECT_EQ(c.time.viscous_number, d.time.viscous_number);
    EXPECT_EQ(c.initial.pressure, d.initial.pressure);
    EXPECT_EQ(c.initial.jitter, d.initial.jitter);
    EXPECT_EQ(c.initial.seed, d.initial.seed);
    EXPECT_EQ(c.output.interval, d.output.interval);
    EXPECT_EQ(c.output.fields, d.output.fields);
    EXPECT_EQ(c.output.checkpoint_interval, d.output.checkpoint_interval);
    EXPECT_EQ(c.output.progress_interval, d.output.progress_interval);
    EXPECT_EQ(c.probes_every, d.probes_every);
    EXPECT_EQ(c.solver.ksp_type, d.solver.ksp_type);
    EXPECT_EQ(c.solver.pc_type, d.solver.pc_type);
    EXPECT_EQ(c.solver.rtol, d.solver.rtol);
    EXPECT_EQ(c.solver.atol, d.solver.atol);
    EXPECT_EQ(c.solver.max_it, d.solver.max_it);
    EXPECT_EQ(c.solver.options_file, d.solver.options_file);
    EXPECT_EQ(c.guards.leak, d.guards.leak);
    EXPECT_EQ(c.guards.min_distance, d.guards.min_distance);
    EXPECT_EQ(c.guards.max_courant, d.guards.max_courant);
    EXPECT_EQ(c.guards.max_retries, d.guards.max_retries);
    EXPECT_EQ(c.guards.max_particles, d.guards.max_particles);
    EXPECT_EQ(c.scheme.preset, d.scheme.preset);
    EXPECT_EQ(c.geometry.fluid[0].velocity, FluidRegionSpec{}.velocity);
    EXPECT_EQ(c.geometry.walls[0].closed, WallSpec{}.closed);
    EXPECT_EQ(c.geometry.walls[0].fluid_side, WallSpec{}.fluid_side);
    EXPECT_EQ(c.geometry.walls[0].offset, WallSpec{}.offset);
    EXPECT_EQ(c.geometry.inlets[0].rows, InletSpec{}.rows);
    EXPECT_EQ(c.probes[0].direction, ProbeSpec{}.direction);
    EXPECT_EQ(c.probes[1].window, ProbeSpec{}.window);
}

void expect_scheme_eq(const SchemeConfig& a, const SchemeConfig& b)
{
    EXPECT_EQ(a.preset, b.preset);
    EXPECT_EQ(a.kernel, b.kernel);
    EXPECT_EQ(a.r_e, b.r_e);
    EXPECT_EQ(a.r_e_lap, b.r_e_lap);
    EXPECT_EQ(a.wall, b.wall);
    EXPECT_EQ(a.dummy_rows, b.dummy_rows);
    EXPECT_EQ(a.surface, b.surface);
    EXPECT_EQ(a.beta1, b.beta1);
    EXPECT_EQ(a.beta2, b.beta2);
    EXPECT_EQ(a.beta_wall, b.beta_wall);
    EXPECT_EQ(a.divergence_threshold, b.divergence_threshold);
    EXPECT_EQ(a.source, b.source);
    EXPECT_EQ(a.relaxation, b.relaxation);
    EXPECT_EQ(a.gamma, b.gamma);
    EXPECT_EQ(a.gradient, b.gradient);
    EXPECT_EQ(a.xsph_eps, b.xsph_eps);
    EXPECT_EQ(a.compressibility, b.compressibility);
    EXPECT_EQ(a.collision, b.collision);
    EXPECT_EQ(a.collision_distance, b.collision_distance);
    EXPECT_EQ(a.negative_pressure, b.negative_pressure);
    EXPECT_EQ(a.sound_speed, b.sound_speed);
}

TEST(Schema, EveryPresetNameGivesThatPreset)
{
    int n = 0;
    for (const char* const* p = scheme_preset_names(); *p; ++p, ++n) {
        SCOPED_TRACE(*p);
        expect_scheme_eq(parse_case(kMinimal, "m.yaml", {std::string("scheme=") + *p}).scheme,
                         scheme_preset(*p));
        // The map form without overrides is the same preset.
        expect_scheme_eq(
            parse_case(kMinimal, "m.yaml", {std::string("scheme={preset: ") + *p + "}"}).scheme,
            scheme_preset(*p));
    }
    EXPECT_EQ(n, 8);
    EXPECT_EQ(find_declared_key("scheme.preset")->choices.size(), 8u);
}

TEST(Schema, EverySchemeChoiceReachesItsEnum)
{
    for (const KeyDecl& k : declared_keys()) {
        if (k.path.rfind("scheme.", 0) != 0 || k.type != KeyType::choice ||
            k.path == "scheme.preset")
            continue;
        const std::string comp = k.path.substr(7);
        for (const std::string& choice : k.choices) {
            std::vector<std::string> sets{k.path + "=" + choice};
            if (choice == "hs")
                sets.push_back("scheme.kernel=standard");
            const CaseConfig c = parse_case(kMinimal, "m.yaml", sets);
            const std::string yaml = c.resolved_yaml;
            EXPECT_NE(yaml.find("  " + comp + ": " + choice + "\n"), std::string::npos)
                << k.path << " = " << choice;
        }
    }
}

TEST(Schema, OverridesChangeOnlyTheirComponent)
{
    const CaseConfig c =
        parse_case(kMinimal, "m.yaml",
                   {"scheme={preset: single-layer, r_e: 3.1, dummy_rows: 5, beta_wall: 0.3, "
                    "sound_speed: 20, compressibility: 1.0e-9, negative_pressure: clamp}"});
    SchemeConfig expected = scheme_preset("single-layer");
    expected.r_e = 3.1;
    expected.dummy_rows = 5;
    expected.beta_wall = 0.3;
    expected.sound_speed = 20;
    expected.compressibility = 1e-9;
    expected.negative_pressure = NegativePressure::clamp;
    expect_scheme_eq(c.scheme, expected);
}

TEST(Schema, PatternsDistancesAndSuggestions)
{
    EXPECT_EQ(key_pattern("geometry.walls[12].radius"), "geometry.walls[].radius");
    EXPECT_EQ(key_pattern("probes[3].x"), "probes.list[].x");
    EXPECT_EQ(key_pattern("probes.list[3].points[1]"), "probes.list[].points[]");
    EXPECT_EQ(edit_distance("spacng", "spacing"), 1u);
    EXPECT_EQ(edit_distance("raduis", "radius"), 1u); // a transposition counts once
    EXPECT_EQ(edit_distance("", "abc"), 3u);
    EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
    EXPECT_EQ(suggest_declared_key("", "spacng"), "spacing");
    EXPECT_EQ(suggest_declared_key("geometry.walls[]", "radus", "arc"), "radius");
    EXPECT_EQ(suggest_declared_key("", "viscosity"), "physics.viscosity");
    EXPECT_EQ(suggest_declared_key("", "zzzzzzzz"), "");
    const std::vector<std::string> arc = declared_children("geometry.walls[]", "arc");
    EXPECT_NE(std::find(arc.begin(), arc.end(), "radius"), arc.end());
    EXPECT_EQ(std::find(arc.begin(), arc.end(), "points"), arc.end());
}

} // namespace
} // namespace mpsflow
