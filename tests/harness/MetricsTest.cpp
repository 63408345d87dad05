#include <cmath>

#include <gtest/gtest.h>

#include "bgonav/harness/Metrics.h"

using namespace bgonav::harness;

TEST(Metrics, LengthAndTotalTurnOfAHandMadeTrajectory)
{
    // East 3 m, turn left 90 deg, north 4 m, turn right 45 deg, 1 m on the diagonal.
    const double d = std::sqrt(0.5);
    const std::vector<TrajectorySample> traj{{0, 0, 0, 0, 1, 0},
                                             {1, 3, 0, 0, 1, 0},
                                             {2, 3, 0, M_PI / 2, 0, 0},
                                             {3, 3, 4, M_PI / 2, 1, 0},
                                             {4, 3, 4, M_PI / 4, 0, 0},
                                             {5, 3 + d, 4 + d, M_PI / 4, 1, 0}};
    EXPECT_NEAR(pathLength(traj), 3.0 + 4.0 + 1.0, 1e-12);
    EXPECT_NEAR(totalTurnDegrees(traj), 90.0 + 45.0, 1e-9);
}

TEST(Metrics, TurnAcrossTheWrapCountsTheRealTurn)
{
    const double a = 179.0 * M_PI / 180.0;
    const std::vector<TrajectorySample> traj{{0, 0, 0, a, 0, 0}, {1, 0, 0, -a, 0, 0}, {2, 0, 0, a, 0, 0}};
    EXPECT_NEAR(totalTurnDegrees(traj), 4.0, 1e-9);
    // An unwrapped full circle in small steps counts 360 degrees.
    std::vector<TrajectorySample> circle;
    for (int i = 0; i <= 100; ++i)
        circle.push_back({double(i), std::cos(i * 2 * M_PI / 100), std::sin(i * 2 * M_PI / 100), i * 2 * M_PI / 100, 0, 0});
    EXPECT_NEAR(totalTurnDegrees(circle), 360.0, 1e-9);
    EXPECT_NEAR(pathLength(circle), 100 * 2 * std::sin(M_PI / 100), 1e-9);
}

TEST(Metrics, PolylineTurnCountsTheTurnIntoThePathAndEveryCorner)
{
    // East 3 m, then north 4 m, then back west: 90 + 90 at the corners.
    const std::vector<Eigen::Vector2d> u{{0, 0}, {3, 0}, {3, 4}, {0, 4}};
    EXPECT_NEAR(polylineTurnDegrees(u, 0.0), 180.0, 1e-9);
    // Starting toward (3, 4) adds the 53.13 deg turn into the first segment.
    EXPECT_NEAR(polylineTurnDegrees(u, std::atan2(4.0, 3.0)), 180.0 + std::atan2(4.0, 3.0) * 180.0 / M_PI, 1e-9);
    // A repeated vertex is no corner; a straight path turns nothing; a heading past the wrap counts the real turn.
    EXPECT_NEAR(polylineTurnDegrees({{0, 0}, {1, 0}, {1, 0}, {2, 0}}, 0.0), 0.0, 1e-12);
    EXPECT_NEAR(polylineTurnDegrees({{0, 0}, {-1, 0.01}, {-2, -0.01}}, M_PI),
                (2.0 * std::atan(0.01) + std::atan(0.02)) * 180.0 / M_PI, 1e-9);
    EXPECT_EQ(polylineTurnDegrees({}, 1.0), 0.0);
    EXPECT_EQ(polylineTurnDegrees({{1, 1}}, 1.0), 0.0);
}

TEST(Metrics, MedianAndSummary)
{
    EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2.0);
    EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);
    EXPECT_DOUBLE_EQ(median({}), 0.0);
    RunResult ok, crashed, late;
    ok.success = true;
    ok.reachedGoal = true;
    ok.outcome = "goal";
    ok.pathLength = 10;
    ok.simTime = 20;
    ok.totalTurnDeg = 30;
    ok.minStaticClearance = 0.5;
    ok.minDynamicClearance = 0.7;
    crashed.outcome = "collision";
    crashed.collisions = 2;
    crashed.pathLength = 4;
    crashed.minStaticClearance = -0.1;
    crashed.minDynamicClearance = 3;
    late.outcome = "timeout";
    late.pathLength = 6;
    late.minStaticClearance = 1;
    late.minDynamicClearance = 1;
    const Summary s = summarize({ok, crashed, late});
    EXPECT_EQ(s.runs, 3);
    EXPECT_EQ(s.successes, 1);
    EXPECT_EQ(s.failures, 2);
    EXPECT_EQ(s.collisionRuns, 1);
    EXPECT_EQ(s.totalCollisions, 2);
    EXPECT_EQ(s.timeouts, 1);
    EXPECT_DOUBLE_EQ(s.meanPathLength, 10.0);
    EXPECT_DOUBLE_EQ(s.meanPathLengthAll, 20.0 / 3.0);
    EXPECT_DOUBLE_EQ(s.minClearance, -0.1);
}
