// The controllers on the world module's real clearance sources (World and DistanceField2D); the flown
// trajectory is checked with World::isFree, independently of the controller.
#include <cmath>

#include <gtest/gtest.h>

#include "bgonav/dwa/DwaController.h"
#include "bgonav/dwa/KeyPoints.h"
#include "bgonav/world/DistanceField2D.h"
#include "bgonav/world/World.h"

using namespace bgonav;
using namespace bgonav::dwa;

namespace
{
    Box box(double x0, double y0, double x1, double y1)
    {
        Box b;
        b.min = Eigen::Vector3d(x0, y0, -1.0);
        b.max = Eigen::Vector3d(x1, y1, 1.0);
        return b;
    }

    World makeWorld()
    {
        // Two walls force an S-shaped route from (1, 1) to (19, 19).
        return World(2, box(0, 0, 20, 20), {box(5, 0, 7, 13), box(12, 7, 14, 20)});
    }

    struct Flight
    {
        bool reached{false};
        bool collided{false};
    };

    Flight fly(LocalPlanner &planner, const World &world, UavState s, int maxSteps)
    {
        Flight f;
        const Config &c = planner.config();
        for (int k = 0; k < maxSteps && !f.reached && !f.collided; ++k)
        {
            const ControlOutput out = planner.step(s, {});
            // Arrival checked here too, not only taken from the controller.
            f.reached = out.goalReached &&
                        (s.position() - planner.subGoals().keyPoints().back()).norm() <= c.goal_tolerance;
            for (int i = 0; i < 10; ++i)
            {
                s.x += out.v * std::cos(s.heading) * c.dt / 10;
                s.y += out.v * std::sin(s.heading) * c.dt / 10;
                s.heading += out.w * c.dt / 10;
                if (!world.isFree(Eigen::Vector3d(s.x, s.y, 0.0), c.radius))
                    f.collided = true;
            }
            s.v = out.v;
            s.w = out.w;
        }
        return f;
    }
}  // namespace

TEST(WorldIntegration, KeyPointsOfAnSPathKeepTheSafetyThresholdOnWorld)
{
    const World world = makeWorld();
    const std::vector<Eigen::Vector2d> path{{1, 1}, {3, 7}, {4, 14}, {6, 16}, {9, 15}, {10, 9},
                                            {11, 5}, {15, 4}, {17, 8}, {18, 14}, {19, 19}};
    KeyPointOptions options;
    options.safetyThreshold = 1.0;
    const auto keys = extractKeyPoints(path, world, options);
    ASSERT_GE(keys.size(), 3u);
    EXPECT_LT(keys.size(), path.size());
    EXPECT_EQ(keys.front(), path.front());
    EXPECT_EQ(keys.back(), path.back());
    for (std::size_t i = 1; i + 1 < keys.size(); ++i)
    {
        // Each dropped run is replaced by a segment that keeps the threshold (checked exactly by FCL).
        EXPECT_TRUE(world.isSegmentFree(Eigen::Vector3d(keys[i - 1].x(), keys[i - 1].y(), 0),
                                        Eigen::Vector3d(keys[i].x(), keys[i].y(), 0), 0.99))
            << i;
    }
}

TEST(WorldIntegration, EaDwaFollowsKeyPointsThroughAnSOnADistanceField)
{
    const World world = makeWorld();
    const DistanceField2D field(world, 0.1);
    Config c = makePreset("ea-dwa");
    setParameter(c, "max_speed", 1.0);  // turning radius 2.9 m: the 20 m map is too tight for 2 m/s
    DwaController controller(c, field);
    controller.setKeyPoints({{1, 1}, {3.5, 15.5}, {9.5, 15.5}, {9.5, 4.5}, {16.5, 4.5}, {19, 19}});
    const Flight f = fly(controller, world, UavState{1, 1, M_PI / 2, 0, 0}, 2000);
    EXPECT_TRUE(f.reached);
    EXPECT_FALSE(f.collided);
}

TEST(WorldIntegration, ClassicDwaOnTheExactWorldDoesNotCollide)
{
    const World world = makeWorld();
    Config c = makePreset("dwa");
    setParameter(c, "max_speed", 1.0);
    setParameter(c, "v_samples", 5.0);  // the exact FCL source is ~40x slower than the field
    setParameter(c, "w_samples", 9.0);
    DwaController controller(c, world);
    controller.setKeyPoints({{1, 1}, {3.5, 15.5}, {9.5, 15.5}, {9.5, 4.5}, {16.5, 4.5}, {19, 19}});
    const Flight f = fly(controller, world, UavState{1, 1, M_PI / 2, 0, 0}, 2000);
    EXPECT_FALSE(f.collided);
    EXPECT_TRUE(f.reached);
}
