#pragma once
// The time loop's step near time.end. Cutting the last step to whatever time is left made it
// arbitrarily shorter than the one before (4.3e-5 s after 3.45e-4 s on the dam break at
// l0 = 0.004 m, 0.15 s), and the PPE sources scale with 1 / dt^2: the last frame's pressure was
// garbage (clamped to 0 almost everywhere on the spillway; a bed probe jumping from 21 to
// 458 Pa). Instead, within kEqualSteps steps of the end, the remaining time is split into
// equal steps no longer than the step the scheme asks for: the last steps are at least
// (kEqualSteps - 1) / kEqualSteps of it. Before that the scheme's step is taken unchanged.
#include "mpsflow/core/types.hpp"

namespace mpsflow {

/// How many steps before the end the remaining time is split equally.
constexpr Real kEqualSteps = 4;

/// The step to take at time t towards `end` when the scheme allows `dt`: dt while more than
/// kEqualSteps steps remain; then (end - t) / n with n = ceil((end - t) / dt), where a remaining
/// time within 1e-9 (relative) of a whole number of steps counts as that number, so a fixed
/// time.dt that divides the run keeps its value (the step may then exceed dt by rounding,
/// ~1e-15 relative). Requires dt > 0; returns end - t if that is <= dt.
Real step_to_end(Real dt, Real t, Real end);

} // namespace mpsflow
