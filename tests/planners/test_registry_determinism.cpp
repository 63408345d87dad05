// The planner registry, and determinism under ompl::RNG::setSeed.
//
// OMPL seeds every new RNG instance from one process-wide seed generator, which RNG::setSeed() can set only
// before the first RNG exists. Two runs in one process therefore never start from the same state. The test
// proves determinism where a user relies on it: it runs this executable twice as a child process
// (--gtest_filter on the child test below, seed in an environment variable), each child seeds first and
// plans, and the parent compares the paths the children wrote. A third child with another seed must differ,
// so the comparison can fail.

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "BoxWorldFixture.h"
#include "bgonav/ompl_plugins/PlannerRegistry.h"
#include "bgonav/world/Errors.h"

using namespace bgotest;

TEST(PlannerRegistry, KnowsTheRequiredPlannersAndBuildsThem)
{
    BoxWorld world(SpaceKind::R2, referenceBoxes(), {0, 0, 0}, {100, 100, 0});
    auto si = world.makeSpaceInformation();
    const auto names = bgonav::plannerNames();
    for (const char *name : {"bgo-rrt", "bgo-rrt-connect", "rrt", "rrt-connect", "rrt-star", "prm", "bit-star"})
    {
        EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
        auto planner = bgonav::allocatePlanner(name, si);
        ASSERT_TRUE(planner) << name;
        EXPECT_EQ(planner->getSpaceInformation(), si);
    }
    EXPECT_EQ(bgonav::allocatePlanner("bgo-rrt", si)->getName(), "BGORRT");
    EXPECT_EQ(bgonav::allocatePlanner("bgo-rrt-connect", si)->getName(), "BGORRTConnect");
    EXPECT_EQ(bgonav::allocatePlanner("rrt-connect", si)->getName(), "RRTConnect");
}

TEST(PlannerRegistry, UnknownNameIsAnInputErrorListingTheChoices)
{
    BoxWorld world(SpaceKind::R2, referenceBoxes(), {0, 0, 0}, {100, 100, 0});
    auto si = world.makeSpaceInformation();
    try
    {
        bgonav::allocatePlanner("x", si);
        FAIL() << "no exception";
    }
    catch (const bgonav::InputError &e)
    {
        EXPECT_EQ(e.field(), "planner");
        EXPECT_NE(std::string(e.what()).find("unknown planner 'x'; expected one of: bgo-rrt, bgo-rrt-connect"),
                  std::string::npos)
            << e.what();
    }
    try
    {
        bgonav::allocatePlanner("bgo-rrt-conect", si);
        FAIL() << "no exception";
    }
    catch (const bgonav::InputError &e)
    {
        EXPECT_NE(std::string(e.what()).find("unknown planner 'bgo-rrt-conect' (did you mean 'bgo-rrt-connect'?)"),
                  std::string::npos)
            << e.what();
    }
}

namespace
{
    std::string runChild(const std::string &seed, const std::string &out)
    {
        const std::string cmd = "BGONAV_DETERMINISM_SEED=" + seed + " BGONAV_DETERMINISM_OUT=" + out +
                                " /proc/" + std::to_string(getpid()) +
                                "/exe --gtest_filter=DeterminismChild.* > /dev/null 2>&1";
        EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
        std::ifstream in(out);
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }
}  // namespace

TEST(DeterminismChild, PlanWithSeedFromEnvironment)
{
    const char *seed = std::getenv("BGONAV_DETERMINISM_SEED");
    const char *out = std::getenv("BGONAV_DETERMINISM_OUT");
    if (!seed || !out)
        GTEST_SKIP() << "only run as a child of Determinism.SameSeedSamePathsAcrossProcesses";
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(std::stoul(seed)));
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    BoxWorld world(SpaceKind::R2, referenceBoxes(), {0, 0, 0}, {100, 100, 0});
    auto si = world.makeSpaceInformation();
    std::ofstream file(out);
    file.precision(17);
    // bgo-rrt-connect twice: with its trees' own path and with more exploration and the explored-graph search
    for (const auto &[name, graph] : {std::pair<const char *, const char *>{"bgo-rrt", nullptr},
                                      {"bgo-rrt-connect", nullptr},
                                      {"bgo-rrt-connect", "10"}})
        for (int run = 0; run < 3; ++run)
        {
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            pdef->setStartAndGoalStates(stateAt(si, SpaceKind::R2, {0, 0, 0}), stateAt(si, SpaceKind::R2, {85, 30, 0}));
            auto planner = bgonav::allocatePlanner(name, si);
            planner->params().setParam("range", "2");
            if (graph)
            {
                ASSERT_TRUE(planner->params().setParam("graph_neighbors", graph));
                ASSERT_TRUE(planner->params().setParam("explore_factor", "3"));
            }
            planner->setProblemDefinition(pdef);
            ASSERT_EQ(planner->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
            const auto *path = pdef->getSolutionPath()->as<og::PathGeometric>();
            file << name << (graph ? "+graph" : "") << ' ' << path->getStateCount();
            for (const auto *s : const_cast<og::PathGeometric *>(path)->getStates())
            {
                const P3 p = positionOf(SpaceKind::R2, s);
                file << ' ' << p.x << ' ' << p.y;
            }
            file << '\n';
        }
    // anytime: the sequence of reported lengths (a count of reports ends the solve, not the clock)
    for (int run = 0; run < 2; ++run)
    {
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        pdef->setStartAndGoalStates(stateAt(si, SpaceKind::R2, {0, 0, 0}), stateAt(si, SpaceKind::R2, {85, 30, 0}));
        std::vector<double> costs;
        pdef->setIntermediateSolutionCallback([&costs](const ob::Planner *, const std::vector<const ob::State *> &,
                                                       const ob::Cost cost) { costs.push_back(cost.value()); });
        auto planner = bgonav::allocatePlanner("bgo-rrt-connect", si);
        for (const char *key : {"prune", "smooth"})
            ASSERT_TRUE(planner->params().setParam(key, "false"));
        ASSERT_TRUE(planner->params().setParam("range", "2"));
        ASSERT_TRUE(planner->params().setParam("anytime", "1"));
        planner->setProblemDefinition(pdef);
        ASSERT_EQ(planner->solve(afterReports(costs, 3)), ob::PlannerStatus::EXACT_SOLUTION);
        file << "anytime";
        for (double c : costs)
            file << ' ' << c;
        file << '\n';
    }
}

TEST(Determinism, SameSeedSamePathsAcrossProcesses)
{
    if (std::getenv("BGONAV_DETERMINISM_SEED"))
        GTEST_SKIP();
    const std::string dir = ::testing::TempDir();
    const std::string a = runChild("7", dir + "bgonav_det_a.txt");
    const std::string b = runChild("7", dir + "bgonav_det_b.txt");
    const std::string c = runChild("8", dir + "bgonav_det_c.txt");
    ASSERT_FALSE(a.empty());
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    std::remove((dir + "bgonav_det_a.txt").c_str());
    std::remove((dir + "bgonav_det_b.txt").c_str());
    std::remove((dir + "bgonav_det_c.txt").c_str());
}
