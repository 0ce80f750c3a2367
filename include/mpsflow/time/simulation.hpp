#pragma once
// The simulation state and one time step (the data's way through the code, ARCHITECTURE.md).
//
// Simulation owns the particles, the decomposition, the halo plan, the neighbour list and the
// pressure solver. step() advances one time step; every communication is a visible line in
// src/time/simulation_step.cpp. The pipeline is assembled from the case: the viscous stage,
// collisions, dummy-pressure copies and velocity smoothing only run when the case needs them.
//
// Single-layer walls (scheme.wall: single-layer, METHOD.md section 6): no dummy particles; wall
// particles enter the PPE by eq. 28-29 (bc/wall_activity.hpp) with per-particle thresholds
// derived from the geometry at set-up (bc/wall_threshold.hpp); the PND of the missing dummy rows
// is estimated from virtual columns behind the wall particles (bc/wall_columns.hpp). When the
// source needs the start-of-step PND n^t (pnd-difference, or gamma > 0), a second neighbour
// list is built at r^n with radius r_e only (r_e,lap when the viscous term needs it there too);
// measured on the hydrostatic tank this costs less than one list at r^n with a skin re-measured
// at r* (the skin list has 1.56 times the pairs, which every later loop then scans).
#include <memory>
#include <mpi.h>
#include <string>
#include <unordered_map>
#include <vector>

#include "mpsflow/bc/wall_columns.hpp"
#include "mpsflow/core/timer.hpp"
#include "mpsflow/io/case.hpp"
#include "mpsflow/mps/lattice_constants.hpp"
#include "mpsflow/neighbor/neighbor_list.hpp"
#include "mpsflow/output/checkpoint.hpp"
#include "mpsflow/parallel/decomposition.hpp"
#include "mpsflow/parallel/halo.hpp"
#include "mpsflow/parallel/rebalance.hpp"
#include "mpsflow/particles/particles.hpp"
#include "mpsflow/ppe/pressure_solver.hpp"
#include "mpsflow/time/ppe_source_history.hpp"
#include "mpsflow/time/open_boundaries.hpp"
#include "mpsflow/time/pipeline.hpp"

namespace mpsflow {

/// Quantities derived once from the case.
struct DerivedConstants {
    Real l0 = 0;
    Real r_e = 0;       ///< absolute [m]
    Real r_lap = 0;     ///< absolute [m]
    Real halo_width = 0;///< r_lap + skin [m]
    LatticeConstants lattice;
    Real lap_coefficient = 0; ///< 2d / (n0_lap lambda)
    Real sound_speed = 0;     ///< c of eos / quasi-compressible, else 0 (time/eos_pressure.hpp)
};

DerivedConstants derive_constants(const CaseConfig& config);

/// The state a step starts from, kept by the driver to redo a step that a guard rejected
/// (guards.max_retries; src/time/step_snapshot.cpp).
struct StepSnapshot {
    Particles particles;    ///< owned particles (no ghosts: the step rebuilds them)
    Real time = 0;
    long step_count = 0;
    OpenBoundaries open;    ///< inlet distances, next id, totals, discharge meters
};

/// Dry wall particles of dummy-rows walls (bc/wet_walls.hpp) over the solves since the run
/// (re)started, all ranks.
struct DryWallCounts {
    long solves = 0;           ///< PPE solves counted
    long dry = 0;              ///< dry wall particles given no row, summed over the solves
    long unknowns_dropped = 0; ///< of those, the ones the free-surface test made unknowns
};

/// What the last step did, for the progress line and the summary.
struct StepReport {
    Real dt = 0;
    int ppe_iterations = 0;
    bool ppe_solved = false;
    std::int64_t ppe_rows = 0;
    Real max_speed = 0;
};

class Simulation {
  public:
    Simulation(const CaseConfig& config, MPI_Comm comm);

    /// Generate the particles, decompose, set the initial pressure. Collective.
    void initialise();
    /// Advance one step of length dt. Collective. Throws GuardError on a failed solve.
    StepReport step(Real dt);
    /// The step length the time-step control allows now (collective).
    Real next_dt() const;

    const CaseConfig& config() const { return config_; }
    const DerivedConstants& constants() const { return constants_; }
    const Particles& particles() const { return particles_; }
    Particles& particles() { return particles_; }
    const NeighborList& neighbors() const { return neighbors_; }
    MPI_Comm comm() const { return comm_; }
    Real time() const { return time_; }
    long step_count() const { return step_count_; }
    StageTimers& timers() { return timers_; }
    const StageTimers& timers() const { return timers_; }
    const PressureSolver& solver() const { return *solver_; }
    /// Rebalance checks and costs, per-rank owned and ghost counts (collective; summary.json).
    DecompositionReport decomposition_report() const
    {
        return mpsflow::decomposition_report(rebalancer_, *decomposition_, halo_, particles_, comm_);
    }

    /// Bounding box of the generated scene (all kinds).
    const VecD& domain_lo() const { return domain_lo_; }
    const VecD& domain_hi() const { return domain_hi_; }

    /// Global count of particles of a kind (collective).
    long global_count(Kind kind) const;

    // Restart (src/time/simulation_state.cpp). What the checkpoint holds besides the
    // particles: time, step, the next step's dt and the id counter in the fixed fields; the
    // scene's bounding box, the background grid, the cell owners and the stage timers as
    // named scalars ("sim.*", "grid.*", "timers.*") and series ("decomposition.cell_owner").
    // Open boundaries add theirs ("inlet.*") in the same two functions.
    /// Collective: fill this simulation's part of `state` (rank 0's copy is the one written).
    void save_state(CheckpointState& state) const;
    /// Collective: instead of initialise(), continue from a checkpoint: `particles` are this
    /// rank's rows as read_checkpoint gave them (CheckpointSplit::as_written). On as many ranks
    /// as wrote it, the decomposition is the stored one and every rank keeps its rows in their
    /// order (the next step equals the uninterrupted run's bit for bit); on another number of
    /// ranks the particles are re-partitioned and migrated. Throws InputError (no where or
    /// key: the caller names the checkpoint) if an entry is missing or does not fit the case.
    void restore_state(const CheckpointState& state, Particles&& particles);

    // Redoing a step (src/time/step_snapshot.cpp). Local, no communication.
    /// Copy the state the next step starts from into `snapshot` (reuses its storage).
    void save_snapshot(StepSnapshot& snapshot) const;
    /// Return to `snapshot`: owned particles, time and step count (ghosts are dropped).
    void restore_snapshot(const StepSnapshot& snapshot);

    /// Inlets, outlets, discharge meters and their totals (time/open_boundaries.hpp).
    const OpenBoundaries& open_boundaries() const { return open_; }
    bool has_open_boundaries() const { return open_.any(); }

    /// The stages this case runs and the ones it skips, with the reason (time/pipeline.hpp).
    Pipeline pipeline() const;
    /// Collective: dry wall particles left out of the PPE (solver.dry_wall_rows: skip).
    DryWallCounts dry_wall_counts() const;
    /// Particle-solves whose density-invariance term hit scheme.gamma_limit, summed over the
    /// ranks and the run's solves (time/ppe_source.hpp). Collective.
    long gamma_limited() const;
    /// Fluid particle-steps whose pressure gradient scheme.gradient_correction corrected,
    /// summed over the ranks and the run's steps (time/gradient_correction.hpp). Collective.
    long gradient_corrected() const;

  private:
    void refresh_decomposition();
    void reorder();   ///< Z-order sort of the owned particles every parallel.reorder_interval steps
    void start_of_step_pnd();
    void viscosity();
    void predictor(Real dt);
    void classify();
    /// A dummy-rows wall particle with no fluid within r_e,lap while solver.dry_wall_rows is
    /// skip (flags current, also on ghosts): no PPE row, P = 0 (bc/wet_walls.hpp).
    bool dry_wall(LocalIndex i) const
    {
        return skip_dry_walls_ && particles_.kind[i] == Kind::wall &&
               !(particles_.flags[i] & flag::wet);
    }
    void mark_unknowns(std::vector<std::uint8_t>& active,
                       std::vector<std::uint8_t>& dirichlet);
    /// Single-layer walls with scheme.missing_wall = all (source, gradient, viscous term).
    bool missing_everywhere() const
    {
        return single_layer_ && config_.scheme.missing_wall == MissingWall::all;
    }
    bool solve_pressure(Real dt, StepReport& report);
    /// Literature sources (eq. 13, 14, 16, 18): rhs_, eq. 13's diagonal into diag_extra_
    /// (src/time/ppe_source_literature.cpp).
    void literature_rhs(Real dt, const std::vector<std::uint8_t>& active);
    /// wc-mps: eq. 15 instead of the PPE (src/time/eos_pressure.cpp).
    void explicit_pressure();
    void copy_dummy_pressure();
    // Open boundaries (src/time/open_boundaries.cpp).
    void setup_open_boundaries(const GeometrySpec& geometry,
                               const std::vector<ParticleRecord>& scene);
    void keep_start_positions();
    void copy_inlet_pressure();
    void inlet_missing_pnd(const NeighborList& list, std::vector<Real>& missing_e,
                           std::vector<Real>& missing_lap) const;
    void inlet_source(Real dt, const std::vector<std::uint8_t>& active);
    void open_boundaries_end(Real dt);
    void save_open_boundaries(CheckpointState& state) const;
    void restore_open_boundaries(const CheckpointState& state);
    void corrector(Real dt);
    void collide(Real dt);

    CaseConfig config_;
    MPI_Comm comm_;
    DerivedConstants constants_;
    Particles particles_;
    std::unique_ptr<Decomposition> decomposition_;
    Halo halo_;
    Rebalancer rebalancer_;     ///< when to re-partition (parallel/rebalance.hpp)
    NeighborList neighbors_;
    NeighborList start_list_;   ///< at r^n: for n^t and the viscous term
    std::unique_ptr<PressureSolver> solver_;
    StageTimers timers_;

    VecD domain_lo_{}, domain_hi_{};
    Real time_ = 0;
    long step_count_ = 0;
    bool viscous_ = false;
    bool has_dummies_ = false;
    bool has_walls_ = false;
    bool skip_dry_walls_ = false; ///< dummy-rows walls and solver.dry_wall_rows: skip
    long dry_solves_ = 0, dry_walls_ = 0, dry_unknowns_ = 0; ///< this rank's DryWallCounts
    long gamma_limited_ = 0;    ///< this rank's share of gamma_limited()
    long gradient_corrected_ = 0; ///< this rank's share of gradient_corrected()
    bool single_layer_ = false; ///< scheme.wall == single-layer
    bool start_pnd_ = false;    ///< the source needs n^t: start_list_ at r^n
    bool smoothing_ = false;    ///< scheme.xsph_eps > 0
    WallColumns columns_;       ///< the missing wall of single-layer walls

    // Per-step scratch, kept to avoid allocation.
    std::vector<VecD> velocity_star_;
    std::vector<VecD> grad_;
    std::vector<char> no_row_;   ///< owned dummies: no row in neighbors_ (nothing reads it)
    std::unordered_map<GlobalId, LocalIndex> wall_of_id_; ///< copy_dummy_pressure's lookup
    std::vector<VecD> lap_u_;
    std::vector<std::int64_t> roles_;
    std::vector<Real> rhs_;
    std::vector<Real> diag_extra_;
    std::vector<Real> pressure_owned_;
    std::vector<Real> surface_value_;   ///< scheme.surface_depth: P_s (owned, ghosts)
    std::vector<Real> pnd_start_;                         ///< n^t (owned)
    std::vector<Real> missing_start_, missing_lap_start_; ///< missing-wall PND at r^n (owned)
    std::vector<std::uint8_t> near_surface_;   ///< owned: a free-surface particle within r_e
    std::vector<Real> missing_, missing_lap_;             ///< missing-wall PND at r* (owned)
    std::vector<VecD> smooth_scratch_;
    PndHistory pnd_history_;            ///< N^{k-1} for kondo-koshizuka
    std::vector<Real> pnd_previous_;    ///< N^{k-1} (owned)
    OpenBoundaries open_;               ///< inlets, outlets, discharge meters, totals
    std::vector<VecD> position_start_;  ///< r^n (owned) for outlets and discharge probes
};

} // namespace mpsflow
