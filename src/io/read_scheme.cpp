// Reader of `scheme`: a preset name, or {preset, component overrides}. The preset's components
// come from scheme_preset() (mps module); the overrides replace single components.
#include <initializer_list>
#include <stdexcept>
#include <string>

#include "mpsflow/core/error.hpp"
#include "reader_detail.hpp"

namespace mpsflow::io_detail
{

namespace
{

template <class E> E enum_named(const std::string& name, std::initializer_list<E> all)
{
    for (E e : all)
        if (name == to_string(e))
            return e;
    throw InternalError("io: schema choice '" + name + "' has no enum value");
}

SchemeConfig preset(const Source& src, const Value& at, const std::string& name)
{
    try {
        return scheme_preset(name);
    } catch (const std::invalid_argument& e) {
        fail(src, at, e.what());
    }
}

template <class E>
void set_choice(const MapReader& m, const char* key, E& field, std::initializer_list<E> all)
{
    if (m.has(key))
        field = enum_named(m.choice(key), all);
}

void apply_overrides(const MapReader& m, SchemeConfig& s)
{
    auto real = [&](const char* key, Real& field) {
        if (m.has(key))
            field = m.real(key);
    };
    using SS = SourceScheme;
    set_choice(m, "kernel", s.kernel, {KernelType::standard, KernelType::wendland});
    real("r_e", s.r_e);
    real("r_e_lap", s.r_e_lap);
    set_choice(m, "wall", s.wall, {WallTreatment::dummy_rows, WallTreatment::single_layer});
    if (m.has("dummy_rows"))
        s.dummy_rows = static_cast<int>(m.integer("dummy_rows"));
    set_choice(m, "surface", s.surface,
               {SurfaceCriterion::pnd, SurfaceCriterion::two_pnd, SurfaceCriterion::divergence,
                SurfaceCriterion::two_pnd_both});
    set_choice(m, "missing_wall", s.missing_wall,
               {MissingWall::none, MissingWall::surface, MissingWall::all});
    real("beta1", s.beta1);
    real("beta2", s.beta2);
    real("beta_wall", s.beta_wall);
    real("divergence_threshold", s.divergence_threshold);
    set_choice(m, "source", s.source,
               {SS::pnd, SS::pnd_difference, SS::hs, SS::quasi_compressible, SS::tanaka_masunaga,
                SS::kondo_koshizuka, SS::eos});
    real("relaxation", s.relaxation);
    real("gamma", s.gamma);
    real("gamma_limit", s.gamma_limit);
    if (m.has("gamma_walls"))
        s.gamma_walls = m.boolean("gamma_walls");
    if (m.has("gamma_surface"))
        s.gamma_surface = m.boolean("gamma_surface");
    set_choice(m, "gradient", s.gradient, {GradientScheme::original, GradientScheme::conservative});
    set_choice(m, "gradient_correction", s.gradient_correction,
               {GradientCorrectionScope::none, GradientCorrectionScope::walls,
                GradientCorrectionScope::all});
    real("gradient_correction_floor", s.gradient_correction_floor);
    real("surface_depth", s.surface_depth);
    real("xsph_eps", s.xsph_eps);
    real("xsph_speed", s.xsph_speed);
    real("compressibility", s.compressibility);
    real("collision", s.collision);
    real("collision_distance", s.collision_distance);
    real("pressure_blend", s.pressure_blend);
    set_choice(m, "negative_pressure", s.negative_pressure,
               {NegativePressure::keep, NegativePressure::clamp});
    real("clamp_floor", s.clamp_floor);
    real("sound_speed", s.sound_speed);
    real("acoustic_courant", s.acoustic_courant);
    if (m.has("quasi_compressibility"))
        s.quasi_compressibility = m.boolean("quasi_compressibility");
    real("kk_beta", s.kk_beta);
}

} // namespace

SchemeConfig read_scheme(const MapReader& top)
{
    const Source& src = top.source();
    const KeyDecl& preset_decl = *find_declared_key("scheme.preset");
    const Value v = top.value("scheme");
    if (!v.node.IsDefined())
        return preset(src, v, top.decl("scheme").default_value);
    if (v.node.IsScalar())
        return preset(src, v, to_choice(src, v, preset_decl));
    if (!v.node.IsMap())
        fail(src, v,
             "expected a preset name or a map {preset: NAME, COMPONENT: VALUE, ...}, got " +
                 describe(v.node));
    const MapReader m(src, v, "scheme");
    SchemeConfig s = preset(src, m.value("preset"), m.choice("preset"));
    apply_overrides(m, s);
    // The higher-order source (Khayyer & Gotoh eq. 14) is derived for the standard kernel only.
    if (s.source == SourceScheme::hs && s.kernel != KernelType::standard)
        m.fail(m.has("kernel") ? "kernel" : "source",
               "source 'hs' needs kernel 'standard' (eq. 14 is derived for w = r_e/r - 1)");
    // Kondo & Koshizuka's error-compensating coefficients (eq. 16): 0 <= gamma <= beta <= 1.
    if (s.source == SourceScheme::kondo_koshizuka && s.gamma > s.kk_beta)
        m.fail(m.has("gamma") ? "gamma" : (m.has("kk_beta") ? "kk_beta" : "source"),
               "source 'kondo-koshizuka' needs gamma <= kk_beta (eq. 16: 0 <= gamma <= beta <= "
               "1), got gamma " + std::to_string(s.gamma) + " and kk_beta " +
                   std::to_string(s.kk_beta));
    return s;
}

} // namespace mpsflow::io_detail
