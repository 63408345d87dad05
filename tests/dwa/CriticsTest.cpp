#include <cmath>

#include <gtest/gtest.h>

#include "bgonav/dwa/Critics.h"

using namespace bgonav::dwa;

namespace
{
    Trajectory straight(double endX, double endY, double endHeading, double v = 1.0, double minClearance = 1.0)
    {
        Trajectory t;
        t.v = v;
        t.timeStep = 0.1;
        t.poses = {{0.0, 0.0, 0.0}, {endX / 2, endY / 2, endHeading / 2}, {endX, endY, endHeading}};
        t.minClearance = minClearance;
        return t;
    }

    CriticContext towards(double gx, double gy)
    {
        CriticContext c;
        c.subGoal = {gx, gy};
        return c;
    }
}  // namespace

TEST(Critics, HeadingScoresTheEndPoseAgainstTheSubGoalBearing)
{
    HeadingCritic critic(0.05);
    EXPECT_EQ(critic.name(), "Heading");
    EXPECT_DOUBLE_EQ(critic.scale(), 0.05);
    critic.prepare(towards(2.0, 0.0));
    EXPECT_NEAR(critic.scoreTrajectory(straight(1, 0, 0)), 1.0, 1e-12);
    critic.prepare(towards(1.0, 1.0));
    EXPECT_NEAR(critic.scoreTrajectory(straight(1, 0, 0)), 0.5, 1e-12);
    EXPECT_NEAR(critic.scoreTrajectory(straight(1, 0, M_PI / 2)), 1.0, 1e-12);
    // An accumulated heading of 2 pi + pi/2 is the same direction.
    EXPECT_NEAR(critic.scoreTrajectory(straight(1, 0, 2 * M_PI + M_PI / 2)), 1.0, 1e-12);
    critic.prepare(towards(0.0, 0.0));
    EXPECT_NEAR(critic.scoreTrajectory(straight(1, 0, 0)), 0.0, 1e-12);
}

TEST(Critics, HeadingGivesARolloutThatArrivesAtTheGoalItsBestScore)
{
    // The route ends at the goal (2, 0); the rollout passes through it and ends beyond it, facing away.
    CriticContext context = towards(2.0, 0.0);
    context.route = {{0.0, 0.0}, {2.0, 0.0}};
    Trajectory through;
    through.poses = {{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {2.0, 0.1, 0.0}, {3.0, 0.5, 0.5}};
    Trajectory wide = through;
    for (Pose2D &p : wide.poses)
        p.y += 1.5;  // passes 1.5 m beside the goal

    HeadingCritic classic(0.05, 0.0, 0.0);
    classic.prepare(context);
    EXPECT_LT(classic.scoreTrajectory(through), 0.5);  // end pose (3, 0.5) faces away from the goal behind it
    EXPECT_FALSE(classic.arrives(through));

    HeadingCritic arriving(0.05, 0.0, 1.0);
    arriving.prepare(context);
    EXPECT_TRUE(arriving.arrives(through));
    EXPECT_DOUBLE_EQ(arriving.scoreTrajectory(through), 1.0);
    EXPECT_FALSE(arriving.arrives(wide));
    EXPECT_DOUBLE_EQ(arriving.scoreTrajectory(wide), classic.scoreTrajectory(wide));

    // Only the route's last point is the goal: passing through an intermediate sub-goal is not arriving.
    context.route = {{0.0, 0.0}, {2.0, 0.0}, {2.0, 10.0}};
    arriving.prepare(context);
    EXPECT_FALSE(arriving.arrives(through));
}

TEST(Critics, ClearanceIsCappedAndScaledToOne)
{
    ClearanceCritic critic(0.05, 3.0);
    EXPECT_EQ(critic.name(), "Dist");
    EXPECT_NEAR(critic.scoreTrajectory(straight(1, 0, 0, 1.0, 1.5)), 0.5, 1e-12);
    EXPECT_NEAR(critic.scoreTrajectory(straight(1, 0, 0, 1.0, 5.0)), 1.0, 1e-12);
    EXPECT_NEAR(critic.scoreTrajectory(straight(1, 0, 0, 1.0, 0.0)), 0.0, 1e-12);
}

TEST(Critics, VelocityIsTheSampledSpeedOverTheMaximum)
{
    VelocityCritic critic(0.35, 2.0);
    EXPECT_EQ(critic.name(), "Vel");
    EXPECT_NEAR(critic.scoreTrajectory(straight(1, 0, 0, 1.5)), 0.75, 1e-12);
    EXPECT_NEAR(critic.scoreTrajectory(straight(1, 0, 0, 0.0)), 0.0, 1e-12);
}

TEST(Critics, AngularChangePenalisesTheTurnOverTheRollout)
{
    AngularChangeCritic critic(0.15);
    EXPECT_EQ(critic.name(), "Ang");
    EXPECT_NEAR(critic.scoreTrajectory(straight(1, 0, 0)), 1.0, 1e-12);
    EXPECT_NEAR(critic.scoreTrajectory(straight(1, 0, M_PI / 2)), 0.5, 1e-12);
    EXPECT_NEAR(critic.scoreTrajectory(straight(1, 0, -M_PI / 4)), 0.75, 1e-12);
    EXPECT_NEAR(critic.scoreTrajectory(straight(1, 0, 4.0)), 0.0, 1e-12);  // more than half a turn
}

TEST(Critics, MinMaxNormalisationMapsTheWindowOntoZeroOne)
{
    const auto n = normalizeScores({1.0, 2.0, 3.0}, Normalization::MinMax);
    ASSERT_EQ(n.size(), 3u);
    EXPECT_DOUBLE_EQ(n[0], 0.0);
    EXPECT_DOUBLE_EQ(n[1], 0.5);
    EXPECT_DOUBLE_EQ(n[2], 1.0);
    const auto flat = normalizeScores({0.4, 0.4}, Normalization::MinMax);
    EXPECT_DOUBLE_EQ(flat[0], 1.0);
    EXPECT_DOUBLE_EQ(flat[1], 1.0);
    EXPECT_TRUE(normalizeScores({}, Normalization::MinMax).empty());
}

TEST(Critics, SumNormalisationDividesByTheColumnSum)
{
    const auto n = normalizeScores({1.0, 3.0}, Normalization::Sum);
    EXPECT_DOUBLE_EQ(n[0], 0.25);
    EXPECT_DOUBLE_EQ(n[1], 0.75);
    const auto zeros = normalizeScores({0.0, 0.0, 0.0, 0.0}, Normalization::Sum);
    EXPECT_DOUBLE_EQ(zeros[2], 0.25);
}

TEST(Critics, AngularChangeAgainstThePathOrTheLineOfSight)
{
    CriticContext context = towards(10.0, 10.0);
    context.pathHeading = M_PI / 2;
    context.lineOfSightHeading = M_PI / 4;
    AngularChangeCritic path(0.15, AngularReference::Path), sight(0.15, AngularReference::LineOfSight);
    path.prepare(context);
    sight.prepare(context);
    EXPECT_NEAR(path.scoreTrajectory(straight(1, 0, M_PI / 2)), 1.0, 1e-12);
    EXPECT_NEAR(path.scoreTrajectory(straight(1, 0, 0)), 0.5, 1e-12);
    EXPECT_NEAR(path.scoreTrajectory(straight(1, 0, -M_PI / 2)), 0.0, 1e-12);
    EXPECT_NEAR(sight.scoreTrajectory(straight(1, 0, 0)), 0.75, 1e-12);
    EXPECT_NEAR(sight.scoreTrajectory(straight(1, 0, 2 * M_PI + M_PI / 4)), 1.0, 1e-12);  // wrapped
}
