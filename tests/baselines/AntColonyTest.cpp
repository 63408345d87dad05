// AntColony: finds valid lattice paths, is deterministic for a fixed seed, honours its parameters.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <ompl/base/PlannerData.h>
#include <ompl/util/Console.h>

#include "bgonav/ompl_plugins/AntColony.h"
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

    BoxMap openMap()
    {
        BoxMap map;
        map.high = {30, 30, 0};
        map.boxes.push_back(Box{{12, 8, 0}, {16, 22, 0}});
        return map;
    }

    std::vector<Vec> runAnts(const BoxMap &map, std::uint_fast32_t seed, ob::PlannerStatus *status,
                             const std::map<std::string, std::string> &params = {})
    {
        auto si = boxSpace(map);
        auto pdef = problem(si, {2, 15, 0}, {28, 15, 0});
        bgonav::AntColony aco(si);
        aco.setLocalSeed(seed);
        aco.setResolution(1.0);
        aco.setIterations(30);
        for (const auto &kv : params)
            EXPECT_TRUE(aco.params().setParam(kv.first, kv.second)) << kv.first;
        aco.setProblemDefinition(pdef);
        *status = aco.solve(ob::timedPlannerTerminationCondition(30.0));
        std::vector<Vec> out;
        if (auto path = solutionPath(pdef))
            for (std::size_t i = 0; i < path->getStateCount(); ++i)
                out.push_back(pos(path->getState(i), 2));
        return out;
    }
}  // namespace

TEST(AntColony, FindsValidPathOnOpenMap)
{
    const BoxMap map = openMap();
    ob::PlannerStatus status;
    const auto path = runAnts(map, 7, &status);
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_GE(path.size(), 2u);
    EXPECT_EQ(path.front(), (Vec{2, 15, 0}));
    EXPECT_EQ(path.back(), (Vec{28, 15, 0}));
    double length = 0.0;
    for (std::size_t i = 1; i < path.size(); ++i)
    {
        ASSERT_TRUE(map.segmentFree(path[i - 1], path[i])) << "segment " << i;
        length += std::hypot(path[i][0] - path[i - 1][0], path[i][1] - path[i - 1][1]);
    }
    EXPECT_GT(length, 26.0);  // it has to go around the block
}

TEST(AntColony, DeterministicForFixedSeed)
{
    const BoxMap map = openMap();
    ob::PlannerStatus s1, s2, s3;
    const auto a = runAnts(map, 12345, &s1);
    const auto b = runAnts(map, 12345, &s2);
    ASSERT_EQ(s1, ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_EQ(s2, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(a, b);
    const auto c = runAnts(map, 999, &s3);
    ASSERT_EQ(s3, ob::PlannerStatus::EXACT_SOLUTION);
    // Not required to differ, but a different seed that reproduces the very same walk would be suspicious.
    EXPECT_NE(a, c);
}

TEST(AntColony, ParamsByStringTakeEffect)
{
    const BoxMap map = openMap();
    auto si = boxSpace(map);
    bgonav::AntColony aco(si);
    ASSERT_TRUE(aco.params().setParam("ants", "3"));
    ASSERT_TRUE(aco.params().setParam("iterations", "4"));
    ASSERT_TRUE(aco.params().setParam("alpha", "0.5"));
    ASSERT_TRUE(aco.params().setParam("beta", "3"));
    ASSERT_TRUE(aco.params().setParam("evaporation", "0.4"));
    ASSERT_TRUE(aco.params().setParam("deposit", "10"));
    ASSERT_TRUE(aco.params().setParam("initial_pheromone", "2"));
    ASSERT_TRUE(aco.params().setParam("max_steps", "500"));
    ASSERT_TRUE(aco.params().setParam("resolution", "1"));
    EXPECT_EQ(aco.getAnts(), 3);
    EXPECT_EQ(aco.getIterations(), 4);
    EXPECT_DOUBLE_EQ(aco.getAlpha(), 0.5);
    EXPECT_DOUBLE_EQ(aco.getBeta(), 3.0);
    EXPECT_DOUBLE_EQ(aco.getEvaporation(), 0.4);
    EXPECT_DOUBLE_EQ(aco.getDeposit(), 10.0);
    EXPECT_DOUBLE_EQ(aco.getInitialPheromone(), 2.0);
    EXPECT_EQ(aco.getMaxSteps(), 500);
    auto pdef = problem(si, {2, 15, 0}, {28, 15, 0});
    aco.setLocalSeed(3);
    aco.setProblemDefinition(pdef);
    aco.solve(ob::timedPlannerTerminationCondition(30.0));
    // 4 iterations of 3 ants: every ant either arrived or was abandoned.
    EXPECT_EQ(aco.getIterationsRun(), 4u);
    EXPECT_EQ(aco.getSuccessfulAnts() + aco.getDeadEnds(), 12u);
    ob::PlannerData data(si);
    aco.getPlannerData(data);
    EXPECT_EQ(data.properties["iterations INTEGER"], "4");

    // max_steps = 5 cannot reach a goal 26 m away: every ant is abandoned, and solve() reports failure.
    bgonav::AntColony shortAnts(si);
    shortAnts.setResolution(1.0);
    ASSERT_TRUE(shortAnts.params().setParam("max_steps", "5"));
    shortAnts.setIterations(3);
    auto pdef2 = problem(si, {2, 15, 0}, {28, 15, 0});
    shortAnts.setProblemDefinition(pdef2);
    EXPECT_EQ(shortAnts.solve(ob::timedPlannerTerminationCondition(10.0)), ob::PlannerStatus::TIMEOUT);
    EXPECT_EQ(shortAnts.getSuccessfulAnts(), 0u);
    EXPECT_EQ(shortAnts.getDeadEnds(), 60u);
}

TEST(AntColony, BadValuesRefused)
{
    auto si = boxSpace(openMap());
    bgonav::AntColony aco(si);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    aco.setAlpha(nan);
    aco.setBeta(-1);
    aco.setEvaporation(1.5);
    aco.setEvaporation(nan);
    aco.setDeposit(0);
    aco.setInitialPheromone(-2);
    aco.setResolution(-1);
    aco.setAnts(0);
    aco.setIterations(-5);
    aco.setMaxSteps(-1);
    aco.params().setParam("ants", "-3");
    EXPECT_DOUBLE_EQ(aco.getAlpha(), 1.0);
    EXPECT_DOUBLE_EQ(aco.getBeta(), 5.0);
    EXPECT_DOUBLE_EQ(aco.getEvaporation(), 0.2);
    EXPECT_DOUBLE_EQ(aco.getDeposit(), 100.0);
    EXPECT_DOUBLE_EQ(aco.getInitialPheromone(), 1.0);
    EXPECT_DOUBLE_EQ(aco.getResolution(), 0.0);
    EXPECT_EQ(aco.getAnts(), 20);
    EXPECT_EQ(aco.getIterations(), 100);
    EXPECT_EQ(aco.getMaxSteps(), 0);
}

TEST(AntColony, NothingValidTerminates)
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
    bgonav::AntColony aco(si);
    aco.setProblemDefinition(pdef);
    EXPECT_EQ(aco.solve(ob::timedPlannerTerminationCondition(10.0)), ob::PlannerStatus::TIMEOUT);
    EXPECT_FALSE(pdef->hasSolution());
    EXPECT_EQ(aco.getDeadEnds(), 20u * 100u);
}

TEST(AntColony, Lattice3D)
{
    BoxMap map;
    map.dim = 3;
    map.high = {8, 8, 8};
    map.boxes.push_back(Box{{3, 0, 0}, {5, 8, 5}});
    auto si = boxSpace(map);
    auto pdef = problem(si, {1, 4, 1}, {7, 4, 1});
    bgonav::AntColony aco(si);
    aco.setLocalSeed(5);
    aco.setResolution(1.0);
    aco.setIterations(20);
    aco.setProblemDefinition(pdef);
    ASSERT_EQ(aco.solve(ob::timedPlannerTerminationCondition(30.0)), ob::PlannerStatus::EXACT_SOLUTION);
    auto path = solutionPath(pdef);
    for (std::size_t i = 1; i < path->getStateCount(); ++i)
        ASSERT_TRUE(map.segmentFree(pos(path->getState(i - 1), 3), pos(path->getState(i), 3)));
}
