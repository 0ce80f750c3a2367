// One time step of the fractional-step MPS method (METHOD.md section 3). Every communication is
// a visible line here.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "mpsflow/bc/free_surface.hpp"
#include "mpsflow/bc/near_surface.hpp"
#include "mpsflow/bc/inlet.hpp"
#include "mpsflow/bc/wall_activity.hpp"
#include "mpsflow/bc/wall_columns.hpp"
#include "mpsflow/bc/wet_walls.hpp"
#include "mpsflow/core/error.hpp"
#include "mpsflow/core/log.hpp"
#include "mpsflow/diag/guards.hpp"
#include "mpsflow/mps/kernel.hpp"
#include "mpsflow/mps/operators.hpp"
#include "mpsflow/particles/spatial_order.hpp"
#include "mpsflow/time/gradient_correction.hpp"
#include "mpsflow/time/grounding.hpp"
#include "mpsflow/time/ppe_source.hpp"
#include "mpsflow/time/ppe_source_literature.hpp"
#include "mpsflow/time/pressure_gradient.hpp"
#include "mpsflow/time/simulation.hpp"
#include "mpsflow/time/stage_scope.hpp"
#include "mpsflow/time/surface_pressure.hpp"
#include "mpsflow/time/xsph.hpp"

namespace mpsflow {

namespace {
bool moves(Kind k) { return k == Kind::fluid || k == Kind::inlet; }
} // namespace

StepReport Simulation::step(Real dt)
{
    StepReport report;
    report.dt = dt;
    const Real list_radius = std::max(constants_.r_lap, constants_.r_e);
    {   // 1. owners and ghosts at the start-of-step positions r^n
        StageScope t(timers_, "halo");
        refresh_decomposition();  // every parallel.rebalance_check steps
        halo_.exchange(particles_, *decomposition_);
        reorder();                // every parallel.reorder_interval steps
        halo_.build(particles_, *decomposition_);
        keep_start_positions();   // r^n for outlets / discharge probes (open_boundaries.cpp)
    }
    if (start_pnd_ || viscous_) {   // 1b. neighbours at r^n (radius r_e; r_e,lap if viscous)
        StageScope t(timers_, "neighbors");
        start_list_.build(particles_.position, particles_.n_local(),
                          viscous_ ? list_radius : constants_.r_e);
        if (start_pnd_) start_of_step_pnd();   // n^t
    }
    if (viscous_) viscosity();   // 1c. nu lap(u) at r^n (skipped when nu = 0)
    {   // 2. predictor: gravity (+ viscosity) -> u*, r*; ghosts refreshed
        predictor(dt);
        const std::string runaway = check_runaway(particles_, domain_lo_, domain_hi_, comm_);
        if (!runaway.empty())   // guarded_step retries or stops (diag/guards.hpp)
            throw GuardError(runaway);  // guarded_step prefixes the step and time
        StageScope t(timers_, "halo");
        halo_.forward(particles_.position);
        halo_.forward(particles_.velocity);
    }
    {   // 3. neighbours and PND at r*
        StageScope t(timers_, "neighbors");
        // Dummies only lend their PND to others and copy a wall particle's pressure: they
        // need no row of their own (a quarter of the rows of the original scheme's tank).
        no_row_.clear();
        if (has_dummies_) {
            no_row_.resize(static_cast<std::size_t>(particles_.n_local()));
            for (LocalIndex i = 0; i < particles_.n_local(); ++i)
                no_row_[static_cast<std::size_t>(i)] = particles_.kind[i] == Kind::dummy;
        }
        neighbors_.build(particles_.position, particles_.n_local(), list_radius, {}, no_row_);
        compute_weights(neighbors_, config_.scheme.kernel, constants_.r_e, constants_.r_lap);
    }
    {
        StageScope t(timers_, "pnd");
        number_density(neighbors_, particles_.pnd, particles_.pnd_lap);
        if (single_layer_)
            missing_wall_pnd(columns_, neighbors_, particles_, missing_, missing_lap_);
        inlet_missing_pnd(neighbors_, missing_, missing_lap_);   // open_boundaries.cpp
        classify();
    }
    // 4. PPE (wc-mps: the explicit equation of state instead, time/eos_pressure.hpp)
    const bool explicit_eos = config_.scheme.source == SourceScheme::eos;
    if (explicit_eos) explicit_pressure();
    if (!explicit_eos && !solve_pressure(dt, report)) {
        std::ostringstream os;
        os << "PPE solve failed at step " << step_count_ + 1 << " (t = " << time_ + dt << " s)";
        throw GuardError(os.str());
    }
    {   // 5. pressure on ghosts, dummies carry their wall particle's pressure
        StageScope t(timers_, "halo");
        halo_.forward(particles_.pressure);
        if (has_dummies_) {
            copy_dummy_pressure();
            halo_.forward(particles_.pressure);
        }
        if (!open_.inlets.empty()) {   // inlet rows behind carry their column's pressure
            copy_inlet_pressure();
            halo_.forward(particles_.pressure);
        }
    }
    corrector(dt);
    if (smoothing_) {   // 6. XSPH-like smoothing of u^{n+1}
        StageScope t(timers_, "smoothing");
        halo_.forward(particles_.velocity);
        xsph_smooth(neighbors_, config_.scheme.xsph_eps, constants_.lattice.n0, particles_,
                    smooth_scratch_, config_.scheme.xsph_speed);
    }
    if (config_.scheme.collision > 0) {
        StageScope t(timers_, "collision");
        halo_.forward(particles_.velocity);
        collide(dt);
    }
    open_boundaries_end(dt);   // discharge counts, outlets, inlet rows (open_boundaries.cpp)
    time_ += dt;
    ++step_count_;
    return report;
}

void Simulation::refresh_decomposition()
{
    // Every parallel.rebalance_check steps: re-partition (then migrate, rebuild ghosts) when
    // the work imbalance exceeds 1 + parallel.rebalance_threshold (parallel/rebalance.hpp).
    // The flags carry the last step's PPE rows, except before the first step.
    if (!rebalancer_.due(step_count_)) return;
    rebalancer_.check(particles_, *decomposition_, halo_, comm_, step_count_ > 0, step_count_);
}

void Simulation::reorder()
{
    // Every parallel.reorder_interval steps, the owned particles (no ghosts now: exchange
    // cleared them) are sorted along a Z-order curve of cells of the list radius, so that
    // neighbours sit near each other in memory. Everything that outlives a step is either a
    // particle field (permuted with the particles) or kept by particle id (PndHistory).
    const long interval = config_.parallel.reorder_interval;
    if (interval <= 0 || step_count_ % interval != 0) return;
    const Real cell = std::max(constants_.r_lap, constants_.r_e);
    particles_.permute_owned(z_order(particles_.position, particles_.n_local(), cell));
}

void Simulation::start_of_step_pnd()
{
    // n^t_i = sum_j w(r_ij; r_e) and the missing-wall PND at r^n, from start_list_ (built at
    // r^n; columns only count for wall neighbours within the list's radius, which covers r_e).
    const LocalIndex n = particles_.n_local();
    pnd_start_.assign(static_cast<std::size_t>(n), 0.0);
    for (LocalIndex i = 0; i < n; ++i) {
        Real sum = 0;
        for (auto k = start_list_.offset[i]; k < start_list_.offset[i + 1]; ++k)
            sum += kernel_weight(config_.scheme.kernel, start_list_.distance[k], constants_.r_e);
        pnd_start_[i] = sum;
    }
    if (single_layer_)
        missing_wall_pnd(columns_, start_list_, particles_, missing_start_, missing_lap_start_);
    else {
        missing_start_.clear();
        missing_lap_start_.clear();
    }
    inlet_missing_pnd(start_list_, missing_start_, missing_lap_start_);   // open_boundaries.cpp
}

void Simulation::viscosity()
{
    // nu lap(u) at r^n from start_list_ (built at r^n with radius r_e,lap). Near single-layer
    // walls the absent dummies (velocity 0) would add (0 - u_i) w_lap: the missing-wall PND on
    // r_e,lap supplies the sum of their w_lap (already at r^n when the source needs n^t).
    StageScope t(timers_, "viscosity");
    const LocalIndex n = particles_.n_local();
    compute_weights(start_list_, config_.scheme.kernel, constants_.r_e, constants_.r_lap);
    laplacian(start_list_, particles_.velocity, constants_.lattice.n0_lap,
              constants_.lattice.lambda, lap_u_);
    if (missing_everywhere()) {
        if (!start_pnd_)
            missing_wall_pnd(columns_, start_list_, particles_, missing_start_,
                             missing_lap_start_);
        const Real c = constants_.lap_coefficient;
        for (LocalIndex i = 0; i < n; ++i)
            lap_u_[i] -= (c * missing_lap_start_[i]) * particles_.velocity[i];
    }
}

void Simulation::predictor(Real dt)
{
    StageScope t(timers_, "predictor");
    const LocalIndex n = particles_.n_local();
    const VecD g = config_.physics.gravity;
    Real max_move2 = 0;
    for (LocalIndex i = 0; i < n; ++i) {
        if (particles_.kind[i] == Kind::fluid) {
            VecD a = g;
            if (viscous_) a += config_.physics.viscosity * lap_u_[i];
            particles_.velocity[i] += dt * a;
        }
        if (moves(particles_.kind[i])) {
            particles_.position[i] += dt * particles_.velocity[i];
            max_move2 = std::max(max_move2, norm2(dt * particles_.velocity[i]));
        }
    }
    velocity_star_.assign(particles_.velocity.begin(), particles_.velocity.begin() + n);
    if (std::sqrt(max_move2) > 0.5 * constants_.l0)
        log_any("warning: a particle moved more than l0/2 in one step; reduce time.dt or use "
                "time.courant");
}

void Simulation::classify()
{
    SurfaceParams sp;
    sp.criterion = config_.scheme.surface;
    sp.beta1 = config_.scheme.beta1;
    sp.beta2 = config_.scheme.beta2;
    sp.divergence_threshold = config_.scheme.divergence_threshold;
    sp.n0 = constants_.lattice.n0;
    sp.n0_lap = constants_.lattice.n0_lap;
    if (!single_layer_) {
        classify_surface(sp, neighbors_, particles_);
        if (skip_dry_walls_) mark_wet_walls(neighbors_, particles_);   // bc/wet_walls.hpp
        return;
    }
    // Single-layer walls: fluid by eq. 26 (with the missing wall's PND unless
    // missing_wall: none), wall particles by eq. 28-29.
    static const std::vector<Real> none;
    const bool add = config_.scheme.missing_wall != MissingWall::none;
    classify_surface_single_layer(sp, add ? missing_ : none, add ? missing_lap_ : none, particles_);
    classify_single_layer_walls(neighbors_, constants_.lattice.n0, particles_);
}

void Simulation::mark_unknowns(std::vector<std::uint8_t>& active,
                               std::vector<std::uint8_t>& dirichlet)
{
    // Unknowns: non-surface fluid and wall particles (single-layer: only wall particles with
    // fluid near, eq. 28-29). Dirichlet: surface particles. Dummies supply PND only and are
    // left out of the Laplacian, as are dry single-layer wall particles. Dry dummy-rows wall
    // particles (no fluid within r_e,lap, solver.dry_wall_rows: skip) are Dirichlet whatever
    // the surface test says, and get no row (kDirichletNoRow, see solve_pressure).
    const LocalIndex n = particles_.n_local();
    const LocalIndex nt = particles_.n_total();
    long dry = 0, dropped = 0;
    active.assign(static_cast<std::size_t>(nt), 0);
    dirichlet.assign(static_cast<std::size_t>(nt), 0);
    for (LocalIndex i = 0; i < nt; ++i) {
        const Kind k = particles_.kind[i];
        const std::uint8_t f = particles_.flags[i];
        if (single_layer_) {
            active[i] = single_layer_unknown(k, f);
            dirichlet[i] = single_layer_dirichlet(k, f);
        } else {
            const bool takes_part = k == Kind::fluid || k == Kind::wall;
            const bool surface = f & flag::surface;
            active[i] = takes_part && !surface;
            dirichlet[i] = takes_part && surface;
            if (dry_wall(i)) {
                if (i < n) {
                    ++dry;
                    dropped += active[i];
                }
                active[i] = 0;
                dirichlet[i] = 1;
            }
        }
        if (inlet_in_ppe(k, f)) {   // the innermost inlet row (bc/inlet.hpp)
            active[i] = !(f & flag::surface);
            dirichlet[i] = !active[i];
        }
    }
    if (skip_dry_walls_) {
        ++dry_solves_;
        dry_walls_ += dry;
        dry_unknowns_ += dropped;
    }
}

bool Simulation::solve_pressure(Real dt, StepReport& report)
{
    const LocalIndex n = particles_.n_local();
    const LocalIndex nt = particles_.n_total();
    {
        StageScope t(timers_, "ppe_setup");
        halo_.forward(particles_.flags);
        std::vector<std::uint8_t> active, dirichlet;
        mark_unknowns(active, dirichlet);
        for (LocalIndex p : find_pins(neighbors_, halo_, n, active, dirichlet, particles_.id)) {
            particles_.flags[p] |= flag::surface;
            active[p] = 0;
            dirichlet[p] = 1;
        }

        roles_.assign(static_cast<std::size_t>(nt), kExcluded);
        for (LocalIndex i = 0; i < n; ++i) {
            if (active[i]) particles_.flags[i] |= flag::active;
            else particles_.flags[i] &= static_cast<std::uint8_t>(~flag::active);
            if (dirichlet[i]) roles_[i] = dry_wall(i) ? kDirichletNoRow : kDirichlet;
        }
        std::vector<char> act(static_cast<std::size_t>(n));
        for (LocalIndex i = 0; i < n; ++i) act[i] = active[i];
        report.ppe_rows = number_rows(comm_, act, roles_);
        halo_.forward(roles_);

        // Source term: time/ppe_source.hpp (eq. 11 relaxed, or eq. 27 + density invariance).
        SourceParams src;
        src.source = config_.scheme.source;
        src.rho = config_.physics.density;
        src.dt = dt;
        src.n0 = constants_.lattice.n0;
        src.relaxation = config_.scheme.relaxation;
        src.gamma = config_.scheme.gamma;
        src.gamma_limit = config_.scheme.gamma_limit;
        src.gamma_walls = config_.scheme.gamma_walls;
        src.missing_in_difference = missing_everywhere();
        if (!config_.scheme.gamma_surface && src.source == SourceScheme::pnd_difference) {
            mark_near_surface(neighbors_, particles_, near_surface_);
            src.near_surface = &near_surface_;
        }
        static const std::vector<Real> none;
        if (!is_literature_source(src.source))
            gamma_limited_ += ppe_source(src, particles_, active, pnd_start_, single_layer_ ? missing_ : none,
                       single_layer_ ? missing_start_ : none, rhs_);
        inlet_source(dt, active);   // the innermost inlet row as fluid (open_boundaries.cpp)
        pressure_owned_.assign(particles_.pressure.begin(), particles_.pressure.begin() + n);
        diag_extra_.clear();
        if (config_.scheme.compressibility > 0) {
            const Real k = config_.physics.density * config_.scheme.compressibility / (dt * dt);
            diag_extra_.assign(static_cast<std::size_t>(n), k);
        }
        if (is_literature_source(src.source))   // eq. 13, 14, 16, 18 (ppe_source_literature.hpp)
            literature_rhs(dt, active);
        surface_value_.clear();
        if (config_.scheme.surface_depth > 0) {   // P_s on surface particles (surface_pressure.hpp)
            SurfaceValueParams sv;
            sv.rho = config_.physics.density;
            sv.gravity = config_.physics.gravity;
            sv.depth = config_.scheme.surface_depth * constants_.l0;
            surface_values(sv, neighbors_, particles_, roles_, surface_value_);
            halo_.forward(surface_value_);
            add_dirichlet_values(neighbors_, roles_, surface_value_, constants_.lap_coefficient,
                                 rhs_);
        }
        solver_->assemble(neighbors_, roles_, report.ppe_rows, constants_.lap_coefficient,
                          diag_extra_);
    }
    StageScope t(timers_, "ppe_solve");
    const SolveResult result = solver_->solve(roles_, rhs_, pressure_owned_);
    report.ppe_iterations = result.iterations;
    report.ppe_solved = true;
    if (!result.converged) {
        log_warning("PPE: " + result.reason_name + " after " + std::to_string(result.iterations) +
                    " iterations");
        return false;
    }
    const bool clamp = config_.scheme.negative_pressure == NegativePressure::clamp;
    // scheme.pressure_blend b < 1: b P_solved + (1 - b) P of the last step on PPE rows, which
    // damps a pressure that alternates from step to step (cases/spillway/README.md, "Measured
    // 2026-12-24"); particles_.pressure still holds the last step's pressure here.
    const Real blend = config_.scheme.pressure_blend;
    for (LocalIndex i = 0; i < n; ++i) {
        Real p = roles_[i] >= 0 ? pressure_owned_[i]
                 : surface_value_.empty() ? 0.0 : surface_value_[i];
        if (roles_[i] >= 0 && blend < 1) p = blend * p + (1 - blend) * particles_.pressure[i];
        if (clamp) p = std::max(p, config_.scheme.clamp_floor);
        particles_.pressure[i] = p;
    }
    return true;
}

void Simulation::copy_dummy_pressure()
{
    // A dummy particle carries the pressure of the wall particle it was generated behind,
    // found by id among the owned and ghost wall particles. It gets 0 if its wall particle is
    // on another rank and farther away than the ghost layer (max(r_e, r_e,lap) + l0): the
    // deepest dummies of a corner block, or rows beyond that with a large scheme.dummy_rows.
    // Such a dummy is beyond the list radius of every fluid particle, so only the frames see
    // it. (Until 2026-12-25 the wall particle was looked up in the dummy's own neighbour row,
    // which left every dummy at or beyond the list radius from its wall at 0.)
    const LocalIndex nt = particles_.n_total();
    wall_of_id_.clear();
    for (LocalIndex j = 0; j < nt; ++j)
        if (particles_.kind[j] == Kind::wall) wall_of_id_.emplace(particles_.id[j], j);
    for (LocalIndex i = 0; i < particles_.n_local(); ++i) {
        if (particles_.kind[i] != Kind::dummy) continue;
        const auto it = wall_of_id_.find(particles_.wall_ref[i]);
        particles_.pressure[i] = it == wall_of_id_.end() ? 0.0 : particles_.pressure[it->second];
    }
}

void Simulation::corrector(Real dt)
{
    StageScope t(timers_, "corrector");
    const LocalIndex n = particles_.n_local();
    GradientParams gp;
    gp.form = config_.scheme.gradient;
    gp.n0 = constants_.lattice.n0;
    gp.columns = missing_everywhere();
    gp.wall = columns_;
    pressure_gradient(gp, neighbors_, particles_, grad_);
    if (config_.scheme.gradient_correction != GradientCorrectionScope::none) {
        GradientCorrection gc;   // time/gradient_correction.hpp
        gc.walls_only = config_.scheme.gradient_correction == GradientCorrectionScope::walls;
        gc.n0 = gp.n0;
        gc.floor = config_.scheme.gradient_correction_floor;
        gc.columns = gp.columns;
        gc.wall = columns_;
        gradient_corrected_ += correct_gradient(gc, neighbors_, particles_, grad_);
    }
    const Real inv_rho = 1.0 / config_.physics.density;
    for (LocalIndex i = 0; i < n; ++i) {
        if (particles_.kind[i] != Kind::fluid) continue;
        const VecD du = -dt * inv_rho * grad_[i];
        particles_.velocity[i] += du;
        particles_.position[i] += dt * du;   // r^{n+1} = r^n + dt u^{n+1}
    }
}

void Simulation::collide(Real dt)
{
    // Koshizuka & Oka's collision model: a pair closer than the collision distance that
    // approaches exchanges the approaching part of its relative velocity (restitution
    // coefficient `collision`); fixed particles reflect it. Uses the velocities before
    // collisions (Jacobi), so the result does not depend on the order of pairs.
    const LocalIndex n = particles_.n_local();
    const Real d_col = config_.scheme.collision_distance * constants_.l0;
    const Real e = config_.scheme.collision;
    std::vector<VecD> du(static_cast<std::size_t>(n), VecD{});
    for (LocalIndex i = 0; i < n; ++i) {
        if (particles_.kind[i] != Kind::fluid) continue;
        for (auto k = neighbors_.offset[i]; k < neighbors_.offset[i + 1]; ++k) {
            const Real r = neighbors_.distance[k];
            if (r >= d_col || r <= 0) continue;
            const LocalIndex j = neighbors_.index[k];
            const VecD nij = (particles_.position[j] - particles_.position[i]) / r;
            const Real approach = dot(particles_.velocity[i] - particles_.velocity[j], nij);
            if (approach <= 0) continue;
            const Real share = moves(particles_.kind[j]) ? 0.5 : 1.0;
            du[i] -= (1.0 + e) * share * approach * nij;
        }
    }
    for (LocalIndex i = 0; i < n; ++i) {
        particles_.velocity[i] += du[i];
        particles_.position[i] += dt * du[i];
    }
}

} // namespace mpsflow
