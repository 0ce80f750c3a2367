#include "mpsflow/time/xsph.hpp"

#include <algorithm>
#include <cmath>

#include "mpsflow/core/error.hpp"

namespace mpsflow {

namespace {

/// f = max(0, 1 - |u| / speed_cut), 1 without a cut.
Real slowness(const VecD& u, Real speed_cut)
{
    if (!(speed_cut > 0)) return 1.0;
    return std::max(Real(0), 1 - std::sqrt(dot(u, u)) / speed_cut);
}

} // namespace

void xsph_smooth(const NeighborList& list, Real eps, Real n0, Particles& p,
                 std::vector<VecD>& scratch, Real speed_cut)
{
    require(n0 > 0, "xsph_smooth: n0 must be positive");
    const LocalIndex n = list.n_rows();
    scratch.assign(static_cast<std::size_t>(n), VecD{});
    const Real coef = eps / n0;
    const bool cut = speed_cut > 0;
    for (LocalIndex i = 0; i < n; ++i) {
        if (p.kind[static_cast<std::size_t>(i)] != Kind::fluid)
            continue;
        const VecD ui = p.velocity[static_cast<std::size_t>(i)];
        const Real fi = slowness(ui, speed_cut);
        VecD s{};
        for (auto k = list.offset[static_cast<std::size_t>(i)];
             k < list.offset[static_cast<std::size_t>(i) + 1]; ++k) {
            const auto j = static_cast<std::size_t>(list.index[static_cast<std::size_t>(k)]);
            const Real w = list.w[static_cast<std::size_t>(k)];
            if (!(w > 0) || p.kind[j] != Kind::fluid) continue;
            const Real f = cut ? 0.5 * (fi + slowness(p.velocity[j], speed_cut)) : 1.0;
            s += (p.velocity[j] - ui) * (w * f);
        }
        scratch[static_cast<std::size_t>(i)] = s * coef;
    }
    for (LocalIndex i = 0; i < n; ++i)
        p.velocity[static_cast<std::size_t>(i)] += scratch[static_cast<std::size_t>(i)];
}

} // namespace mpsflow
