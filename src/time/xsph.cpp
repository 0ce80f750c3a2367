#include "mpsflow/time/xsph.hpp"

#include <algorithm>

#include "mpsflow/core/error.hpp"

namespace mpsflow {

void xsph_smooth(const NeighborList& list, Real eps, Real n0, Particles& p,
                 std::vector<VecD>& scratch, Real speed_cut)
{
    require(n0 > 0, "xsph_smooth: n0 must be positive");
    const LocalIndex n = list.n_rows();
    scratch.assign(static_cast<std::size_t>(n), VecD{});
    const Real coef = eps / n0;
    // With a speed cut: f = max(0, 1 - |u| / speed_cut) of every particle in the list (owned and
    // ghosts), once, from the velocities before smoothing.
    std::vector<Real> slow;
    if (speed_cut > 0) {
        require(p.velocity.size() >= static_cast<std::size_t>(list.n_columns()),
                "xsph_smooth: velocities must cover every column of the list");
        slow.resize(static_cast<std::size_t>(list.n_columns()));
        for (std::size_t j = 0; j < slow.size(); ++j)
            slow[j] = std::max(Real(0), 1 - norm(p.velocity[j]) / speed_cut);
    }
    for (LocalIndex i = 0; i < n; ++i) {
        if (p.kind[static_cast<std::size_t>(i)] != Kind::fluid)
            continue;
        const VecD ui = p.velocity[static_cast<std::size_t>(i)];
        VecD s{};
        for (auto k = list.offset[static_cast<std::size_t>(i)];
             k < list.offset[static_cast<std::size_t>(i) + 1]; ++k) {
            const auto j = static_cast<std::size_t>(list.index[static_cast<std::size_t>(k)]);
            const Real w = list.w[static_cast<std::size_t>(k)];
            if (!(w > 0) || p.kind[j] != Kind::fluid) continue;
            const Real f = slow.empty() ? 1.0 : 0.5 * (slow[static_cast<std::size_t>(i)] + slow[j]);
            s += (p.velocity[j] - ui) * (w * f);
        }
        scratch[static_cast<std::size_t>(i)] = s * coef;
    }
    for (LocalIndex i = 0; i < n; ++i)
        p.velocity[static_cast<std::size_t>(i)] += scratch[static_cast<std::size_t>(i)];
}

} // namespace mpsflow
