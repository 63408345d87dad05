// GridAStar / GridDijkstra: optimal octile lengths on hand-made maps and on Moving AI scenarios, paths
// checked exactly by the test's own geometry, parameters, failure statuses, 3D lattices.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include "bgonav/ompl_plugins/GridAStar.h"
#include "bgonav/ompl_plugins/GridDijkstra.h"
#include "TestWorlds.h"

using namespace testworlds;
namespace ob = ompl::base;

namespace
{
    const std::string dataDir = BGONAV_DATA_DIR;

    struct Quiet
    {
        Quiet()
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }
    } quiet;

    /** Every state valid and every segment free, by the test's geometry. */
    void expectGridPathValid(const CharGrid &grid, const ompl::geometric::PathGeometric &path)
    {
        auto si = gridSpace(grid);
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            ASSERT_TRUE(si->isValid(path.getState(i))) << "state " << i;
        for (std::size_t i = 1; i < path.getStateCount(); ++i)
            ASSERT_TRUE(si->checkMotion(path.getState(i - 1), path.getState(i))) << "segment " << i;
    }

    using Result = LatticeResult;

    template <typename PlannerT>
    Result runGrid(const CharGrid &grid, int sx, int sy, int gx, int gy, double resolution = 1.0)
    {
        return runLattice<PlannerT>(gridSpace(grid), {sx + 0.5, sy + 0.5, 0}, {gx + 0.5, gy + 0.5, 0}, resolution);
    }

    void expectOptimal(const CharGrid &grid, const Scenario &s, std::uint64_t *astarExpanded = nullptr)
    {
        SCOPED_TRACE("bucket " + std::to_string(s.bucket) + " (" + std::to_string(s.sx) + "," +
                     std::to_string(s.sy) + ")->(" + std::to_string(s.gx) + "," + std::to_string(s.gy) + ")");
        const double tol = std::max(1e-6 * s.optimal, s.printedTolerance);
        const Result a = runGrid<bgonav::GridAStar>(grid, s.sx, s.sy, s.gx, s.gy);
        ASSERT_EQ(a.status, ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_NEAR(a.length, s.optimal, tol);
        expectGridPathValid(grid, *a.path);
        const Result d = runGrid<bgonav::GridDijkstra>(grid, s.sx, s.sy, s.gx, s.gy);
        ASSERT_EQ(d.status, ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_NEAR(d.length, s.optimal, tol);
        expectGridPathValid(grid, *d.path);
        EXPECT_GE(d.expanded, a.expanded);
        if (astarExpanded)
            *astarExpanded = a.expanded;
    }

    /** Problems of the given buckets (all of the largest if buckets is empty), at most perBucket each. */
    std::vector<Scenario> pick(const std::vector<Scenario> &all, std::vector<int> buckets, std::size_t perBucket)
    {
        int largest = 0;
        for (const auto &s : all)
            largest = std::max(largest, s.bucket);
        if (buckets.empty())
            buckets.push_back(largest);
        std::vector<Scenario> out;
        for (int b : buckets)
        {
            std::size_t n = 0;
            for (const auto &s : all)
                if (s.bucket == (b < 0 ? largest : b) && n < perBucket)
                {
                    out.push_back(s);
                    ++n;
                }
        }
        return out;
    }
}  // namespace

TEST(GridSearch, NoCornerCutting)
{
    const auto grid = CharGrid::fromRows({".@", ".."});
    const Result a = runGrid<bgonav::GridAStar>(grid, 0, 0, 1, 1);
    ASSERT_EQ(a.status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(a.length, 2.0, 1e-12);  // the diagonal would touch the blocked cell's corner
    expectGridPathValid(grid, *a.path);
}

TEST(GridSearch, HandMadeWallDetour)
{
    const auto grid = CharGrid::fromRows({".....", "@@@@.", "....."});
    // (0,0) -> (4,0) -> (4,1) -> (4,2) -> (0,2); diagonals past the wall end would cut its corner.
    for (const Result &r :
         {runGrid<bgonav::GridAStar>(grid, 0, 0, 0, 2), runGrid<bgonav::GridDijkstra>(grid, 0, 0, 0, 2)})
    {
        ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_NEAR(r.length, 10.0, 1e-12);
        expectGridPathValid(grid, *r.path);
    }
}

TEST(GridSearch, HandMadeOpenOctile)
{
    const auto grid = CharGrid::fromRows(std::vector<std::string>(10, std::string(12, '.')));
    const Result a = runGrid<bgonav::GridAStar>(grid, 0, 0, 9, 5);
    ASSERT_EQ(a.status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(a.length, 5.0 * std::sqrt(2.0) + 4.0, 1e-12);
    // On an open map A* with a consistent heuristic and deep tie-breaking expands little more than the path.
    EXPECT_LT(a.expanded, 30u);
    const Result d = runGrid<bgonav::GridDijkstra>(grid, 0, 0, 9, 5);
    EXPECT_NEAR(d.length, a.length, 1e-12);
    EXPECT_GT(d.expanded, a.expanded);
}

TEST(GridSearch, MovingAiRandom32)
{
    const auto grid = CharGrid::load(dataDir + "/movingai/mapf/random-32-32-20.map");
    const auto all = loadScenarios(dataDir + "/movingai/mapf/random-32-32-20-random-1.scen");
    ASSERT_FALSE(all.empty());
    int count = 0;
    for (const auto &s : pick(all, {5, 10, -1}, 2))
    {
        expectOptimal(grid, s);
        ++count;
    }
    EXPECT_GE(count, 5);
}

TEST(GridSearch, MovingAiDen312d)
{
    const auto grid = CharGrid::load(dataDir + "/movingai/dao/den312d.map");
    const auto all = loadScenarios(dataDir + "/movingai/dao/den312d.map.scen");
    int count = 0;
    for (const auto &s : pick(all, {3, 15, -1}, 3))
    {
        expectOptimal(grid, s);
        ++count;
    }
    EXPECT_EQ(count, 9);
}

TEST(GridSearch, MovingAiRandom512LargestBucket)
{
    const auto grid = CharGrid::load(dataDir + "/movingai/random/random512-10-0.map");
    const auto all = loadScenarios(dataDir + "/movingai/random/random512-10-0.map.scen");
    int count = 0;
    for (const auto &s : pick(all, {-1}, 4))
    {
        expectOptimal(grid, s);
        ++count;
    }
    EXPECT_EQ(count, 4);
}

TEST(GridSearch, MovingAiMaze512)
{
    // Corridors one cell wide: every diagonal past a corner is forbidden.
    const auto grid = CharGrid::load(dataDir + "/movingai/maze/maze512-1-0.map");
    const auto all = loadScenarios(dataDir + "/movingai/maze/maze512-1-0.map.scen");
    for (const auto &s : pick(all, {40}, 2))
        expectOptimal(grid, s);
}

TEST(GridSearch, ParamsByStringTakeEffect)
{
    const auto grid = CharGrid::fromRows(std::vector<std::string>(4, std::string(20, '.')));
    auto si = gridSpace(grid);
    for (double res : {1.0, 2.0})
    {
        auto pdef = problem(si, {0.5, 0.5, 0}, {16.5, 0.5, 0});
        bgonav::GridAStar planner(si);
        ASSERT_TRUE(planner.params().setParam("resolution", std::to_string(res)));
        EXPECT_DOUBLE_EQ(planner.getResolution(), res);
        planner.setProblemDefinition(pdef);
        ASSERT_EQ(planner.solve(ob::timedPlannerTerminationCondition(5.0)), ob::PlannerStatus::EXACT_SOLUTION);
        // A straight corridor of 16 m: 16 / res lattice steps.
        EXPECT_EQ(solutionPath(pdef)->getStateCount(), std::size_t(16 / res) + 1);
    }
}

TEST(GridSearch, BadValuesRefused)
{
    const auto grid = CharGrid::fromRows({"...."});
    auto si = gridSpace(grid);
    bgonav::GridDijkstra planner(si);
    planner.setResolution(0.5);
    planner.setResolution(-1.0);
    EXPECT_DOUBLE_EQ(planner.getResolution(), 0.5);
    planner.setResolution(std::numeric_limits<double>::quiet_NaN());
    EXPECT_DOUBLE_EQ(planner.getResolution(), 0.5);
    planner.params().setParam("resolution", "-3");
    EXPECT_DOUBLE_EQ(planner.getResolution(), 0.5);
    bool accepted = true;
    try  // OMPL 1.5.2's stod throws on text that is not a number; either way it must not be taken
    {
        accepted = planner.params().setParam("resolution", "abc");
    }
    catch (const std::exception &)
    {
        accepted = false;
    }
    EXPECT_FALSE(accepted);
    EXPECT_DOUBLE_EQ(planner.getResolution(), 0.5);
    EXPECT_FALSE(planner.params().setParam("no_such_param", "1"));
}

TEST(GridSearch, AutoResolutionIsOnePercentOfLongestSide)
{
    auto si = makeSpace(2, {0, 0, 0}, {200, 50, 0});
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    bgonav::GridAStar planner(si);
    planner.setup();
    EXPECT_DOUBLE_EQ(planner.getResolution(), 2.0);
}

TEST(GridSearch, NothingValidButStartAndGoalTerminates)
{
    auto si = makeSpace(2, {0, 0, 0}, {50, 50, 0});
    si->setStateValidityChecker(
        [](const ob::State *s)
        {
            const Vec p = pos(s, 2);
            return (p[0] == 1 && p[1] == 1) || (p[0] == 40 && p[1] == 40);
        });
    si->setup();
    for (bool heuristic : {true, false})
    {
        auto pdef = problem(si, {1, 1, 0}, {40, 40, 0});
        std::unique_ptr<bgonav::GridSearch> planner;
        if (heuristic)
            planner = std::make_unique<bgonav::GridAStar>(si);
        else
            planner = std::make_unique<bgonav::GridDijkstra>(si);
        planner->setProblemDefinition(pdef);
        const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(10.0));
        EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);  // OMPL 1.5.2: "failed to find a solution"
        EXPECT_TRUE(planner->searchExhausted());
        EXPECT_FALSE(pdef->hasSolution());
        EXPECT_EQ(planner->getExpandedNodes(), 1u);
    }
}

TEST(GridSearch, InterruptedSearchResumes)
{
    const auto grid = CharGrid::load(dataDir + "/movingai/random/random512-10-0.map");
    const auto s = pick(loadScenarios(dataDir + "/movingai/random/random512-10-0.map.scen"), {-1}, 1).front();
    auto si = gridSpace(grid);
    auto pdef = problem(si, {s.sx + 0.5, s.sy + 0.5, 0}, {s.gx + 0.5, s.gy + 0.5, 0});
    bgonav::GridDijkstra planner(si);
    planner.setResolution(1.0);
    planner.setProblemDefinition(pdef);
    int calls = 0;
    ob::PlannerStatus status;
    do
    {
        // Stops after a handful of polls each time; the search must go on where it stopped.
        int polls = 0;
        status = planner.solve(ob::PlannerTerminationCondition([&polls] { return ++polls > 200; }));
        ++calls;
        if (status == ob::PlannerStatus::TIMEOUT)
        {
            EXPECT_FALSE(planner.searchExhausted());
        }
    } while (status == ob::PlannerStatus::TIMEOUT && calls < 10000);
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(calls, 3);
    EXPECT_NEAR(solutionPath(pdef)->length(), s.optimal, std::max(1e-6 * s.optimal, s.printedTolerance));
}

TEST(GridSearch, InvalidStartAndGoal)
{
    const auto grid = CharGrid::fromRows({"..@", "..."});
    auto si = gridSpace(grid);
    {
        auto pdef = problem(si, {2.5, 0.5, 0}, {0.5, 0.5, 0});
        bgonav::GridAStar planner(si);
        planner.setProblemDefinition(pdef);
        EXPECT_EQ(planner.solve(1.0), ob::PlannerStatus::INVALID_START);
    }
    {
        auto pdef = problem(si, {0.5, 0.5, 0}, {2.5, 0.5, 0});
        bgonav::GridAStar planner(si);
        planner.setProblemDefinition(pdef);
        EXPECT_EQ(planner.solve(1.0), ob::PlannerStatus::INVALID_GOAL);
    }
}

TEST(GridSearch, OffLatticeGoalIsConnected)
{
    BoxMap map;
    map.high = {10, 10, 0};
    map.boxes.push_back(Box{{4, 0, 0}, {5, 7, 0}});
    auto si = boxSpace(map);
    auto pdef = problem(si, {1, 1, 0}, {8.3, 2.7, 0});
    bgonav::GridAStar planner(si);
    planner.setResolution(0.5);
    planner.setProblemDefinition(pdef);
    ASSERT_EQ(planner.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    auto path = solutionPath(pdef);
    const Vec last = pos(path->getState(path->getStateCount() - 1), 2);
    EXPECT_DOUBLE_EQ(last[0], 8.3);
    EXPECT_DOUBLE_EQ(last[1], 2.7);
    for (std::size_t i = 1; i < path->getStateCount(); ++i)
        EXPECT_TRUE(map.segmentFree(pos(path->getState(i - 1), 2), pos(path->getState(i), 2)));
    // It must pass above the wall (y >= 7).
    double maxY = 0;
    for (std::size_t i = 0; i < path->getStateCount(); ++i)
        maxY = std::max(maxY, pos(path->getState(i), 2)[1]);
    EXPECT_GT(maxY, 7.0);
}

namespace
{
    class RightHalf : public ob::GoalRegion
    {
    public:
        explicit RightHalf(const ob::SpaceInformationPtr &si) : ob::GoalRegion(si)
        {
            setThreshold(1e-9);  // GoalRegion::isSatisfied is distanceGoal < threshold
        }
        double distanceGoal(const ob::State *s) const override
        {
            return std::max(0.0, 8.0 - pos(s, 2)[0]);
        }
    };
}  // namespace

TEST(GridSearch, GoalRegionWithoutStates)
{
    BoxMap map;
    map.high = {10, 10, 0};
    auto si = boxSpace(map);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(si->getStateSpace());
    start[0] = 1;
    start[1] = 5;
    pdef->addStartState(start);
    pdef->setGoal(std::make_shared<RightHalf>(si));
    bgonav::GridAStar planner(si);
    planner.setResolution(1.0);
    planner.setProblemDefinition(pdef);
    ASSERT_EQ(planner.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(solutionPath(pdef)->length(), 7.0, 1e-12);
    EXPECT_LE(planner.getExpandedNodes(), 10u);
}

TEST(GridSearch, Lattice3D)
{
    BoxMap map;
    map.dim = 3;
    map.high = {10, 10, 10};
    // A wall at x in [4,6] with a window only at the top (z > 8).
    map.boxes.push_back(Box{{4, 0, 0}, {6, 10, 8}});
    auto si = boxSpace(map);
    auto pdef = problem(si, {1, 5, 1}, {9, 5, 1});
    bgonav::GridAStar astar(si);
    astar.setResolution(1.0);
    astar.setProblemDefinition(pdef);
    ASSERT_EQ(astar.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    auto path = solutionPath(pdef);
    for (std::size_t i = 1; i < path->getStateCount(); ++i)
        ASSERT_TRUE(map.segmentFree(pos(path->getState(i - 1), 3), pos(path->getState(i), 3)));
    double maxZ = 0;
    for (std::size_t i = 0; i < path->getStateCount(); ++i)
        maxZ = std::max(maxZ, pos(path->getState(i), 3)[2]);
    EXPECT_GE(maxZ, 9.0);  // over the wall through the window, on lattice nodes (z = 9)
    const double aLength = path->length();

    auto pdef2 = problem(si, {1, 5, 1}, {9, 5, 1});
    bgonav::GridDijkstra dijkstra(si);
    dijkstra.setResolution(1.0);
    dijkstra.setProblemDefinition(pdef2);
    ASSERT_EQ(dijkstra.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(solutionPath(pdef2)->length(), aLength, 1e-9);
    EXPECT_GE(dijkstra.getExpandedNodes(), astar.getExpandedNodes());
    // Any path must climb from (1, z=1) to the wall top (x=4, z>8) and back down: Euclidean bound.
    EXPECT_GT(aLength, 2.0 * std::sqrt(9.0 + 49.0) + 2.0);
}

TEST(GridSearch, Lattice3DOpenDiagonal)
{
    BoxMap map;
    map.dim = 3;
    map.high = {5, 5, 5};
    auto si = boxSpace(map);
    auto pdef = problem(si, {0, 0, 0}, {3, 3, 3});
    bgonav::GridAStar planner(si);
    planner.setResolution(1.0);
    planner.setProblemDefinition(pdef);
    ASSERT_EQ(planner.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(solutionPath(pdef)->length(), 3.0 * std::sqrt(3.0), 1e-12);
    EXPECT_EQ(solutionPath(pdef)->getStateCount(), 4u);
}

TEST(GridSearch, PlannerDataReportsExpandedNodes)
{
    const auto grid = CharGrid::load(dataDir + "/movingai/dao/den312d.map");
    const auto s = pick(loadScenarios(dataDir + "/movingai/dao/den312d.map.scen"), {-1}, 1).front();
    auto si = gridSpace(grid);
    auto pdef = problem(si, {s.sx + 0.5, s.sy + 0.5, 0}, {s.gx + 0.5, s.gy + 0.5, 0});
    bgonav::GridAStar planner(si);
    planner.setResolution(1.0);
    planner.setProblemDefinition(pdef);
    ASSERT_TRUE(planner.solve(5.0));
    ob::PlannerData data(si);
    planner.getPlannerData(data);
    ASSERT_EQ(data.properties.count("expanded nodes INTEGER"), 1u);
    EXPECT_EQ(data.properties["expanded nodes INTEGER"], std::to_string(planner.getExpandedNodes()));
    // expanded nodes, plus the goal state when the last step was a goal connection
    EXPECT_GE(data.numVertices(), planner.getExpandedNodes());
    EXPECT_LE(data.numVertices(), planner.getExpandedNodes() + 1);
    EXPECT_EQ(data.numStartVertices(), 1u);
    EXPECT_EQ(data.numGoalVertices(), 1u);
    planner.clear();
    EXPECT_EQ(planner.getExpandedNodes(), 0u);
    // clear() then solve again gives the same length.
    pdef->clearSolutionPaths();
    ASSERT_TRUE(planner.solve(5.0));
    EXPECT_NEAR(solutionPath(pdef)->length(), s.optimal, std::max(1e-6 * s.optimal, s.printedTolerance));
}
