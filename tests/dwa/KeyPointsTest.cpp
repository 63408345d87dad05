#include <gtest/gtest.h>

#include "TestWorlds.h"
#include "bgonav/dwa/KeyPoints.h"
#include "bgonav/world/Errors.h"

using namespace bgonav::dwa;
using bgonav::dwa::test::BoxClearance;

namespace
{
    using Path = std::vector<Eigen::Vector2d>;
    void expectPath(const Path &actual, const Path &expected)
    {
        ASSERT_EQ(actual.size(), expected.size());
        for (std::size_t i = 0; i < actual.size(); ++i)
        {
            EXPECT_NEAR(actual[i].x(), expected[i].x(), 1e-12) << i;
            EXPECT_NEAR(actual[i].y(), expected[i].y(), 1e-12) << i;
        }
    }
}  // namespace

TEST(KeyPoints, CollinearNodesAreDropped)
{
    BoxClearance free;
    // Far from everything, yet the first pass alone must remove these.
    const Path path{{0, 0}, {1, 0}, {2, 0}, {3, 0}};
    expectPath(extractKeyPoints(path, free, KeyPointOptions{}), {{0, 0}, {3, 0}});
}

TEST(KeyPoints, LTurnAroundAnObstacleKeepsTheCorner)
{
    BoxClearance world({{0.5, 1.5, 3.5, 5.0}});
    const Path path{{0, 0}, {2.5, 0}, {5, 0}, {5, 2.5}, {5, 5}};
    const Path keys = extractKeyPoints(path, world, KeyPointOptions{});
    expectPath(keys, {{0, 0}, {5, 0}, {5, 5}});
    // Independent check: every kept segment keeps the safety threshold.
    for (std::size_t i = 0; i + 1 < keys.size(); ++i)
        for (int k = 0; k <= 100; ++k)
        {
            const Eigen::Vector2d p = keys[i] + (keys[i + 1] - keys[i]) * (k / 100.0);
            EXPECT_GT(world.distance(Eigen::Vector3d(p.x(), p.y(), 0)), 1.0);
        }
}

TEST(KeyPoints, ClearShortcutDropsTheCorner)
{
    BoxClearance world({{10, 10, 11, 11}});
    const Path path{{0, 0}, {2.5, 0}, {5, 0}, {5, 2.5}, {5, 5}};
    expectPath(extractKeyPoints(path, world, KeyPointOptions{}), {{0, 0}, {5, 5}});
}

TEST(KeyPoints, ShortcutGrazingTheThresholdIsRejected)
{
    // Diagonal (0,0)-(5,5) passes 0.707 m from the box corner at (3, 2): below the 1 m threshold.
    BoxClearance world({{3.0, 0.5, 4.5, 2.0}});
    const Path path{{0, 0}, {5, 0}, {5, 5}};
    expectPath(extractKeyPoints(path, world, KeyPointOptions{}), {{0, 0}, {5, 0}, {5, 5}});
    KeyPointOptions loose;
    loose.safetyThreshold = 0.5;
    expectPath(extractKeyPoints(path, world, loose), {{0, 0}, {5, 5}});
}

TEST(KeyPoints, ZigZagKeepsOnlyTheNecessaryCorners)
{
    // Two walls force an S: (0,0) -> (4,0) -> (4,6) -> (8,6); the shortcut (0,0)->(4,6) cuts the wall.
    BoxClearance world({{1.0, 1.5, 3.0, 8.0}, {5.0, -2.0, 7.0, 4.5}});
    const Path path{{0, 0}, {2, 0}, {4, 0}, {4, 3}, {4, 6}, {6, 6}, {8, 6}};
    expectPath(extractKeyPoints(path, world, KeyPointOptions{}), {{0, 0}, {4, 0}, {4, 6}, {8, 6}});
}

TEST(KeyPoints, EndpointsAlwaysKeptAndDuplicatesDropped)
{
    BoxClearance free;
    expectPath(extractKeyPoints({{1, 1}}, free, KeyPointOptions{}), {{1, 1}});
    expectPath(extractKeyPoints({{1, 1}, {1, 1}, {2, 2}}, free, KeyPointOptions{}), {{1, 1}, {2, 2}});
    EXPECT_TRUE(extractKeyPoints({}, free, KeyPointOptions{}).empty());
}

TEST(KeyPoints, BadInputThrowsInputError)
{
    BoxClearance free;
    KeyPointOptions bad;
    bad.checkStep = 0.0;
    EXPECT_THROW(extractKeyPoints({{0, 0}, {1, 0}}, free, bad), bgonav::InputError);
    EXPECT_THROW(extractKeyPoints({{0, 0}, {std::nan(""), 0}}, free, KeyPointOptions{}), bgonav::InputError);
}

TEST(KeyPoints, OptionsComeFromTheConfigKeys)
{
    Config c = makePreset("ea-dwa");
    setParameter(c, "keypoint_safety", 0.5);
    const KeyPointOptions o = keyPointOptions(c);
    EXPECT_DOUBLE_EQ(o.safetyThreshold, 0.5);
    EXPECT_DOUBLE_EQ(o.angleTolerance, c.keypoint_angle_tolerance);
    // The grazing shortcut of ShortcutGrazingTheThresholdIsRejected passes with the looser threshold.
    BoxClearance world({{3.0, 0.5, 4.5, 2.0}});
    EXPECT_EQ(extractKeyPoints({{0, 0}, {5, 0}, {5, 5}}, world, o).size(), 2u);
}
