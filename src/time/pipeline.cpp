#include "mpsflow/time/pipeline.hpp"

namespace mpsflow {

Pipeline describe_pipeline(const PipelineCase& c)
{
    Pipeline p;
    // A stage runs (listed) or is skipped with its reason; a stage timed under another timer
    // records that timer.
    auto stage = [&p](const char* name, bool runs, const std::string& reason = "",
                      const char* timer = nullptr) {
        if (runs) p.stages.emplace_back(name);
        else p.skipped.emplace_back(name, reason);
        if (timer) p.timed_under.emplace_back(name, timer);
    };
    const bool ppe = !c.explicit_eos;
    stage("halo", true);
    stage("neighbors_start", c.viscous || c.start_pnd,
          "physics.viscosity = 0 and scheme.source needs no n^t: one neighbour list per step",
          "neighbors");
    stage("viscosity", c.viscous, "physics.viscosity = 0");
    stage("predictor", true);
    stage("neighbors", true);
    stage("pnd", true);
    if (c.single_layer) stage("wall_columns", true, "", "pnd");  // the missing dummy rows' PND
    if (ppe) {
        stage("ppe_setup", true);
        std::string dry_reason = c.single_layer ? "scheme.wall: single-layer (dry wall particles "
                                                  "are left out, eq. 28-29)"
                                 : !c.has_walls ? "no wall particles"
                                                : "solver.dry_wall_rows: skip";
        stage("dry_wall_rows", !c.single_layer && c.has_walls && c.keep_dry_wall_rows,
              dry_reason, "ppe_setup");
        stage("surface_value", c.surface_value, "scheme.surface_depth = 0", "ppe_setup");
        stage("ppe_solve", true);
    } else {
        stage("eos", true);
        p.skipped.emplace_back("ppe_setup", "scheme.source: eos (explicit pressure, no PPE)");
        p.skipped.emplace_back("ppe_solve", "scheme.source: eos (explicit pressure, no PPE)");
    }
    stage("dummy_pressure", c.has_dummies,
          c.single_layer ? "scheme.wall: single-layer (no dummy rows)" : "no dummy particles",
          "halo");
    stage("inlet_pressure", c.has_inlets, "no geometry.inlets", "halo");
    stage("corrector", true);
    stage("gradient_correction", c.gradient_correction, "scheme.gradient_correction: none",
          "corrector");
    stage("smoothing", c.smoothing, "scheme.xsph_eps = 0");
    stage("collision", c.collision, "scheme.collision = 0");
    stage("open_boundaries", c.open_boundaries,
          "no geometry.inlets, geometry.outlets or discharge probes");
    return p;
}

} // namespace mpsflow
