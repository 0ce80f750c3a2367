// Dispatch of the literature source terms (time/ppe_source_literature.hpp) and the
// Simulation's call of them from solve_pressure (src/time/simulation_step.cpp).
#include "mpsflow/time/ppe_source_literature.hpp"

#include "mpsflow/core/error.hpp"
#include "mpsflow/time/simulation.hpp"

namespace mpsflow {

bool is_literature_source(SourceScheme s)
{
    return s == SourceScheme::hs || s == SourceScheme::quasi_compressible ||
           s == SourceScheme::tanaka_masunaga || s == SourceScheme::kondo_koshizuka;
}

void literature_source(const LiteratureSourceParams& p, const NeighborList& list,
                       const Particles& particles, const std::vector<std::uint8_t>& active,
                       const LiteratureSourcePnd& pnd, std::vector<Real>& rhs,
                       std::vector<Real>& diag)
{
    require(p.dt > 0 && p.n0 > 0 && p.rho > 0, "literature_source: rho, dt and n0 must be positive");
    require(list.n_rows() >= particles.n_local() &&
                active.size() >= static_cast<std::size_t>(particles.n_local()),
            "literature_source: the list and `active` must cover the owned particles");
    diag.clear();
    require(!p.quasi_compressibility || p.source == SourceScheme::hs ||
                p.source == SourceScheme::tanaka_masunaga,
            "literature_source: quasi_compressibility is for the hs and tanaka-masunaga sources");
    switch (p.source) {
    case SourceScheme::hs:
        hs_source(p, list, particles, active, rhs);
        if (p.quasi_compressibility) add_quasi_compressibility(p, particles, active, rhs, diag);
        return;
    case SourceScheme::quasi_compressible:
        quasi_compressible_source(p, list, particles, active, rhs, diag);
        return;
    case SourceScheme::tanaka_masunaga:
        tanaka_masunaga_source(p, list, particles, active, pnd, rhs);
        if (p.quasi_compressibility) add_quasi_compressibility(p, particles, active, rhs, diag);
        return;
    case SourceScheme::kondo_koshizuka:
        kondo_koshizuka_source(p, particles, active, pnd, rhs);
        return;
    default: break;
    }
    throw InternalError(std::string("literature_source: '") + to_string(p.source) +
                        "' is not a literature source term");
}

void Simulation::literature_rhs(Real dt, const std::vector<std::uint8_t>& active)
{
    // rhs_ for eq. 13, 14, 16 or 18, and eq. 13's diagonal (source quasi-compressible, or
    // scheme.quasi_compressibility on eq. 14 or 18) added to diag_extra_ (which holds
    // the scheme.compressibility term, if any). Kondo & Koshizuka's N^{k-1} is looked up here:
    // the halo layout is still that of the start of the step, where pnd_start_ was computed.
    const SchemeConfig& s = config_.scheme;
    static const std::vector<Real> none;
    if (s.source == SourceScheme::kondo_koshizuka)
        pnd_history_.advance(step_count_, particles_, halo_, pnd_start_,
                             single_layer_ ? missing_start_ : none, pnd_previous_);
    LiteratureSourceParams p;
    p.source = s.source;
    p.rho = config_.physics.density;
    p.dt = dt;
    p.n0 = constants_.lattice.n0;
    p.r_e = constants_.r_e;
    p.relaxation = s.relaxation;
    p.gamma = s.gamma;
    p.kk_beta = s.kk_beta;
    p.sound_speed = constants_.sound_speed;
    p.quasi_compressibility = s.quasi_compressibility;
    const LiteratureSourcePnd pnd{pnd_start_, single_layer_ ? missing_start_ : none,
                                  pnd_previous_, single_layer_ ? missing_ : none};
    std::vector<Real> diag;
    literature_source(p, neighbors_, particles_, active, pnd, rhs_, diag);
    if (diag.empty()) return;
    const auto n = static_cast<std::size_t>(particles_.n_local());
    if (diag_extra_.empty()) diag_extra_.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) diag_extra_[i] += diag[i];
}

} // namespace mpsflow
