// APFRRT: valid paths (checked with the test's exact geometry), the potential field takes effect,
// parameters, determinism, termination.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <ompl/base/PlannerData.h>
#include <ompl/util/Console.h>

#include "bgonav/ompl_plugins/APFRRT.h"
#include "TestWorlds.h"

using namespace testworlds;
namespace ob = ompl::base;

namespace
{
    struct Quiet
    {
        Quiet()
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }
    } quiet;

    /** 50 x 50 with a few blocks between (1,1) and (45,20), in the spirit of the thesis's T2 map. */
    BoxMap blockMap()
    {
        BoxMap map;
        map.high = {50, 50, 0};
        map.boxes = {Box{{8, 0, 0}, {12, 15, 0}}, Box{{18, 10, 0}, {24, 30, 0}}, Box{{30, 0, 0}, {34, 18, 0}},
                     Box{{38, 22, 0}, {50, 26, 0}}, Box{{26, 35, 0}, {40, 40, 0}}};
        return map;
    }

    struct ApfRun
    {
        ob::PlannerStatus status;
        std::vector<Vec> path;
        std::uint64_t repelled{0};
    };

    ApfRun runApf(const BoxMap &map, const Vec &start, const Vec &goal, std::uint_fast32_t seed,
               const std::map<std::string, std::string> &params = {}, double time = 10.0)
    {
        auto si = boxSpace(map);
        auto pdef = problem(si, start, goal);
        bgonav::APFRRT planner(si);
        planner.setLocalSeed(seed);
        for (const auto &kv : params)
            EXPECT_TRUE(planner.params().setParam(kv.first, kv.second)) << kv.first;
        planner.setProblemDefinition(pdef);
        ApfRun run;
        run.status = planner.solve(ob::timedPlannerTerminationCondition(time));
        run.repelled = planner.getRepelledSteps();
        if (auto path = solutionPath(pdef))
            for (std::size_t i = 0; i < path->getStateCount(); ++i)
                run.path.push_back(pos(path->getState(i), map.dim));
        return run;
    }

    void expectValidPath(const BoxMap &map, const std::vector<Vec> &path, const Vec &start, const Vec &goal,
                         double range)
    {
        ASSERT_GE(path.size(), 2u);
        EXPECT_EQ(path.front(), start);
        EXPECT_EQ(path.back(), goal);
        for (std::size_t i = 1; i < path.size(); ++i)
        {
            ASSERT_TRUE(map.segmentFree(path[i - 1], path[i])) << "segment " << i;
            double len = 0;
            for (unsigned int k = 0; k < map.dim; ++k)
                len += (path[i][k] - path[i - 1][k]) * (path[i][k] - path[i - 1][k]);
            EXPECT_LE(std::sqrt(len), range + 1e-9);
        }
    }
}  // namespace

TEST(APFRRT, FindsValidPathOnBoxMap)
{
    const BoxMap map = blockMap();
    for (std::uint_fast32_t seed : {1u, 2u, 3u})
    {
        const ApfRun run = runApf(map, {1, 1, 0}, {45, 20, 0}, seed, {{"range", "1"}});
        ASSERT_EQ(run.status, ob::PlannerStatus::EXACT_SOLUTION) << "seed " << seed;
        expectValidPath(map, run.path, {1, 1, 0}, {45, 20, 0}, 1.0);
        EXPECT_GT(run.repelled, 0u);
    }
}

TEST(APFRRT, DeterministicForFixedSeed)
{
    const BoxMap map = blockMap();
    const ApfRun a = runApf(map, {1, 1, 0}, {45, 20, 0}, 77, {{"range", "1"}});
    const ApfRun b = runApf(map, {1, 1, 0}, {45, 20, 0}, 77, {{"range", "1"}});
    ASSERT_EQ(a.status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(a.path, b.path);
}

TEST(APFRRT, AttractionPullsTowardTheGoal)
{
    BoxMap open;
    open.high = {100, 100, 0};
    // Strong attraction, no goal bias: the tree grows nearly straight to the goal.
    const ApfRun pulled =
        runApf(open, {5, 5, 0}, {95, 50, 0}, 4, {{"range", "2"}, {"attraction", "1"}, {"goal_bias", "0"}});
    ASSERT_EQ(pulled.status, ob::PlannerStatus::EXACT_SOLUTION);
    const double straight = std::hypot(90.0, 45.0);
    EXPECT_LE(double(pulled.path.size() - 1) * 2.0, straight * 1.1 + 2.0);
    // Without attraction it is a plain RRT with goal bias, and wanders more (many seeds: all longer).
    const ApfRun plain =
        runApf(open, {5, 5, 0}, {95, 50, 0}, 4, {{"range", "2"}, {"attraction", "0"}, {"goal_bias", "0.05"}});
    ASSERT_EQ(plain.status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(plain.path.size(), pulled.path.size());
}

TEST(APFRRT, RepulsionCanBeSwitchedOff)
{
    const BoxMap map = blockMap();
    const ApfRun off = runApf(map, {1, 1, 0}, {45, 20, 0}, 9, {{"range", "1"}, {"repulsion", "0"}});
    ASSERT_EQ(off.status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(off.repelled, 0u);
    expectValidPath(map, off.path, {1, 1, 0}, {45, 20, 0}, 1.0);
    // A tiny influence distance means almost no node feels the obstacles.
    const ApfRun near = runApf(map, {1, 1, 0}, {45, 20, 0}, 9, {{"range", "1"}, {"influence", "0.001"}});
    ASSERT_EQ(near.status, ob::PlannerStatus::EXACT_SOLUTION);
    const ApfRun wide = runApf(map, {1, 1, 0}, {45, 20, 0}, 9, {{"range", "1"}, {"influence", "5"}});
    ASSERT_EQ(wide.status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_LT(near.repelled, wide.repelled);
}

TEST(APFRRT, ParamsAndBadValues)
{
    auto si = boxSpace(blockMap());
    bgonav::APFRRT planner(si);
    ASSERT_TRUE(planner.params().setParam("range", "3.5"));
    ASSERT_TRUE(planner.params().setParam("goal_bias", "0.2"));
    ASSERT_TRUE(planner.params().setParam("attraction", "0.3"));
    ASSERT_TRUE(planner.params().setParam("repulsion", "2"));
    ASSERT_TRUE(planner.params().setParam("influence", "4"));
    EXPECT_DOUBLE_EQ(planner.getRange(), 3.5);
    EXPECT_DOUBLE_EQ(planner.getGoalBias(), 0.2);
    EXPECT_DOUBLE_EQ(planner.getAttraction(), 0.3);
    EXPECT_DOUBLE_EQ(planner.getRepulsion(), 2.0);
    EXPECT_DOUBLE_EQ(planner.getInfluence(), 4.0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    planner.setRange(-1);
    planner.setRange(nan);
    planner.setGoalBias(1.5);
    planner.setGoalBias(nan);
    planner.setAttraction(-0.1);
    planner.setRepulsion(nan);
    planner.setInfluence(-4);
    planner.params().setParam("range", "-2");
    EXPECT_DOUBLE_EQ(planner.getRange(), 3.5);
    EXPECT_DOUBLE_EQ(planner.getGoalBias(), 0.2);
    EXPECT_DOUBLE_EQ(planner.getAttraction(), 0.3);
    EXPECT_DOUBLE_EQ(planner.getRepulsion(), 2.0);
    EXPECT_DOUBLE_EQ(planner.getInfluence(), 4.0);

    bgonav::APFRRT autoRange(si);
    autoRange.setup();
    EXPECT_NEAR(autoRange.getRange(), 0.2 * std::hypot(50.0, 50.0), 1e-9);
    EXPECT_DOUBLE_EQ(autoRange.getInfluence(), autoRange.getRange());
}

TEST(APFRRT, NothingValidTerminates)
{
    auto si = makeSpace(2, {0, 0, 0}, {50, 50, 0});
    si->setStateValidityChecker(
        [](const ob::State *s)
        {
            const Vec p = pos(s, 2);
            return (p[0] == 1 && p[1] == 1) || (p[0] == 40 && p[1] == 40);
        });
    si->setup();
    auto pdef = problem(si, {1, 1, 0}, {40, 40, 0});
    bgonav::APFRRT planner(si);
    planner.setProblemDefinition(pdef);
    EXPECT_EQ(planner.solve(0.2), ob::PlannerStatus::TIMEOUT);
    EXPECT_FALSE(pdef->hasSolution());
}

TEST(APFRRT, InvalidStartAndGoal)
{
    const BoxMap map = blockMap();
    auto si = boxSpace(map);
    {
        bgonav::APFRRT planner(si);
        planner.setProblemDefinition(problem(si, {10, 5, 0}, {45, 20, 0}));
        EXPECT_EQ(planner.solve(1.0), ob::PlannerStatus::INVALID_START);
    }
    {
        bgonav::APFRRT planner(si);
        planner.setProblemDefinition(problem(si, {1, 1, 0}, {10, 5, 0}));
        EXPECT_EQ(planner.solve(1.0), ob::PlannerStatus::INVALID_GOAL);
    }
}

TEST(APFRRT, Works3DAndReportsTree)
{
    BoxMap map;
    map.dim = 3;
    map.high = {20, 20, 20};
    map.boxes.push_back(Box{{8, 0, 0}, {12, 20, 14}});
    auto si = boxSpace(map);
    auto pdef = problem(si, {2, 10, 2}, {18, 10, 2});
    bgonav::APFRRT planner(si);
    planner.setLocalSeed(11);
    planner.setRange(1.0);
    planner.setProblemDefinition(pdef);
    ASSERT_EQ(planner.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    std::vector<Vec> path;
    for (std::size_t i = 0; i < solutionPath(pdef)->getStateCount(); ++i)
        path.push_back(pos(solutionPath(pdef)->getState(i), 3));
    expectValidPath(map, path, {2, 10, 2}, {18, 10, 2}, 1.0);
    ob::PlannerData data(si);
    planner.getPlannerData(data);
    EXPECT_GE(data.numVertices(), path.size());
    EXPECT_EQ(data.numStartVertices(), 1u);
    EXPECT_EQ(data.numGoalVertices(), 1u);
}
