#pragma once
// The explicit weakly-compressible pressure of WC-MPS (source: eos, preset wc-mps):
// A. Shakibaeinia, Y.-C. Jin (2010), "A weakly compressible MPS method for modeling of
// open-boundary free-surface flow", International Journal for Numerical Methods in Fluids
// 63(10), 1208-1232. The reviewed paper's eq. 15:
//     P_i = rho c^2 / gamma ((n*_i / n0)^gamma - 1),      gamma = 7,
// from the PND at the predicted positions; no linear system is solved. The same particles
// get a pressure as would have a PPE unknown (non-surface fluid and wall particles; surface
// particles keep P = 0), and scheme.negative_pressure (with scheme.clamp_floor) applies. With
// single-layer walls n*_i includes the missing-wall PND, as in the PND source.
//
// Sound speed c = scheme.sound_speed, or, when that is 0, derived from the case as
//     c = 10 max(sqrt(2 |g| H), |u0|_max)
// (the usual weakly-compressible choice: ten times the largest expected speed keeps density
// variations near 1 %), with H the extent of the initial fluid regions along g (the height a
// particle can fall) and |u0|_max the largest initial or inlet speed. Set it explicitly when the
// fluid can fall further than its initial height.
// Time step: explicit in the sound speed, so the step also obeys the acoustic condition
//     c dt / l0 <= scheme.acoustic_courant
// (Simulation::next_dt, with time.dt or time.courant; the smaller step wins). The same sound
// speed and step condition serve eq. 13's compressibility term (source quasi-compressible, or
// scheme.quasi_compressibility on hs / tanaka-masunaga; time/ppe_source_literature.hpp), which
// acts only when c dt / l0 is about 1 or less.
#include <cstdint>
#include <vector>

#include "mpsflow/io/case.hpp"
#include "mpsflow/particles/particles.hpp"

namespace mpsflow {

constexpr Real kEosExponent = 7.0; ///< gamma of eq. 15 ("a coefficient equal to 7")

struct EosParams {
    Real rho = 0;
    Real sound_speed = 0; ///< c [m/s], > 0
    Real n0 = 0;
    bool clamp = false;   ///< scheme.negative_pressure == clamp
    Real floor = 0;       ///< with clamp: pressures below this are raised to it (scheme.clamp_floor)
};

/// P_i by eq. 15 for the owned particles with active[i] != 0 (their flag::active is set), with
/// n*_i = particles.pnd[i] + missing[i] (missing may be empty); P_i = 0 and flag::active cleared
/// for the other owned particles. Ghost pressures are not touched (forward them afterwards).
void eos_pressure(const EosParams& params, const std::vector<std::uint8_t>& active,
                  const std::vector<Real>& missing, Particles& particles);

/// The sound speed the case uses (see above) for the schemes with one (has_sound_speed in
/// mps/scheme.hpp: eos, quasi-compressible, quasi_compressibility), 0 for others. Throws
/// InputError (key scheme.sound_speed) when it cannot be derived (no gravity and no initial
/// motion).
Real resolved_sound_speed(const CaseConfig& config);

/// The acoustic step limit scheme.acoustic_courant * l0 / c. Requires c > 0.
Real acoustic_dt_limit(const CaseConfig& config, Real sound_speed);

} // namespace mpsflow
