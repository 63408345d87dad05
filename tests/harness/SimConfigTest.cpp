// Scenario keys of the simulation and the errors a bad file gets.
#include <gtest/gtest.h>

#include "TestScenario.h"
#include "bgonav/harness/SimConfig.h"
#include "bgonav/world/Errors.h"

using namespace bgonav;
using namespace bgonav::harness;

namespace
{
    const std::string kBase = kSmallSimScenario;

    // The field named by the InputError thrown when loading base + extra ("" if none).
    std::string errorField(const std::string &name, const std::string &extra)
    {
        try
        {
            loadSimScenario(writeScenario(name, kBase + extra));
        }
        catch (const InputError &e)
        {
            EXPECT_FALSE(e.reason().empty());
            EXPECT_NE(std::string(e.what()).find("bgonav_harness_" + name), std::string::npos) << e.what();
            return e.field();
        }
        return "";
    }
}  // namespace

TEST(SimConfig, ReadsEveryBlock)
{
    const std::string file = writeScenario("full", kBase + R"(
dynamic_obstacles:
  - {size: [1, 2], from: [5, 2], to: [5, 6], speed: 0.5, phase: 0.3}
  - {size: [1, 1], from: [15, 3], heading: 1.57, speed: 0.2}
local: {preset: dwa, r1: 4, r2: 1.5, horizon: 2.5, v_samples: 9}
sim: {dt: 0.05, time_limit: 77, goal_tolerance: 0.4, stop_on_collision: false, randomize_phase: false}
sensor:
  range: 8
  camera: {fx: 300, fy: 300, cx: 160, cy: 120, width: 320, height: 240, noise_px: 1.5, pitch_deg: 10}
)");
    const SimScenario s = loadSimScenario(file);
    ASSERT_EQ(s.movers.size(), 2u);
    EXPECT_DOUBLE_EQ(s.movers[0].size.y(), 2.0);
    EXPECT_DOUBLE_EQ(s.movers[0].phase, 0.3);
    EXPECT_EQ(s.movers[1].motion, MovingObstacle::Motion::ConstantHeading);
    EXPECT_DOUBLE_EQ(s.sim.dt, 0.05);
    EXPECT_DOUBLE_EQ(*s.sim.timeLimit, 77.0);
    EXPECT_FALSE(s.sim.stopOnCollision);
    EXPECT_FALSE(s.sim.randomizePhase);
    EXPECT_DOUBLE_EQ(s.sensor.range, 8.0);
    ASSERT_TRUE(s.sensor.camera);
    EXPECT_EQ(s.sensor.camera->width, 320);
    EXPECT_DOUBLE_EQ(s.sensor.pixelNoise, 1.5);
    EXPECT_EQ(s.preset, "dwa");

    // uav and sim feed the controller; local keys and then --set override.
    const dwa::Config c = makeLocalConfig(s);
    EXPECT_EQ(c.preset, "dwa");
    EXPECT_DOUBLE_EQ(c.radius, 0.3);
    EXPECT_DOUBLE_EQ(c.max_speed, 1.5);
    EXPECT_DOUBLE_EQ(c.max_yaw_accel, 1.0);
    EXPECT_DOUBLE_EQ(c.dt, 0.05);
    EXPECT_DOUBLE_EQ(c.goal_tolerance, 0.4);
    EXPECT_DOUBLE_EQ(c.r1, 4.0);
    EXPECT_DOUBLE_EQ(c.horizon, 2.5);
    EXPECT_EQ(c.v_samples, 9);
    EXPECT_EQ(c.window, dwa::WindowKind::Period);
    const dwa::Config ea = makeLocalConfig(s, "ea-dwa", {parseSetting("horizon=1.5"), parseSetting("a4=0.3")});
    EXPECT_EQ(ea.preset, "ea-dwa");
    EXPECT_EQ(ea.window, dwa::WindowKind::Horizon);
    EXPECT_DOUBLE_EQ(ea.horizon, 1.5);
    EXPECT_DOUBLE_EQ(ea.angular_change_weight, 0.3);
    EXPECT_DOUBLE_EQ(ea.r1, 4.0);  // the scenario's local block still applies
}

TEST(SimConfig, BadInputNamesTheField)
{
    EXPECT_EQ(errorField("zero_size", "dynamic_obstacles: [{size: [0, 1], from: [5, 5], to: [5, 6], speed: 1}]"),
              "dynamic_obstacles[0].size");
    EXPECT_EQ(errorField("zero_seg", "dynamic_obstacles: [{size: [1, 1], from: [5, 5], to: [5, 5], speed: 1}]"),
              "dynamic_obstacles[0].to");
    EXPECT_EQ(errorField("neg_speed", "dynamic_obstacles: [{size: [1, 1], from: [5, 5], to: [5, 9], speed: -1}]"),
              "dynamic_obstacles[0].speed");
    EXPECT_EQ(errorField("phase", "dynamic_obstacles: [{size: [1, 1], from: [5, 5], to: [5, 9], speed: 1, phase: 1}]"),
              "dynamic_obstacles[0].phase");
    EXPECT_EQ(errorField("range", "sensor: {range: 0}"), "sensor.range");
    EXPECT_EQ(errorField("dt", "sim: {dt: -0.1}"), "sim.dt");
    EXPECT_EQ(errorField("unknown_sim", "sim: {dtt: 0.1}"), "sim.dtt");
    EXPECT_EQ(errorField("camera", "sensor: {range: 5, camera: {fx: 0, fy: 1, cx: 1, cy: 1, width: 2, height: 2}}"),
              "sensor.camera.fx");
    EXPECT_EQ(errorField("local_method", "local: {preset: teb}"), "local.preset");
    EXPECT_EQ(errorField("local_key", "local: {frobnicate: 3}"), "local.frobnicate");
    EXPECT_EQ(errorField("local_neg", "local: {a1: -1}"), "local.a1");
    EXPECT_EQ(errorField("local_dt", "local: {dt: 0.2}"), "local.dt");
    // The start disc (1, 1) r 0.3 against the box swept along a mover's segment, whatever its phase.
    EXPECT_EQ(errorField("track_ok", "dynamic_obstacles: [{size: [2.4, 1], from: [4, 1], to: [4, 6], speed: 1}]"), "");
    // x span 1.2..6.8 covers the disc's x, y span 2.5..6.5 does not reach 1.3: clear.
    EXPECT_EQ(errorField("track_y", "dynamic_obstacles: [{size: [5.6, 1], from: [4, 3], to: [4, 6], speed: 1}]"), "");
    // Same box, segment down to y = 1.5: y span 1.0..6.5, the swept box overlaps the disc.
    EXPECT_EQ(errorField("track_hit", "dynamic_obstacles: [{size: [5.6, 1], from: [4, 6], to: [4, 1.5], speed: 1}]"),
              "dynamic_obstacles[0]");
}

TEST(SimConfig, AThreeDimensionalScenarioIsRefusedNamingTheBounds)
{
    const std::string file =
        writeScenario("three_d", "bounds: [0, 0, 0, 10, 10, 10]\nstart: [1, 1, 1]\ngoal: [9, 9, 9]\n");
    try
    {
        loadSimScenario(file);
        ADD_FAILURE() << "a 3D scenario was accepted for the planar simulation";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.file(), file);
        EXPECT_EQ(e.field(), "bounds");
        EXPECT_NE(std::string(e.what()).find("flies in the plane"), std::string::npos) << e.what();
    }
}

TEST(SimConfig, SetOverridesAreCheckedToo)
{
    const SimScenario s = loadSimScenario(writeScenario("set", kBase));
    EXPECT_THROW(makeLocalConfig(s, "nonsense"), InputError);
    try
    {
        makeLocalConfig(s, "", {parseSetting("horizon=-2")});
        FAIL() << "negative horizon accepted";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.field(), "--set.horizon");
    }
    EXPECT_THROW(parseSetting("novalue"), InputError);
    EXPECT_THROW(parseSetting("=3"), InputError);
}

TEST(SimConfig, NegativeUavLimitIsRejected)
{
    const std::string file = writeScenario("neg_uav", R"(
bounds: [0, 0, 20, 20]
start: [1, 1]
goal: [18, 18]
uav: {radius: 0.3, max_speed: -1}
)");
    try
    {
        loadSimScenario(file);
        FAIL() << "accepted";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.field(), "uav.max_speed");
    }
}
