// step_to_end (driver/step_to_end.hpp): equal steps to time.end instead of a cut last step.
#include <gtest/gtest.h>

#include <cmath>

#include "mpsflow/driver/step_to_end.hpp"

using namespace mpsflow;

TEST(StepToEnd, RemainingTimeWithinOneStepIsTakenWhole)
{
    EXPECT_EQ(step_to_end(1e-3, 0.9995, 1.0), 1.0 - 0.9995);
    EXPECT_EQ(step_to_end(1e-3, 0.999, 1.0), 1.0 - 0.999);
}

TEST(StepToEnd, AWholeNumberOfStepsKeepsTheStep)
{
    // 4 s of 0.5 ms steps (the spillway's dt_max): 8000 steps of exactly dt, also with the
    // rounding of a time accumulated step by step.
    EXPECT_NEAR(step_to_end(5e-4, 0.0, 4.0), 5e-4, 1e-18);
    Real t = 0;
    for (int k = 0; k < 7000; ++k) t += 5e-4;
    EXPECT_NEAR(step_to_end(5e-4, t, 4.0), 5e-4, 1e-15);
}

TEST(StepToEnd, TheLastStepsAreEqualAndNotLonger)
{
    // 2.1 steps left: three equal steps of 0.7 dt, not 2 x dt and a 0.1 dt stub.
    const Real dt = 3.45e-4, end = 0.15;
    Real t = end - 2.1 * dt;
    int steps = 0;
    Real smallest = dt, largest = 0;
    while (t < end - 1e-12 * end) {
        const Real h = step_to_end(dt, t, end);
        smallest = std::min(smallest, h);
        largest = std::max(largest, h);
        t += h;
        ++steps;
    }
    EXPECT_EQ(steps, 3);
    EXPECT_NEAR(smallest, 0.7 * dt, 1e-12 * dt);
    EXPECT_NEAR(largest, 0.7 * dt, 1e-12 * dt);
    EXPECT_NEAR(t, end, 1e-15);
}

TEST(StepToEnd, FarFromTheEndTheStepIsTheSchemesOwn)
{
    const Real dt = 1.2345e-3;
    EXPECT_EQ(step_to_end(dt, 0.0, 1000.5 * dt), dt); // bit for bit
    EXPECT_EQ(step_to_end(dt, 0.0, 4.01 * dt), dt);
    // Within 4 steps: split; 3.5 steps left -> 4 steps of 0.875 dt.
    EXPECT_NEAR(step_to_end(dt, 0.0, 3.5 * dt), 0.875 * dt, 1e-15 * dt);
}

TEST(StepToEnd, NonPositiveStepIsRefused)
{
    EXPECT_ANY_THROW(step_to_end(0.0, 0.0, 1.0));
}
