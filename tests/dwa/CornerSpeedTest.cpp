// The corner speed cap (cornerSpeedLimit, Config::corner_speed_cap): the speed it allows ahead of a bend of the
// key-point route, and what it does to a fast UAV's flight round a corridor corner.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "TestWorlds.h"
#include "bgonav/dwa/CornerSpeed.h"
#include "bgonav/dwa/DwaController.h"

using namespace bgonav::dwa;
using bgonav::dwa::test::BoxClearance;

namespace
{
    const CornerSpeedOptions kFast{M_PI / 4.0, 1.0, 3.0, 6.0};  // T6's UAV: w_max pi/4, 1 m/s^2, reach 3 m

    /** \brief Sum of |heading change| over the flight, degrees (the thesis's total turning angle). */
    double turnDegrees(const UavState &start, const std::vector<UavState> &states)
    {
        double turn = 0.0, previous = start.heading;
        for (const UavState &s : states)
        {
            turn += std::abs(std::remainder(s.heading - previous, 2.0 * M_PI));
            previous = s.heading;
        }
        return turn * 180.0 / M_PI;
    }

    /** \brief The T6 UAV and controller (maps/t6_fusion_dynamic.yaml's limits and local: keys). */
    Config fastConfig(bool cornerCap)
    {
        Config c = makePreset("ea-dwa");
        c.max_speed = 6.0;
        c.max_yaw_rate = M_PI / 4.0;
        c.max_accel = 1.0;
        c.r1 = 5.0;
        c.reach_radius = 3.0;
        c.pass_radius = 10.0;
        c.goal_tolerance = 1.0;
        c.keypoint_safety = 2.0;
        c.corner_speed_cap = cornerCap;
        return c;
    }

    /** \brief A 10 m wide corridor east from (0, 0) to (40, 0), then north to (40, 40). */
    BoxClearance cornerCorridor()
    {
        return BoxClearance({{-20.0, -30.0, 70.0, -5.0}, {-20.0, 5.0, 35.0, 70.0}, {45.0, -5.0, 70.0, 70.0}});
    }
}  // namespace

TEST(CornerSpeed, NoCapOnAStraightRouteOrTheLastLeg)
{
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(cornerSpeedLimit({{0, 0}, {10, 0}, {50, 0}}, 1, {0, 0}, kFast), inf);
    EXPECT_EQ(cornerSpeedLimit({{0, 0}, {10, 0}, {10, 10}}, 2, {10, 5}, kFast), inf);  // on the last leg
    EXPECT_EQ(cornerSpeedLimit({}, 0, {0, 0}, kFast), inf);
}

TEST(CornerSpeed, ARightAngleAllowsTheSpeedOfAnArcThatStartsAtTheReachRadius)
{
    // 90 deg: the arc tangent to both legs that starts reach = 3 m before the corner has radius 3 m, flown at
    // w_max * 3; 13 m before the corner the UAV may go as fast as it can still brake to that over 10 m.
    const double vc = kFast.maxYawRate * 3.0;
    EXPECT_NEAR(cornerSpeedLimit({{0, 0}, {20, 0}, {20, 20}}, 1, {7, 0}, kFast), std::sqrt(vc * vc + 2.0 * 10.0),
                1e-9);
    // Within the reach radius the cap is the corner's speed itself.
    EXPECT_NEAR(cornerSpeedLimit({{0, 0}, {20, 0}, {20, 20}}, 1, {18, 0}, kFast), vc, 1e-9);
    // A gentler bend allows more: 45 deg -> w_max * 3 / tan(22.5 deg).
    EXPECT_NEAR(cornerSpeedLimit({{0, 0}, {20, 0}, {40, 20}}, 1, {18, 0}, kFast),
                kFast.maxYawRate * 3.0 / std::tan(M_PI / 8.0), 1e-9);
    // A U-turn must be taken from rest.
    EXPECT_NEAR(cornerSpeedLimit({{0, 0}, {20, 0}, {0, 0.0001}}, 1, {18, 0}, kFast), 0.0, 1e-3);
}

TEST(CornerSpeed, ABendSpreadOverCloseKeyPointsCountsByItsWholeTurn)
{
    // The B-spline rounds a right angle into several key points half a metre apart, each turning by less than
    // 30 deg: the cap is that of the whole 90 deg bend, as for the sharp corner.
    const std::vector<Eigen::Vector2d> rounded{{0, 0}, {19.5, 0}, {19.9, 0.2}, {20.0, 0.6}, {20.0, 20.0}};
    const std::vector<Eigen::Vector2d> sharp{{0, 0}, {20, 0}, {20, 20}};
    const double capRounded = cornerSpeedLimit(rounded, 1, {10, 0}, kFast);
    const double capSharp = cornerSpeedLimit(sharp, 1, {10, 0}, kFast);
    EXPECT_NEAR(capRounded, capSharp, 0.5);
    EXPECT_LT(capRounded, 6.0);
}

TEST(CornerSpeed, CornersBeyondTheBrakingDistanceDoNotBind)
{
    // From 6 m/s at 1 m/s^2 the UAV stops within 18 m: a corner 60 m down the route leaves it at full speed.
    EXPECT_GE(cornerSpeedLimit({{0, 0}, {60, 0}, {60, 20}}, 1, {0, 0}, kFast), 6.0);
}

TEST(CornerSpeed, AFastUavSlowsForACorridorCornerAndTurnsLess)
{
    const BoxClearance world = cornerCorridor();
    const UavState start{0, 0, 0, 0.0, 0.0};
    const std::vector<Eigen::Vector2d> keys{{0, 0}, {40, 0}, {40, 40}};
    // Speed where the turn begins: at the reach radius (3 m) before the corner, where the sub-goal switches.
    auto cornerSpeed = [](const std::vector<UavState> &states) {
        for (const UavState &s : states)
            if (s.x >= 37.0)
                return s.v;
        return 0.0;
    };
    DwaController capped(fastConfig(true), world);
    capped.setKeyPoints(keys);
    const auto flown = bgonav::dwa::test::simulate(capped, world, start, 600);
    ASSERT_TRUE(flown.reached);
    EXPECT_FALSE(flown.collided);
    // The arc that starts at the reach radius has radius 3 m: w_max * 3 = 2.36 m/s, plus what one control
    // period of braking cannot shed.
    EXPECT_LT(cornerSpeed(flown.states), M_PI / 4.0 * 3.0 + 0.2);
    // The route turns 90 deg; flying it takes that and the way back onto the second leg after the arc, not a
    // second corner's worth.
    const double turn = turnDegrees(start, flown.states);
    EXPECT_LT(turn, 120.0);

    // Without the cap the same controller takes the corner at speed on a wider arc and turns more.
    DwaController uncapped(fastConfig(false), world);
    uncapped.setKeyPoints(keys);
    const auto wide = bgonav::dwa::test::simulate(uncapped, world, start, 600);
    ASSERT_TRUE(wide.reached);
    EXPECT_GT(cornerSpeed(wide.states), cornerSpeed(flown.states) + 0.5);
    EXPECT_GT(turnDegrees(start, wide.states), turn);
}

TEST(CornerSpeed, AStraightCorridorIsFlownStraight)
{
    // No corner, no mover: the only turning is what the controller adds, and there is nothing to add.
    const BoxClearance world({{-20.0, -30.0, 120.0, -5.0}, {-20.0, 5.0, 120.0, 30.0}});
    const UavState start{0, 0, 0, 0.0, 0.0};
    DwaController controller(fastConfig(true), world);
    controller.setKeyPoints({{0, 0}, {30, 0}, {60, 0}, {90, 0}});
    const auto flown = bgonav::dwa::test::simulate(controller, world, start, 600);
    ASSERT_TRUE(flown.reached);
    EXPECT_FALSE(flown.collided);
    EXPECT_LT(turnDegrees(start, flown.states), 5.0);
}

TEST(CornerSpeed, GoalArcSpeedIsThatOfTheArcTurningByTheBearingWithinTheHorizon)
{
    const double inf = std::numeric_limits<double>::infinity();
    // Straight at the goal, or passing it within the goal tolerance: no cap.
    EXPECT_EQ(goalArcSpeedLimit({0, 0}, 0.0, {10, 0}, 3.0, 1.0, 0.0), inf);
    EXPECT_EQ(goalArcSpeedLimit({0, 0}, 0.0, {10, 0.9}, 3.0, 1.0, 0.0), inf);
    // 10 m away at 150 deg (beyond 90 deg the sine is taken as 1): turning by 150 deg within 3 s, the arc
    // has the radius 5 m of a half turn onto the goal at 10 * (5 pi / 6) / (2 * 3) = 4.36 m/s.
    const Eigen::Vector2d behind(10.0 * std::cos(5.0 * M_PI / 6.0), 10.0 * std::sin(5.0 * M_PI / 6.0));
    EXPECT_NEAR(goalArcSpeedLimit({0, 0}, 0.0, behind, 3.0, 1.0, 0.0), 10.0 * (5.0 * M_PI / 6.0) / 6.0, 1e-9);
    // At 30 deg that arc's speed (1.745 m/s) is below d / horizon = 3.33 m/s, at which the rollouts end short of
    // the goal: the cap is d / horizon, lower nearer the goal.
    const Eigen::Vector2d goal(10.0 * std::cos(M_PI / 6.0), 10.0 * std::sin(M_PI / 6.0));
    EXPECT_NEAR(goalArcSpeedLimit({0, 0}, 0.0, goal, 3.0, 1.0, 0.0), 10.0 / 3.0, 1e-9);
    EXPECT_NEAR(goalArcSpeedLimit({0, 0}, 0.0, goal / 2.0, 3.0, 1.0, 0.0), 5.0 / 3.0, 1e-9);
    // Straight behind the UAV the sine is taken as 1.
    EXPECT_NEAR(goalArcSpeedLimit({0, 0}, 0.0, {-10, 0.0001}, 3.0, 1.0, 0.0), M_PI * 10.0 / 6.0, 1e-3);
    // Within the reach radius the UAV is at the goal's door: no cap (it would tend to 0 there).
    EXPECT_EQ(goalArcSpeedLimit({0, 0}, 0.0, goal / 5.0, 3.0, 1.0, 2.5), inf);
}

TEST(CornerSpeed, AGoalReachedOffTheLineIsNotCircled)
{
    // A fast UAV 12 m from the goal, 35 deg off its heading, in the open: without the cap the arc Ang prefers
    // passes beside the goal and the UAV spirals in; with it, it turns in once.
    const BoxClearance world;
    const UavState start{0, 0, 0, 4.0, 0.0};
    const Eigen::Vector2d goal(12.0 * std::cos(0.61), 12.0 * std::sin(0.61));
    const std::vector<Eigen::Vector2d> keys{{0, 0}, goal};
    Config withCap = fastConfig(true);
    DwaController capped(withCap, world);
    capped.setKeyPoints(keys);
    const auto flown = bgonav::dwa::test::simulate(capped, world, start, 600);
    ASSERT_TRUE(flown.reached);
    // The arc through the goal turns by twice the bearing (70 deg); a spiral turns by more than a half turn.
    const double turn = turnDegrees(start, flown.states);
    EXPECT_LT(turn, 100.0);

    Config withoutCap = fastConfig(true);
    withoutCap.goal_arc_cap = false;
    DwaController uncapped(withoutCap, world);
    uncapped.setKeyPoints(keys);
    const auto spiral = bgonav::dwa::test::simulate(uncapped, world, start, 600);
    ASSERT_TRUE(spiral.reached);
    EXPECT_GT(turnDegrees(start, spiral.states), turn);
}
