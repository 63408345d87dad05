// BGO-RRT and BGO-RRT-Connect in 3D on the public voxel maps (Moving AI's Warframe "Complex", ETH's OctoMap
// forest), through the scenario files in maps/ and the project's FCL validity. Every returned path is audited
// here without the World: exactly (BoxWorldFixture's Liang-Barsky test) against the merged boxes themselves, and
// for the clearance the UAV needs, by each segment's distance to every box (support/BoxClearance.h).

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "BoxWorldFixture.h"
#include "support/BoxClearance.h"
#include "bgonav/ompl_plugins/BGORRT.h"
#include "bgonav/ompl_plugins/BGORRTConnect.h"
#include "bgonav/ompl_plugins/WorldValidity.h"
#include "bgonav/world/Scenario.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    Eigen::Vector3d positionOf(const ob::State *s)
    {
        const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return {v[0], v[1], v[2]};
    }

    /** \brief The exact segment-box test of BoxWorldFixture.h (Liang-Barsky, touching counts). */
    bool segmentEntersBox(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const bgonav::Box &box)
    {
        const bgotest::AABB aabb{{box.min.x(), box.min.y(), box.min.z()}, {box.max.x(), box.max.y(), box.max.z()}};
        return bgotest::segmentHitsBox({a.x(), a.y(), a.z()}, {b.x(), b.y(), b.z()}, aabb, true);
    }

    /** \brief The audit: "" when the path stays inside the bounds, no segment passes through a box and every
        segment keeps at least `radius` (less 1e-9) from every box; else what is wrong. */
    std::string pathProblem(const og::PathGeometric &path, const bgonav::Scenario &s, double radius)
    {
        if (path.getStateCount() < 2)
            return "fewer than 2 states";
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const std::string where = "segment " + std::to_string(i);
            const Eigen::Vector3d p = positionOf(path.getState(i));
            for (int a = 0; a < 3; ++a)
                if (!(p[a] >= s.bounds.min[a] - 1e-9 && p[a] <= s.bounds.max[a] + 1e-9))
                    return "state " + std::to_string(i) + " out of bounds";
            if (i + 1 == path.getStateCount())
                break;
            const Eigen::Vector3d q = positionOf(path.getState(i + 1));
            for (const bgonav::Box &box : s.boxes)
            {
                if (segmentEntersBox(p, q, box))
                    return where + " passes through a box";
                // Only boxes near the segment can come within the radius.
                const Eigen::Vector3d lo = p.cwiseMin(q).array() - radius, hi = p.cwiseMax(q).array() + radius;
                if ((box.max.array() < lo.array()).any() || (box.min.array() > hi.array()).any())
                    continue;
                if (box_clearance::segmentBoxDistance(p, q, box) < radius - 1e-9)
                    return where + " comes closer than the radius to a box";
            }
        }
        return "";
    }

    ob::SpaceInformationPtr spaceFor(const bgonav::Scenario &s)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(3);
        ob::RealVectorBounds bounds(3);
        for (int a = 0; a < 3; ++a)
        {
            bounds.setLow(a, s.bounds.min[a]);
            bounds.setHigh(a, s.bounds.max[a]);
        }
        space->setBounds(bounds);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        bgonav::useWorld(si, std::make_shared<const bgonav::World>(s.makeWorld()), s.planningRadius());
        si->setup();
        return si;
    }

    void solveAndAudit(const std::string &scenarioFile, bool connect)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const bgonav::Scenario s = bgonav::loadScenario(std::string(BGONAV_SOURCE_DIR) + "/maps/" + scenarioFile);
        ASSERT_EQ(s.dimension, 3);
        const ob::SpaceInformationPtr si = spaceFor(s);
        // Not a free flight: the straight line fails the audit, so the planner has to go around.
        og::PathGeometric straight(si);
        for (const Eigen::Vector3d &p : {s.start, s.goal})
        {
            ob::ScopedState<> st(si->getStateSpace());
            for (int a = 0; a < 3; ++a)
                st[a] = p[a];
            straight.append(st.get());
        }
        EXPECT_NE(pathProblem(straight, s, s.planningRadius()), "");
        for (int run = 0; run < 3; ++run)
        {
            SCOPED_TRACE(scenarioFile + " run " + std::to_string(run));
            ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
            for (int a = 0; a < 3; ++a)
            {
                start[a] = s.start[a];
                goal[a] = s.goal[a];
            }
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            pdef->setStartAndGoalStates(start, goal);
            ob::PlannerPtr planner;
            if (connect)
                planner = std::make_shared<bgonav::BGORRTConnect>(si);
            else
                planner = std::make_shared<bgonav::BGORRT>(si);
            planner->setProblemDefinition(pdef);
            planner->setup();
            ASSERT_EQ(planner->solve(ob::timedPlannerTerminationCondition(30.0)), ob::PlannerStatus::EXACT_SOLUTION);
            const auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
            ASSERT_TRUE(path);
            EXPECT_LT((positionOf(path->getState(0)) - s.start).norm(), 1e-9);
            EXPECT_LT((positionOf(path->getState(path->getStateCount() - 1)) - s.goal).norm(), 1e-9);
            EXPECT_EQ(pathProblem(*path, s, s.planningRadius()), "");
            // The processed path is a real shortcut of a tree branch: never shorter than the straight line.
            EXPECT_GE(path->length(), (s.goal - s.start).norm() - 1e-9);
        }
    }
}  // namespace

TEST(VoxelMapPlanning, BGORRTConnectSolvesTheWarframeMapWithAClearPath) { solveAndAudit("warframe_complex.yaml", true); }
TEST(VoxelMapPlanning, BGORRTSolvesTheWarframeMapWithAClearPath) { solveAndAudit("warframe_complex.yaml", false); }
TEST(VoxelMapPlanning, BGORRTConnectSolvesTheForestWithAClearPath) { solveAndAudit("forest0.yaml", true); }
TEST(VoxelMapPlanning, BGORRTSolvesTheForestWithAClearPath) { solveAndAudit("forest0.yaml", false); }

TEST(VoxelMapPlanning, TheAuditsClearanceIsTheSegmentsTrueDistance)
{
    bgonav::Box unit;
    unit.max = Eigen::Vector3d::Ones();
    // Past a face, past an edge, past a corner, through the box, and a segment whose ends are both far but whose
    // middle comes close.
    EXPECT_NEAR(box_clearance::segmentBoxDistance({2, -1, 0.5}, {2, 2, 0.5}, unit), 1.0, 1e-9);
    EXPECT_NEAR(box_clearance::segmentBoxDistance({1.5, 1.5, -1}, {1.5, 1.5, 3}, unit), std::sqrt(0.5), 1e-9);
    EXPECT_NEAR(box_clearance::segmentBoxDistance({2, 2, 2}, {3, 3, 3}, unit), std::sqrt(3.0), 1e-9);
    EXPECT_NEAR(box_clearance::segmentBoxDistance({-1, 0.5, 0.5}, {2, 0.5, 0.5}, unit), 0.0, 1e-9);
    EXPECT_NEAR(box_clearance::segmentBoxDistance({-5, 1.2, 0.5}, {6, 1.2, 0.5}, unit), 0.2, 1e-9);
}
