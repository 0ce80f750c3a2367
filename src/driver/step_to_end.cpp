#include "mpsflow/driver/step_to_end.hpp"

#include <cmath>

#include "mpsflow/core/error.hpp"

namespace mpsflow {

Real step_to_end(Real dt, Real t, Real end)
{
    require(dt > 0, "step_to_end: dt must be positive");
    const Real remaining = end - t;
    if (remaining <= dt) return remaining;
    // Far from the end the step is the scheme's own, to the bit (the runs before this function
    // existed are reproduced step for step); within kEqualSteps steps of it the rest is split.
    if (remaining > kEqualSteps * dt) return dt;
    const Real steps = std::ceil(remaining / dt * (1.0 - 1e-9));
    return remaining / steps;
}

} // namespace mpsflow
