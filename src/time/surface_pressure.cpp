#include "mpsflow/time/surface_pressure.hpp"

#include <algorithm>
#include <cmath>

#include "mpsflow/ppe/pressure_solver.hpp" // kDirichlet, kDirichletNoRow

namespace mpsflow {

namespace {
bool is_dirichlet(std::int64_t role) { return role == kDirichlet || role == kDirichletNoRow; }
} // namespace

void surface_values(const SurfaceValueParams& p, const NeighborList& list,
                    const Particles& particles, const std::vector<std::int64_t>& roles,
                    std::vector<Real>& value)
{
    value.assign(static_cast<std::size_t>(particles.n_total()), 0.0);
    if (!(p.depth > 0)) return;
    const LocalIndex n = list.n_rows();
    for (LocalIndex i = 0; i < n; ++i) {
        const auto si = static_cast<std::size_t>(i);
        const Kind k = particles.kind[si];
        if (k != Kind::fluid && k != Kind::inlet) continue;
        if (!(particles.flags[si] & flag::surface) || !is_dirichlet(roles[si])) continue;
        VecD centre{};
        for (std::int64_t e = list.offset[si]; e < list.offset[si + 1]; ++e) {
            const auto se = static_cast<std::size_t>(e);
            const auto j = static_cast<std::size_t>(list.index[se]);
            centre += list.w[se] * (particles.position[j] - particles.position[si]);
        }
        const Real length = std::sqrt(norm2(centre));
        if (!(length > 0)) continue;
        const Real along = dot(p.gravity, centre) / length;   // g . m_i
        value[si] = p.rho * p.depth * std::max<Real>(0, along);
    }
}

long add_dirichlet_values(const NeighborList& list, const std::vector<std::int64_t>& roles,
                          const std::vector<Real>& value, Real c, std::vector<Real>& rhs)
{
    long changed = 0;
    const LocalIndex n = list.n_rows();
    for (LocalIndex i = 0; i < n; ++i) {
        const auto si = static_cast<std::size_t>(i);
        if (roles[si] < 0) continue;
        Real sum = 0;
        for (std::int64_t e = list.offset[si]; e < list.offset[si + 1]; ++e) {
            const auto se = static_cast<std::size_t>(e);
            const auto j = static_cast<std::size_t>(list.index[se]);
            if (is_dirichlet(roles[j]) && value[j] != 0) sum += list.w_lap[se] * value[j];
        }
        if (sum != 0) {
            rhs[si] += c * sum;
            ++changed;
        }
    }
    return changed;
}

} // namespace mpsflow
