#pragma once
// Source terms of the pressure Poisson equation A P = b, A = -<Laplacian> (METHOD.md sections
// 3 and 6). rho density, dt step, n0 the lattice PND, alpha = scheme.relaxation,
// gamma = scheme.gamma; n*_i the PND at the predicted positions, n^t_i at the start of the step;
// m*_i, m^t_i the missing-wall PND of single-layer walls (bc/wall_columns.hpp) at those
// positions, zero with dummy rows.
//
//   pnd (eq. 11, relaxed):
//       b_i = alpha rho / dt^2 (n*_i + m*_i - n0) / n0
//   pnd-difference (eq. 11 with eq. 27, our reading, METHOD.md section 6):
//       D_i = n*_i - n^t_i                (+ m*_i - m^t_i with scheme.missing_wall = all)
//       b_i = alpha rho / dt^2 D_i / <n^t_i>_corrected,   <n^t_i>_corrected = n^t_i + (n0 - n*_i)
//             (with the missing-wall terms when they are in D_i: n0 - D_i in both cases)
//           + gamma rho / dt^2 E_L((n^t_i + m^t_i - n0) / n0)   on fluid particles (and on
//             wall particles with scheme.gamma_walls, those within the limit L only; with
//             scheme.gamma_surface false, not on fluid particles next to the free surface)
//       E_L(e) = e clamped to [-L, L], L = scheme.gamma_limit (E_L(e) = e when L = 0)
// The second line is the density-invariance term (in the spirit of Tanaka & Masunaga, eq. 18)
// that pulls the PND back to n0, with the missing wall rows added (METHOD.md section 6); by
// default it is not applied to wall particles, whose PND is not n0 even at rest with dummy
// rows (METHOD.md section 9). With scheme.gamma_walls it is applied to them too: a single-layer
// wall particle with its own column and fluid in front reads about n0 (bc/wall_columns.hpp),
// and without the term its pressure answers only to how fast its PND changes. That brakes a
// stream along the wall: on cases/slide the bed layer of an inviscid 1 m/s stream slows to
// 0.35 U within 0.4 m without it and keeps 1.01 U with it (cases/slide/README.md). A wall
// particle whose error is beyond gamma_limit is left out: at the water line it has no fluid
// above it and reads far below n0, which the term turned into suction (the single-layer tank
// with pressures kept stopped at 0.96 s when every wall particle got it). With gamma_limit 0
// every wall particle gets the term.
// With scheme.gamma_surface false the fluid particles with a free-surface particle within r_e
// (bc/near_surface.hpp) get no density-invariance term: their PND lacks the fluid beyond the
// surface, 1 % below n0 on average one row down, and gamma rho / dt^2 turns that into a suction
// of a few rho g l0 under every free surface. In a thin jet that is all the jet: on
// cases/spillway at Hd/l0 = 20 with pressures kept the crest read -0.18 to -0.59 rho g Hd with
// the term there and -0.10 to +0.03 without it (x = 0 to 2 Hd; cases/spillway/README.md). They
// are left out whatever the sign of their error: leaving out only the deficits turns the noise
// of their PND into a mean push outwards (cases/spillway, Hd/l0 = 10: head 1.058 Hd against
// 1.041, C 2.018 against 2.089). Off by default: with it the single-layer dam break at
// l0 = 8 mm stops at the impact on the far wall (t = 0.27 s), so the cases that need it set it.
// The corrected denominator is floored at 0.1 n0: it reaches that only after a PND change of
// 0.9 n0 within one step, far past any meaningful state, and it must not change sign.
// The limit L keeps the density-invariance term what it is for, the correction of a slow
// drift: a particle pair pushed together (a jittered start, a splash) is left to the PND
// change and the collisions instead of a gamma rho / dt^2 kick (src/mps/scheme.cpp).
#include <cstdint>
#include <vector>

#include "mpsflow/mps/scheme.hpp"
#include "mpsflow/particles/particles.hpp"

namespace mpsflow {

struct SourceParams {
    SourceScheme source = SourceScheme::pnd;
    Real rho = 0;
    Real dt = 0;
    Real n0 = 0;
    Real relaxation = 1;
    Real gamma = 0;
    Real gamma_limit = 0;               ///< 0 = no limit
    bool gamma_walls = false;           ///< the gamma term on wall particles too
    bool missing_in_difference = false; ///< scheme.missing_wall == all
    /// If given (scheme.gamma_surface false): fluid particles i with (*near_surface)[i] != 0, a
    /// free-surface particle within r_e (bc/near_surface.hpp), get no gamma term
    const std::vector<std::uint8_t>* near_surface = nullptr;
};

/// The relative PND error (n - n0) / n0 the density-invariance term corrects: clamped to
/// [-limit, limit] when limit > 0. `limited`, if given, is set to whether the clamp acted.
Real density_error(Real n, Real n0, Real limit, bool* limited = nullptr);

/// b_i for every owned particle with active[i] != 0; other entries are 0. `n_start`,
/// `missing_now`, `missing_start` are indexed by owned particle (n_start may be empty for the
/// pnd source, a missing vector may be empty = zero). Throws InternalError for a source this
/// function does not implement (only pnd and pnd-difference are). Returns the number of
/// particles whose density-invariance term was limited (|error| > gamma_limit > 0).
std::size_t ppe_source(const SourceParams& params, const Particles& particles,
                       const std::vector<std::uint8_t>& active, const std::vector<Real>& n_start,
                       const std::vector<Real>& missing_now,
                       const std::vector<Real>& missing_start, std::vector<Real>& rhs);

} // namespace mpsflow
