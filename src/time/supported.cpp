#include "mpsflow/time/supported.hpp"

#include "mpsflow/core/error.hpp"

namespace mpsflow {

void require_supported(const CaseConfig& c)
{
    const SchemeConfig& s = c.scheme;
    // The literature sources (time/ppe_source_literature.hpp, time/eos_pressure.hpp) are used
    // as printed: no relaxation (hs has it as an option, 1 = as printed); gamma only where the
    // equation has it.
    const bool literature =
        s.source != SourceScheme::pnd && s.source != SourceScheme::pnd_difference;
    if (s.source == SourceScheme::hs && s.kernel != KernelType::standard)
        throw InputError(c.file, "scheme.kernel",
                         "source 'hs' needs kernel 'standard' (eq. 14 is derived for w = r_e/r - 1)");
    if (literature && s.source != SourceScheme::hs && s.relaxation != 1)
        throw InputError(c.file, "scheme.relaxation",
                         std::string("source '") + to_string(s.source) +
                             "' has no relaxation (set 1, as its preset does)");
    // eq. 13's compressibility term on the other velocity sources (quasi-compressible has it).
    if (s.quasi_compressibility && s.source != SourceScheme::hs &&
        s.source != SourceScheme::tanaka_masunaga)
        throw InputError(c.file, "scheme.quasi_compressibility",
                         std::string("adds eq. 13's term to sources 'hs' and 'tanaka-masunaga' "
                                     "only, not to '") +
                             to_string(s.source) + "'");
    // The density-invariance term is part of the pnd-difference source (time/ppe_source.hpp),
    // and the gamma of eq. 18 and eq. 16.
    if (s.gamma != 0 && s.source != SourceScheme::pnd_difference &&
        s.source != SourceScheme::tanaka_masunaga && s.source != SourceScheme::kondo_koshizuka)
        throw InputError(c.file, "scheme.gamma",
                         "gamma is used by sources 'pnd-difference', 'tanaka-masunaga' and "
                         "'kondo-koshizuka' only");
    // gamma_walls extends the pnd-difference source's density-invariance term to wall particles.
    if (s.gamma_walls && (s.source != SourceScheme::pnd_difference || s.gamma <= 0))
        throw InputError(c.file, "scheme.gamma_walls",
                         "gamma_walls applies the density-invariance term of source "
                         "'pnd-difference' to wall particles: it needs that source and gamma > 0");
    // gamma_surface false leaves fluid particles out of that same term.
    if (!s.gamma_surface && (s.source != SourceScheme::pnd_difference || s.gamma <= 0))
        throw InputError(c.file, "scheme.gamma_surface",
                         "gamma_surface false leaves the fluid particles next to the free surface "
                         "out of the density-invariance term of source 'pnd-difference': it needs "
                         "that source and gamma > 0");
}

} // namespace mpsflow
