#pragma once
// Source terms of the literature schemes the reviewed paper lists (METHOD.md section 4.2), one
// file each (src/time/source_<name>.cpp), for the PPE A P = b of ppe/pressure_solver.hpp:
//     A = -<Laplacian> + k_i,   so   b_i = -(right-hand side of "Laplacian P = ...").
// Notation (all at one particle i; j its neighbours within r_e in the list at r*):
//   rho, dt, n0            density, step, lattice PND
//   N*_i, N^k_i, N^{k-1}_i PND at the predicted positions r*, at the start of this step and at
//                          the start of the previous one, each plus the missing-wall PND of
//                          single-layer walls (bc/wall_columns.hpp; zero with dummy rows)
//   r_ij = r_j - r_i, u_ij = u*_j - u*_i, r_ij = |r_ij|, at the predicted state (r*, u*)
//   <div u*>_i = d/n0 sum_j u_ij . r_ij / r_ij^2 w_ij      (the divergence analogue of eq. 3)
//
//   hs                 Khayyer & Gotoh (2009), eq. 14:  b_i = alpha rho/(n0 dt) (Dn/Dt)*_i,
//                      (Dn/Dt)*_i = sum_j w'(r_ij) u_ij . r_ij / r_ij = -sum_j r_e/r_ij^3 u_ij . r_ij
//                      (standard kernel only: w' = -r_e/r^2; alpha = scheme.relaxation, 1 as
//                      printed)
//   quasi-compressible Khayyer & Gotoh (2009), eq. 13:  k_i = 1/(c^2 dt^2),
//                      b_i = P^k_i/(c^2 dt^2) - rho/dt <div u*>_i
//                      (with scheme.quasi_compressibility, hs and tanaka-masunaga get the same
//                      k_i and add k_i P^k_i to their b_i: eq. 13's term on eq. 14 or eq. 18)
//   tanaka-masunaga    Tanaka & Masunaga (2010), eq. 18:
//                      b_i = -rho/dt <div u*>_i + gamma rho/dt^2 (N^k_i - n0)/n0
//   kondo-koshizuka    Kondo & Koshizuka (2011), eq. 16:
//                      b_i = rho/(dt^2 N*_i) [ (1 - beta)(N*_i - 2 N^k_i + N^{k-1}_i)
//                                             + (beta - gamma)(N*_i - N^k_i)
//                                             + gamma (N*_i - n0) ]
// The readings of the printed equations (signs, the denominators of eq. 16) are argued in the
// source files and in docs/case-format.md. The velocity terms sum over the particles that exist:
// the absent dummy rows of single-layer walls (velocity 0) are not added to them.
#include <cstdint>
#include <vector>

#include "mpsflow/mps/scheme.hpp"
#include "mpsflow/neighbor/neighbor_list.hpp"
#include "mpsflow/particles/particles.hpp"

namespace mpsflow {

struct LiteratureSourceParams {
    SourceScheme source = SourceScheme::hs;
    Real rho = 0;
    Real dt = 0;
    Real n0 = 0;
    Real r_e = 0;          ///< absolute [m] (hs)
    Real relaxation = 1;   ///< hs: alpha on eq. 14 (scheme.relaxation; 1 = as printed)
    Real gamma = 0;        ///< tanaka-masunaga gamma, kondo-koshizuka gamma (scheme.gamma)
    Real kk_beta = 0;      ///< kondo-koshizuka beta (scheme.kk_beta)
    Real sound_speed = 0;  ///< quasi-compressible c [m/s], resolved (> 0)
    bool quasi_compressibility = false; ///< hs, tanaka-masunaga: add eq. 13's term
};

/// The per-particle PND inputs, indexed by owned particle: N* = particles.pnd + missing_now,
/// N^k = n_start + missing_start (tanaka-masunaga, kondo-koshizuka), N^{k-1} = n_previous
/// (kondo-koshizuka; already with its missing-wall part, time/ppe_source_history.hpp). A
/// missing vector may be empty (= zero).
struct LiteratureSourcePnd {
    const std::vector<Real>& n_start;
    const std::vector<Real>& missing_start;
    const std::vector<Real>& n_previous;
    const std::vector<Real>& missing_now;
};

/// True for the sources this header implements (hs, quasi-compressible, tanaka-masunaga,
/// kondo-koshizuka).
bool is_literature_source(SourceScheme s);

/// b_i (and, for quasi-compressible, the diagonal k_i; `diag` is cleared otherwise) for every
/// owned particle with active[i] != 0; other entries 0. `list` is the list at r* with weights
/// (mps compute_weights), rows = owned particles; particles' positions and velocities must be
/// current on ghosts (u*), particles.pressure holds P^k. Throws InternalError for a source that
/// is not a literature source or for missing inputs.
void literature_source(const LiteratureSourceParams& params, const NeighborList& list,
                       const Particles& particles, const std::vector<std::uint8_t>& active,
                       const LiteratureSourcePnd& pnd, std::vector<Real>& rhs,
                       std::vector<Real>& diag);

// ---- the parts, exposed for the unit tests ----------------------------------------------------

/// <div u>_i = d/n0 sum_j (u_j - u_i).(r_j - r_i)/r_ij^2 w_ij over the list's neighbours with
/// w_ij > 0 and r_ij > 0, for the list's rows (src/time/source_divergence.cpp).
void velocity_divergence(const NeighborList& list, const std::vector<VecD>& position,
                         const std::vector<VecD>& velocity, Real n0, std::vector<Real>& div);

/// (Dn/Dt)_i = -sum_j r_e/r_ij^3 (u_j - u_i).(r_j - r_i) over neighbours with 0 < r_ij < r_e:
/// the rate of the standard-kernel PND (src/time/source_hs.cpp).
void pnd_rate_standard(const NeighborList& list, const std::vector<VecD>& position,
                       const std::vector<VecD>& velocity, Real r_e, std::vector<Real>& rate);

void hs_source(const LiteratureSourceParams& p, const NeighborList& list,
               const Particles& particles, const std::vector<std::uint8_t>& active,
               std::vector<Real>& rhs);
/// eq. 13's compressibility term: diag = 1/(c^2 dt^2) on every owned row, and
/// rhs_i += diag_i P^k_i on the active rows (src/time/source_quasi_compressible.cpp).
void add_quasi_compressibility(const LiteratureSourceParams& p, const Particles& particles,
                               const std::vector<std::uint8_t>& active, std::vector<Real>& rhs,
                               std::vector<Real>& diag);
void quasi_compressible_source(const LiteratureSourceParams& p, const NeighborList& list,
                               const Particles& particles,
                               const std::vector<std::uint8_t>& active, std::vector<Real>& rhs,
                               std::vector<Real>& diag);
void tanaka_masunaga_source(const LiteratureSourceParams& p, const NeighborList& list,
                            const Particles& particles, const std::vector<std::uint8_t>& active,
                            const LiteratureSourcePnd& pnd, std::vector<Real>& rhs);
void kondo_koshizuka_source(const LiteratureSourceParams& p, const Particles& particles,
                            const std::vector<std::uint8_t>& active,
                            const LiteratureSourcePnd& pnd, std::vector<Real>& rhs);

} // namespace mpsflow
