#pragma once
// The numerical scheme's components (INTERFACES.md `scheme`) and the named presets.
#include <string>

#include "mpsflow/core/types.hpp"

namespace mpsflow {

enum class KernelType { standard, wendland };
enum class WallTreatment { dummy_rows, single_layer };
/// pnd: eq. 24; two_pnd: eq. 26 read as "either PND low" (METHOD.md section 4.1);
/// two_pnd_both: eq. 26 read as "both PNDs low" (the paper prints the two inequalities without
/// a connective); divergence: eq. 25.
enum class SurfaceCriterion { pnd, two_pnd, divergence, two_pnd_both };
enum class SourceScheme {
    pnd,                ///< Koshizuka & Oka 1996, eq. 11, with relaxation alpha
    pnd_difference,     ///< single-layer source (n* - n^t) / n^t_corrected, eq. 27
    hs,                 ///< Khayyer & Gotoh 2009 higher-order source, eq. 14
    quasi_compressible, ///< Khayyer & Gotoh, eq. 13
    tanaka_masunaga,    ///< Tanaka & Masunaga 2010, eq. 18
    kondo_koshizuka,    ///< Kondo & Koshizuka 2011, eq. 16
    eos,                ///< Shakibaeinia & Jin 2010, explicit EOS, eq. 15
};
enum class GradientScheme { original, conservative };
enum class NegativePressure { keep, clamp };
/// Which fluid particles the gradient correction acts on (time/gradient_correction.hpp):
///   none   nowhere
///   walls  those with a wall particle within r_e
///   all    every non-surface fluid particle
enum class GradientCorrectionScope { none, walls, all };
/// Where the single-layer scheme adds the PND of the missing dummy rows (bc/wall_columns.hpp):
///   none     nowhere (the paper as printed; the density-invariance term, if on, still uses it)
///   surface  in the free-surface test (eq. 26) of fluid particles near walls (METHOD.md section 9)
///   all      also in the PND-difference source, the pressure gradient and the viscous term
enum class MissingWall { none, surface, all };

struct SchemeConfig {
    std::string preset = "original";
    KernelType kernel = KernelType::standard;
    Real r_e = 2.1;         ///< effective radius for PND and gradient, in units of l0
    Real r_e_lap = 4.0;     ///< radius for the Laplacian, in units of l0
    WallTreatment wall = WallTreatment::dummy_rows;
    int dummy_rows = 0;     ///< 0 means ceil(r_e_lap)
    SurfaceCriterion surface = SurfaceCriterion::pnd;
    Real beta1 = 0.97;
    Real beta2 = 0.85;
    Real beta_wall = 0.5;   ///< factor of beta1 for straight single-layer walls
    Real divergence_threshold = 1.5;
    SourceScheme source = SourceScheme::pnd;
    Real relaxation = 0.2;  ///< alpha on the PND source
    Real gamma = 0.0;       ///< density-invariance coefficient
    /// pnd-difference: the density-invariance term corrects at most this |n^t - n0| / n0 per
    /// step (time/ppe_source.hpp density_error); 0 = no limit
    Real gamma_limit = 0.0;
    /// pnd-difference: apply the density-invariance term to wall particles too (with their
    /// missing-wall PND), not only to fluid ones (time/ppe_source.hpp)
    bool gamma_walls = false;
    /// pnd-difference: apply the density-invariance term to fluid particles with a free-surface
    /// particle within r_e too; false leaves them out (their PND lacks the fluid beyond the
    /// surface, which the term would read as expansion: time/ppe_source.hpp)
    bool gamma_surface = true;
    GradientScheme gradient = GradientScheme::original;
    /// multiply the pressure gradient of non-surface fluid particles (all, or those next to a
    /// wall) by the inverse of their moment matrix (time/gradient_correction.hpp)
    GradientCorrectionScope gradient_correction = GradientCorrectionScope::none;
    /// gradient_correction: only where the moment matrix's smaller eigenvalue is at least this
    Real gradient_correction_floor = 0.4;
    /// Dirichlet value of free-surface particles: the pressure at this depth [l0] below a
    /// still surface, rho (surface_depth l0) max(0, g . m) (time/surface_pressure.hpp);
    /// 0 = P = 0 (the printed method)
    Real surface_depth = 0.0;
    Real xsph_eps = 0.0;
    /// XSPH on slow fluid only: pair weight (f_i + f_j) / 2, f = max(0, 1 - |u| / xsph_speed)
    /// [m/s] (time/xsph.hpp); 0 = every pair
    Real xsph_speed = 0.0;
    Real compressibility = 0.0; ///< artificial compressibility [1/Pa]; 0 = off
    Real collision = 0.0;       ///< collision coefficient (K&O); 0 = off
    Real collision_distance = 0.5; ///< collision distance, in units of l0
    NegativePressure negative_pressure = NegativePressure::keep;
    /// negative_pressure clamp: pressures below this are raised to it [Pa] (<= 0); 0 = at 0
    Real clamp_floor = 0.0;
    /// PPE solvers: the pressure kept is blend P_solved + (1 - blend) P_previous on the
    /// particles with a PPE row (before the clamp); 1 = the solved pressure alone
    Real pressure_blend = 1.0;
    Real sound_speed = 0.0;     ///< EOS / quasi-compressible sound speed [m/s]; 0 = derived
    Real acoustic_courant = 0.2;///< has_sound_speed(): the step obeys sound_speed dt / l0 <= this
    /// hs, tanaka-masunaga: add eq. 13's (P^{k+1} - P^k)/(c^2 dt^2)
    /// (time/ppe_source_literature.hpp)
    bool quasi_compressibility = false;
    Real kk_beta = 0.5;         ///< kondo-koshizuka beta (gamma = `gamma`), 0 <= gamma <= beta <= 1
    MissingWall missing_wall = MissingWall::none; ///< single-layer only (see MissingWall)

    int resolved_dummy_rows() const;
};

/// True for the schemes with a sound speed: source eos (eq. 15), source quasi-compressible
/// (eq. 13) and quasi_compressibility (eq. 13's term on hs or tanaka-masunaga). Their step also
/// obeys sound_speed dt / l0 <= acoustic_courant (time/eos_pressure.hpp).
bool has_sound_speed(const SchemeConfig& s);

/// The preset's components. Throws std::invalid_argument for an unknown name.
SchemeConfig scheme_preset(const std::string& name);
/// All preset names, in documentation order.
const char* const* scheme_preset_names();

const char* to_string(KernelType v);
const char* to_string(WallTreatment v);
const char* to_string(SurfaceCriterion v);
const char* to_string(SourceScheme v);
const char* to_string(GradientScheme v);
const char* to_string(NegativePressure v);
const char* to_string(MissingWall v);
const char* to_string(GradientCorrectionScope v);

} // namespace mpsflow
