#include <cmath>

#include <gtest/gtest.h>

#include "bgonav/harness/PinholeCamera.h"
#include "bgonav/harness/SensorModel.h"

using namespace bgonav::harness;

namespace
{
    PinholeCamera camera()
    {
        PinholeCamera c;
        c.fx = 500.0;
        c.fy = 400.0;
        c.cx = 320.0;
        c.cy = 240.0;
        c.width = 640;
        c.height = 480;
        return c;
    }

    MovingObstacle boxAt(double x, double y, double vx = 0.0)
    {
        MovingObstacle o;
        o.size = {1.0, 1.0};
        o.from = {x, y};
        if (vx != 0.0)
        {
            o.motion = MovingObstacle::Motion::ConstantHeading;
            o.heading = vx > 0 ? 0.0 : M_PI;
            o.speed = std::abs(vx);
        }
        else
            o.to = o.from;
        return o;
    }
}  // namespace

TEST(PinholeCamera, ProjectsKnownPointsToKnownPixels)
{
    const PinholeCamera c = camera();
    // u = fx X / Z + cx, v = fy Y / Z + cy
    auto uv = c.project({1.0, -0.5, 10.0});
    ASSERT_TRUE(uv);
    EXPECT_NEAR(uv->x(), 500.0 * 0.1 + 320.0, 1e-12);
    EXPECT_NEAR(uv->y(), 400.0 * -0.05 + 240.0, 1e-12);
    uv = c.project({0.0, 0.0, 3.0});
    ASSERT_TRUE(uv);
    EXPECT_NEAR(uv->x(), 320.0, 1e-12);
    // Back-projection with the known depth inverts it.
    const Eigen::Vector3d p = c.backProject({370.0, 220.0}, 10.0);
    EXPECT_NEAR(p.x(), 1.0, 1e-12);
    EXPECT_NEAR(p.y(), -0.5, 1e-12);
}

TEST(PinholeCamera, RejectsPointsBehindOrOutsideTheImage)
{
    const PinholeCamera c = camera();
    EXPECT_FALSE(c.project({0.0, 0.0, -2.0}));   // behind
    EXPECT_FALSE(c.project({0.0, 0.0, 0.0}));    // at the centre of projection
    EXPECT_FALSE(c.project({7.0, 0.0, 10.0}));   // u = 670 >= 640
    EXPECT_FALSE(c.project({0.0, 6.5, 10.0}));   // v = 500 >= 480
    EXPECT_FALSE(c.project({-6.5, 0.0, 10.0}));  // u = -5 < 0
}

TEST(PinholeCamera, MountedAlongTheHeading)
{
    const PinholeCamera c = camera();
    const Pose2 uav{2.0, 3.0, M_PI / 2};  // looking along +y
    // A point 5 m ahead is on the optical axis; one 1 m to the left (-x in the world) images left of centre.
    const Eigen::Vector3d ahead = c.worldToCamera(uav, {2.0, 8.0, 0.0});
    EXPECT_NEAR(ahead.x(), 0.0, 1e-12);
    EXPECT_NEAR(ahead.z(), 5.0, 1e-12);
    const Eigen::Vector3d left = c.worldToCamera(uav, {1.0, 8.0, 0.0});
    EXPECT_NEAR(left.x(), -1.0, 1e-12);  // optical X points right
    const auto uv = c.project(left);
    ASSERT_TRUE(uv);
    EXPECT_LT(uv->x(), 320.0);
    // A point behind the UAV is not imaged.
    EXPECT_FALSE(c.project(c.worldToCamera(uav, {2.0, 0.0, 0.0})));
    // Round trip world -> camera -> world.
    const Eigen::Vector3d back = c.cameraToWorld(uav, left);
    EXPECT_NEAR(back.x(), 1.0, 1e-12);
    EXPECT_NEAR(back.y(), 8.0, 1e-12);
}

TEST(PinholeCamera, PitchedDownSeesTheGroundAheadBelowTheCentre)
{
    PinholeCamera c = camera();
    c.pitch = 0.3;
    c.flightHeight = 2.0;
    const Pose2 uav{0.0, 0.0, 0.0};
    // The point where the optical axis meets the ground: 2 / tan(0.3) ahead.
    const auto uv = c.project(c.worldToCamera(uav, {2.0 / std::tan(0.3), 0.0, 0.0}));
    ASSERT_TRUE(uv);
    EXPECT_NEAR(uv->x(), 320.0, 1e-9);
    EXPECT_NEAR(uv->y(), 240.0, 1e-9);
}

TEST(SensorModel, RangeFilterUsesTheSurfaceDistance)
{
    SensorConfig config;
    config.range = 3.0;
    SensorModel sensor(config, 1);
    // Centres 3.4 m and 3.6 m away: surfaces (half size 0.5) at 2.9 m and 3.1 m.
    const std::vector<MovingObstacle> obstacles{boxAt(3.4, 0.0), boxAt(0.0, -3.6)};
    const auto seen = sensor.sense({0, 0, 0}, 0.0, obstacles);
    ASSERT_EQ(seen.size(), 1u);
    EXPECT_EQ(seen[0].id, 0u);
    EXPECT_NEAR(seen[0].obstacle.centre.x(), 3.4, 1e-12);
    EXPECT_NEAR(seen[0].obstacle.halfSize.x(), 0.5, 1e-12);
}

TEST(SensorModel, CameraSeesOnlyItsFieldOfView)
{
    SensorConfig config;
    config.range = 50.0;
    config.camera = camera();  // horizontal half-FOV atan(320/500) = 32.6 deg
    SensorModel sensor(config, 1);
    const std::vector<MovingObstacle> obstacles{boxAt(10.0, 1.0), boxAt(10.0, 9.0), boxAt(-10.0, 0.0)};
    const auto seen = sensor.sense({0, 0, 0}, 0.0, obstacles);
    ASSERT_EQ(seen.size(), 1u);
    EXPECT_EQ(seen[0].id, 0u);
    EXPECT_NEAR(seen[0].obstacle.centre.x(), 10.0, 1e-9);  // no noise: exact back-projection
    EXPECT_NEAR(seen[0].obstacle.centre.y(), 1.0, 1e-9);
}

TEST(SensorModel, VelocityFromTwoDetectionsAndZeroOnFirstSight)
{
    SensorConfig config;
    config.range = 50.0;
    SensorModel sensor(config, 1);
    const std::vector<MovingObstacle> obstacles{boxAt(5.0, 0.0, -1.5)};
    auto first = sensor.sense({0, 0, 0}, 0.0, obstacles);
    ASSERT_EQ(first.size(), 1u);
    EXPECT_FALSE(first[0].velocityKnown);
    EXPECT_EQ(first[0].obstacle.velocity, Eigen::Vector2d::Zero());
    auto second = sensor.sense({0, 0, 0}, 0.2, obstacles);
    ASSERT_EQ(second.size(), 1u);
    EXPECT_TRUE(second[0].velocityKnown);
    EXPECT_NEAR(second[0].obstacle.velocity.x(), -1.5, 1e-9);
    EXPECT_NEAR(second[0].obstacle.velocity.y(), 0.0, 1e-9);
    // After a long gap the track is forgotten.
    auto later = sensor.sense({0, 0, 0}, 5.0, obstacles);
    ASSERT_EQ(later.size(), 1u);
    EXPECT_FALSE(later[0].velocityKnown);
}

TEST(SensorModel, PixelNoiseIsSeededAndScalesWithDepth)
{
    SensorConfig config;
    config.range = 100.0;
    config.camera = camera();
    config.pixelNoise = 2.0;
    const std::vector<MovingObstacle> obstacles{boxAt(20.0, 0.0)};
    SensorModel a(config, 7), b(config, 7), c(config, 8);
    double sumSq = 0.0;
    const int n = 400;
    for (int i = 0; i < n; ++i)
    {
        const auto da = a.sense({0, 0, 0}, 10.0 * i, obstacles);  // 10 s apart: no velocity coupling
        const auto db = b.sense({0, 0, 0}, 10.0 * i, obstacles);
        ASSERT_EQ(da.size(), 1u);
        EXPECT_EQ(da[0].obstacle.centre, db[0].obstacle.centre);  // same seed, same noise
        EXPECT_NEAR(da[0].obstacle.centre.x(), 20.0, 1e-9);        // depth is known: no error along the axis
        const double e = da[0].obstacle.centre.y();
        sumSq += e * e;
    }
    const auto dc = c.sense({0, 0, 0}, 0.0, obstacles);
    const auto a0 = SensorModel(config, 7).sense({0, 0, 0}, 0.0, obstacles);
    EXPECT_NE(dc[0].obstacle.centre.y(), a0[0].obstacle.centre.y());
    // Lateral sigma = sigma_px Z / fx = 2 * 20 / 500 = 0.08 m; 400 samples: within 20 %.
    EXPECT_NEAR(std::sqrt(sumSq / n), 0.08, 0.016);
}
