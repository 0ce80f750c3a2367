#include "mpsflow/driver/run_summary.hpp"

#include <filesystem>
#include <fstream>

#include "mpsflow/core/log.hpp"
#include "mpsflow/core/timer.hpp"
#include "mpsflow/diag/signal_stats.hpp"
#include "mpsflow/driver/report_json.hpp"
#include "mpsflow/driver/spillway_summary.hpp"
#include "mpsflow/ppe/versions.hpp"

namespace mpsflow {

nlohmann::json make_summary(const Simulation& sim, const RunTotals& tot, const ProbeSet& probes,
                            const ProbeRecorder& rec, long penetrations)
{
    nlohmann::json j;
    const CaseConfig& c = sim.config();
    j["status"] = tot.status;
    if (!tot.message.empty()) j["message"] = tot.message;
    j["steps"] = tot.steps;
    j["sim_time"] = sim.time();
    j["wall_time_s"] = tot.wall_before + (wall_seconds() - tot.wall_start);
    j["ranks"] = world_size();
    j["restarts"] = tot.restarts;
    for (const auto& [stage, s] : sim.timers().seconds()) j["stages"][stage] = s;
    // The stages the case assembled, in order, and the ones it skips with the reason
    // (time/pipeline.hpp; docs/case-format.md "summary.json pipeline").
    const Pipeline pipeline = sim.pipeline();
    j["pipeline"]["stages"] = pipeline.stages;
    j["pipeline"]["skipped"] = nlohmann::json::object();
    for (const auto& [stage, reason] : pipeline.skipped) j["pipeline"]["skipped"][stage] = reason;
    j["pipeline"]["timed_under"] = nlohmann::json::object();
    for (const auto& [stage, timer] : pipeline.timed_under)
        j["pipeline"]["timed_under"][stage] = timer;
    j["ppe"]["solves"] = tot.ppe_solves;
    j["ppe"]["iterations_mean"] =
        tot.ppe_solves > 0 ? static_cast<double>(tot.ppe_iterations) / tot.ppe_solves : 0.0;
    j["ppe"]["iterations_max"] = tot.ppe_iterations_max;
    j["ppe"]["solver"] = sim.solver().describe();
    j["ppe"]["pc_refresh"] = sim.solver().pc_refresh();
    j["ppe"]["pc_setups"] = sim.solver().pc_setups();
    // The radius in effect: 0 where the AMG gets the full matrix (solver.pc_radius 0 or at or
    // beyond r_e,lap, another PC than BoomerAMG, or preonly).
    j["ppe"]["pc_radius"] = sim.solver().pc_drop_active() ? sim.config().solver.pc_radius : 0.0;
    const auto [pc_kept, pc_dropped] = sim.solver().pc_entries();   // collective
    j["ppe"]["pc_entries_kept"] = pc_kept;
    j["ppe"]["pc_entries_dropped"] = pc_dropped;
    j["ppe"]["pc_fallbacks"] = sim.solver().pc_fallbacks();   // the same on every rank
    const DryWallCounts dry = sim.dry_wall_counts();   // collective
    j["ppe"]["dry_walls_mean"] =
        dry.solves > 0 ? static_cast<double>(dry.dry) / static_cast<double>(dry.solves) : 0.0;
    j["ppe"]["dry_wall_unknowns_dropped"] = dry.unknowns_dropped;
    const long limited = sim.gamma_limited();   // collective
    j["ppe"]["gamma_limited_mean"] =
        tot.ppe_solves > 0 ? static_cast<double>(limited) / tot.ppe_solves : 0.0;
    // scheme.gradient_correction: fluid particles per step whose gradient was corrected (the
    // corrector follows every solve, so solves count the steps; time/gradient_correction.hpp)
    const long corrected = sim.gradient_corrected();   // collective
    j["corrector"]["gradient_corrected_mean"] =
        tot.ppe_solves > 0 ? static_cast<double>(corrected) / tot.ppe_solves : 0.0;
    j["particles"]["fluid_initial"] = tot.fluid_initial;
    j["particles"]["fluid_final"] = sim.global_count(Kind::fluid);
    j["particles"]["wall"] = sim.global_count(Kind::wall);
    j["particles"]["dummy"] = sim.global_count(Kind::dummy);
    j["particles"]["injected"] = sim.open_boundaries().injected;   // time/open_boundaries.hpp
    j["particles"]["removed"] = sim.open_boundaries().removed;
    j["particles"]["inlet"] = sim.global_count(Kind::inlet);
    j["particles"]["leaked"] = tot.leaked;
    j["penetrations"] = penetrations;
    j["guards"]["retries"] = tot.retries;
    j["decomposition"] = decomposition_json(sim.decomposition_report()); // collective
    // Noise figures over the second half of the run (stated in the summary).
    const Real t0 = 0.5 * sim.time(), t1 = sim.time();
    for (std::size_t col : probes.pressure_columns()) {
        const NoiseFigures f = noise_figures(rec.times(), rec.series(col), t0, t1);
        auto& pj = j["probes"][probes.columns()[col]];
        pj["mean"] = f.mean;
        pj["noise_raw"] = f.noise_raw;
        pj["noise_filtered"] = f.noise_filtered;
        pj["lag1"] = f.lag1;
        pj["window"] = {t0, t1};
        pj["samples"] = f.samples;
    }
    if (c.spillway.enabled) j["spillway"] = spillway_summary(c, probes, rec);
    j["scheme"] = scheme_json(c.scheme);
    j["constants"] = {{"n0", sim.constants().lattice.n0},
                      {"n0_lap", sim.constants().lattice.n0_lap},
                      {"lambda", sim.constants().lattice.lambda}};
    j["provenance"] = {{"commit", commit_string()},   {"version", version_string()},
                       {"petsc", petsc_version()},    {"hypre", hypre_version()},
                       {"case", c.resolved_yaml},     {"case_file", c.file},
                       {"petsc_options", petsc_options_string()}};
    return j;
}

void write_json_atomically(const std::string& path, const nlohmann::json& j)
{
    if (world_rank() != 0) return;
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp);
        out << j.dump(2) << "\n";
    }
    std::filesystem::rename(tmp, path);
}

} // namespace mpsflow
