// BGO-RRT-Connect's anytime mode: after its first path it keeps exploring and reports every shorter path through
// the problem definition's intermediate-solution callback, as RRT* and BIT* do. Paths are audited with the
// analytic box test of BoxWorldFixture.h. Time limits here only bound a test that would otherwise hang; every
// assertion holds however fast the machine is (the searches end on a count of reports or on the objective).

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/util/Console.h>

#include "BoxWorldFixture.h"
#include "bgonav/ompl_plugins/BGORRTConnect.h"

using namespace bgotest;

namespace
{
    /** BGO-RRT-Connect at range 2 on the reference map from (0, 0) to (85, 30), recording every report. */
    struct AnytimeConnect
    {
        BoxWorld world{SpaceKind::R2, referenceBoxes(), P3{0, 0, 0}, P3{100, 100, 0}};
        ob::SpaceInformationPtr si{world.makeSpaceInformation()};
        std::shared_ptr<bgonav::BGORRTConnect> planner{std::make_shared<bgonav::BGORRTConnect>(si)};
        ob::ProblemDefinitionPtr pdef{std::make_shared<ob::ProblemDefinition>(si)};
        std::vector<double> costs;
        std::vector<og::PathGeometric> paths;

        AnytimeConnect()
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            pdef->setStartAndGoalStates(stateAt(si, SpaceKind::R2, {0, 0, 0}), stateAt(si, SpaceKind::R2, {85, 30, 0}));
            pdef->setIntermediateSolutionCallback(
                [this](const ob::Planner *, const std::vector<const ob::State *> &states, const ob::Cost cost)
                {
                    costs.push_back(cost.value());
                    og::PathGeometric path(si);
                    for (const ob::State *s : states)
                        path.append(s);
                    paths.push_back(path);
                });
            EXPECT_TRUE(planner->params().setParam("range", "2"));
            planner->setProblemDefinition(pdef);
        }

        /** Ends the solve once `reports` paths were reported (or, as a guard only, after a minute). */
        ob::PlannerStatus solveUntilReports(std::size_t reports)
        {
            return planner->solve(afterReports(costs, reports));
        }

        /** Connections between the trees in the planner data (start-tree vertex -> goal-tree vertex edges). */
        int bridges() const
        {
            ob::PlannerData data(si);
            planner->getPlannerData(data);
            return treeBridges(data);
        }
    };
}  // namespace

TEST(BGORRTConnectAnytime, OffByDefaultAndSetByStringWithTheGraphItNeeds)
{
    AnytimeConnect a;
    EXPECT_FALSE(a.planner->getAnytime());
    ASSERT_TRUE(a.planner->params().setParam("anytime", "1"));
    EXPECT_TRUE(a.planner->getAnytime());
    EXPECT_EQ(a.planner->params().getParam("anytime")->getValue(), "1");
    a.planner->setup();
    // graph_neighbors 0 cannot shorten anything: setup() chooses the large-map setting's k
    EXPECT_EQ(a.planner->getGraphNeighbors(), bgonav::BGORRTConnect::kAnytimeGraphNeighbors);
    EXPECT_EQ(a.planner->getAnytimeGrowth(), 1.25);
    for (const char *bad : {"1", "0.5", "-2"})
        EXPECT_FALSE(a.planner->params().setParam("anytime_growth", bad)) << bad;
    EXPECT_FALSE(a.planner->setAnytimeGrowth(std::nan("")));
    EXPECT_FALSE(a.planner->setAnytimeGrowth(std::numeric_limits<double>::infinity()));
    ASSERT_TRUE(a.planner->params().setParam("anytime_growth", "1.5"));
    EXPECT_EQ(a.planner->getAnytimeGrowth(), 1.5);
    // one the user chose is kept
    AnytimeConnect b;
    ASSERT_TRUE(b.planner->params().setParam("anytime", "true"));
    ASSERT_TRUE(b.planner->params().setParam("graph_neighbors", "3"));
    b.planner->setup();
    EXPECT_EQ(b.planner->getGraphNeighbors(), 3u);
}

TEST(BGORRTConnectAnytime, ReportsOnlyShorterValidPathsAndReturnsTheLast)
{
    AnytimeConnect a;
    ASSERT_TRUE(a.planner->params().setParam("anytime", "1"));
    // Unprocessed, the trees' first path is a jagged branch that the graph over more states keeps shortening
    // (processed, it is often already the shortest this map has, and nothing would be reported after it).
    ASSERT_TRUE(a.planner->params().setParam("prune", "false"));
    ASSERT_TRUE(a.planner->params().setParam("smooth", "false"));
    ASSERT_EQ(a.solveUntilReports(3), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_EQ(a.costs.size(), 3u) << "the exploration stopped improving the first path";
    for (std::size_t i = 0; i < a.paths.size(); ++i)
    {
        std::string why;
        EXPECT_TRUE(a.world.pathFree(a.paths[i], &why)) << "report " << i << ": " << why;
        EXPECT_NEAR(a.paths[i].length(), a.costs[i], 1e-9 * a.costs[i]);
        EXPECT_LT(dist(positionOf(SpaceKind::R2, a.paths[i].getState(0)), P3{0, 0, 0}), 1e-9);
        EXPECT_LT(dist(positionOf(SpaceKind::R2, a.paths[i].getState(a.paths[i].getStateCount() - 1)),
                       P3{85, 30, 0}),
                  1e-9);
        if (i > 0)
        {
            EXPECT_LT(a.costs[i], a.costs[i - 1]) << "report " << i;
        }
    }
    // the problem definition's best solution is the last report
    const auto *best = a.pdef->getSolutionPath()->as<og::PathGeometric>();
    EXPECT_NEAR(best->length(), a.costs.back(), 1e-9 * a.costs.back());
    EXPECT_GT(a.bridges(), 1);  // the trees went on growing and connecting after the first connection
}

TEST(BGORRTConnectAnytime, ASatisfiedObjectiveEndsTheSolveAtTheFirstPath)
{
    AnytimeConnect a;
    ASSERT_TRUE(a.planner->params().setParam("anytime", "1"));
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(a.si);
    objective->setCostThreshold(ob::Cost(1e9));  // any path satisfies it
    a.pdef->setOptimizationObjective(objective);
    // No count ends this solve: only the satisfied objective can end it before the guard's minute.
    ASSERT_EQ(a.planner->solve(ob::timedPlannerTerminationCondition(60.)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(a.costs.size(), 1u);
    EXPECT_EQ(a.bridges(), 1);
    std::string why;
    EXPECT_TRUE(a.world.pathFree(*a.pdef->getSolutionPath()->as<og::PathGeometric>(), &why)) << why;
}

TEST(BGORRTConnectAnytime, KinematicConstraintsTurnItOffLikeTheGraph)
{
    // The graph joins states without the turn test, so under constraints the planner stops at its first path.
    AnytimeConnect a;
    ASSERT_TRUE(a.planner->params().setParam("anytime", "1"));
    ASSERT_TRUE(a.planner->params().setParam("max_turn_angle", "60"));
    ASSERT_EQ(a.planner->solve(ob::timedPlannerTerminationCondition(60.)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(a.bridges(), 1);
    EXPECT_EQ(a.costs.size(), 1u);
}
