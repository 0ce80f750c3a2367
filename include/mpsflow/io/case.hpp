#pragma once
// The resolved case: every key of the case file, validated, with defaults filled in.
// Produced by io/case_reader; consumed by every other module through the plain structs below.
#include <string>
#include <vector>

#include "mpsflow/core/vec.hpp"
#include "mpsflow/geometry/spec.hpp"
#include "mpsflow/mps/scheme.hpp"

namespace mpsflow {

struct PhysicsConfig {
    Real density = 1000.0;          ///< rho [kg/m^3]
    Real viscosity = 0.0;           ///< nu [m^2/s]; 0 skips the viscous stage
    Vec2 gravity{{0.0, -9.81}};     ///< [m/s^2]
};

struct TimeConfig {
    Real end = 1.0;                 ///< [s]
    Real dt = 0.0;                  ///< fixed step [s]; 0 = use courant + dt_max
    Real courant = 0.0;             ///< Courant number (u_max dt / l0)
    Real dt_max = 0.0;              ///< [s]
    Real dt_min = 1e-8;             ///< [s]
    Real viscous_number = 0.25;     ///< nu dt / l0^2 limit when nu > 0
};

struct InitialConfig {
    enum class Pressure { zero, hydrostatic };
    Pressure pressure = Pressure::zero;
    Real jitter = 0.0;              ///< random displacement of the fluid lattice [l0]; 0 = off
    long long seed = 1;             ///< seed of the jitter's generator
};

struct OutputConfig {
    Real interval = 0.0;            ///< simulated seconds between frames; 0 = first/last only
    std::vector<std::string> fields{"position", "velocity", "pressure", "pnd", "kind", "flags",
                                    "id"};
    std::string dir;                ///< as written; default runs/<name>
    bool dir_is_default = false;    ///< dir was not given (the reader filled in runs/<name>)
    Real checkpoint_interval = 0.0; ///< simulated seconds between checkpoints; 0 = end only
    Real checkpoint_wall_interval = 0.0; ///< wall-clock seconds between checkpoints; 0 = off
    Real progress_interval = 2.0;   ///< wall-clock seconds between progress lines
};

struct ProbeSpec {
    enum class Type { pressure, front, depth, head, discharge, force };
    Type type = Type::pressure;
    std::string name;
    std::vector<Vec2> points;       ///< pressure: points; depth/head: stations (x used)
    Vec2 direction{{1.0, 0.0}};     ///< front: direction of travel
    Vec2 origin{};                  ///< front: inner wall line point; depth/head: bed/datum
    Vec2 a{}, b{};                  ///< discharge / force: segment
    Real window = 0.0;              ///< discharge: averaging window [s]
    std::string where;
};

struct SolverConfig {
    std::string ksp_type = "cg";
    std::string pc_type = "hypre";
    Real rtol = 1e-8;
    Real atol = 1e-50;
    int max_it = 1000;
    std::string options_file;       ///< optional PETSc options file (relative to the case)
    /// Dummy-rows wall particles with no fluid within r_e,lap: no PPE row, P = 0 (skip), or
    /// the roles of the free-surface test (keep) (bc/wet_walls.hpp).
    bool keep_dry_wall_rows = true;
    /// Build the AMG preconditioner from the PPE matrix without the pairs farther apart than
    /// this (units of l0; ppe/pc_sparsify.hpp); 0, or r_e,lap or more = from the matrix itself.
    Real pc_radius = 2.5;
};

struct GuardsConfig {
    enum class Leak { warn, stop };
    Leak leak = Leak::warn;
    Real min_distance = 0.0;        ///< fraction of l0; 0 = off
    Real max_courant = 1.0;
    int max_retries = 0;            ///< halve dt and retry this many times, then stop
    long max_particles = 20000000;  ///< check/run refuse larger cases (exit code 2)
};

/// Domain decomposition and load balance (section `parallel`, parallel/rebalance.hpp).
struct ParallelConfig {
    enum class Decomposition { slab, metis };
    Decomposition decomposition = Decomposition::metis;
    Real rebalance_threshold = 0.10; ///< re-partition above max/mean work = 1 + this
    long rebalance_check = 20;       ///< steps between imbalance checks
    long ppe_row_weight = 6;         ///< extra work units of a PPE row (a particle is 1)
    long reorder_interval = 0;       ///< steps between Z-order sorts of the owned particles (0 = never)
};

/// The spillway figures of summary.json (section `spillway`; driver/spillway_summary.hpp): the
/// level h above the crest from a head probe whose datum is the crest level, the discharge q from
/// a discharge probe, and with the spillway height P: V = q / (h + P), He = h + V^2 / (2 g),
/// C = q / He^1.5, all from time means over a window of the recorded probe series.
struct SpillwayConfig {
    bool enabled = false;           ///< the case has a `spillway` section
    std::string head_probe;         ///< name of a head probe (datum: the crest level)
    std::string discharge_probe;    ///< name of a discharge probe
    Real height = 0;                ///< P, the crest above the approach bed [m]
    bool window_given = false;      ///< false: the last second of the run
    Vec2 window{};                  ///< [t0, t1] of the time means [s], when given
};

struct CaseConfig {
    std::string file;               ///< path of the case file (or "<string>")
    std::string name;
    Real spacing = 0.0;             ///< l0 [m]
    PhysicsConfig physics;
    SchemeConfig scheme;
    TimeConfig time;
    GeometrySpec geometry;
    InitialConfig initial;
    OutputConfig output;
    std::vector<ProbeSpec> probes;
    int probes_every = 1;
    SolverConfig solver;
    GuardsConfig guards;
    ParallelConfig parallel;
    SpillwayConfig spillway;
    std::string resolved_yaml;      ///< the case with all defaults, as YAML (provenance.case)
};

} // namespace mpsflow
