// Hostile numbers in the simulation's sections (issue 22): step counts, distance-field sizes, camera sizes and
// mover speeds are checked against their cost when the scenario is loaded (or, for the default time limit, when a
// run knows its path), and each error names the key the user wrote and how to raise the limit.
#include <string>

#include <gtest/gtest.h>

#include "TestScenario.h"
#include "bgonav/harness/SimConfig.h"
#include "bgonav/world/Errors.h"

using namespace bgonav;
using namespace bgonav::harness;

namespace
{
    const std::string kBase = kSmallSimScenario;

    /** The InputError of loading kBase + extra: its field, and its message in `what`. */
    std::string errorField(const std::string &name, const std::string &extra, std::string *what = nullptr)
    {
        try
        {
            loadSimScenario(writeScenario(name, kBase + extra));
        }
        catch (const InputError &e)
        {
            if (what)
                *what = e.what();
            return e.field();
        }
        return "";
    }

    void expectError(const std::string &name, const std::string &extra, const std::string &field,
                     const std::string &fragment)
    {
        std::string what;
        EXPECT_EQ(errorField(name, extra, &what), field) << what;
        EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
}  // namespace

TEST(SimLimits, StepCountsBeyondTheLimitNameTheKey)
{
    // 1e-7 s steps of a run of at least 30 s: 3e8 steps, which ran for ever at 22 MB.
    expectError("dt_tiny", "sim: {dt: 1e-7}\n", "sim.dt",
                "steps >= 30 s / sim.dt = 30 / 1e-07 = 3e+08, more than the limit of 1000000 (raise it with "
                "'limits: {max_steps: N}'");
    expectError("dt_denormal", "sim: {dt: 1e-300}\n", "sim.dt", "more than the limit");
    expectError("time_huge", "sim: {time_limit: 1e18}\n", "sim.time_limit",
                "steps = sim.time_limit / sim.dt = 1e+18 / 0.1 = 1e+19");
    // The limit is the scenario's to raise.
    EXPECT_EQ(errorField("time_raised", "sim: {time_limit: 2e5}\nlimits: {max_steps: 2e6}\n"), "");
    // A huge dt reaches the controller's own check, blamed on the key the user wrote.
    expectError("dt_huge", "sim: {dt: 1e300}\n", "sim.dt", "horizon");
}

TEST(SimLimits, AFineDistanceFieldIsRefusedBeforeAllocating)
{
    // 0.0005 m on 20 m: 40000 x 40000 samples (6 GB before); 1e-9 wrapped the count and the UAV flew into a wall.
    expectError("field_fine", "sim: {clearance_resolution: 0.0005}\n", "sim.clearance_resolution",
                "the controller's distance field of 40000 x 40000 samples = 1.6e+09, more than the limit of 1e+08");
    expectError("field_wrap", "sim: {clearance_resolution: 1e-9}\n", "sim.clearance_resolution", "max_cells");
    EXPECT_EQ(errorField("field_ok", "sim: {clearance_resolution: 0.01}\n"), "");
}

TEST(SimLimits, CameraSizesMustBeWholePixelsThatFitAnInt)
{
    const std::string camera = "sensor:\n  camera: {fx: 300, fy: 300, cx: 160, cy: 120, width: ";
    expectError("cam_wide", camera + "3e9, height: 240}\n", "sensor.camera.width",
                "expected a whole number of pixels in [1, 1000000], got 3e+09");
    expectError("cam_tall", camera + "320, height: 3e9}\n", "sensor.camera.height", "got 3e+09");
    expectError("cam_frac", camera + "320.5, height: 240}\n", "sensor.camera.width", "whole number of pixels");
}

TEST(SimLimits, MoverSpeedsThatTurnManyTimesPerStepAreRefused)
{
    const std::string mover = "dynamic_obstacles:\n  - {size: [1, 1], from: [5, 12], to: [5, 16], speed: ";
    // 1e12 m/s over a 4 m segment turns 1.25e10 times in a 0.1 s step (5-6 GB before).
    expectError("mover_fast", mover + "1e12}\n", "dynamic_obstacles[0].speed", "expected at most 1e+07 m/s");
    expectError("mover_turns", mover + "1e6}\n", "dynamic_obstacles[0].speed",
                "turns per step = speed x sim.dt / (2 x segment) = 1000000 x 0.1 / (2 x 4) = 12500, more than the "
                "limit of 1000 (raise it with 'limits: {max_turns_per_step: N}'");
    expectError("mover_heading", "dynamic_obstacles:\n  - {size: [1, 1], from: [5, 12], heading: 0, speed: 1e300}\n",
                "dynamic_obstacles[0].speed", "expected at most 1e+07 m/s");
    EXPECT_EQ(errorField("mover_ok", mover + "2}\n"), "");
}
