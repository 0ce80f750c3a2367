#include "mpsflow/driver/report_json.hpp"

#include <algorithm>
#include <cmath>

namespace mpsflow {

nlohmann::json scheme_json(const SchemeConfig& s)
{
    nlohmann::json j;
    j["preset"] = s.preset;
    j["kernel"] = to_string(s.kernel);
    j["r_e"] = s.r_e;
    j["r_e_lap"] = s.r_e_lap;
    j["wall"] = to_string(s.wall);
    j["dummy_rows"] = s.resolved_dummy_rows();
    j["surface"] = to_string(s.surface);
    j["missing_wall"] = to_string(s.missing_wall);
    j["beta1"] = s.beta1;
    j["beta2"] = s.beta2;
    j["beta_wall"] = s.beta_wall;
    j["divergence_threshold"] = s.divergence_threshold;
    j["source"] = to_string(s.source);
    j["relaxation"] = s.relaxation;
    j["gamma"] = s.gamma;
    j["gamma_limit"] = s.gamma_limit;
    j["gamma_walls"] = s.gamma_walls;
    j["gamma_surface"] = s.gamma_surface;
    j["gradient"] = to_string(s.gradient);
    j["gradient_correction"] = to_string(s.gradient_correction);
    j["gradient_correction_floor"] = s.gradient_correction_floor;
    j["surface_depth"] = s.surface_depth;
    j["xsph_eps"] = s.xsph_eps;
    j["compressibility"] = s.compressibility;
    j["collision"] = s.collision;
    j["collision_distance"] = s.collision_distance;
    j["negative_pressure"] = to_string(s.negative_pressure);
    j["sound_speed"] = s.sound_speed;
    j["acoustic_courant"] = s.acoustic_courant;
    j["quasi_compressibility"] = s.quasi_compressibility;
    j["kk_beta"] = s.kk_beta;
    return j;
}

namespace {

/// max and mean of a per-rank list, with the list itself.
template <class T> nlohmann::json per_rank_json(const std::vector<T>& v)
{
    double sum = 0, max_v = 0;
    for (const T x : v) {
        sum += static_cast<double>(x);
        max_v = std::max(max_v, static_cast<double>(x));
    }
    return {{"max", max_v}, {"mean", v.empty() ? 0.0 : sum / static_cast<double>(v.size())},
            {"per_rank", v}};
}

} // namespace

nlohmann::json decomposition_json(const DecompositionReport& r)
{
    nlohmann::json j;
    j["kind"] = r.kind;
    j["ranks"] = r.ranks;
    j["rebalance_check"] = r.options.check_every;
    j["rebalance_threshold"] = r.options.threshold;
    j["ppe_row_weight"] = r.ppe_row_weight;
    j["checks"] = r.stats.checks;
    j["rebalances"] = r.stats.rebalances;
    j["rebalance_s"] = r.stats.rebalance_s();
    j["partition_s"] = r.stats.partition_s;
    j["migration_s"] = r.stats.migration_s;
    j["halo_rebuild_s"] = r.stats.halo_s;
    j["migrated"] = r.stats.migrated;
    j["imbalance"] = {{"now", r.imbalance_now},
                      {"last_check", r.stats.imbalance_last},
                      {"worst_check", r.stats.imbalance_worst},
                      {"after_last_rebalance", r.stats.imbalance_after}};
    j["owned"] = per_rank_json(r.owned);
    j["ghosts"] = per_rank_json(r.ghosts);
    j["sent"] = per_rank_json(r.sent);
    j["neighbors"] = per_rank_json(r.neighbors);
    return j;
}

Real estimated_bytes_per_particle(const SchemeConfig& s)
{
    // Neighbours within r_e,lap on a square lattice ~ pi r^2; each pair caches an index, a
    // distance and two weights (28 B) and gives a matrix entry (12 B) that hypre copies and
    // coarsens (about 3x in all). Particle fields take about 150 B.
    const Real neighbours = M_PI * s.r_e_lap * s.r_e_lap;
    return 150.0 + neighbours * (28.0 + 3.0 * 12.0);
}

} // namespace mpsflow
