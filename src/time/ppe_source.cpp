#include "mpsflow/time/ppe_source.hpp"

#include <algorithm>

#include "mpsflow/core/error.hpp"

namespace mpsflow {

namespace {

Real entry(const std::vector<Real>& v, LocalIndex i)
{
    return v.empty() ? 0.0 : v[static_cast<std::size_t>(i)];
}

} // namespace

Real density_error(Real n, Real n0, Real limit, bool* limited)
{
    const Real e = (n - n0) / n0;
    const Real out = limit > 0 ? std::clamp(e, -limit, limit) : e;
    if (limited) *limited = out != e;
    return out;
}

std::size_t ppe_source(const SourceParams& s, const Particles& p,
                       const std::vector<std::uint8_t>& active, const std::vector<Real>& n_start,
                       const std::vector<Real>& missing_now,
                       const std::vector<Real>& missing_start, std::vector<Real>& rhs)
{
    const LocalIndex n = p.n_local();
    require(s.dt > 0 && s.n0 > 0, "ppe_source: dt and n0 must be positive");
    require(s.source == SourceScheme::pnd || s.source == SourceScheme::pnd_difference,
            std::string("ppe_source: source '") + to_string(s.source) + "' is not implemented");
    const bool difference = s.source == SourceScheme::pnd_difference;
    require(!difference || n_start.size() >= static_cast<std::size_t>(n),
            "ppe_source: pnd-difference needs the start-of-step PND of every owned particle");
    const Real scale = s.rho / (s.dt * s.dt);
    rhs.assign(static_cast<std::size_t>(n), 0.0);
    std::size_t limited = 0;
    for (LocalIndex i = 0; i < n; ++i) {
        if (!active[static_cast<std::size_t>(i)])
            continue;
        const Real n_star = p.pnd[static_cast<std::size_t>(i)];
        Real b = 0;
        if (!difference) {
            b = s.relaxation * (n_star + entry(missing_now, i) - s.n0) / s.n0;
        } else {
            const Real n_t = n_start[static_cast<std::size_t>(i)];
            Real change = n_star - n_t;
            if (s.missing_in_difference)
                change += entry(missing_now, i) - entry(missing_start, i);
            const Real corrected = std::max(s.n0 - change, 0.1 * s.n0);
            b = s.relaxation * change / corrected;
            const Kind kind = p.kind[static_cast<std::size_t>(i)];
            // Next to the free surface the PND lacks the fluid beyond it; with gamma_surface
            // false that deficit is not read as expansion (bc/near_surface.hpp).
            const bool by_surface = kind == Kind::fluid && s.near_surface &&
                                    (*s.near_surface)[static_cast<std::size_t>(i)];
            if ((kind == Kind::fluid || (s.gamma_walls && kind == Kind::wall)) && s.gamma > 0 &&
                !by_surface) {
                bool hit = false;
                const Real e =
                    density_error(n_t + entry(missing_start, i), s.n0, s.gamma_limit, &hit);
                // A wall particle beyond the limit has no full neighbourhood (the water line):
                // its error is not a density error, and the term would suck fluid onto it. It
                // is left out, not limited, so it is not counted as limited either.
                if (kind == Kind::fluid) {
                    b += s.gamma * e;
                    limited += hit;
                } else if (!hit) {
                    b += s.gamma * e;
                }
            }
        }
        rhs[static_cast<std::size_t>(i)] = scale * b;
    }
    return limited;
}

} // namespace mpsflow
