// Quasi-compressible PPE of Khayyer & Gotoh, as the reviewed paper cites it (Khayyer & Gotoh
// 2009, Coastal Engineering 56(4), 419-440), eq. 13:
//     <Laplacian P^{k+1}>_i = (P^{k+1} - P^k)_i / (dt^2 c^2) + rho/dt <div u*>_i.
// It follows from the continuity equation with a slightly compressible fluid,
// (P^{k+1} - P^k)/(c^2 dt) = -rho div u^{k+1}, and u^{k+1} = u* - dt/rho grad P^{k+1}. Moving
// the unknown to the left, for A = -<Laplacian> + k (time/ppe_source_literature.hpp):
//     k_i = 1/(c^2 dt^2),      b_i = P^k_i/(c^2 dt^2) - rho/dt <div u*>_i.
// The diagonal k_i is exactly the artificial-compressibility term rho kappa/dt^2 of
// scheme.compressibility with kappa = 1/(rho c^2), but eq. 13 differs from that option in two
// ways: P^k on the right-hand side (the term relaxes the pressure towards its previous value
// instead of towards zero) and a velocity-divergence source instead of the PND deviation. So
// the scheme uses scheme.sound_speed c (0 = derived, time/eos_pressure.hpp) for k_i, and
// scheme.compressibility, if also set, adds its own diagonal on top (the preset leaves it 0).
// Large c recovers the incompressible divergence-free projection: the term weighs against the
// Laplacian's diagonal 2d/(lambda) as 0.93/C^2, C = c dt / l0 (r_e,lap = 4 l0, lambda = 3.71
// l0^2), so the step obeys C <= scheme.acoustic_courant (time/eos_pressure.hpp; preset 0.5).
// add_quasi_compressibility is the term alone, which scheme.quasi_compressibility adds to the
// hs and tanaka-masunaga sources.
#include "mpsflow/core/error.hpp"
#include "mpsflow/time/ppe_source_literature.hpp"

namespace mpsflow {

void add_quasi_compressibility(const LiteratureSourceParams& p, const Particles& particles,
                               const std::vector<std::uint8_t>& active, std::vector<Real>& rhs,
                               std::vector<Real>& diag)
{
    require(p.sound_speed > 0, "add_quasi_compressibility: the sound speed must be resolved");
    const auto n = static_cast<std::size_t>(particles.n_local());
    require(rhs.size() >= n, "add_quasi_compressibility: rhs must cover the owned particles");
    const Real k = 1.0 / (p.sound_speed * p.sound_speed * p.dt * p.dt);
    diag.assign(n, k);
    for (std::size_t i = 0; i < n; ++i)
        if (active[i]) rhs[i] += k * particles.pressure[i];
}

void quasi_compressible_source(const LiteratureSourceParams& p, const NeighborList& list,
                               const Particles& particles,
                               const std::vector<std::uint8_t>& active, std::vector<Real>& rhs,
                               std::vector<Real>& diag)
{
    const LocalIndex n = particles.n_local();
    std::vector<Real> div;
    velocity_divergence(list, particles.position, particles.velocity, p.n0, div);
    rhs.assign(static_cast<std::size_t>(n), 0.0);
    for (LocalIndex i = 0; i < n; ++i)
        if (active[static_cast<std::size_t>(i)])
            rhs[static_cast<std::size_t>(i)] = -p.rho / p.dt * div[static_cast<std::size_t>(i)];
    add_quasi_compressibility(p, particles, active, rhs, diag);
}

} // namespace mpsflow
