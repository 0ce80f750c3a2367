// Each class of input error yields an InputError with the right key and the offending line.
#include "case_text.hpp"

namespace mpsflow
{
namespace
{

using test::at;
using test::kDamBreak;
using test::line_containing;
using test::parse_error;
using test::replaced;

bool contains(const std::string& s, const std::string& part)
{
    return s.find(part) != std::string::npos;
}

/// Replaces `from` by `to` in the dam break and expects an error at the line of `to`.
void expect_error_at_edit(const std::string& from, const std::string& to, const std::string& key,
                          const std::string& message_part, const std::string& line_of = "")
{
    const std::string text = replaced(kDamBreak, from, to);
    const InputError e = parse_error(text);
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_EQ(e.where(), at(line_containing(text, line_of.empty() ? to : line_of))) << e.what();
    EXPECT_TRUE(contains(e.what(), message_part)) << e.what();
}

TEST(CaseErrors, YamlSyntaxErrorCitesItsLine)
{
    const std::string text = replaced(kDamBreak, "  density: 998.2", "  density: 998: 2");
    const InputError e = parse_error(text);
    EXPECT_EQ(e.where(), at(line_containing(text, "density: 998: 2")));
    EXPECT_TRUE(contains(e.what(), "YAML syntax error")) << e.what();
    // A tab in the indentation.
    const std::string tab = replaced(kDamBreak, "  viscosity", "\tviscosity");
    EXPECT_EQ(parse_error(tab).where(), at(line_containing(tab, "\tviscosity")));
}

TEST(CaseErrors, UnknownKeySuggestsTheNearestDeclaredKey)
{
    expect_error_at_edit("spacing: 0.004", "spacng: 0.004", "spacng", "did you mean 'spacing'?");
    expect_error_at_edit("  viscosity: 1.0e-6", "  visocsity: 1.0e-6", "physics.visocsity",
                         "did you mean 'viscosity'?");
}

TEST(CaseErrors, UnknownKeyInAListEntryAndMisplacedKey)
{
    expect_error_at_edit("      type: polyline\n", "      type: polyline\n      clsoed: true\n",
                         "geometry.walls[0].clsoed", "did you mean 'closed'?", "clsoed");
    // The right name in the wrong place: suggests the full path.
    expect_error_at_edit("name: dam_break\n", "name: dam_break\ndensity: 1000\n", "density",
                         "did you mean 'physics.density'?", "density: 1000");
    // A key of another wall type.
    expect_error_at_edit("      type: polyline\n", "      type: polyline\n      radius: 1\n",
                         "geometry.walls[0].radius", "does not apply to type 'polyline'",
                         "radius: 1");
}

TEST(CaseErrors, WrongTypes)
{
    expect_error_at_edit("spacing: 0.004", "spacing: abc", "spacing", "expected a number");
    expect_error_at_edit("spacing: 0.004", "spacing: \"0.004\"", "spacing", "expected a number");
    expect_error_at_edit("  gravity: [0, -9.81]", "  gravity: 9.81", "physics.gravity",
                         "expected [x, y]");
    expect_error_at_edit("  gravity: [0, -9.81]", "  gravity: [0, -9.81, 0]", "physics.gravity",
                         "got a list of 3");
    expect_error_at_edit("  gravity: [0, -9.81]", "  gravity: [0, down]", "physics.gravity[1]",
                         "expected a number");
    expect_error_at_edit("      max: [0.146, 0.292]", "      max: [0.146, [0.292]]",
                         "geometry.fluid[0].max[1]", "expected a number");
    expect_error_at_edit("initial:\n  pressure: hydrostatic\n", "initial: 3\n", "initial",
                         "expected a map", "initial: 3");
    expect_error_at_edit("  walls:\n    - name: tank\n      type: polyline\n"
                         "      points: [[0, 0.6], [0, 0], [0.584, 0], [0.584, 0.6]]\n",
                         "  walls: tank\n", "geometry.walls", "expected a list", "walls: tank");
    expect_error_at_edit("  every: 2", "  every: 2.5", "probes.every", "whole number");
}

TEST(CaseErrors, ValuesOutOfRange)
{
    expect_error_at_edit("spacing: 0.004", "spacing: 0", "spacing", "must be > 0");
    expect_error_at_edit("spacing: 0.004", "spacing: -0.004", "spacing", "must be > 0");
    expect_error_at_edit("  density: 998.2", "  density: -998.2", "physics.density", "must be > 0");
    expect_error_at_edit("scheme: single-layer", "scheme: {preset: single-layer, pressure_blend: 0}",
                         "scheme.pressure_blend", "(0, 1]");
    expect_error_at_edit("  rtol: 1.0e-9", "  rtol: 2", "solver.rtol", "(0, 1)");
    expect_error_at_edit("  courant: 0.2", "  courant: .inf", "time.courant", "expected a number");
    expect_error_at_edit("      max: [0.146, 0.292]", "      max: [0.146, -0.1]",
                         "geometry.fluid[0].max", "must exceed");
}

TEST(CaseErrors, BadEnumListsTheChoices)
{
    expect_error_at_edit("  pressure: hydrostatic", "  pressure: hydrostatc", "initial.pressure",
                         "expected one of: zero, hydrostatic; got 'hydrostatc' (did you mean "
                         "'hydrostatic'?)");
    expect_error_at_edit("  fields: [position, pressure, velocity]",
                         "  fields: [position, pressure, speed]", "output.fields[2]",
                         "expected one of: position, velocity");
    expect_error_at_edit("  leak: stop", "  leak: abort", "guards.leak", "warn, stop");
}

TEST(CaseErrors, MissingRequiredKeysCiteTheEnclosingMap)
{
    struct Case {
        std::string remove, key, line_of;
    };
    for (const Case& c :
         {Case{"name: dam_break\n", "name", "spacing:"},
          Case{"spacing: 0.004\n", "spacing", "name:"}, Case{"  end: 1.5\n", "time.end", "time:"},
          Case{"      points: [[0, 0.6], [0, 0], [0.584, 0], [0.584, 0.6]]\n",
               "geometry.walls[0].points", "name: tank"}}) {
        const std::string text = replaced(kDamBreak, c.remove, "");
        const InputError e = parse_error(text);
        EXPECT_EQ(e.key(), c.key) << e.what();
        EXPECT_EQ(e.where(), at(line_containing(text, c.line_of))) << e.what();
        EXPECT_TRUE(contains(e.what(), "missing required key")) << e.what();
    }
    const std::string no_fluid = replaced(
        kDamBreak, "  fluid:\n    - type: box\n      min: [0, 0]\n      max: [0.146, 0.292]\n", "");
    EXPECT_EQ(parse_error(no_fluid).key(), "geometry.fluid");
    EXPECT_EQ(parse_error(no_fluid).where(), at(line_containing(no_fluid, "geometry:")));
    const std::string no_walls = kDamBreak.substr(0, kDamBreak.find("  walls:")) +
                                 kDamBreak.substr(kDamBreak.find("initial:"));
    EXPECT_EQ(parse_error(no_walls).key(), "geometry.walls");
    const std::string empty_walls = replaced(no_walls, "initial:", "  walls: []\ninitial:");
    EXPECT_EQ(parse_error(empty_walls).key(), "geometry.walls");
    EXPECT_TRUE(contains(parse_error(empty_walls).what(), "at least 1"));
}

TEST(CaseErrors, TimeStepNeedsExactlyOneOfDtAndCourant)
{
    expect_error_at_edit("  courant: 0.2\n", "  courant: 0.2\n  dt: 1.0e-4\n", "time.courant",
                         "not both", "courant: 0.2");
    const std::string neither =
        replaced(replaced(kDamBreak, "  courant: 0.2\n", ""), "  dt_max: 1.0e-3\n", "");
    const InputError e = parse_error(neither);
    EXPECT_EQ(e.key(), "time.dt");
    EXPECT_EQ(e.where(), at(line_containing(neither, "time:")));
    const std::string no_max = replaced(kDamBreak, "  dt_max: 1.0e-3\n", "");
    const InputError m = parse_error(no_max);
    EXPECT_EQ(m.key(), "time.dt_max");
    EXPECT_EQ(m.where(), at(line_containing(no_max, "courant: 0.2")));
    EXPECT_TRUE(contains(m.what(), "requires time.dt_max"));
    expect_error_at_edit("  courant: 0.2", "  dt: 0.0001", "time.dt_max", "only with time.courant",
                         "dt_max");
}

TEST(CaseErrors, ShapesWithTooFewPointsOrBadRadius)
{
    expect_error_at_edit("    - type: box\n      min: [0, 0]\n      max: [0.146, 0.292]\n",
                         "    - type: polygon\n      points: [[0, 0], [1, 1]]\n",
                         "geometry.fluid[0].points", "at least 3 points",
                         "points: [[0, 0], [1, 1]]");
    expect_error_at_edit("      points: [[0, 0.6], [0, 0], [0.584, 0], [0.584, 0.6]]",
                         "      points: [[0, 0.6]]", "geometry.walls[0].points", "at least 2");
    expect_error_at_edit("      points: [[0, 0.6], [0, 0], [0.584, 0], [0.584, 0.6]]",
                         "      points: [[0, 0.6], [0, 0.6], [0.5, 0]]",
                         "geometry.walls[0].points[1]", "zero-length");
    const std::string arc = "    - type: arc\n      center: [0, 0]\n      radius: 0\n"
                            "      start: 0\n      end: 90\n";
    expect_error_at_edit("initial:", arc + "initial:", "geometry.walls[1].radius", "must be > 0",
                         "radius: 0");
    const std::string gen = "    - {type: generator, generator: wes_ogee, offset: 0.5}\n";
    expect_error_at_edit("initial:", gen + "initial:", "geometry.walls[1].offset",
                         "does not apply to type 'generator'", "offset: 0.5");
    const std::string neg = "    - {type: arc, center: [0, 0], radius: -1, start: 0, end: 90}\n";
    expect_error_at_edit("initial:", neg + "initial:", "geometry.walls[1].radius", "must be > 0",
                         "radius: -1");
}

TEST(CaseErrors, UnknownSchemePresetListsPresets)
{
    expect_error_at_edit("scheme: single-layer", "scheme: single-layr", "scheme",
                         "did you mean 'single-layer'?");
    expect_error_at_edit("scheme: single-layer", "scheme: {preset: foo, xsph_eps: 0}",
                         "scheme.preset", "original, single-layer");
    expect_error_at_edit("scheme: single-layer", "scheme: {preset: original, wall: single}",
                         "scheme.wall", "dummy-rows, single-layer");
    expect_error_at_edit("scheme: single-layer",
                         "scheme: {preset: khayyer-gotoh, kernel: wendland}", "scheme.kernel",
                         "needs kernel 'standard'");
}

TEST(CaseErrors, DuplicateKeysEmptyFilesAndOtherShapes)
{
    expect_error_at_edit("spacing: 0.004\n", "spacing: 0.004\nspacing: 0.002\n", "spacing",
                         "duplicate key", "spacing: 0.002");
    EXPECT_EQ(parse_error("").where(), "case.yaml:1");
    EXPECT_TRUE(contains(parse_error("# nothing\n").what(), "empty"));
    EXPECT_TRUE(contains(parse_error("[1, 2]\n").what(), "expected a map of keys"));
    const InputError two = parse_error("name: a\n---\nname: b\n");
    EXPECT_EQ(two.where(), "case.yaml:3");
    EXPECT_TRUE(contains(two.what(), "second YAML document"));
    const InputError stray = parse_error("# c\n,\nname: a\n");
    EXPECT_EQ(stray.where(), "case.yaml:2");
    EXPECT_TRUE(contains(stray.what(), "no value")) << stray.what();
    EXPECT_TRUE(contains(parse_error("name: a\n? [x]\n: 1\n").what(), "keys must be names"));
    expect_error_at_edit("    - {name: front, type: front, origin: [0, 0]}",
                         "    - {name: p_low, type: front, origin: [0, 0]}", "probes.list[2].name",
                         "already named 'p_low'");
}

} // namespace
} // namespace mpsflow
