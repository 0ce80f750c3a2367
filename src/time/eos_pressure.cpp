// Explicit weakly-compressible pressure (eq. 15, Shakibaeinia & Jin 2010; time/eos_pressure.hpp)
// and the Simulation's branch that uses it instead of the PPE.
#include "mpsflow/time/eos_pressure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mpsflow/core/error.hpp"
#include "mpsflow/time/simulation.hpp"
#include "mpsflow/time/stage_scope.hpp"

namespace mpsflow {

void eos_pressure(const EosParams& p, const std::vector<std::uint8_t>& active,
                  const std::vector<Real>& missing, Particles& particles)
{
    require(p.sound_speed > 0 && p.n0 > 0 && p.rho > 0,
            "eos_pressure: rho, the sound speed and n0 must be positive");
    const auto n = static_cast<std::size_t>(particles.n_local());
    require(active.size() >= n, "eos_pressure: `active` must cover the owned particles");
    const Real b = p.rho * p.sound_speed * p.sound_speed / kEosExponent;
    for (std::size_t i = 0; i < n; ++i) {
        if (!active[i]) {
            particles.pressure[i] = 0.0;
            particles.flags[i] &= static_cast<std::uint8_t>(~flag::active);
            continue;
        }
        particles.flags[i] |= flag::active;
        const Real ratio = (particles.pnd[i] + (missing.empty() ? 0.0 : missing[i])) / p.n0;
        Real P = b * (std::pow(ratio, kEosExponent) - 1.0);
        if (p.clamp) P = std::max(P, p.floor);
        particles.pressure[i] = P;
    }
}

namespace {

/// Extent of the initial fluid regions along the unit vector `down`.
Real fluid_extent(const GeometrySpec& g, const Vec2& down)
{
    Real lo = std::numeric_limits<Real>::infinity(), hi = -lo;
    auto take = [&](const Vec2& v) {
        const Real s = dot(v, down);
        lo = std::min(lo, s);
        hi = std::max(hi, s);
    };
    for (const auto& region : g.fluid) {
        if (region.type == FluidRegionSpec::Type::box) {
            take(region.min);
            take(region.max);
            take(Vec2{{region.min[0], region.max[1]}});
            take(Vec2{{region.max[0], region.min[1]}});
        } else {
            for (const auto& v : region.points) take(v);
        }
    }
    return hi > lo ? hi - lo : 0.0;
}

} // namespace

Real resolved_sound_speed(const CaseConfig& c)
{
    const SchemeConfig& s = c.scheme;
    if (!has_sound_speed(s)) return 0.0;
    if (s.sound_speed > 0) return s.sound_speed;
    const Real g = norm(c.physics.gravity);
    Real fall = 0;
    if (g > 0) fall = std::sqrt(2.0 * g * fluid_extent(c.geometry, c.physics.gravity / g));
    Real u0 = 0;
    for (const auto& region : c.geometry.fluid) u0 = std::max(u0, norm(region.velocity));
    for (const auto& inlet : c.geometry.inlets) u0 = std::max(u0, std::abs(inlet.velocity));
    const Real speed = 10.0 * std::max(fall, u0);
    if (!(speed > 0))
        throw InputError(c.file, "scheme.sound_speed",
                         "cannot be derived for source '" + std::string(to_string(s.source)) +
                             "'" + (s.quasi_compressibility ? " with quasi_compressibility" : "") +
                             " (no gravity and no initial motion): give a value > 0");
    return speed;
}

Real acoustic_dt_limit(const CaseConfig& c, Real sound_speed)
{
    require(sound_speed > 0, "acoustic_dt_limit: the sound speed must be positive");
    return c.scheme.acoustic_courant * c.spacing / sound_speed;
}

void Simulation::explicit_pressure()
{
    // Step 4 of wc-mps: eq. 15 on the particles that would be PPE unknowns (no pins: there is
    // no linear system whose null space they would fix).
    StageScope t(timers_, "eos");
    std::vector<std::uint8_t> active, dirichlet;
    mark_unknowns(active, dirichlet);
    EosParams p;
    p.rho = config_.physics.density;
    p.sound_speed = constants_.sound_speed;
    p.n0 = constants_.lattice.n0;
    p.clamp = config_.scheme.negative_pressure == NegativePressure::clamp;
    p.floor = config_.scheme.clamp_floor;
    static const std::vector<Real> none;
    eos_pressure(p, active, single_layer_ ? missing_ : none, particles_);
}

} // namespace mpsflow
