// ExploredGraph: the lazy shortest-path search BGO-RRT-Connect runs over its trees' states (graph_neighbors), and
// the planner's use of it. Paths are audited with the analytic box test of BoxWorldFixture.h.

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include "BoxWorldFixture.h"
#include "bgonav/ompl_plugins/BGORRTConnect.h"
#include "bgonav/ompl_plugins/ExploredGraph.h"

using namespace bgotest;

namespace
{
    /** A box across the straight line (0,0) -> (10,0) (grown by the fixture's 0.5); (5,6) passes above it, (5,-4)
        below it. */
    struct Detour
    {
        BoxWorld world{SpaceKind::R2, {{{4, -1.5, 0}, {6, 3, 0}}}, P3{-5, -5, 0}, P3{15, 15, 0}};
        ob::SpaceInformationPtr si{world.makeSpaceInformation()};
        std::vector<ob::ScopedState<>> states;
        Detour()
        {
            for (P3 p : {P3{0, 0, 0}, P3{5, 6, 0}, P3{10, 0, 0}, P3{5, -4, 0}})
                states.push_back(stateAt(si, SpaceKind::R2, p));
        }
    };

    double lengthOf(const og::PathGeometric &path)
    {
        double sum = 0.;
        for (std::size_t i = 1; i < path.getStateCount(); ++i)
            sum += path.getSpaceInformation()->distance(path.getState(i - 1), path.getState(i));
        return sum;
    }

    /** BGO-RRT-Connect on the reference map from (0, 0) to (85, 30), with its problem definition set. */
    struct ReferenceConnect
    {
        BoxWorld world{SpaceKind::R2, referenceBoxes(), P3{0, 0, 0}, P3{100, 100, 0}};
        ob::SpaceInformationPtr si{world.makeSpaceInformation()};
        std::shared_ptr<bgonav::BGORRTConnect> planner{std::make_shared<bgonav::BGORRTConnect>(si)};
        ob::ProblemDefinitionPtr pdef{std::make_shared<ob::ProblemDefinition>(si)};
        ReferenceConnect()
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            pdef->setStartAndGoalStates(stateAt(si, SpaceKind::R2, {0, 0, 0}), stateAt(si, SpaceKind::R2, {85, 30, 0}));
            planner->setProblemDefinition(pdef);
        }
    };
}  // namespace

TEST(ExploredGraph, FindsTheShortestValidPathCheckingOnlyWhatItPops)
{
    Detour d;
    bgonav::ExploredGraph graph(d.si);
    for (auto &s : d.states)
        graph.addVertex(s.get());
    graph.addKnownEdge(0, 1);  // the known detour over the box, 15.6 long
    graph.addKnownEdge(1, 2);
    graph.addCandidatePair(0, 2);  // straight through the box: invalid, 10 long
    graph.addCandidatePair(0, 3);  // under the box: valid, 12.8 long
    graph.addCandidatePair(3, 2);
    graph.addCandidatePair(1, 1);  // self-loop: ignored
    graph.addCandidatePair(1, 0);  // 1 -> 0 is new, 0 -> 1 stays known
    EXPECT_EQ(graph.edgeCount(), 2u + 6u + 1u);

    std::vector<std::size_t> path;
    ASSERT_TRUE(graph.shortestValidPath({0}, {2}, path, ob::plannerNonTerminatingCondition()));
    EXPECT_EQ(path, (std::vector<std::size_t>{0, 3, 2}));
    // 0 -> 2 (refuted), then 0 -> 3 and 3 -> 2; the known edges and 1 -> 0 are never checked
    EXPECT_EQ(graph.checkedEdges(), 3u);
    EXPECT_EQ(graph.refutedEdges(), 1u);

    // A second search reuses what the first learned: no check at all.
    path.clear();
    ASSERT_TRUE(graph.shortestValidPath({0}, {2}, path, ob::plannerNonTerminatingCondition()));
    EXPECT_EQ(path, (std::vector<std::size_t>{0, 3, 2}));
    EXPECT_EQ(graph.checkedEdges(), 3u);
}

TEST(ExploredGraph, FallsBackOnKnownEdgesAndReportsNoPathOrTermination)
{
    Detour d;
    bgonav::ExploredGraph graph(d.si);
    for (auto &s : d.states)
        graph.addVertex(s.get());
    graph.addKnownEdge(0, 1);
    graph.addKnownEdge(1, 2);
    graph.addCandidatePair(0, 2);
    std::vector<std::size_t> path;
    ASSERT_TRUE(graph.shortestValidPath({0}, {2}, path, ob::plannerNonTerminatingCondition()));
    EXPECT_EQ(path, (std::vector<std::size_t>{0, 1, 2}));

    // Vertex 3 has no edge here: no path.
    path.clear();
    EXPECT_FALSE(graph.shortestValidPath({2}, {3}, path, ob::plannerNonTerminatingCondition()));
    EXPECT_TRUE(path.empty());
    // A source that is a target: the path is that one vertex.
    ASSERT_TRUE(graph.shortestValidPath({3}, {3}, path, ob::plannerNonTerminatingCondition()));
    EXPECT_EQ(path, (std::vector<std::size_t>{3}));
    path.clear();
    EXPECT_FALSE(graph.shortestValidPath({0}, {2}, path, ob::PlannerTerminationCondition([] { return true; })));
    EXPECT_TRUE(path.empty());
}

TEST(BGORRTConnectGraph, ParameterByStringAndThePathIsNeverLongerThanTheTreesOwnAndValid)
{
    ReferenceConnect r;
    const BoxWorld &world = r.world;
    const ob::SpaceInformationPtr &si = r.si;
    const auto &planner = r.planner;
    const ob::ProblemDefinitionPtr &pdef = r.pdef;
    EXPECT_EQ(planner->getGraphNeighbors(), 0u);  // off by default: the thesis's path
    ASSERT_TRUE(planner->params().setParam("graph_neighbors", "8"));
    EXPECT_EQ(planner->getGraphNeighbors(), 8u);
    ASSERT_TRUE(planner->params().setParam("range", "2"));
    // Without post-processing the returned path is the graph's, to compare with the trees' own path.
    ASSERT_TRUE(planner->params().setParam("prune", "false"));
    ASSERT_TRUE(planner->params().setParam("smooth", "false"));
    int shorter = 0;
    for (int run = 0; run < 8; ++run)
    {
        planner->clear();
        pdef->clearSolutionPaths();
        ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
        const og::PathGeometric path = *pdef->getSolutionPath()->as<og::PathGeometric>();
        std::string why;
        EXPECT_TRUE(world.pathFree(path, &why)) << why;
        EXPECT_LT(dist(positionOf(SpaceKind::R2, path.getState(0)), P3{0, 0, 0}), 1e-9);
        EXPECT_LT(dist(positionOf(SpaceKind::R2, path.getState(path.getStateCount() - 1)), P3{85, 30, 0}), 1e-9);

        // The trees (with the bridge) form one tree: its unique start -> goal path is the trees' own.
        ob::PlannerData data(si);
        planner->getPlannerData(data);
        std::map<unsigned int, unsigned int> parent;
        std::vector<unsigned int> frontier{data.getStartIndex(0)};
        parent[frontier.front()] = frontier.front();
        while (!frontier.empty())
        {
            const unsigned int v = frontier.back();
            frontier.pop_back();
            std::vector<unsigned int> out;
            data.getEdges(v, out);
            for (unsigned int w : out)
                if (parent.emplace(w, v).second)
                    frontier.push_back(w);
        }
        const unsigned int goal = data.getGoalIndex(0);
        ASSERT_TRUE(parent.count(goal));
        double treeLength = 0.;
        for (unsigned int v = goal; v != parent[v]; v = parent[v])
            treeLength += si->distance(data.getVertex(v).getState(), data.getVertex(parent[v]).getState());
        const double length = lengthOf(path);
        EXPECT_LE(length, treeLength + 1e-9) << "run " << run;
        shorter += length < treeLength - 1e-6 ? 1 : 0;
    }
    EXPECT_GE(shorter, 6);  // measured: the graph shortens the raw tree path in every run on this map
}

TEST(BGORRTConnectGraph, ExploreFactorGrowsTheTreesAfterTheFirstConnectionAndRefusesBadValues)
{
    ReferenceConnect r;
    const BoxWorld &world = r.world;
    const ob::SpaceInformationPtr &si = r.si;
    const auto &planner = r.planner;
    const ob::ProblemDefinitionPtr &pdef = r.pdef;
    auto &params = planner->params();
    EXPECT_EQ(planner->getExploreFactor(), 1.);
    for (const char *bad : {"0.5", "0", "-2"})
        EXPECT_FALSE(params.setParam("explore_factor", bad)) << bad;
    // OMPL 1.5.2's string conversion throws for text such as "nan"; the setter itself refuses NaN and infinity
    EXPECT_FALSE(planner->setExploreFactor(std::nan("")));
    EXPECT_FALSE(planner->setExploreFactor(std::numeric_limits<double>::infinity()));
    EXPECT_EQ(planner->getExploreFactor(), 1.);
    ASSERT_TRUE(params.setParam("range", "2"));
    ASSERT_TRUE(params.setParam("graph_neighbors", "6"));

    auto statesAndBridges = [&](const char *factor)
    {
        EXPECT_TRUE(params.setParam("explore_factor", factor));
        std::vector<double> states;
        int bridged = 0;
        for (int run = 0; run < 5; ++run)
        {
            planner->clear();
            pdef->clearSolutionPaths();
            EXPECT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
            std::string why;
            EXPECT_TRUE(world.pathFree(*pdef->getSolutionPath()->as<og::PathGeometric>(), &why)) << why;
            ob::PlannerData data(si);
            planner->getPlannerData(data);
            states.push_back(data.numVertices());
            bridged += treeBridges(data) > 1 ? 1 : 0;
        }
        std::sort(states.begin(), states.end());
        return std::make_pair(states[2], bridged);
    };
    const auto [once, bridgedOnce] = statesAndBridges("1");
    const auto [thrice, bridgedThrice] = statesAndBridges("3");
    EXPECT_EQ(planner->getExploreFactor(), 3.);
    EXPECT_EQ(bridgedOnce, 0);  // one connection: the solve stops there
    EXPECT_EQ(bridgedThrice, 5);  // connected trees go on connecting while they grow
    // per run at least 3x the states of its first connection; medians of different runs: a margin
    EXPECT_GT(thrice, 2. * once) << once << " -> " << thrice;
}

TEST(BGORRTConnectGraph, ATimeLimitThatEndsTheExplorationStillReturnsTheFirstConnectionsProcessedPath)
{
    ReferenceConnect r;
    const BoxWorld &world = r.world;
    const auto &planner = r.planner;
    const ob::ProblemDefinitionPtr &pdef = r.pdef;
    auto &params = planner->params();
    ASSERT_TRUE(params.setParam("range", "2"));
    ASSERT_TRUE(params.setParam("graph_neighbors", "6"));
    ASSERT_TRUE(params.setParam("explore_factor", "100000"));  // never reached: the time limit ends the search
    ASSERT_TRUE(params.setParam("smooth", "false"));  // so that a pruned path is recognisable by its few vertices
    ASSERT_EQ(planner->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    std::string why;
    EXPECT_TRUE(world.pathFree(path, &why)) << why;
    // a raw branch at range 2 over about 100 m has more than 45 vertices; pruned and tightened, a handful
    EXPECT_LT(path.getStateCount(), 25u);
    EXPECT_LT(dist(positionOf(SpaceKind::R2, path.getState(path.getStateCount() - 1)), P3{85, 30, 0}), 1e-9);
}
