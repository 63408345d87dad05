#include <cmath>

#include <gtest/gtest.h>

#include "bgonav/harness/MovingObstacle.h"

using bgonav::harness::MovingObstacle;

TEST(MovingObstacle, BackAndForthPositionsAtKnownTimes)
{
    MovingObstacle o;
    o.from = {0.0, 0.0};
    o.to = {4.0, 0.0};
    o.speed = 2.0;  // 2 s out, 2 s back: period 4 s
    EXPECT_DOUBLE_EQ(o.period(), 4.0);
    EXPECT_NEAR(o.centre(0.0).x(), 0.0, 1e-12);
    EXPECT_NEAR(o.centre(1.0).x(), 2.0, 1e-12);
    EXPECT_NEAR(o.centre(2.0).x(), 4.0, 1e-12);
    EXPECT_NEAR(o.centre(3.0).x(), 2.0, 1e-12);
    EXPECT_NEAR(o.centre(4.0).x(), 0.0, 1e-12);
    EXPECT_NEAR(o.centre(9.5).x(), 3.0, 1e-12);  // 9.5 = 2 periods + 1.5 s
    EXPECT_NEAR(o.velocity(1.0).x(), 2.0, 1e-12);
    EXPECT_NEAR(o.velocity(3.0).x(), -2.0, 1e-12);
    EXPECT_DOUBLE_EQ(o.centre(3.0).y(), 0.0);
}

TEST(MovingObstacle, PhaseShiftsTheCycle)
{
    MovingObstacle o;
    o.from = {0.0, 0.0};
    o.to = {0.0, 4.0};
    o.speed = 2.0;
    o.phase = 0.5;  // starts at `to`, heading back
    EXPECT_NEAR(o.centre(0.0).y(), 4.0, 1e-12);
    EXPECT_NEAR(o.centre(1.0).y(), 2.0, 1e-12);
    EXPECT_NEAR(o.velocity(0.5).y(), -2.0, 1e-12);
    o.phase = 0.25;  // half way out
    EXPECT_NEAR(o.centre(0.0).y(), 2.0, 1e-12);
    EXPECT_NEAR(o.centre(1.0).y(), 4.0, 1e-12);
}

TEST(MovingObstacle, TurningPointsSplitTheStep)
{
    MovingObstacle o;
    o.from = {0.0, 0.0};
    o.to = {1.0, 0.0};
    o.speed = 1.0;
    o.phase = 0.1;  // cycle 2 s, at t = 0 the cycle time is 0.2 s: turns at t = 0.8, 1.8, 2.8, ...
    const auto tp = o.turningPoints(0.5, 3.0);
    ASSERT_EQ(tp.size(), 3u);
    EXPECT_NEAR(tp[0], 0.8, 1e-12);
    EXPECT_NEAR(tp[1], 1.8, 1e-12);
    EXPECT_NEAR(tp[2], 2.8, 1e-12);
    EXPECT_NEAR(o.centre(0.8).x(), 1.0, 1e-12);
    EXPECT_TRUE(o.turningPoints(0.81, 1.79).empty());
}

TEST(MovingObstacle, ConstantHeadingAndStandingStill)
{
    MovingObstacle o;
    o.motion = MovingObstacle::Motion::ConstantHeading;
    o.from = {1.0, 1.0};
    o.heading = M_PI / 2;
    o.speed = 3.0;
    EXPECT_NEAR(o.centre(2.0).x(), 1.0, 1e-12);
    EXPECT_NEAR(o.centre(2.0).y(), 7.0, 1e-12);
    EXPECT_TRUE(o.turningPoints(0.0, 100.0).empty());

    MovingObstacle still;
    still.from = {2.0, 3.0};
    still.to = still.from;
    EXPECT_NEAR(still.centre(42.0).x(), 2.0, 1e-12);
    EXPECT_EQ(still.period(), 0.0);
    const auto box = still.box(0.0);
    EXPECT_DOUBLE_EQ(box.min.x(), 1.5);
    EXPECT_DOUBLE_EQ(box.max.y(), 3.5);
}
