#include <cmath>

#include <gtest/gtest.h>

#include "TestWorlds.h"
#include "bgonav/dwa/ApfController.h"

using namespace bgonav::dwa;
using bgonav::dwa::test::BoxClearance;

TEST(ApfController, MovesTowardsTheGoalInFreeSpace)
{
    const Config c = makePreset("apf");
    BoxClearance free;
    ApfController controller(c, free);
    controller.setKeyPoints({{0, 0}, {10, 0}});
    const test::SimResult r = test::simulate(controller, free, UavState{0, 0, 0, 0, 0}, 400);
    EXPECT_TRUE(r.reached);
    ASSERT_FALSE(r.states.empty());
    EXPECT_GT(r.states.back().x, 9.0);
}

TEST(ApfController, TurnsTowardsAGoalOnTheLeft)
{
    const Config c = makePreset("apf");
    BoxClearance free;
    ApfController controller(c, free);
    controller.setKeyPoints({{0, 0}, {0, 10}});
    const ControlOutput out = controller.step(UavState{0, 0, 0, 0.5, 0}, {});
    EXPECT_GT(out.w, 0.0);
    EXPECT_LE(std::abs(out.w), c.max_yaw_accel * c.dt + 1e-12);
}

TEST(ApfController, IsPushedAwayFromANearObstacle)
{
    const Config c = makePreset("apf");
    BoxClearance world({{1.0, -2.0, 3.0, 2.0}});  // clearance 0.5 to the disc at the origin
    ApfController controller(c, world);
    const Eigen::Vector2d f = controller.force({0, 0}, {0, 0}, {});
    EXPECT_LT(f.x(), 0.0);
    EXPECT_NEAR(f.y(), 0.0, 1e-6);
    // The same from a mover box.
    BoxClearance free;
    ApfController open(c, free);
    const Eigen::Vector2d g = open.force({0, 0}, {0, 0}, {PerceivedObstacle{{0.0, 1.5}, {0.5, 0.5}, {0, 0}}});
    EXPECT_LT(g.y(), 0.0);
    EXPECT_NEAR(g.x(), 0.0, 1e-12);
    // Outside the influence distance D0 there is no push.
    const Eigen::Vector2d none = open.force({0, 0}, {0, 0}, {PerceivedObstacle{{0.0, 10.0}, {0.5, 0.5}, {0, 0}}});
    EXPECT_DOUBLE_EQ(none.norm(), 0.0);
    // Flying along the wall with the goal ahead, the command steers away from it.
    controller.setKeyPoints({{0, -3}, {0, 10}});
    const ControlOutput out = controller.step(UavState{0, 0, M_PI / 2, 1.0, 0}, {});
    EXPECT_GT(out.w, 0.0);  // heading +y, wall at +x: turning left is away
}
