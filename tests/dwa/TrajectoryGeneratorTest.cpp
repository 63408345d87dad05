#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "TestWorlds.h"
#include "bgonav/dwa/Config.h"
#include "bgonav/dwa/TrajectoryGenerator.h"

using namespace bgonav::dwa;
using bgonav::dwa::test::BoxClearance;

TEST(TrajectoryGenerator, RolloutCoversTheHorizonInSubSteps)
{
    const Config c = makePreset("ea-dwa");
    BoxClearance free;
    TrajectoryGenerator gen(c, free);
    Trajectory t;
    ASSERT_TRUE(gen.generate(UavState{0, 0, 0, 1.0, 0}, 1.0, 0.0, {}, t));
    ASSERT_EQ(t.poses.size(), 31u);  // 3 s / 0.1 s + the start pose
    EXPECT_NEAR(t.poses.back().x, 3.0, 1e-9);
    EXPECT_NEAR(t.poses.back().y, 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(t.timeStep, 0.1);
}

TEST(TrajectoryGenerator, UnicycleArcMatchesTheExplicitEulerModel)
{
    const Config c = makePreset("ea-dwa");
    BoxClearance free;
    TrajectoryGenerator gen(c, free);
    Trajectory t;
    ASSERT_TRUE(gen.generate(UavState{1, 2, 0.3, 1.0, 0.2}, 1.0, 0.2, {}, t));
    double x = 1, y = 2, th = 0.3;
    for (int k = 1; k <= 30; ++k)
    {
        x += std::cos(th) * 0.1;
        y += std::sin(th) * 0.1;
        th += 0.2 * 0.1;
        EXPECT_NEAR(t.poses[k].x, x, 1e-9);
        EXPECT_NEAR(t.poses[k].y, y, 1e-9);
        EXPECT_NEAR(t.poses[k].heading, th, 1e-12);
    }
}

TEST(TrajectoryGenerator, RolloutNeverExceedsSpeedOrAccelerationLimits)
{
    Config c = makePreset("ea-dwa");
    BoxClearance free;
    TrajectoryGenerator gen(c, free);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> uv(-1.0, 3.0), uw(-1.0, 1.0);
    Trajectory t;
    for (int trial = 0; trial < 200; ++trial)
    {
        const UavState s{0, 0, 0, std::clamp(uv(rng), 0.0, 2.0), std::clamp(uw(rng), -0.349, 0.349)};
        ASSERT_TRUE(gen.generate(s, uv(rng), uw(rng), {}, t));
        double prevV = s.v, prevW = s.w;
        for (std::size_t k = 1; k < t.poses.size(); ++k)
        {
            const double v = std::hypot(t.poses[k].x - t.poses[k - 1].x, t.poses[k].y - t.poses[k - 1].y) / 0.1;
            const double w = (t.poses[k].heading - t.poses[k - 1].heading) / 0.1;
            EXPECT_LE(v, c.max_speed + 1e-9);
            EXPECT_LE(std::abs(w), c.max_yaw_rate + 1e-9);
            EXPECT_LE(std::abs(v - prevV), c.max_accel * 0.1 + 1e-9);
            EXPECT_LE(std::abs(w - prevW), c.max_yaw_accel * 0.1 + 1e-9);
            prevV = v;
            prevW = w;
        }
    }
}

TEST(TrajectoryGenerator, StaticCollisionWithinTheHorizonIsReported)
{
    Config c = makePreset("ea-dwa");  // radius 0.5
    setParameter(c, "safe_stop", 0.0);
    setParameter(c, "collision_margin", 0.0);
    BoxClearance wall({{2.7, -1.0, 3.0, 1.0}});
    TrajectoryGenerator gen(c, wall);
    Trajectory t;
    EXPECT_FALSE(gen.generate(UavState{0, 0, 0, 1.0, 0}, 1.0, 0.0, {}, t));  // front reaches 2.7 at t = 2.2 s
    EXPECT_TRUE(gen.generate(UavState{0, 0, 0, 1.0, 0}, 0.0, 0.0, {}, t));   // braking at 0.2 m/s^2 stops short: x = 2.07
}

TEST(TrajectoryGenerator, MoverOnACollisionCourseIsPredictedWithConstantVelocity)
{
    Config c = makePreset("ea-dwa");
    c.mover_prediction = MoverPrediction::ConstantVelocity;
    c.safe_stop_movers = false;
    BoxClearance free;
    TrajectoryGenerator gen(c, free);
    Trajectory t;
    // Mover 0.5 m half-size at (6, 0) closing at 2 m/s: meets the UAV flying at 1 m/s near t = 1.7 s.
    const PerceivedObstacle headOn{{6.0, 0.0}, {0.5, 0.5}, {-2.0, 0.0}};
    EXPECT_FALSE(gen.generate(UavState{0, 0, 0, 1.0, 0}, 1.0, 0.0, {headOn}, t));
    // The same mover moving away is no threat although it is on the line.
    const PerceivedObstacle away{{6.0, 0.0}, {0.5, 0.5}, {2.0, 0.0}};
    EXPECT_TRUE(gen.generate(UavState{0, 0, 0, 1.0, 0}, 1.0, 0.0, {away}, t));
    EXPECT_NEAR(t.minClearance, std::min(3.0, 6.0 - 0.5 - 0.5), 1e-9);  // closest at t = 0 ... capped by r1
    // A mover that may reverse (the ea-dwa default's view of an unlearnt track) is a threat either way.
    c.mover_prediction = MoverPrediction::Reversible;
    TrajectoryGenerator cautious(c, free);
    EXPECT_FALSE(cautious.generate(UavState{0, 0, 0, 1.0, 0}, 1.0, 0.0, {away}, t));
}

TEST(TrajectoryGenerator, SkippedClearanceQueriesKeepTheCappedMinimumExact)
{
    const Config c = makePreset("ea-dwa");  // cap = r1 = 3
    BoxClearance world({{4.0, -0.5, 5.0, 0.5}, {1.0, 3.0, 2.0, 9.0}, {-6.0, -6.0, -5.0, 6.0}});
    TrajectoryGenerator gen(c, world);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> uv(0.0, 2.0), uw(-0.349, 0.349), uh(-M_PI, M_PI);
    Trajectory t;
    int admissible = 0;
    for (int trial = 0; trial < 300; ++trial)
    {
        const UavState s{0, 0, uh(rng), uv(rng), 0.0};
        if (!gen.generate(s, uv(rng), uw(rng), {}, t))
            continue;
        ++admissible;
        double expected = 3.0;
        for (std::size_t k = 1; k < t.poses.size(); ++k)
            expected = std::min(expected, test::discToRects(world, t.poses[k].x, t.poses[k].y, 0.5));
        EXPECT_NEAR(t.minClearance, expected, 1e-12);
    }
    EXPECT_GT(admissible, 50);
}

TEST(TrajectoryGenerator, CollisionMarginWidensTheStaticCheck)
{
    Config c = makePreset("ea-dwa");
    setParameter(c, "safe_stop", 0.0);
    setParameter(c, "collision_margin", 0.0);
    BoxClearance wall({{-5.0, 0.8, 5.0, 1.0}});  // 0.3 m beside the disc, parallel to the flight
    Trajectory t;
    EXPECT_TRUE(TrajectoryGenerator(c, wall).generate(UavState{0, 0, 0, 1.0, 0}, 1.0, 0.0, {}, t));
    EXPECT_NEAR(t.minClearance, 0.3, 1e-12);
    setParameter(c, "collision_margin", 0.35);
    EXPECT_FALSE(TrajectoryGenerator(c, wall).generate(UavState{0, 0, 0, 1.0, 0}, 1.0, 0.0, {}, t));
}

TEST(TrajectoryGenerator, SafeStopRejectsRolloutsThatCannotBrakeBeforeAWallBeyondTheHorizon)
{
    Config c = makePreset("ea-dwa");  // 2 m/s needs 10 m to stop at 0.2 m/s^2
    BoxClearance wall({{9.0, -5.0, 10.0, 5.0}});
    Trajectory t;
    // Full speed for 3 s ends at x = 6 (front 6.5 < 9): inside the horizon there is no collision ...
    setParameter(c, "safe_stop", 0.0);
    EXPECT_TRUE(TrajectoryGenerator(c, wall).generate(UavState{0, 0, 0, 2.0, 0}, 2.0, 0.0, {}, t));
    // ... but the UAV could not stop before the wall afterwards.
    setParameter(c, "safe_stop", 1.0);
    TrajectoryGenerator gen(c, wall);
    EXPECT_FALSE(gen.generate(UavState{0, 0, 0, 2.0, 0}, 2.0, 0.0, {}, t));
    EXPECT_FALSE(gen.canStopFrom(0, 0, 0, 2.0, 0));      // 10 m straight ahead: front at 10.5
    EXPECT_TRUE(gen.canStopFrom(0, 0, 0, 1.0, 0));       // 2.5 m
    EXPECT_TRUE(gen.canStopFrom(0, 0, M_PI, 2.0, 0));    // braking away from the wall
}

// A UAV already inside the collision margin of a wall (0.05 m from it, margin 0.1 m): with static_escape it may
// turn on the spot and fly away from the wall, never nearer; without, every rollout from there is rejected.
TEST(TrajectoryGenerator, InsideTheMarginOnlyTurningAndMovingAwayAreAdmissible)
{
    Config c = makePreset("ea-dwa");
    c.radius = 0.25;
    BoxClearance wall({{0.3, -5.0, 1.0, 5.0}});
    const UavState facingWall{0, 0, 0.0, 0.0, 0.0};
    const UavState facingAway{0, 0, M_PI, 0.0, 0.0};
    Trajectory t;
    {
        TrajectoryGenerator gen(c, wall);
        EXPECT_TRUE(gen.generate(facingWall, 0.0, c.max_yaw_rate, {}, t));  // turning on the spot
        EXPECT_TRUE(gen.generate(facingAway, 0.5, 0.0, {}, t));             // away from the wall
        EXPECT_FALSE(gen.generate(facingWall, 0.5, 0.0, {}, t));            // into it
    }
    c.static_escape = false;
    TrajectoryGenerator strict(c, wall);
    EXPECT_FALSE(strict.generate(facingWall, 0.0, c.max_yaw_rate, {}, t));
    EXPECT_FALSE(strict.generate(facingAway, 0.5, 0.0, {}, t));
}
