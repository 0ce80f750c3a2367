// The step pipeline a case assembles (time/pipeline.hpp): every optional stage is either run or
// skipped with a reason, never both, and the order is the step's.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "mpsflow/time/pipeline.hpp"

namespace mpsflow {
namespace {

bool runs(const Pipeline& p, const std::string& s)
{
    return std::find(p.stages.begin(), p.stages.end(), s) != p.stages.end();
}

std::string reason(const Pipeline& p, const std::string& s)
{
    for (const auto& [name, why] : p.skipped)
        if (name == s) return why;
    return "";
}

/// The stage that runs right after `s`, or "" if `s` does not run or is the last.
std::string next_stage(const Pipeline& p, const std::string& s)
{
    const auto at = std::find(p.stages.begin(), p.stages.end(), s);
    return at == p.stages.end() || at + 1 == p.stages.end() ? "" : *(at + 1);
}

/// The timer a stage is timed under, or "" if it has its own.
std::string timer_of(const Pipeline& p, const std::string& s)
{
    for (const auto& [name, timer] : p.timed_under)
        if (name == s) return timer;
    return "";
}

void each_stage_once(const Pipeline& p)
{
    for (const auto& s : p.stages) {
        EXPECT_EQ(std::count(p.stages.begin(), p.stages.end(), s), 1) << s;
        EXPECT_EQ(reason(p, s), "") << s << " both runs and is skipped";
    }
    for (const auto& [name, why] : p.skipped) EXPECT_FALSE(why.empty()) << name;
}

TEST(Pipeline, DamBreakOfTheOriginalSchemeSkipsWhatItDoesNotNeed)
{
    PipelineCase c;   // nu = 0, dummy rows, no open boundaries, collisions on
    c.has_walls = c.has_dummies = true;
    c.collision = true;
    const Pipeline p = describe_pipeline(c);
    each_stage_once(p);
    EXPECT_EQ(p.stages, (std::vector<std::string>{"halo", "predictor", "neighbors", "pnd",
                                                  "ppe_setup", "dry_wall_rows", "ppe_solve",
                                                  "dummy_pressure", "corrector", "collision"}))
        << "solver.dry_wall_rows: keep is the default";
    EXPECT_EQ(reason(p, "viscosity"), "physics.viscosity = 0");
    EXPECT_NE(reason(p, "neighbors_start").find("one neighbour list per step"), std::string::npos);
    c.keep_dry_wall_rows = false;
    const Pipeline skipped = describe_pipeline(c);
    each_stage_once(skipped);
    EXPECT_FALSE(runs(skipped, "dry_wall_rows"));
    EXPECT_EQ(reason(skipped, "dry_wall_rows"), "solver.dry_wall_rows: skip");
    EXPECT_EQ(reason(p, "open_boundaries"),
              "no geometry.inlets, geometry.outlets or discharge probes");
    EXPECT_EQ(reason(p, "smoothing"), "scheme.xsph_eps = 0");
    EXPECT_EQ(reason(p, "collision"), "");
}

TEST(Pipeline, ViscousSingleLayerSpillwayRunsItsExtraStages)
{
    PipelineCase c;
    c.viscous = c.single_layer = c.has_walls = c.has_inlets = c.open_boundaries = true;
    c.smoothing = true;
    const Pipeline p = describe_pipeline(c);
    each_stage_once(p);
    EXPECT_EQ(p.stages, (std::vector<std::string>{"halo", "neighbors_start", "viscosity",
                                                  "predictor", "neighbors", "pnd", "wall_columns",
                                                  "ppe_setup", "ppe_solve", "inlet_pressure",
                                                  "corrector", "smoothing", "open_boundaries"}));
    EXPECT_EQ(reason(p, "dummy_pressure"), "scheme.wall: single-layer (no dummy rows)");
    EXPECT_NE(reason(p, "dry_wall_rows").find("single-layer"), std::string::npos);
    EXPECT_EQ(reason(p, "collision"), "scheme.collision = 0");
    EXPECT_EQ(reason(p, "gradient_correction"), "scheme.gradient_correction: none");
    EXPECT_EQ(reason(p, "surface_value"), "scheme.surface_depth = 0");
    c.gradient_correction = c.surface_value = true;
    const Pipeline both = describe_pipeline(c);
    each_stage_once(both);
    EXPECT_EQ(next_stage(both, "corrector"), "gradient_correction")
        << "right after the corrector's gradient";
    EXPECT_EQ(timer_of(both, "gradient_correction"), "corrector");
    EXPECT_EQ(next_stage(both, "ppe_setup"), "surface_value")
        << "part of the PPE's set-up, before the solve";
    EXPECT_EQ(timer_of(both, "surface_value"), "ppe_setup");
}

TEST(Pipeline, KeptDryWallRowsAndTheEquationOfState)
{
    PipelineCase c;
    c.has_walls = c.has_dummies = c.keep_dry_wall_rows = true;
    Pipeline p = describe_pipeline(c);
    EXPECT_TRUE(runs(p, "dry_wall_rows"));
    c.start_pnd = true;   // n^t without viscosity: the list at r^n, no viscous stage
    c.explicit_eos = true;
    p = describe_pipeline(c);
    each_stage_once(p);
    EXPECT_TRUE(runs(p, "neighbors_start"));
    EXPECT_FALSE(runs(p, "viscosity"));
    EXPECT_TRUE(runs(p, "eos"));
    EXPECT_FALSE(runs(p, "dry_wall_rows")) << "no PPE, no rows";
    EXPECT_NE(reason(p, "ppe_solve").find("eos"), std::string::npos);
}

TEST(Pipeline, TimedUnderNamesARunningTimer)
{
    PipelineCase c;
    c.viscous = c.has_walls = c.has_dummies = c.keep_dry_wall_rows = true;
    const Pipeline p = describe_pipeline(c);
    for (const auto& [stage, timer] : p.timed_under) {
        if (!runs(p, stage)) continue;
        EXPECT_TRUE(runs(p, timer)) << stage << " is timed under " << timer;
    }
}

} // namespace
} // namespace mpsflow
