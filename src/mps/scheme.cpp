#include "mpsflow/mps/scheme.hpp"

#include <cmath>
#include <stdexcept>

namespace mpsflow {

int SchemeConfig::resolved_dummy_rows() const
{
    return dummy_rows > 0 ? dummy_rows : static_cast<int>(std::ceil(r_e_lap - 1e-9));
}

namespace {
const char* const kPresets[] = {"original",        "single-layer",   "single-layer-paper",
                                "khayyer-gotoh",   "quasi-compressible", "tanaka-masunaga",
                                "kondo-koshizuka", "wc-mps",         nullptr};
}

const char* const* scheme_preset_names() { return kPresets; }

bool has_sound_speed(const SchemeConfig& s)
{
    return s.source == SourceScheme::eos || s.source == SourceScheme::quasi_compressible ||
           s.quasi_compressibility;
}

SchemeConfig scheme_preset(const std::string& name)
{
    SchemeConfig s; // defaults are the original Koshizuka & Oka scheme
    s.preset = name;
    if (name == "original") return s;
    if (name == "single-layer" || name == "single-layer-paper") {
        // single-layer-paper: the paper as printed (METHOD.md section 6): eq. 27 source with
        // relaxation 1, eq. 26 as METHOD.md reads it, 0.5 beta1 on straight walls, nothing else.
        s.wall = WallTreatment::single_layer;
        s.surface = SurfaceCriterion::two_pnd;
        s.source = SourceScheme::pnd_difference;
        s.relaxation = 1.0;
        s.beta_wall = 0.5;
        s.missing_wall = MissingWall::none;
        if (name == "single-layer") {
            // The best stable configuration measured (cases/hydrostatic_sl/README.md):
            //  - relaxation 0.5: below 1/R = 0.71 (R = 1.42 is the lattice's PND response to
            //    the PPE's Laplacian), so the PND-difference correction no longer overshoots
            //    and flips sign every step (lag-1 autocorrelation -0.74 at 1, +0.5 at 0.5);
            //  - eq. 26 read as "both PNDs low": a compressed particle at the surface is not
            //    made Dirichlet (surface particles clumping and toggling drove the rest of
            //    the odd-even noise);
            //  - the missing wall rows added everywhere (surface test, source, gradient,
            //    viscous term);
            //  - gamma 0.1 on fluid particles: the PND-difference source corrects only
            //    relaxation x R = 0.71 of each step's compression, the rest accumulates until
            //    the density-invariance term balances it (near-bed PND after 20 s at
            //    dt = 2 ms: +1.35 % with gamma 0.02, +0.41 % with 0.05, +0.15 % with 0.1);
            //  - XSPH 0.05: with gamma 0.1 half the smoothing of the earlier preset (0.1)
            //    suffices, and less smoothing lets the free surface settle lower: at
            //    l0 = h/40 the bed-pressure mean is +0.63 % instead of +2.45 % and its
            //    filtered noise 0.59 % instead of 2.58 % (the 2 x 2 study of gamma and XSPH is
            //    in cases/hydrostatic_sl/README.md).
            s.surface = SurfaceCriterion::two_pnd_both;
            s.relaxation = 0.5;
            s.gamma = 0.1;
            //  - gamma_limit 0.05: the density-invariance term is for slow drift (a lattice
            //    at rest is within 1 % of n0). A particle pair pushed together by a 0.2 l0
            //    jitter starts 10-50 % above n0, and gamma 0.1 of that, times rho / dt^2,
            //    kicked a particle to 6 m/s in the third step (tank, dt = 2 ms, seeds 1-4).
            //    Bounding the corrected error at 5 % lets all four seeds run 2 s
            //    (docs/stability.md, "Suspected solver defects" 4).
            s.gamma_limit = 0.05;
            s.xsph_eps = 0.05;
            s.missing_wall = MissingWall::all;
            // Where a case turns collisions on (violent flows), keep fluid 0.8 l0 from
            // particles: a single wall row has gaps of l0 and no dummies behind it (measured
            // on the dam break: 0.5 l0 lets the surge through the far wall at t = 0.28 s).
            s.collision_distance = 0.8;
        }
        return s;
    }
    // The literature schemes of METHOD.md section 4.2 (sources: time/ppe_source_literature.hpp,
    // time/eos_pressure.hpp). Dummy-row walls, the surface test and the gradient of the
    // original unless the authors changed them; relaxation 1: the sources as printed.
    // The three velocity sources (eq. 13, 14, 18) ask the pressure to cancel the whole
    // velocity divergence in one step; without eq. 13's compressibility term nothing limits
    // how fast the pressure may change, and a particle that joins the bulk next to a wall or
    // the free surface takes the full impulse alone (measured on the dam break,
    // docs/case-format.md "Measured: dam break and hydrostatic tank"). eq. 13's term acts only
    // when the acoustic Courant number C = c dt / l0 is about 1 or less: its diagonal
    // 1/(c^2 dt^2) is 0.93 / C^2 of the Laplacian's (r_e,lap = 4 l0, lambda = 3.71 l0^2).
    if (name == "khayyer-gotoh") {
        // Khayyer & Gotoh 2009 (CMPS-HS): eq. 14 with their momentum-conserving gradient (eq. 12,
        // here `conservative`, time/pressure_gradient.hpp). As printed it stops on the dam
        // break (t = 0.060 s at l0 = 8 mm, 0.042 s at 4 mm); quasi_compressibility: true runs
        // it to 1 s at both, with the acoustic Courant number 0.5 set here (used only then).
        s.source = SourceScheme::hs;
        s.gradient = GradientScheme::conservative;
        s.relaxation = 1.0;
        s.acoustic_courant = 0.5;
        return s;
    }
    if (name == "quasi-compressible") {
        // Khayyer & Gotoh's eq. 13 alone (the original gradient); the sound speed is derived
        // from the case (sound_speed 0), and the separate artificial compressibility stays
        // off: eq. 13 carries its own diagonal. Acoustic Courant number 0.5, measured on the
        // dam break (cases/dambreak, courant 0.2): at the case's dt = 1 ms (C = 3) the run
        // stops at t = 0.071 s, with C = 2 at 0.069 s; with the walls raised to 1.5 m, C = 1
        // stops at 0.84 s (l0 = 8 mm) and 0.93 s (4 mm), and C = 0.5 runs to 1 s at both (with
        // the case's 0.6 m walls a splash droplet trips the runaway guard at 0.69 / 0.60 s).
        // Negative pressures clamped: eq. 13 carries P^k over from step to step, so a tension
        // below the free surface is not forgotten; with `keep` the hydrostatic tank stops at
        // 0.71 s, with `clamp` it runs 2 s (docs/case-format.md).
        s.source = SourceScheme::quasi_compressible;
        s.relaxation = 1.0;
        s.compressibility = 0.0;
        s.acoustic_courant = 0.5;
        s.negative_pressure = NegativePressure::clamp;
        return s;
    }
    if (name == "tanaka-masunaga") {
        // Tanaka & Masunaga 2010, eq. 18 as the reviewed paper prints it; gamma: see
        // docs/case-format.md (the reviewed paper prints no value). Their title names
        // quasi-compressibility as the stabiliser, whose form the reviewed paper does not
        // print: as printed the scheme stops on the dam break (t = 0.082 s at l0 = 8 mm, 0.048 s
        // at 4 mm); quasi_compressibility: true (eq. 13's term, our reading) runs it to 1 s (at
        // 4 mm with walls raised to 1.5 m, else a splash droplet trips the runaway guard at
        // 0.58 s), with the acoustic Courant number 0.5 set here (used only then).
        s.source = SourceScheme::tanaka_masunaga;
        s.relaxation = 1.0;
        s.gamma = 0.01;
        s.acoustic_courant = 0.5;
        return s;
    }
    if (name == "kondo-koshizuka") {
        // Kondo & Koshizuka 2011, eq. 16; beta and gamma: see docs/case-format.md (the
        // reviewed paper prints only 0 <= gamma <= beta <= 1).
        s.source = SourceScheme::kondo_koshizuka;
        s.relaxation = 1.0;
        s.kk_beta = 0.5;
        s.gamma = 0.05;
        return s;
    }
    if (name == "wc-mps") {
        // Shakibaeinia & Jin 2010, eq. 15 (gamma = 7); derived sound speed, acoustic Courant 0.2.
        // Negative pressures clamped: eq. 15 turns the PND deficit below the free surface into
        // a tension far above the hydrostatic pressure (n = 0.99 n0 gives -0.068 rho c^2 / 7), and
        // with `keep` the hydrostatic tank tears apart (docs/case-format.md, measured).
        s.source = SourceScheme::eos;
        s.relaxation = 1.0;
        s.acoustic_courant = 0.2;
        s.negative_pressure = NegativePressure::clamp;
        return s;
    }
    throw std::invalid_argument("unknown scheme preset '" + name + "'");
}

const char* to_string(KernelType v) { return v == KernelType::standard ? "standard" : "wendland"; }
const char* to_string(WallTreatment v)
{
    return v == WallTreatment::dummy_rows ? "dummy-rows" : "single-layer";
}
const char* to_string(SurfaceCriterion v)
{
    switch (v) {
    case SurfaceCriterion::pnd: return "pnd";
    case SurfaceCriterion::two_pnd: return "two-pnd";
    case SurfaceCriterion::divergence: return "divergence";
    case SurfaceCriterion::two_pnd_both: return "two-pnd-both";
    }
    return "?";
}
const char* to_string(SourceScheme v)
{
    switch (v) {
    case SourceScheme::pnd: return "pnd";
    case SourceScheme::pnd_difference: return "pnd-difference";
    case SourceScheme::hs: return "hs";
    case SourceScheme::quasi_compressible: return "quasi-compressible";
    case SourceScheme::tanaka_masunaga: return "tanaka-masunaga";
    case SourceScheme::kondo_koshizuka: return "kondo-koshizuka";
    case SourceScheme::eos: return "eos";
    }
    return "?";
}
const char* to_string(GradientScheme v)
{
    return v == GradientScheme::original ? "original" : "conservative";
}
const char* to_string(NegativePressure v)
{
    return v == NegativePressure::keep ? "keep" : "clamp";
}
const char* to_string(GradientCorrectionScope v)
{
    switch (v) {
    case GradientCorrectionScope::none: return "none";
    case GradientCorrectionScope::walls: return "walls";
    case GradientCorrectionScope::all: return "all";
    }
    return "?";
}
const char* to_string(MissingWall v)
{
    switch (v) {
    case MissingWall::none: return "none";
    case MissingWall::surface: return "surface";
    case MissingWall::all: return "all";
    }
    return "?";
}

} // namespace mpsflow
