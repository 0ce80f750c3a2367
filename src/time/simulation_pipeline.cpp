// The pipeline this simulation runs (time/pipeline.hpp) and its dry-wall counts, for
// summary.json.
#include "mpsflow/time/simulation.hpp"

namespace mpsflow {

Pipeline Simulation::pipeline() const
{
    PipelineCase c;
    c.viscous = viscous_;
    c.start_pnd = start_pnd_;
    c.single_layer = single_layer_;
    c.has_walls = has_walls_;
    c.has_dummies = has_dummies_;
    c.has_inlets = !open_.inlets.empty();
    c.open_boundaries = open_.any();
    c.smoothing = smoothing_;
    c.collision = config_.scheme.collision > 0;
    c.gradient_correction = config_.scheme.gradient_correction != GradientCorrectionScope::none;
    c.surface_value = config_.scheme.surface_depth > 0;
    c.explicit_eos = config_.scheme.source == SourceScheme::eos;
    c.keep_dry_wall_rows = config_.solver.keep_dry_wall_rows;
    return describe_pipeline(c);
}

DryWallCounts Simulation::dry_wall_counts() const
{
    long local[3] = {dry_solves_, dry_walls_, dry_unknowns_}, global[3] = {0, 0, 0};
    MPI_Allreduce(local, global, 3, MPI_LONG, MPI_SUM, comm_);
    DryWallCounts c;
    int size = 1;
    MPI_Comm_size(comm_, &size);
    c.solves = global[0] / size;   // every rank counts every solve
    c.dry = global[1];
    c.unknowns_dropped = global[2];
    return c;
}

long Simulation::gamma_limited() const
{
    long total = 0;
    MPI_Allreduce(&gamma_limited_, &total, 1, MPI_LONG, MPI_SUM, comm_);
    return total;
}

long Simulation::gradient_corrected() const
{
    long total = 0;
    MPI_Allreduce(&gradient_corrected_, &total, 1, MPI_LONG, MPI_SUM, comm_);
    return total;
}

} // namespace mpsflow
