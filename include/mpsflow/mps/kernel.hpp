#pragma once
// MPS weight functions (METHOD.md eq. 6a, 6b). Both are zero for r >= r_e (and for a NaN r).
//   standard:  w(r) = r_e / r - 1            (singular at r -> 0: guarded, see below)
//   wendland:  w(r) = 7/(pi r_e^2) (1 + 4 r/r_e) (1 - r/r_e)^4   (2-D C2, integral over the
//              plane = 1, so its PND has units 1/m^2; n0 comes from the same kernel)
// Coincident particles: the standard kernel is evaluated at max(r, kMinDistanceFraction * r_e),
// which bounds w by 1/kMinDistanceFraction - 1 (= 99).
// r is a distance (r >= 0); r_e > 0.
#include <algorithm>
#include <numbers>

#include "mpsflow/core/types.hpp"
#include "mpsflow/mps/scheme.hpp"

namespace mpsflow {

constexpr Real kMinDistanceFraction = 0.01;

/// w(r) for the kernel `type` with radius r_e.
Real kernel_weight(KernelType type, Real r, Real r_e);

// Both are evaluated unconditionally and then selected, so that loops over them vectorise
// (a division under a branch is not speculated by the compiler); the selected values are the
// same as with the branch.

/// The standard kernel (eq. 6a) with the coincident-particle guard. Inline for hot loops.
inline Real standard_weight(Real r, Real r_e)
{
    const Real w = r_e / std::max(r, kMinDistanceFraction * r_e) - 1.0;
    return r < r_e ? w : 0.0;
}

/// The 2-D Wendland C2 kernel (eq. 6b). Inline for hot loops.
inline Real wendland_weight(Real r, Real r_e)
{
    const Real q = std::max(r, Real(0)) / r_e;
    const Real a = 1.0 - q;
    const Real a2 = a * a;
    const Real w = 7.0 / (std::numbers::pi * r_e * r_e) * (1.0 + 4.0 * q) * (a2 * a2);
    return r < r_e ? w : 0.0;
}

} // namespace mpsflow
