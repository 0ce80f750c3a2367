// Simulation set-up: derived constants, particle generation, decomposition, initial pressure.
#include <algorithm>
#include <cmath>
#include <map>

#include "mpsflow/bc/wall_threshold.hpp"
#include "mpsflow/core/error.hpp"
#include "mpsflow/core/log.hpp"
#include "mpsflow/geometry/jitter.hpp"
#include "mpsflow/geometry/scene.hpp"
#include "mpsflow/geometry/wall_offset.hpp"
#include "mpsflow/geometry/wall_sampling.hpp"
#include "mpsflow/mps/kernel.hpp"
#include "mpsflow/mps/operators.hpp"
#include "mpsflow/time/simulation.hpp"
#include "mpsflow/time/supported.hpp"
#include "mpsflow/time/eos_pressure.hpp"

namespace mpsflow {

DerivedConstants derive_constants(const CaseConfig& config)
{
    DerivedConstants c;
    c.l0 = config.spacing;
    c.r_e = config.scheme.r_e * c.l0;
    c.r_lap = config.scheme.r_e_lap * c.l0;
    // The halo is built from positions at the start of a step and used at the predicted
    // positions: the skin covers the relative displacement of two particles within a step
    // (each at most courant_limit * l0, see Simulation::next_dt).
    c.halo_width = std::max(c.r_lap, c.r_e) + 1.0 * c.l0;
    c.lattice = lattice_constants(config.scheme.kernel, c.l0, c.r_e, c.r_lap);
    c.lap_coefficient = 2.0 * kDim / (c.lattice.n0_lap * c.lattice.lambda);
    c.sound_speed = resolved_sound_speed(config);   // eos, quasi-compressible; else 0
    return c;
}

Simulation::Simulation(const CaseConfig& config, MPI_Comm comm)
    : config_(config), comm_(comm), constants_(derive_constants(config)), halo_(comm)
{
    require_supported(config_);
    const SchemeConfig& sc = config_.scheme;
    viscous_ = config_.physics.viscosity > 0;
    single_layer_ = sc.wall == WallTreatment::single_layer;
    start_pnd_ = sc.source == SourceScheme::pnd_difference || sc.gamma > 0 ||
                 sc.source == SourceScheme::tanaka_masunaga ||   // n^k of eq. 18
                 sc.source == SourceScheme::kondo_koshizuka;     // n^k of eq. 16
    smoothing_ = sc.xsph_eps > 0;
    skip_dry_walls_ = !single_layer_ && !config_.solver.keep_dry_wall_rows;
    columns_.kernel = sc.kernel;
    columns_.l0 = constants_.l0;
    columns_.r_e = constants_.r_e;
    columns_.r_lap = constants_.r_lap;
    columns_.rows = sc.resolved_dummy_rows();
    solver_ = std::make_unique<PressureSolver>(comm_, config_.solver);
    const Real pc_radius = config_.solver.pc_radius;
    if (pc_radius > 0 && pc_radius < sc.r_e_lap) {   // at or beyond r_e,lap nothing would go
        // a_ij = -c w_lap(r_ij), w_lap decreasing in r: |a_ij| < c w_lap(r_pc) <=> r_ij > r_pc.
        solver_->set_pc_drop(constants_.lap_coefficient *
                             kernel_weight(sc.kernel, pc_radius * constants_.l0, constants_.r_lap));
    }
}

namespace {

/// P = rho |g| (h_column - y) for fluid particles, h_column the top of the fluid in the
/// particle's lattice column plus l0/2. Computed on the full scene (identical on every rank).
void set_hydrostatic(std::vector<ParticleRecord>& records, const CaseConfig& config)
{
    const Real l0 = config.spacing;
    const Real g = norm(config.physics.gravity);
    std::map<long, Real> top;
    auto column = [&](const ParticleRecord& r) {
        return std::lround(std::floor(r.position[0] / l0));
    };
    for (const auto& r : records) {
        if (r.kind != Kind::fluid) continue;
        auto [it, inserted] = top.emplace(column(r), r.position[1]);
        if (!inserted) it->second = std::max(it->second, r.position[1]);
    }
    for (auto& r : records) {
        if (r.kind != Kind::fluid) continue;
        r.pressure = config.physics.density * g * (top[column(r)] + 0.5 * l0 - r.position[1]);
    }
}

} // namespace

void Simulation::initialise()
{
    const GeometrySpec geometry = resolve_offsets(config_.geometry, constants_.l0);
    Scene scene = build_scene(geometry, constants_.l0, !single_layer_,
                              config_.scheme.resolved_dummy_rows());
    if (single_layer_) {
        WallThresholdParams tp;
        tp.kernel = config_.scheme.kernel;
        tp.l0 = constants_.l0;
        tp.r_e = constants_.r_e;
        tp.beta_wall = config_.scheme.beta_wall;
        tp.beta1 = config_.scheme.beta1;
        set_wall_thresholds(tp, sample_walls(geometry.walls, constants_.l0), scene.particles);
    }
    if (config_.initial.pressure == InitialConfig::Pressure::hydrostatic)
        set_hydrostatic(scene.particles, config_);
    // after the hydrostatic pressure, which is taken from the lattice's columns
    jitter_fluid(scene.particles, config_.initial.jitter * constants_.l0,
                 static_cast<std::uint64_t>(config_.initial.seed));
    time_ = 0;
    setup_open_boundaries(geometry, scene.particles);   // time/open_boundaries.hpp

    // Each rank starts with a contiguous slice of the (identical) scene, then the particles
    // migrate to the owners of their cells.
    int rank = 0, size = 1;
    MPI_Comm_rank(comm_, &rank);
    MPI_Comm_size(comm_, &size);
    const std::size_t n = scene.particles.size();
    const std::size_t begin = n * static_cast<std::size_t>(rank) / static_cast<std::size_t>(size);
    const std::size_t end = n * static_cast<std::size_t>(rank + 1) / static_cast<std::size_t>(size);
    particles_.clear();
    for (std::size_t k = begin; k < end; ++k) particles_.push_owned(scene.particles[k]);
    has_dummies_ = scene.counts.dummy > 0;
    has_walls_ = scene.counts.wall > 0;

    // A margin of two cells lets fluid splash above the walls without leaving the grid.
    domain_lo_ = scene.lo;
    domain_hi_ = scene.hi;
    VecD lo = scene.lo, hi = scene.hi;
    for (int d = 0; d < kDim; ++d) {
        lo[d] -= 2 * constants_.halo_width;
        hi[d] += 2 * constants_.halo_width;
    }
    CellGrid grid = CellGrid::covering(lo, hi, constants_.halo_width);
    // The case's `parallel` section: decomposition kind, work model, rebalancing (before the
    // first PPE the work model counts every fluid particle as a row).
    const ParallelConfig& pc = config_.parallel;
    decomposition_ = make_decomposition(pc.decomposition == ParallelConfig::Decomposition::slab
                                            ? DecompositionKind::slab
                                            : DecompositionKind::metis,
                                        grid, size);
    decomposition_->set_work_model(WorkModel{pc.ppe_row_weight, false});
    rebalancer_ = Rebalancer(RebalanceOptions{pc.rebalance_check, pc.rebalance_threshold});
    decomposition_->partition(particles_, comm_);
    halo_.exchange(particles_, *decomposition_);
    time_ = 0;
    step_count_ = 0;
}

Real Simulation::next_dt() const
{
    const TimeConfig& t = config_.time;
    // The schemes with a sound speed (wc-mps's explicit EOS, eq. 13's compressibility term)
    // also limit the step by it (time/eos_pressure.hpp).
    const bool acoustic = has_sound_speed(config_.scheme);
    if (t.dt > 0 && acoustic)
        return std::min(t.dt, acoustic_dt_limit(config_, constants_.sound_speed));
    if (t.dt > 0) return t.dt;
    Real local = 0;
    for (LocalIndex i = 0; i < particles_.n_local(); ++i)
        if (particles_.kind[i] == Kind::fluid || particles_.kind[i] == Kind::inlet)
            local = std::max(local, norm2(particles_.velocity[i]));
    Real vmax2 = 0;
    MPI_Allreduce(&local, &vmax2, 1, MPI_DOUBLE, MPI_MAX, comm_);
    // Gravity over one step also moves particles: use the speed the fastest particle reaches.
    const Real vmax = std::sqrt(vmax2);
    Real dt = t.dt_max;
    if (vmax > 0) dt = std::min(dt, t.courant * constants_.l0 / vmax);
    if (viscous_)
        dt = std::min(dt, t.viscous_number * constants_.l0 * constants_.l0 /
                              config_.physics.viscosity);
    if (acoustic) dt = std::min(dt, acoustic_dt_limit(config_, constants_.sound_speed));
    return std::max(dt, t.dt_min);
}

long Simulation::global_count(Kind kind) const
{
    long local = particles_.count_owned(kind), global = 0;
    MPI_Allreduce(&local, &global, 1, MPI_LONG, MPI_SUM, comm_);
    return global;
}

} // namespace mpsflow
