#pragma once
// The step pipeline a case assembles (issue 7, "skip what a scene doesn't need -- and show
// it"): the stages Simulation::step runs, in order, and the optional stages it leaves out with
// the reason, for summary.json `pipeline` (docs/case-format.md, "summary.json pipeline").
//
// Stage names are the `stages.<name>` timers where a stage has its own timer; a few are timed
// under a larger one (timed_under): neighbors_start under neighbors, wall_columns under pnd,
// dry_wall_rows and surface_value under ppe_setup, dummy_pressure and inlet_pressure under halo.
#include <string>
#include <utility>
#include <vector>

namespace mpsflow {

/// What decides the pipeline: the case and what the scene generated.
struct PipelineCase {
    bool viscous = false;        ///< physics.viscosity > 0
    bool start_pnd = false;      ///< the source needs n^t (neighbour list at r^n)
    bool single_layer = false;   ///< scheme.wall: single-layer
    bool has_walls = false;      ///< the scene has wall particles
    bool has_dummies = false;    ///< the scene has dummy particles
    bool has_inlets = false;     ///< geometry.inlets
    bool open_boundaries = false;///< inlets, outlets or discharge meters
    bool smoothing = false;      ///< scheme.xsph_eps > 0
    bool collision = false;      ///< scheme.collision > 0
    bool gradient_correction = false; ///< scheme.gradient_correction != none
    bool surface_value = false;  ///< scheme.surface_depth > 0
    bool explicit_eos = false;   ///< scheme.source: eos (no PPE)
    bool keep_dry_wall_rows = true; ///< solver.dry_wall_rows: keep (the default)
};

struct Pipeline {
    std::vector<std::string> stages;                            ///< in the order they run
    std::vector<std::pair<std::string, std::string>> skipped;   ///< stage, reason (step order)
    std::vector<std::pair<std::string, std::string>> timed_under; ///< stage, its timer
};

Pipeline describe_pipeline(const PipelineCase& c);

} // namespace mpsflow
