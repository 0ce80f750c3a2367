// mpsflow run: the time loop with output, probes, checkpoints, progress line and summary.json,
// started from the case (a new run) or from a checkpoint (--restart, driver/restart.hpp).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "mpsflow/core/error.hpp"
#include "mpsflow/core/log.hpp"
#include "mpsflow/core/signals.hpp"
#include "mpsflow/diag/leaks.hpp"
#include "mpsflow/driver/checkpointing.hpp"
#include "mpsflow/driver/commands.hpp"
#include "mpsflow/driver/guarded_step.hpp"
#include "mpsflow/driver/probe_recorder.hpp"
#include "mpsflow/driver/report_json.hpp"
#include "mpsflow/driver/restart.hpp"
#include "mpsflow/driver/run_directory.hpp"
#include "mpsflow/driver/run_summary.hpp"
#include "mpsflow/driver/step_to_end.hpp"
#include "mpsflow/output/frame_writer.hpp"
#include "mpsflow/ppe/versions.hpp"
#include "mpsflow/time/simulation.hpp"

namespace mpsflow {

namespace {

/// What the loop works on; the same for a new and a restarted run.
struct Run {
    Simulation& sim;
    const ProbeSet& probes;
    FrameWriter& frames;
    ProbeRecorder& recorder;
    RunTotals& tot;
    RunClock& clock;
    std::string dir;
};

std::string format_progress(const Simulation& sim, const StepReport& r, Real end, double elapsed,
                            long fluid)
{
    const double frac = sim.time() / end;
    const double eta = frac > 0 ? elapsed * (1 - frac) / frac : 0;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "t = %.4f s (%5.1f %%)  step %ld  dt %.2e s  PPE %d it  fluid %ld  wall %.0f s  ETA %.0f s",
                  sim.time(), 100 * frac, sim.step_count(), r.dt, r.ppe_iterations, fluid, elapsed,
                  eta);
    return buf;
}

long count_penetrated(const Simulation& sim)
{
    const Particles& p = sim.particles();
    long local = 0;
    for (LocalIndex i = 0; i < p.n_local(); ++i)
        if (p.kind[i] == Kind::fluid && (p.flags[i] & flag::penetrated)) ++local;
    long global = 0;
    MPI_Allreduce(&local, &global, 1, MPI_LONG, MPI_SUM, sim.comm());
    return global;
}

/// Totals of an accepted step.
void count_step(const GuardedStep& g, const Simulation& sim, RunTotals& tot)
{
    ++tot.steps;
    tot.retries += g.retries;
    if (g.report.ppe_solved) {
        ++tot.ppe_solves;
        tot.ppe_iterations += g.report.ppe_iterations;
        tot.ppe_iterations_max = std::max(tot.ppe_iterations_max, g.report.ppe_iterations);
    }
    if (g.leaked.removed == 0) return;
    tot.leaked += g.leaked.removed;
    tot.leaked_penetrated += g.leaked.penetrated;
    log_warning("step " + std::to_string(sim.step_count()) + ": " + describe_leak(g.leaked) +
                ", removed; " + std::to_string(tot.leaked) + " in all");
}

/// Frames at every output.interval (with interval 0: at the last step only) and periodic
/// checkpoints (every output.checkpoint_interval of simulated time, and when `wall_due`: every
/// output.checkpoint_wall_interval of wall-clock time); the clock advances before a checkpoint
/// is written, so a run restarted from it writes its next frame and checkpoint where the
/// uninterrupted run would.
void write_due_output(Run& r, bool last, bool wall_due)
{
    const CaseConfig& config = r.sim.config();
    const Real end = config.time.end, t = r.sim.time();
    const Real interval = config.output.interval;
    if (interval > 0 ? t >= r.clock.next_frame_time - 1e-9 * end : last) {
        r.frames.write(r.sim.particles(), r.clock.next_frame++, t, r.sim.step_count());
        while (interval > 0 && r.clock.next_frame_time <= t + 1e-9 * end)
            r.clock.next_frame_time += interval;
    }
    const Real ckpt_interval = config.output.checkpoint_interval;
    const bool sim_due = ckpt_interval > 0 && t >= r.clock.next_checkpoint_time - 1e-9 * end;
    if (last || !(sim_due || wall_due)) return;
    while (ckpt_interval > 0 && r.clock.next_checkpoint_time <= t + 1e-9 * end)
        r.clock.next_checkpoint_time += ckpt_interval;
    save_checkpoint(r.sim, r.dir, r.clock, r.recorder, r.tot);
}

/// The time loop. Returns 0 when time.end is reached, or the stop signal that ended it (a
/// checkpoint is due then). Throws GuardError when a guard stops the run.
int run_steps(Run& r)
{
    const CaseConfig& config = r.sim.config();
    const Real end = config.time.end;
    double last_progress = wall_seconds(), last_checkpoint = last_progress;
    const double wall_interval = config.output.checkpoint_wall_interval;
    StepSnapshot snapshot;
    while (r.sim.time() < end - 1e-12 * end) {
        const Real dt = step_to_end(r.sim.next_dt(), r.sim.time(), end);
        const GuardedStep g = guarded_step(r.sim, snapshot, dt);
        count_step(g, r.sim, r.tot);
        if (r.sim.step_count() % config.probes_every == 0)
            r.recorder.record(r.sim.particles(), r.sim.time());
        const bool last = r.sim.time() >= end - 1e-12 * end;
        // The ranks' clocks differ, and the progress line and a checkpoint are collective:
        // rank 0's clock decides for all (a rank deciding alone desynchronised the collectives).
        const double now = wall_seconds();
        int due[2] = {now - last_progress > config.output.progress_interval || last,
                      wall_interval > 0 && now - last_checkpoint > wall_interval};
        MPI_Bcast(due, 2, MPI_INT, 0, r.sim.comm());
        if (due[1]) last_checkpoint = now;
        write_due_output(r, last, due[1] != 0);
        if (due[0]) {
            last_progress = wall_seconds();
            log_info(format_progress(r.sim, g.report, end, last_progress - r.tot.wall_start,
                                     r.sim.global_count(Kind::fluid)));
        }
        if (const int sig = agree_stop_signal(r.sim.comm())) return sig;
    }
    return 0;
}

/// Run the loop and end the run: final checkpoint and summary.json; exit code.
int execute(Run& r)
{
    const std::string summary_path = (std::filesystem::path(r.dir) / "summary.json").string();
    auto finish = [&](const std::string& status, const std::string& message) {
        r.tot.status = status;
        r.tot.message = message;
        const long penetrations = count_penetrated(r.sim) + r.tot.leaked_penetrated;
        write_json_atomically(summary_path,
                              make_summary(r.sim, r.tot, r.probes, r.recorder, penetrations));
        return penetrations;
    };
    int signal = 0;
    try {
        signal = run_steps(r);
    } catch (const GuardError& e) {
        // guarded_step left the state before the failed step: the checkpoint can be restarted.
        const std::string ckpt = save_checkpoint(r.sim, r.dir, r.clock, r.recorder, r.tot);
        finish("failed", std::string(e.what()) + " (diagnostic checkpoint " + ckpt + ")");
        throw GuardError(std::string(e.what()) + "; diagnostic checkpoint (the state before "
                         "that step): " + ckpt);
    }
    const std::string ckpt = save_checkpoint(r.sim, r.dir, r.clock, r.recorder, r.tot);
    if (signal != 0) {
        const std::string msg = "interrupted by " + stop_signal_name(signal) + " at t = " +
                                std::to_string(r.sim.time()) + " s, step " +
                                std::to_string(r.sim.step_count()) + "; checkpoint: " + ckpt;
        finish("interrupted", msg);
        log_info(msg);
        return exit_code::interrupted;
    }
    const long penetrations = finish("completed", "");
    log_info("done: " + std::to_string(r.tot.steps) + " steps, " +
             std::to_string(r.clock.next_frame) + " frames, penetrations " +
             std::to_string(penetrations) + ", leaked " + std::to_string(r.tot.leaked) +
             ", guard retries " + std::to_string(r.tot.retries) + "; checkpoint " + ckpt);
    log_info("output: " + r.dir + "/particles.xdmf (open in ParaView: File > Open, choose the Xdmf3 "
             "reader, then apply a Point Gaussian representation), probes.csv, summary.json");
    return exit_code::completed;
}

void log_start(const Simulation& sim, const std::string& dir)
{
    const CaseConfig& config = sim.config();
    log_info("mpsflow " + std::string(version_string()) + " (" + commit_string() + ") on " +
             std::to_string(world_size()) + " rank(s): " + config.name + " -> " + dir);
    log_info("scheme " + scheme_json(config.scheme).dump());
    log_info("PPE " + sim.solver().describe());
}

int run_new(const CommandLine& cl, MPI_Comm comm)
{
    const CaseConfig config = load_case(cl, comm);
    RunTotals tot;
    tot.wall_start = wall_seconds();
    checked_estimate(config);       // refuses an absurd size before generating anything
    Simulation sim(config, comm);
    sim.initialise();               // validates the geometry: nothing written before this
    const DerivedConstants& k = sim.constants();
    ProbeSet probes(config.probes, k.l0, k.r_e, config.scheme.kernel,
                    &sim.open_boundaries().meters, has_inlets_or_outlets(config));

    const std::string dir = resolve_run_directory(config, cl.out_dir);
    prepare_run_directory(dir, cl.overwrite, comm);
    log_start(sim, dir);
    FrameWriter frames(comm, dir, config.output.fields);
    ProbeRecorder recorder(probes, (std::filesystem::path(dir) / "probes.csv").string(), comm);
    tot.fluid_initial = sim.global_count(Kind::fluid);

    RunClock clock;
    clock.next_frame_time = config.output.interval;
    clock.next_checkpoint_time = config.output.checkpoint_interval;
    frames.write(sim.particles(), clock.next_frame++, sim.time(), sim.step_count());
    recorder.record(sim.particles(), sim.time());
    Run run{sim, probes, frames, recorder, tot, clock, dir};
    return execute(run);
}

int run_restart(const CommandLine& cl, MPI_Comm comm)
{
    RestartPoint rp = load_restart(cl, comm);
    RunTotals tot;
    tot.wall_start = wall_seconds();
    RunClock clock;
    Simulation sim(rp.config, comm);
    const DerivedConstants& k = sim.constants();
    ProbeSet probes(rp.config.probes, k.l0, k.r_e, rp.config.scheme.kernel,
                    &sim.open_boundaries().meters, has_inlets_or_outlets(rp.config));
    try {
        restore_run_state(rp.state, tot, clock);
        ProbeRecorder::check_restorable(probes, rp.state);
        sim.restore_state(rp.state, std::move(rp.particles));
    } catch (const InputError& e) {
        throw InputError(rp.path, "--restart", e.what());
    }
    // Validated up to here; from now on the run directory changes.
    FrameWriter frames(comm, rp.dir, rp.config.output.fields);
    const std::string truncated = truncate_run_directory(rp, frames, comm);
    ProbeRecorder recorder(probes, (std::filesystem::path(rp.dir) / "probes.csv").string(), comm,
                           rp.state);
    ++tot.restarts;
    log_start(sim, rp.dir);
    log_info("restart from " + rp.path + " at t = " + std::to_string(sim.time()) + " s, step " +
             std::to_string(sim.step_count()) + " (written on " +
             std::to_string(rp.state.written_ranks) + " rank(s))");
    log_info(truncated + "; probes.csv: " + std::to_string(recorder.dropped_rows()) +
             " row(s) after the checkpoint removed, " + std::to_string(recorder.times().size()) +
             " kept");
    Run run{sim, probes, frames, recorder, tot, clock, rp.dir};
    return execute(run);
}

} // namespace

int run_command(const CommandLine& cl, MPI_Comm comm)
{
    return cl.restart.empty() ? run_new(cl, comm) : run_restart(cl, comm);
}

} // namespace mpsflow
