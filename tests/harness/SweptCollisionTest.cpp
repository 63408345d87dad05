// Swept contact checks: what the simulator counts as a collision between two control steps.
#include <cmath>

#include <gtest/gtest.h>

#include "bgonav/harness/SweptCollision.h"
#include "bgonav/world/World.h"

using namespace bgonav;
using namespace bgonav::harness;

namespace
{
    World wallWorld(double x0, double x1)
    {
        Box wall;
        wall.min = Eigen::Vector3d(x0, -5.0, -1.0);
        wall.max = Eigen::Vector3d(x1, 5.0, 1.0);
        Bounds bounds;
        bounds.min = Eigen::Vector3d(-20, -20, -1);
        bounds.max = Eigen::Vector3d(20, 20, 1);
        return World(2, bounds, {wall});
    }

    // Independent reference: dense sampling of both motions in time, with a margin for the sampling gap.
    double sampledMinDistance(const MovingObstacle &o, double t0, const Pose2 &start, double v, double w, double dt)
    {
        double best = 1e9;
        const int n = 20000;
        for (int i = 0; i <= n; ++i)
        {
            const double t = dt * i / n;
            const Pose2 p = integrateUnicycle(start, v, w, t);
            const Eigen::Vector2d c = o.centre(t0 + t), h = o.halfExtents();
            const double dx = std::max(std::abs(p.x - c.x()) - h.x(), 0.0);
            const double dy = std::max(std::abs(p.y - c.y()) - h.y(), 0.0);
            best = std::min(best, std::hypot(dx, dy));
        }
        return best;
    }
}  // namespace

TEST(SegmentRectangleDistance, ClosedFormCases)
{
    const Eigen::Vector2d lo(-1, -1), hi(1, 1);
    EXPECT_DOUBLE_EQ(segmentRectangleDistance({-3, 0}, {3, 0}, lo, hi), 0.0);   // crosses
    EXPECT_DOUBLE_EQ(segmentRectangleDistance({-3, 2}, {3, 2}, lo, hi), 1.0);   // passes above
    // diagonal past the corner (1, 1): the line x + y = 5 is 3/sqrt(2) away, foot (2.5, 2.5) on the segment
    EXPECT_NEAR(segmentRectangleDistance({2, 3}, {3, 2}, lo, hi), 3.0 / std::sqrt(2.0), 1e-12);
    EXPECT_DOUBLE_EQ(segmentRectangleDistance({0, 0}, {0.5, 0.5}, lo, hi), 0.0);  // inside
    EXPECT_DOUBLE_EQ(segmentRectangleDistance({4, 0}, {4, 0}, lo, hi), 3.0);      // degenerate segment
}

TEST(SweptCollision, FastObstacleJumpingOverTheUavBetweenStepsIsCaught)
{
    // A 0.2 m box moving at 100 m/s along y = 0 passes through the hovering UAV at the origin within one
    // 0.1 s step: at t = 0 it is 5 m to the left, at t = 0.1 s 5 m to the right. Both end states are free.
    MovingObstacle o;
    o.size = {0.2, 0.2};
    o.from = {-5.0, 0.0};
    o.heading = 0.0;
    o.speed = 100.0;
    o.motion = MovingObstacle::Motion::ConstantHeading;
    const Pose2 uav{0.0, 0.0, M_PI / 2};
    const double radius = 0.3;
    const Eigen::Vector2d c0 = o.centre(0.0), c1 = o.centre(0.1);
    EXPECT_GT(pointRectangleDistance(uav.position(), c0 - o.halfExtents(), c0 + o.halfExtents()), radius);
    EXPECT_GT(pointRectangleDistance(uav.position(), c1 - o.halfExtents(), c1 + o.halfExtents()), radius);
    SweptCollision swept;
    EXPECT_TRUE(swept.hitsMoving(o, 0.0, uav, 0.0, 0.0, 0.1, radius));
    // The same obstacle passing 0.6 m away does not touch.
    o.from = {-5.0, 0.6};
    EXPECT_FALSE(swept.hitsMoving(o, 0.0, uav, 0.0, 0.0, 0.1, radius));
}

TEST(SweptCollision, BothMovingCrossingPathsAtDifferentTimesDoNotCollide)
{
    // UAV goes east along y = 0, the box goes north along x = 1 but passes x-axis after the UAV is gone.
    MovingObstacle o;
    o.size = {0.2, 0.2};
    o.from = {1.0, -3.0};
    o.to = {1.0, 3.0};
    o.speed = 2.0;
    const Pose2 uav{0.0, 0.0, 0.0};
    SweptCollision swept;
    // Box reaches y = 0 at t = 1.5 s; UAV at 4 m/s passes x = 1 at t = 0.25 s.
    EXPECT_FALSE(swept.hitsMoving(o, 0.0, uav, 4.0, 0.0, 1.0, 0.2));
    // Starting 1.2 s later, they meet.
    EXPECT_TRUE(swept.hitsMoving(o, 1.3, uav, 4.0, 0.0, 1.0, 0.2));
}

TEST(SweptCollision, ArcAgainstMovingBoxMatchesDenseSampling)
{
    // Random-looking but fixed arcs and a box that turns around within the step: the verdict must agree
    // with a dense independent sampling whenever the sampled distance is not within 1 mm of the radius.
    MovingObstacle o;
    o.size = {0.5, 0.3};
    o.from = {0.5, 1.0};
    o.to = {1.5, 1.0};
    o.speed = 3.0;
    o.phase = 0.4;
    SweptCollision swept;
    int checked = 0;
    for (int k = 0; k < 60; ++k)
    {
        const Pose2 start{-0.5 + 0.03 * k, 0.1 * (k % 7), 0.2 * k};
        const double v = 1.0 + 0.1 * (k % 5), w = -1.5 + 0.05 * k, dt = 0.8;
        const double t0 = 0.11 * k;
        const double d = sampledMinDistance(o, t0, start, v, w, dt);
        for (double radius : {0.1, 0.4, 0.8})
        {
            if (std::abs(d - radius) < 1e-3)
                continue;
            EXPECT_EQ(swept.hitsMoving(o, t0, start, v, w, dt, radius), d <= radius) << "k=" << k << " r=" << radius;
            ++checked;
        }
    }
    EXPECT_GT(checked, 150);
}

TEST(SweptCollision, ThinStaticWallCrossedWithinOneStepIsCaught)
{
    const World world = wallWorld(1.0, 1.01);  // 1 cm thick
    SweptCollision swept;
    const Pose2 start{0.0, 0.0, 0.0};
    // 3 m in one 0.1 s step: both end points (x = 0 and x = 3) are far from the wall.
    EXPECT_TRUE(world.isFree(Eigen::Vector3d(0, 0, 0), 0.2));
    EXPECT_TRUE(world.isFree(Eigen::Vector3d(3, 0, 0), 0.2));
    EXPECT_TRUE(swept.hitsStatic(world, start, 30.0, 0.0, 0.1, 0.2));
    // On an arc too (turning while crossing).
    EXPECT_TRUE(swept.hitsStatic(world, start, 30.0, 2.0, 0.1, 0.2));
    // Stopping short of it is free.
    EXPECT_FALSE(swept.hitsStatic(world, start, 7.0, 0.0, 0.1, 0.2));
}

TEST(SweptCollision, ArcThatBulgesIntoAWallIsCaughtWhileItsChordIsFree)
{
    // Half circle of radius 1 from (0,0) heading +x turning left ends at (0, 2); its chord is x = 0, but the
    // arc reaches x = 1. A wall starting at x = 1.1 is touched by a disc of 0.15, not by one of 0.05.
    const World world = wallWorld(1.1, 2.0);
    SweptCollision swept;
    const Pose2 start{0.0, 0.0, 0.0};
    EXPECT_TRUE(swept.hitsStatic(world, start, 1.0, 1.0, M_PI, 0.15));
    EXPECT_FALSE(swept.hitsStatic(world, start, 1.0, 1.0, M_PI, 0.05));
}

TEST(Unicycle, ExactArcIntegration)
{
    const Pose2 p = integrateUnicycle({0, 0, 0}, 1.0, 1.0, M_PI / 2);  // quarter circle of radius 1
    EXPECT_NEAR(p.x, 1.0, 1e-12);
    EXPECT_NEAR(p.y, 1.0, 1e-12);
    EXPECT_NEAR(p.heading, M_PI / 2, 1e-12);
    const Pose2 q = integrateUnicycle({1, 2, M_PI / 2}, 2.0, 0.0, 1.5);
    EXPECT_NEAR(q.x, 1.0, 1e-12);
    EXPECT_NEAR(q.y, 5.0, 1e-12);
}
