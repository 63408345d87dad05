#include <cmath>

#include <gtest/gtest.h>

#include "TestWorlds.h"
#include "bgonav/dwa/DwaController.h"
#include "bgonav/dwa/Geometry2D.h"

using namespace bgonav::dwa;
using bgonav::dwa::test::BoxClearance;

namespace
{
    void expectCommandWithinLimits(const Config &c, const UavState &s, const ControlOutput &out)
    {
        EXPECT_GE(out.v, 0.0);
        EXPECT_LE(out.v, c.max_speed + 1e-12);
        EXPECT_LE(std::abs(out.w), c.max_yaw_rate + 1e-12);
        EXPECT_LE(std::abs(out.v - s.v), std::max(c.max_accel, c.effectiveBrakeDecel()) * c.dt + 1e-12);
        EXPECT_LE(std::abs(out.w - s.w), c.max_yaw_accel * c.dt + 1e-12);
    }
}  // namespace

TEST(DwaController, TurnsTowardsASubGoalOnTheLeft)
{
    const Config c = makePreset("dwa");
    BoxClearance free;
    DwaController controller(c, free);
    controller.setKeyPoints({{0, 0}, {0, 10}});
    const UavState s{0, 0, 0, 1.0, 0.0};
    const ControlOutput out = controller.step(s, {});
    EXPECT_GT(out.w, 0.0);
    EXPECT_EQ(out.subGoalIndex, 1u);  // the first key point (the start) is within reach
    EXPECT_EQ(out.admissible, out.candidates);
    expectCommandWithinLimits(c, s, out);
}

TEST(DwaController, DiscardsRolloutsThatHitAMoverOnACollisionCourse)
{
    Config c = makePreset("ea-dwa");
    setParameter(c, "danger_ranges", 0.0);  // only the rollout check protects
    setParameter(c, "mover_prediction", "constant_velocity");
    setParameter(c, "safe_stop_movers", 0.0);
    BoxClearance free;
    DwaController controller(c, free);
    controller.setKeyPoints({{0, 0}, {20, 0}});
    const UavState s{0, 0, 0, 1.0, 0.0};
    const PerceivedObstacle mover{{6.0, 0.0}, {0.5, 0.5}, {-1.0, 0.0}};
    const ControlOutput out = controller.step(s, {mover});
    EXPECT_LT(out.admissible, out.candidates);
    EXPECT_GT(out.admissible, 0u);
    ASSERT_FALSE(out.chosen.poses.empty());
    for (std::size_t k = 1; k < out.chosen.poses.size(); ++k)
        EXPECT_GT(test::discToMoverBox(out.chosen.poses[k].x, out.chosen.poses[k].y, c.radius, mover,
                                       k * out.chosen.timeStep),
                  0.0)
            << "pose " << k;
}

TEST(DwaController, BrakesWhenNoRolloutIsAdmissible)
{
    Config c = makePreset("dwa");
    BoxClearance wall({{1.0, -5.0, 1.5, 5.0}});  // 0.5 m ahead of the disc, at 2 m/s
    DwaController controller(c, wall);
    controller.setKeyPoints({{0, 0}, {10, 0}});
    const UavState s{0, 0, 0, 2.0, 0.0};
    const ControlOutput out = controller.step(s, {});
    EXPECT_EQ(out.admissible, 0u);
    EXPECT_TRUE(out.noAdmissible);
    EXPECT_NEAR(out.v, 2.0 - c.max_accel * c.dt, 1e-12);
}

TEST(DwaController, ControllableZoneCapsTheWindowAtHalfTheSpeed)
{
    const Config c = makePreset("ea-dwa");
    BoxClearance free;
    DwaController controller(c, free);
    controller.setKeyPoints({{0, 0}, {20, 0}});
    const UavState s{0, 0, 0, 1.6, 0.0};  // horizon window v in [1.0, 2.0]
    // Mover abeam at surface distance 2.5 (between r2 = 2 and r1 = 3), moving away.
    const PerceivedObstacle mover{{0.0, 3.5}, {0.5, 0.5}, {0.0, 1.0}};
    const ControlOutput out = controller.step(s, {mover});
    EXPECT_EQ(out.zone, DangerZone::Controllable);
    EXPECT_NEAR(out.nearestMoverDistance, 2.5, 1e-12);
    EXPECT_DOUBLE_EQ(out.window.vMax, 0.5 * c.max_speed);
    EXPECT_DOUBLE_EQ(out.window.vMin, 1.0);
    EXPECT_LE(out.targetV, 0.5 * c.max_speed + 1e-12);
    EXPECT_LT(out.v, s.v);
    expectCommandWithinLimits(c, s, out);
}

TEST(DwaController, ExtremeZoneStopsAndRetargetsTheNextKeyPoint)
{
    Config c = makePreset("ea-dwa");
    // The governor's rule alone: a receding mover trusted to keep its course.
    c.mover_prediction = MoverPrediction::ConstantVelocity;
    c.safe_stop_movers = false;
    BoxClearance free;
    DwaController controller(c, free);
    controller.setKeyPoints({{0, 0}, {6, 0}, {6, 6}, {12, 6}});
    const UavState s{0, 0, 0, 1.0, 0.0};
    const PerceivedObstacle mover{{3.0, 0.0}, {0.5, 0.5}, {1.2, 0.0}};  // d = 1.5 <= r2, moving away
    ControlOutput out = controller.step(s, {mover});
    EXPECT_EQ(out.zone, DangerZone::Extreme);
    EXPECT_TRUE(out.stopped);
    EXPECT_FALSE(out.evasive);
    EXPECT_TRUE(out.replanned);
    EXPECT_EQ(out.subGoalIndex, 2u);
    EXPECT_DOUBLE_EQ(out.v, 1.0 - c.max_accel * c.dt);
    EXPECT_DOUBLE_EQ(out.window.vMax, 0.0);
    // Still in the zone next step: no second skip.
    out = controller.step(UavState{0.1, 0, 0, out.v, out.w}, {mover});
    EXPECT_TRUE(out.stopped);
    EXPECT_FALSE(out.replanned);
    EXPECT_EQ(out.subGoalIndex, 2u);
}

TEST(DwaController, ReplanKeepsTheSubGoalWhenTheWayToTheNextIsBlocked)
{
    const Config c = makePreset("ea-dwa");
    BoxClearance world({{2.0, 2.0, 4.0, 4.0}});  // between the UAV and (6, 6)
    DwaController controller(c, world);
    controller.setKeyPoints({{0, 0}, {6, 0}, {6, 6}});
    const PerceivedObstacle mover{{3.0, -0.2}, {0.5, 0.5}, {1.5, 0.0}};  // receding: stop, not evade
    const ControlOutput out = controller.step(UavState{0, 0, 0, 1.0, 0.0}, {mover});
    EXPECT_TRUE(out.stopped);
    EXPECT_FALSE(out.replanned);
    EXPECT_EQ(out.subGoalIndex, 1u);
}

TEST(DwaController, SameInputsGiveTheSameOutput)
{
    const Config c = makePreset("ea-dwa");
    BoxClearance world({{3.0, -1.0, 4.0, 0.5}});
    DwaController a(c, world), b(c, world);
    a.setKeyPoints({{0, 0}, {8, 1}});
    b.setKeyPoints({{0, 0}, {8, 1}});
    const std::vector<PerceivedObstacle> movers{{{5.0, 4.0}, {0.5, 0.5}, {0.0, -1.0}}};
    for (int i = 0; i < 3; ++i)
    {
        const UavState s{0.1 * i, 0.0, 0.05 * i, 0.8, 0.01};
        const ControlOutput oa = a.step(s, movers), ob = b.step(s, movers);
        EXPECT_EQ(oa.v, ob.v);
        EXPECT_EQ(oa.w, ob.w);
        EXPECT_EQ(oa.score, ob.score);
        ASSERT_EQ(oa.chosen.poses.size(), ob.chosen.poses.size());
        EXPECT_EQ(oa.chosen.poses.back().x, ob.chosen.poses.back().x);
    }
}

TEST(DwaController, ClassicDwaReachesTheGoalAroundAWallWithoutCollision)
{
    const Config c = makePreset("dwa");
    BoxClearance world({{4.0, -3.0, 5.0, 1.0}});
    DwaController controller(c, world);
    controller.setKeyPoints({{0, 0}, {3, 3}, {10, 0}});
    const test::SimResult r = test::simulate(controller, world, UavState{0, 0, 0, 0, 0}, 600);
    EXPECT_TRUE(r.reached);
    EXPECT_FALSE(r.collided);
}

TEST(DwaController, EaDwaReachesTheT4GoalInFreeSpace)
{
    const Config c = makePreset("ea-dwa");
    BoxClearance free;
    DwaController controller(c, free);
    controller.setKeyPoints({{0, 0}, {10, 8}});
    const test::SimResult r = test::simulate(controller, free, UavState{0, 0, 0, 0, 0}, 600);
    EXPECT_TRUE(r.reached);
    EXPECT_FALSE(r.collided);
}

TEST(DwaController, EaDwaAvoidsACrossingMover)
{
    const Config c = makePreset("ea-dwa");
    BoxClearance free;
    DwaController controller(c, free);
    controller.setKeyPoints({{0, 0}, {10, 8}});
    // Crosses the straight line around (5, 4).
    const std::vector<PerceivedObstacle> movers{{{5.0, -2.0}, {0.5, 0.5}, {0.0, 0.6}}};
    const test::SimResult r = test::simulate(controller, free, UavState{0, 0, 0.67, 0, 0}, 900, movers);
    EXPECT_FALSE(r.collided);
    EXPECT_TRUE(r.reached);
}

TEST(DwaController, GoalApproachCapsTheSpeedSoTheUavCanStopAtTheGoal)
{
    Config c = makePreset("ea-dwa");
    BoxClearance free;
    DwaController controller(c, free);
    controller.setKeyPoints({{0, 0}, {2.5, 0}});
    // 2.5 m - 0 from the goal: sqrt(2 * 0.2 * 2.5) = 1.0 m/s.
    ControlOutput out = controller.step(UavState{0, 0, 0, 1.0, 0.0}, {});
    EXPECT_NEAR(out.window.vMax, 1.0, 1e-12);
    setParameter(c, "goal_approach", 0.0);
    DwaController uncapped(c, free);
    uncapped.setKeyPoints({{0, 0}, {2.5, 0}});
    out = uncapped.step(UavState{0, 0, 0, 1.0, 0.0}, {});
    EXPECT_NEAR(out.window.vMax, 1.6, 1e-12);
}

TEST(DwaController, LiteralStartReferenceAngTermKeepsTheUavFromTurning)
{
    // Documents why line_of_sight is the default: with a4 > a1 and Ang against the rollout's start
    // heading, every turn toward an off-axis sub-goal scores lower than flying straight.
    Config c = makePreset("ea-dwa");
    setParameter(c, "angular_change_reference", std::string("start"));
    BoxClearance free;
    DwaController literal(c, free);
    literal.setKeyPoints({{0, 0}, {10, 8}});
    EXPECT_DOUBLE_EQ(literal.step(UavState{0, 0, 0, 1.0, 0.0}, {}).targetW, 0.0);
    DwaController defaults(makePreset("ea-dwa"), free);
    defaults.setKeyPoints({{0, 0}, {10, 8}});
    EXPECT_GT(defaults.step(UavState{0, 0, 0, 1.0, 0.0}, {}).targetW, 0.0);
}

TEST(DwaController, EveryCommandRespectsTheLimitsInAClosedLoop)
{
    const Config c = makePreset("ea-dwa");
    BoxClearance world({{4.0, 2.0, 6.0, 4.0}});
    DwaController controller(c, world);
    controller.setKeyPoints({{0, 0}, {10, 8}});
    const std::vector<PerceivedObstacle> movers{{{8.0, 2.0}, {0.5, 0.5}, {-0.3, 0.2}}};
    UavState s{0, 0, 0, 0, 0};
    for (int k = 0; k < 150; ++k)
    {
        const ControlOutput out = controller.step(s, movers);
        expectCommandWithinLimits(c, s, out);
        s.x += out.v * std::cos(s.heading) * c.dt;
        s.y += out.v * std::sin(s.heading) * c.dt;
        s.heading += out.w * c.dt;
        s.v = out.v;
        s.w = out.w;
    }
}

TEST(DwaController, ExtremeZoneEvadesAMoverClosingIn)
{
    const Config c = makePreset("ea-dwa");
    BoxClearance free;
    DwaController controller(c, free);
    controller.setKeyPoints({{0, 0}, {20, 0}});
    const UavState s{0, 0, 0, 1.0, 0.0};
    // Coming from the left side at 1 m/s, d = 1.5 <= r2.
    const PerceivedObstacle mover{{0.0, 2.5}, {0.5, 0.5}, {0.0, -1.0}};
    ControlOutput out = controller.step(s, {mover});
    EXPECT_EQ(out.zone, DangerZone::Extreme);
    EXPECT_TRUE(out.evasive);
    EXPECT_FALSE(out.stopped);
    EXPECT_GT(out.window.vMax, 0.0);
    ASSERT_GT(out.admissible, 0u);
    for (std::size_t k = 1; k < out.chosen.poses.size(); ++k)
        EXPECT_GT(test::discToMoverBox(out.chosen.poses[k].x, out.chosen.poses[k].y, c.radius, mover, k * 0.1), 0.0);
    // With evasion switched off the rule is the thesis's literal stop.
    Config literal = c;
    setParameter(literal, "evade_closing", 0.0);
    DwaController stopper(literal, free);
    stopper.setKeyPoints({{0, 0}, {20, 0}});
    out = stopper.step(s, {mover});
    EXPECT_NE(out.stopped, out.evasive);  // stops, unless stopping itself is predicted to be hit
    if (out.stopped)
    {
        EXPECT_DOUBLE_EQ(out.window.vMax, 0.0);
    }
}

namespace
{
    /** T6's UAV (6 m/s, pi/4 rad/s, 1 m/s^2) in a 14 m wide north-south corridor, flying south at 5.5 m/s
        with its sub-goal 20 m north, behind it: T6 after a dodge. */
    Config t6Uav()
    {
        Config c = makePreset("ea-dwa");
        setParameter(c, "max_speed", 6.0);
        setParameter(c, "max_yaw_rate", M_PI / 4.0);
        setParameter(c, "max_accel", 1.0);
        return c;
    }
    const BoxClearance kCorridor({{-10.0, -200.0, 0.0, 200.0}, {14.0, -200.0, 24.0, 200.0}});
}  // namespace

TEST(DwaController, TurnSpeedCapFitsAUTurnIntoTheRoomAroundTheUav)
{
    const Config c = t6Uav();
    DwaController controller(c, kCorridor);
    controller.setKeyPoints({{7.0, -1.0}, {7.0, 20.0}});
    const UavState s{7.0, 0.0, -M_PI / 2.0, 1.0, 0.0};
    const ControlOutput out = controller.step(s, {});
    // Room 7 - 0.5 - 0.1 = 6.4 m: a circle of radius 6.4 / 3 m, flown at pi/4 * 6.4 / 3 = 1.68 m/s.
    EXPECT_NEAR(out.window.vMax, M_PI / 4.0 * 6.4 / 3.0, 1e-9);
    // The same state in the open: only the half turn to the sub-goal 20 m away caps, at pi/4 * 10 m/s.
    BoxClearance open;
    DwaController unbounded(c, open);
    unbounded.setKeyPoints({{7.0, -1.0}, {7.0, 20.0}});
    EXPECT_NEAR(unbounded.step(s, {}).window.vMax, 1.0 + c.max_accel * c.horizon, 1e-9);
}

TEST(DwaController, TurnsBackInsideACorridorInsteadOfFlyingOnAway)
{
    const Config c = t6Uav();
    DwaController controller(c, kCorridor);
    controller.setKeyPoints({{7.0, -1.0}, {7.0, 20.0}});
    const test::SimResult r = test::simulate(controller, kCorridor, UavState{7.0, 0.0, -M_PI / 2.0, 5.5, 0.0}, 600);
    EXPECT_TRUE(r.reached);
    EXPECT_FALSE(r.collided);
    double southmost = 0.0;
    for (const UavState &s : r.states)
        southmost = std::min(southmost, s.y);
    // Braking alone from 5.5 m/s takes 15 m; turning in a 14 m corridor at that speed is not admissible.
    EXPECT_GT(southmost, -25.0);
}

namespace
{
    /** Total |yaw change| on T6's last leg until the goal is reached, in the open: from where seed 1 was 13.4 m
        from the goal at 4.2 m/s, 27 deg right of the bearing to it (where its rollouts begin to reach the goal). */
    double turningOnTheWayIntoTheGoal(bool arrivalHeading)
    {
        Config c = t6Uav();
        setParameter(c, "goal_tolerance", 1.0);
        setParameter(c, "arrival_heading", arrivalHeading ? 1.0 : 0.0);
        setParameter(c, "goal_arc_cap", 0.0);  // arrival_heading alone; the cap is tested in CornerSpeedTest
        BoxClearance open;
        DwaController controller(c, open);
        controller.setKeyPoints({{56.24, 78.09}, {50.0, 90.0}});
        const test::SimResult r =
            test::simulate(controller, open, UavState{56.24, 78.09, 91.0 * M_PI / 180.0, 4.2, 0.0}, 400);
        EXPECT_TRUE(r.reached);
        double turning = 0.0;
        for (std::size_t i = 1; i < r.states.size(); ++i)
            turning += std::abs(wrapAngle(r.states[i].heading - r.states[i - 1].heading));
        return turning * 180.0 / M_PI;
    }
}  // namespace

TEST(DwaController, FliesIntoTheGoalInsteadOfCirclingIt)
{
    // Without arrival_heading the rollouts that pass through the goal end beyond it, facing away, and score
    // worst on Heading: the UAV curves in and goes round the goal before it gets within tolerance.
    const double circling = turningOnTheWayIntoTheGoal(false);
    const double arriving = turningOnTheWayIntoTheGoal(true);
    EXPECT_GT(circling, 120.0);
    // Turning onto the arc through the goal takes twice the 27 deg bearing error.
    EXPECT_LT(arriving, 60.0) << "circling: " << circling;
}

namespace
{
    /** EA-DWA at (0, 0) with v = 1, sub-goal (10, 0), a 1 x 6 m mover 2.5 m ahead (within r1 = 3 m, outside
        r2 = 2 m) closing in at 0.5 m/s. */
    ControlOutput stepBesideAClosingMover(double heading, bool yield)
    {
        Config c = makePreset("ea-dwa");
        setParameter(c, "yield_to_movers", yield ? 1.0 : 0.0);
        BoxClearance free;
        DwaController controller(c, free);
        controller.setKeyPoints({{0, 0}, {10, 0}});
        const PerceivedObstacle mover{{3.5, 0.0}, {0.5, 3.0}, {-0.5, 0.0}};
        return controller.step(UavState{0, 0, heading, 1.0, 0.0}, {mover});
    }

    double endDistanceToSubGoal(const ControlOutput &out)
    {
        const Pose2D &end = out.chosen.poses.back();
        return std::hypot(10.0 - end.x, end.y);
    }
}  // namespace

TEST(DwaController, YieldsToAClosingMoverWhenTheBestChoiceMakesNoProgress)
{
    // Facing away (heading 2 rad), the best-scored rollout ends farther from the sub-goal than the UAV is:
    // it would circle at the r1 speed cap. Yielding flies the slowest admissible sample instead.
    const ControlOutput circling = stepBesideAClosingMover(2.0, false);
    ASSERT_EQ(circling.zone, DangerZone::Controllable);
    ASSERT_GT(endDistanceToSubGoal(circling), 10.0);
    const ControlOutput yielding = stepBesideAClosingMover(2.0, true);
    EXPECT_LT(yielding.targetV, circling.targetV);
    EXPECT_LE(yielding.v, circling.v);
    EXPECT_GT(yielding.admissible, 0u);
    // Headed toward the sub-goal (heading 1.5 rad) the best rollout still ends nearer it: no yielding.
    const ControlOutput progressing = stepBesideAClosingMover(1.5, false);
    ASSERT_LT(endDistanceToSubGoal(progressing), 10.0);
    const ControlOutput same = stepBesideAClosingMover(1.5, true);
    EXPECT_EQ(same.targetV, progressing.targetV);
    EXPECT_EQ(same.targetW, progressing.targetW);
}
