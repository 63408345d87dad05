// The scenario generator: same seed, same files; every file loads as a simulation scenario and keeps its
// family's constraints, checked with this test's own geometry (IndependentGeometry.h).
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "IndependentGeometry.h"
#include "bgonav/harness/ScenarioGenerator.h"
#include "bgonav/harness/SimConfig.h"
#include "bgonav/world/Errors.h"

using namespace bgonav;
using namespace bgonav::harness;

namespace
{
    std::string readFile(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }

    std::string scratch(const std::string &name)
    {
        const std::string dir = ::testing::TempDir() + "bgonav_generator_" + name;
        std::filesystem::remove_all(dir);
        return dir;
    }

    independent::Rect rectOf(const Box &b) { return {b.min.head<2>(), b.max.head<2>()}; }

    double trackDistanceTo(const MovingObstacle &o, const Eigen::Vector2d &p)
    {
        return independent::sweptBoxDistance(p, o.from, o.to, 0.5 * o.size);
    }

    // An axis-aligned track is the rectangle from the box at one end to the box at the other.
    independent::Rect axisTrack(const MovingObstacle &o)
    {
        return {o.from.cwiseMin(o.to) - 0.5 * o.size, o.from.cwiseMax(o.to) + 0.5 * o.size};
    }

    bool axisAligned(const MovingObstacle &o) { return o.from.x() == o.to.x() || o.from.y() == o.to.y(); }

    double rectGap(const independent::Rect &a, const independent::Rect &b)
    {
        const Eigen::Vector2d gap = (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(0.0);
        return gap.norm();
    }

    Eigen::Vector2d at(const Eigen::Vector3d &p) { return p.head<2>(); }

    // A static path for a disc of `radius` (8-connected flood fill over cells of `cell` m, centres checked).
    bool staticWay(const SimScenario &s, double radius, double cell, const std::vector<independent::Rect> &extra = {})
    {
        const Eigen::Vector2d lo = at(s.scenario.bounds.min), hi = at(s.scenario.bounds.max);
        return independent::connected(lo, hi, cell, at(s.scenario.start), at(s.scenario.goal), [&](const Eigen::Vector2d &p) {
            for (const Box &b : s.scenario.boxes)
                if (independent::pointRect(p, rectOf(b)) <= radius)
                    return false;
            for (const auto &r : extra)
                if (independent::pointRect(p, r) <= radius)
                    return false;
            return true;
        });
    }

    void expectLimits(const SimScenario &generated, const std::string &reference)
    {
        const SimScenario thesis = loadSimScenario(std::string(BGONAV_SOURCE_DIR) + "/" + reference);
        const dwa::Config a = makeLocalConfig(generated), b = makeLocalConfig(thesis);
        EXPECT_DOUBLE_EQ(generated.scenario.uavRadius, thesis.scenario.uavRadius);
        EXPECT_DOUBLE_EQ(generated.scenario.inflation, thesis.scenario.inflation);
        EXPECT_DOUBLE_EQ(a.max_speed, b.max_speed);
        EXPECT_NEAR(a.max_yaw_rate, b.max_yaw_rate, 1e-12);
        EXPECT_DOUBLE_EQ(a.max_accel, b.max_accel);
        EXPECT_NEAR(a.max_yaw_accel, b.max_yaw_accel, 1e-12);
        EXPECT_DOUBLE_EQ(a.heading_weight, b.heading_weight);
        EXPECT_DOUBLE_EQ(a.clearance_weight, b.clearance_weight);
        EXPECT_DOUBLE_EQ(a.velocity_weight, b.velocity_weight);
        EXPECT_DOUBLE_EQ(a.angular_change_weight, b.angular_change_weight);
        EXPECT_DOUBLE_EQ(a.r1, b.r1);
        EXPECT_DOUBLE_EQ(a.r2, b.r2);
        EXPECT_DOUBLE_EQ(a.goal_tolerance, b.goal_tolerance);
        EXPECT_DOUBLE_EQ(generated.sensor.range, thesis.sensor.range);
        ASSERT_TRUE(generated.sim.timeLimit.has_value());
        EXPECT_DOUBLE_EQ(*generated.sim.timeLimit, 120.0);
    }
}  // namespace

TEST(ScenarioGenerator, SameSeedWritesByteIdenticalFilesAndAnotherSeedOthers)
{
    for (const ScenarioFamily family : {ScenarioFamily::T4Like, ScenarioFamily::T6Like})
    {
        const auto a = writeGeneratedScenarios(family, 6, 7, scratch("a"));
        const auto b = writeGeneratedScenarios(family, 6, 7, scratch("b"));
        const auto c = writeGeneratedScenarios(family, 6, 8, scratch("c"));
        ASSERT_EQ(a.size(), 6u);
        int differing = 0;
        for (std::size_t i = 0; i < a.size(); ++i)
        {
            EXPECT_EQ(readFile(a[i]), readFile(b[i])) << a[i];
            differing += readFile(a[i]) != readFile(c[i]);
        }
        EXPECT_EQ(differing, 6);
        // Layout i does not depend on how many were asked for.
        EXPECT_EQ(layoutYaml(generateLayout(family, 7, 4)), readFile(a[4]));
    }
}

TEST(ScenarioGenerator, T4LikeFilesLoadAndKeepTheFamilyConstraints)
{
    const auto files = writeGeneratedScenarios(ScenarioFamily::T4Like, 40, 3, scratch("t4"));
    int ringed = 0, withStatics = 0;
    for (std::size_t i = 0; i < files.size(); ++i)
    {
        SCOPED_TRACE(files[i]);
        const SimScenario s = loadSimScenario(files[i]);
        expectLimits(s, "maps/t4_dynamic_small.yaml");
        const Eigen::Vector2d size = at(s.scenario.bounds.max - s.scenario.bounds.min);
        EXPECT_GE(size.x(), 10.0);
        EXPECT_LE(size.x(), 14.0);
        EXPECT_DOUBLE_EQ(size.y(), 10.0);
        EXPECT_GE(s.movers.size(), 3u);
        EXPECT_LE(s.movers.size(), 5u);
        EXPECT_LE(s.scenario.boxes.size(), 2u);
        withStatics += !s.scenario.boxes.empty();
        for (const MovingObstacle &o : s.movers)
        {
            EXPECT_GE(o.size.x(), 0.6);
            EXPECT_LE(o.size.x(), 1.0);
            EXPECT_DOUBLE_EQ(o.size.x(), o.size.y());
            EXPECT_GE((o.to - o.from).norm(), 3.0);
            EXPECT_LE((o.to - o.from).norm(), 7.0);
            EXPECT_GE(o.speed, 0.3);
            EXPECT_LE(o.speed, 0.7);
            EXPECT_GE(trackDistanceTo(o, at(s.scenario.start)), 1.5);
            EXPECT_GE(trackDistanceTo(o, at(s.scenario.goal)), 1.5);
        }
        EXPECT_TRUE(staticWay(s, s.scenario.planningRadius(), 0.05));
        const bool ring = readFile(files[i]).find("ringed by tracks") != std::string::npos;
        EXPECT_EQ(ring, i % 4 == 3);
        if (ring)
        {
            ++ringed;
            // The first two tracks cut the start off from the goal: every way out crosses one of them.
            ASSERT_TRUE(axisAligned(s.movers[0]) && axisAligned(s.movers[1]));
            EXPECT_FALSE(staticWay(s, s.scenario.uavRadius, 0.05, {axisTrack(s.movers[0]), axisTrack(s.movers[1])}));
        }
    }
    EXPECT_EQ(ringed, 10);
    EXPECT_GT(withStatics, 0);
}

TEST(ScenarioGenerator, T6LikeFilesLoadAndKeepTheFamilyConstraints)
{
    const auto files = writeGeneratedScenarios(ScenarioFamily::T6Like, 12, 3, scratch("t6"));
    for (const std::string &file : files)
    {
        SCOPED_TRACE(file);
        const SimScenario s = loadSimScenario(file);
        expectLimits(s, "maps/t6_fusion_dynamic.yaml");
        EXPECT_EQ(at(s.scenario.bounds.min), Eigen::Vector2d(0, 0));
        EXPECT_EQ(at(s.scenario.bounds.max), Eigen::Vector2d(100, 100));
        EXPECT_GE(s.scenario.boxes.size(), 3u);  // the corridors' walls
        EXPECT_GE(s.movers.size(), 2u);
        EXPECT_LE(s.movers.size(), 3u);
        for (const MovingObstacle &o : s.movers)
        {
            EXPECT_EQ(o.size, Eigen::Vector2d(5, 5));
            EXPECT_DOUBLE_EQ(o.speed, 2.0);
            ASSERT_TRUE(axisAligned(o));
            EXPECT_GE((o.to - o.from).norm(), 5.0);
            EXPECT_GE(trackDistanceTo(o, at(s.scenario.start)), 5.0);
            EXPECT_GE(trackDistanceTo(o, at(s.scenario.goal)), 5.0);
            for (const Box &b : s.scenario.boxes)  // in a corridor: clear of every wall
                EXPECT_GT(rectGap(axisTrack(o), rectOf(b)), 0.0);
        }
        EXPECT_TRUE(staticWay(s, s.scenario.planningRadius(), 0.5));
    }
}

TEST(ScenarioGenerator, BadArgumentsAreInputErrorsNamingTheField)
{
    try
    {
        parseScenarioFamily("t5-like");
        FAIL() << "expected an InputError";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.field(), "FAMILY");
        EXPECT_NE(e.reason().find("t4-like"), std::string::npos);
        EXPECT_NE(e.reason().find("t6-like"), std::string::npos);
    }
    EXPECT_THROW(writeGeneratedScenarios(ScenarioFamily::T4Like, 0, 1, scratch("zero")), InputError);
    const std::string blocker = scratch("file");
    std::ofstream(blocker) << "a file, not a folder";
    EXPECT_THROW(writeGeneratedScenarios(ScenarioFamily::T4Like, 1, 1, blocker + "/sub"), InputError);
}
