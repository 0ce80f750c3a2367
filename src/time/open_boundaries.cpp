// The open-boundary stage of the time step (time/open_boundaries.hpp, METHOD.md section 7):
// inlet rows, outlet removal and the discharge probes' crossing counts.
#include "mpsflow/time/open_boundaries.hpp"

#include <algorithm>
#include <string>

#include "mpsflow/bc/inlet.hpp"
#include "mpsflow/bc/outlet.hpp"
#include "mpsflow/core/error.hpp"
#include "mpsflow/time/ppe_source.hpp"
#include "mpsflow/time/simulation.hpp"
#include "mpsflow/time/stage_scope.hpp"

namespace mpsflow {

namespace {

/// Remove the owned particles with keep[i] == 0 and append `added` as owned particles, keeping
/// the ghosts (after the owned ones, as before) and remapping `list` (rows: the owned
/// particles; columns: owned and ghosts) to the new indices: rows and entries of removed
/// particles are dropped, the added particles get empty rows.
void restructure(Particles& p, NeighborList& list, const std::vector<char>& keep,
                 const std::vector<ParticleRecord>& added)
{
    const LocalIndex n_old = p.n_local(), nt_old = p.n_total();
    require(list.n_rows() == n_old, "open boundaries: the neighbour list does not match");
    std::vector<ParticleRecord> ghosts;
    ghosts.reserve(static_cast<std::size_t>(nt_old - n_old));
    for (LocalIndex g = n_old; g < nt_old; ++g) ghosts.push_back(p.record(g));
    p.clear_ghosts();
    p.compact_owned(keep);
    for (const ParticleRecord& r : added) p.push_owned(r);
    const LocalIndex n_new = p.n_local();
    for (const ParticleRecord& r : ghosts) p.push_ghost(r);

    std::vector<LocalIndex> map(static_cast<std::size_t>(nt_old), -1);
    LocalIndex next = 0;
    for (LocalIndex i = 0; i < n_old; ++i)
        if (keep[static_cast<std::size_t>(i)]) map[static_cast<std::size_t>(i)] = next++;
    for (LocalIndex g = n_old; g < nt_old; ++g)
        map[static_cast<std::size_t>(g)] = g - n_old + n_new;

    const bool has_w = !list.w.empty(), has_w_lap = !list.w_lap.empty();
    std::vector<std::int64_t> offset;
    offset.reserve(static_cast<std::size_t>(n_new) + 1);
    offset.push_back(0);
    std::int64_t out = 0; // entries are only dropped: writing at out <= k is safe
    for (LocalIndex i = 0; i < n_old; ++i) {
        if (!keep[static_cast<std::size_t>(i)]) continue;
        for (auto k = list.offset[i]; k < list.offset[i + 1]; ++k) {
            const LocalIndex j = map[static_cast<std::size_t>(list.index[k])];
            if (j < 0) continue;
            list.index[out] = j;
            list.distance[out] = list.distance[k];
            if (has_w) list.w[out] = list.w[k];
            if (has_w_lap) list.w_lap[out] = list.w_lap[k];
            ++out;
        }
        offset.push_back(out);
    }
    for (std::size_t a = 0; a < added.size(); ++a) offset.push_back(out);
    list.offset = std::move(offset);
    const auto size = static_cast<std::size_t>(out);
    list.index.resize(size);
    list.distance.resize(size);
    if (has_w) list.w.resize(size);
    if (has_w_lap) list.w_lap.resize(size);
}

ParticleRecord inlet_record(const InletBand& band, const Vec2& position, GlobalId id, bool innermost)
{
    ParticleRecord r;
    r.kind = Kind::inlet;
    r.position = position;
    r.velocity = band.n * band.speed;
    r.id = id;
    if (innermost) r.flags |= flag::inlet_ppe;
    return r;
}

} // namespace

void Simulation::setup_open_boundaries(const GeometrySpec& geometry,
                                       const std::vector<ParticleRecord>& scene)
{
    open_ = OpenBoundaries{};
    const Real l0 = constants_.l0;
    std::vector<Vec2> solid;
    for (const ParticleRecord& r : scene)
        if (r.kind == Kind::wall || r.kind == Kind::dummy) solid.push_back(r.position);
    for (std::size_t q = 0; q < geometry.inlets.size(); ++q)
        open_.inlets.push_back(make_inlet_band(geometry.inlets[q], l0, q, solid));
    open_.outlets = geometry.outlets;
    open_.meters = DischargeMeters(config_.probes, l0);
    open_.meters.start(time_);
    GlobalId max_id = -1;
    for (const ParticleRecord& r : scene) max_id = std::max(max_id, r.id);
    open_.next_id = max_id + 1;
}

void Simulation::keep_start_positions()
{
    // Only outlet segments and discharge probes look at the step r^n -> r^{n+1}.
    if (open_.meters.size() == 0 && open_.outlets.empty()) return;
    position_start_.assign(particles_.position.begin(),
                           particles_.position.begin() + particles_.n_local());
}

void Simulation::copy_inlet_pressure()
{
    for (LocalIndex i = 0; i < particles_.n_local(); ++i) {
        if (particles_.kind[i] != Kind::inlet || (particles_.flags[i] & flag::inlet_ppe))
            continue;
        const LocalIndex j = inlet_pressure_source(neighbors_, particles_, i);
        particles_.pressure[i] = j >= 0 ? particles_.pressure[j] : 0.0;
    }
}

void Simulation::inlet_missing_pnd(const NeighborList& list, std::vector<Real>& missing_e,
                                   std::vector<Real>& missing_lap) const
{
    if (!single_layer_ || open_.inlets.empty()) return;
    add_inlet_missing_pnd(columns_, list, particles_, missing_e, missing_lap);
}

void Simulation::inlet_source(Real dt, const std::vector<std::uint8_t>& active)
{
    // The density-invariance term of the pnd-difference source (time/ppe_source.hpp), which
    // ppe_source gives fluid particles only, on the innermost inlet row too: the row becomes
    // fluid after l0, and a term switched on at that step would kick the pressure once per
    // l0 / U (measured on cases/channel when this was written: +37 Pa, 10 % of the local
    // pressure, at a probe 3 l0 downstream in the step after each row change; that note was
    // never committed). What remains on the spillway: docs/validation.md, "Ogee spillway".
    const SchemeConfig& sc = config_.scheme;
    if (open_.inlets.empty() || sc.source != SourceScheme::pnd_difference || !(sc.gamma > 0))
        return;
    const Real scale = config_.physics.density / (dt * dt);
    const Real n0 = constants_.lattice.n0;
    for (LocalIndex i = 0; i < particles_.n_local(); ++i) {
        const auto u = static_cast<std::size_t>(i);
        if (!active[u] || !inlet_in_ppe(particles_.kind[i], particles_.flags[i])) continue;
        const Real m = missing_start_.empty() ? 0.0 : missing_start_[u];
        bool hit = false;
        rhs_[u] += scale * sc.gamma * density_error(pnd_start_[u] + m, n0, sc.gamma_limit, &hit);
        gamma_limited_ += hit;
    }
}

void Simulation::open_boundaries_end(Real dt)
{
    if (!open_.any()) return;
    StageScope t(timers_, "open_boundaries");
    const Real l0 = constants_.l0;
    const LocalIndex n = particles_.n_local();
    const std::size_t n_meters = open_.meters.size();
    const bool steps = n_meters > 0 || !open_.outlets.empty();
    require(!steps || position_start_.size() == static_cast<std::size_t>(n),
            "open boundaries: start-of-step positions missing");

    // (1) crossings of the discharge segments, (2) outlets: the fluid's step r^n -> r^{n+1}.
    // counts: the meters, then removed, injected (became fluid), created.
    std::vector<long> counts(n_meters + 3, 0);
    long& removed = counts[n_meters];
    long& injected = counts[n_meters + 1];
    long& created = counts[n_meters + 2];
    std::vector<char> keep(static_cast<std::size_t>(n), 1);
    for (LocalIndex i = 0; steps && i < n; ++i) {
        if (particles_.kind[i] != Kind::fluid) continue;
        const Vec2& before = position_start_[static_cast<std::size_t>(i)];
        const Vec2& after = particles_.position[i];
        for (std::size_t k = 0; k < n_meters; ++k) {
            const ProbeSpec& s = open_.meters.spec(k);
            counts[k] += segment_crossing(s.a, s.b, before, after);
        }
        for (const OutletSpec& o : open_.outlets)
            if (leaves_through(o, before, after)) {
                keep[static_cast<std::size_t>(i)] = 0;
                ++removed;
                break;
            }
    }

    // (3) inlets: advance by U dt (identical on every rank); rows past the segment become fluid.
    int rank = 0;
    MPI_Comm_rank(comm_, &rank);
    std::vector<ParticleRecord> added;
    for (InletBand& band : open_.inlets) {
        const int changes = advance_inlet(band, dt, l0);
        if (changes == 0) continue;
        for (LocalIndex i = 0; i < n; ++i) {
            if (particles_.kind[i] != Kind::inlet) continue;
            const int row = inlet_row(band, particles_.position[i], l0);
            if (row == kOutsideBand) continue;
            if (row < 0) {
                particles_.kind[i] = Kind::fluid;
                particles_.flags[i] &= static_cast<std::uint8_t>(~flag::inlet_ppe);
                ++injected;
            } else if (row == 0) {
                particles_.flags[i] |= flag::inlet_ppe;
            }
        }
        for (int back = 0; back < changes; ++back) {
            const std::vector<Vec2> row = new_inlet_row(band, l0, changes, back);
            const bool innermost = band.rows - changes + back == 0;
            for (std::size_t k = 0; k < row.size(); ++k)
                if (decomposition_->owner_of(row[k]) == rank) {
                    added.push_back(inlet_record(band, row[k],
                                                 open_.next_id + static_cast<GlobalId>(k),
                                                 innermost));
                    ++created;
                }
            open_.next_id += static_cast<GlobalId>(row.size());
        }
    }
    if (removed > 0 || !added.empty()) restructure(particles_, neighbors_, keep, added);

    MPI_Allreduce(MPI_IN_PLACE, counts.data(), static_cast<int>(counts.size()), MPI_LONG,
                  MPI_SUM, comm_);
    open_.removed += counts[n_meters];
    open_.injected += counts[n_meters + 1];
    open_.created += counts[n_meters + 2];
    if (n_meters > 0)
        open_.meters.record(time_ + dt, std::vector<long>(counts.begin(),
                                                          counts.begin() + static_cast<long>(n_meters)));
}

void Simulation::save_open_boundaries(CheckpointState& state) const
{
    // Ids are never reused: the counter, not the largest id alive, is the next one.
    state.next_id = std::max<long>(state.next_id, static_cast<long>(open_.next_id));
    if (!open_.any()) return;
    auto& sc = state.scalars;
    for (std::size_t q = 0; q < open_.inlets.size(); ++q)
        sc["inlet." + std::to_string(q) + ".travelled"] = open_.inlets[q].travelled;
    sc["inlet.injected"] = static_cast<double>(open_.injected);
    sc["inlet.created"] = static_cast<double>(open_.created);
    sc["outlet.removed"] = static_cast<double>(open_.removed);
    open_.meters.save(state.scalars, state.series);
}

void Simulation::restore_open_boundaries(const CheckpointState& state)
{
    open_.next_id = std::max<GlobalId>(open_.next_id, static_cast<GlobalId>(state.next_id));
    if (!open_.any()) return;
    auto entry = [&](const std::string& name) {
        return checkpoint_scalar(state, name, "was it written for a case without these inlets?");
    };
    for (std::size_t q = 0; q < open_.inlets.size(); ++q)
        open_.inlets[q].travelled = entry("inlet." + std::to_string(q) + ".travelled");
    open_.injected = static_cast<long>(entry("inlet.injected"));
    open_.created = static_cast<long>(entry("inlet.created"));
    open_.removed = static_cast<long>(entry("outlet.removed"));
    open_.meters.restore(state.scalars, state.series);
}

} // namespace mpsflow
