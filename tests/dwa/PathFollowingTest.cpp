// Sub-goal approach and fallback behaviour of the ea-dwa preset (turn-feasible speed cap, look-ahead carrot,
// least-bad fallback), and that the classic dwa preset keeps none of them.
#include <cmath>

#include <gtest/gtest.h>

#include "TestWorlds.h"
#include "bgonav/dwa/Critics.h"
#include "bgonav/dwa/DwaController.h"
#include "bgonav/world/Errors.h"

using namespace bgonav::dwa;
using bgonav::dwa::test::BoxClearance;

TEST(PathFollowing, TurnSpeedCapKeepsAnOffAxisSubGoalReachable)
{
    Config c = makePreset("ea-dwa");
    setParameter(c, "goal_approach", 0.0);
    BoxClearance free;
    DwaController controller(c, free);
    // Sub-goal 4 m away, 90 deg to the left: the tightest arc through it has radius 2 m, so v <= 2 w_max.
    controller.setKeyPoints({{0, 4}, {0, 20}});
    const UavState s{0, 0, 0, 1.5, 0.0};  // horizon window v in [0.9, 2.0]
    const ControlOutput out = controller.step(s, {});
    EXPECT_NEAR(out.window.vMax, std::max(out.window.vMin, 2.0 * c.max_yaw_rate), 1e-12);
    EXPECT_LE(out.targetV, out.window.vMax + 1e-12);

    Config classic = makePreset("dwa");
    setParameter(classic, "goal_approach", 0.0);
    DwaController uncapped(classic, free);
    uncapped.setKeyPoints({{0, 4}, {0, 20}});
    const ControlOutput plain = uncapped.step(s, {});
    EXPECT_NEAR(plain.window.vMax, 1.5 + classic.max_accel * classic.dt, 1e-12);  // one-period window, no cap
}

TEST(PathFollowing, HeadingCarrotFollowsTheRouteAndStopsAtItsEnd)
{
    HeadingCritic critic(1.0, 2.0);
    CriticContext context;
    context.subGoal = {10, 0};
    context.route = {{0, 0}, {10, 0}, {10, 10}};
    critic.prepare(context);
    EXPECT_TRUE(critic.target({5, 1}).isApprox(Eigen::Vector2d(7, 0)));
    EXPECT_TRUE(critic.target({9, -1}).isApprox(Eigen::Vector2d(10, 1)));   // past the corner: on the next leg
    EXPECT_TRUE(critic.target({12, 0}).isApprox(Eigen::Vector2d(10, 2)));   // overshot: projection clamped
    context.route = {{0, 0}, {10, 0}};
    critic.prepare(context);
    EXPECT_TRUE(critic.target({9.5, 0}).isApprox(Eigen::Vector2d(10, 0)));  // never beyond the last key point

    // A rollout that overshot the corner scores better facing the next leg than turning back to the corner.
    context.route = {{0, 0}, {10, 0}, {10, 10}};
    critic.prepare(context);
    Trajectory facingNextLeg, facingCorner;
    facingNextLeg.poses = {{0, 0, 0}, {11, 1, M_PI / 2}};
    facingCorner.poses = {{0, 0, 0}, {11, 1, -3.0 * M_PI / 4}};
    EXPECT_GT(critic.scoreTrajectory(facingNextLeg), critic.scoreTrajectory(facingCorner));

    HeadingCritic classic(1.0, 0.0);
    classic.prepare(context);
    EXPECT_TRUE(classic.target({9, -1}).isApprox(Eigen::Vector2d(10, 0)));
}

TEST(PathFollowing, LeastBadFallbackSteersWhileBrakingInsteadOfFlyingStraightIn)
{
    // A wall 0.5 m ahead at 2 m/s: nothing is admissible. Classic DWA brakes with w -> 0; ea-dwa picks the
    // candidate with the latest predicted contact, which turns away, and still brakes as hard as allowed.
    BoxClearance wall({{1.0, -5.0, 1.5, 5.0}});
    const UavState s{0, 0, 0, 2.0, 0.0};

    const Config ea = makePreset("ea-dwa");
    DwaController controller(ea, wall);
    controller.setKeyPoints({{0, 0}, {10, 0}});
    const ControlOutput out = controller.step(s, {});
    EXPECT_TRUE(out.noAdmissible);
    EXPECT_EQ(out.admissible, 0u);
    EXPECT_NE(out.w, 0.0);
    EXPECT_GE(out.v, s.v - ea.effectiveBrakeDecel() * ea.dt - 1e-12);
    EXPECT_LE(out.v, s.v + 1e-12);
    ASSERT_GE(out.chosen.poses.size(), 2u);
    // Its first contact is no earlier than flying straight on.
    Trajectory straight;
    TrajectoryGenerator generator(ea, wall);
    generator.generate(s, 0.0, 0.0, {}, straight);
    EXPECT_GE(out.chosen.poses.size(), straight.poses.size());

    const Config classic = makePreset("dwa");
    DwaController braking(classic, wall);
    braking.setKeyPoints({{0, 0}, {10, 0}});
    const ControlOutput plain = braking.step(s, {});
    EXPECT_TRUE(plain.noAdmissible);
    EXPECT_DOUBLE_EQ(plain.w, 0.0);
}

TEST(PathFollowing, PresetsSetTheNewSwitchesAndTheyCanBeSetByName)
{
    const Config ea = makePreset("ea-dwa");
    EXPECT_TRUE(ea.turn_speed_cap);
    EXPECT_TRUE(ea.least_bad_fallback);
    EXPECT_GT(ea.heading_lookahead, 0.0);
    const Config classic = makePreset("dwa");
    EXPECT_FALSE(classic.turn_speed_cap);
    EXPECT_FALSE(classic.least_bad_fallback);
    EXPECT_EQ(classic.heading_lookahead, 0.0);
    EXPECT_EQ(classic.mover_uncertainty, 0.0);
    Config c = makePreset("ea-dwa");
    setParameter(c, "turn_speed_cap", "false");
    setParameter(c, "least_bad_fallback", "0");
    setParameter(c, "heading_lookahead", "3.5");
    setParameter(c, "mover_uncertainty", "0.4");
    EXPECT_FALSE(c.turn_speed_cap);
    EXPECT_FALSE(c.least_bad_fallback);
    EXPECT_DOUBLE_EQ(c.heading_lookahead, 3.5);
    EXPECT_DOUBLE_EQ(c.mover_uncertainty, 0.4);
    EXPECT_THROW(setParameter(c, "heading_lookahead", -1.0), bgonav::InputError);
}
