// Behaviour of BGORRT and BGORRTConnect: every returned path is audited with the analytic box test of
// BoxWorldFixture.h (independent of the planners and of bgonav's validity code).

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>  // before OMPL 1.5.2's GNAT header, which uses std::cout without it
#include <memory>

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "BoxWorldFixture.h"
#include "bgonav/ompl_plugins/BGORRT.h"
#include "bgonav/ompl_plugins/BGORRTConnect.h"
#include "bgonav/ompl_plugins/EuclideanNearestNeighbors.h"

using namespace bgotest;

namespace
{
    enum class Algo
    {
        BGORRT,
        BGORRTConnect
    };

    ob::PlannerPtr makePlanner(Algo a, const ob::SpaceInformationPtr &si)
    {
        if (a == Algo::BGORRT)
            return std::make_shared<bgonav::BGORRT>(si);
        return std::make_shared<bgonav::BGORRTConnect>(si);
    }

    struct Problem
    {
        std::unique_ptr<BoxWorld> world;
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
        P3 start, goal;
    };

    Problem referenceProblem(SpaceKind kind)
    {
        Problem p;
        p.world = std::make_unique<BoxWorld>(kind, referenceBoxes(), P3{0, 0, 0}, P3{100, 100, 20});
        p.si = p.world->makeSpaceInformation();
        p.start = {0, 0, is3D(kind) ? 5. : 0.};
        p.goal = {85, 30, is3D(kind) ? 5. : 0.};
        p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
        p.pdef->setStartAndGoalStates(stateAt(p.si, kind, p.start), stateAt(p.si, kind, p.goal));
        return p;
    }

    class Quiet : public ::testing::Environment
    {
    public:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }
    };
    const auto *const quiet = ::testing::AddGlobalTestEnvironment(new Quiet);

    og::PathGeometric solutionOf(const ob::ProblemDefinitionPtr &pdef)
    {
        return *pdef->getSolutionPath()->as<og::PathGeometric>();
    }
}  // namespace

class EverySpace : public ::testing::TestWithParam<std::tuple<Algo, SpaceKind>>
{
};

TEST_P(EverySpace, SolvesAndReturnsAnExactlyCollisionFreePathFromStartToGoal)
{
    const auto [algo, kind] = GetParam();
    Problem p = referenceProblem(kind);
    auto planner = makePlanner(algo, p.si);
    planner->params().setParam("range", "2");
    planner->setProblemDefinition(p.pdef);
    planner->setup();
    for (int run = 0; run < 5; ++run)
    {
        planner->clear();
        p.pdef->clearSolutionPaths();
        const ob::PlannerStatus status = planner->solve(5.0);
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << kindName(kind);
        og::PathGeometric path = solutionOf(p.pdef);
        std::string why;
        EXPECT_TRUE(p.world->pathFree(path, &why)) << kindName(kind) << ": " << why;
        EXPECT_LT(dist(positionOf(kind, path.getState(0)), p.start), 1e-9);
        EXPECT_LT(dist(positionOf(kind, path.getStates().back()), p.goal), 1e-9);
        EXPECT_TRUE(p.pdef->getGoal()->isSatisfied(path.getStates().back()));
    }
}

INSTANTIATE_TEST_SUITE_P(Planners, EverySpace,
                         ::testing::Combine(::testing::Values(Algo::BGORRT, Algo::BGORRTConnect),
                                            ::testing::Values(SpaceKind::R2, SpaceKind::R3, SpaceKind::SE2,
                                                              SpaceKind::SE3)));

class EveryPlanner : public ::testing::TestWithParam<Algo>
{
};

TEST_P(EveryPlanner, RangeSetByStringChangesTreeEdgeLengths)
{
    for (const char *range : {"1.5", "3"})
    {
        Problem p = referenceProblem(SpaceKind::R2);
        auto planner = makePlanner(GetParam(), p.si);
        ASSERT_TRUE(planner->params().setParam("range", range));
        planner->setProblemDefinition(p.pdef);
        ASSERT_EQ(planner->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
        ob::PlannerData data(p.si);
        planner->getPlannerData(data);
        double longest = 0.;
        for (unsigned int i = 0; i < data.numVertices(); ++i)
        {
            std::vector<unsigned int> out;
            data.getEdges(i, out);
            for (unsigned int j : out)
            {
                const double d = p.si->distance(data.getVertex(i).getState(), data.getVertex(j).getState());
                // The bridge of BGORRTConnect joins two tree nodes, each edge of a tree is at most μ.
                if (data.getVertex(i).getTag() == data.getVertex(j).getTag())
                    longest = std::max(longest, d);
            }
        }
        const double mu = std::stod(range);
        EXPECT_LE(longest, mu + 1e-9) << range;
        EXPECT_GT(longest, 0.9 * mu) << range;
    }
}

namespace
{
    /** The processed path and the number of tree states of one seeded solve, the trees in OMPL's GNAT or in the
        default structure (EuclideanNearestNeighbors on this RealVectorStateSpace). */
    std::pair<std::vector<P3>, unsigned int> seededSolve(Algo algo, std::uint_fast32_t seed, bool gnat,
                                                         const std::vector<std::pair<const char *, const char *>> &params)
    {
        ompl::RNG::setSeed(seed);  // restarts OMPL's seed sequence: both runs draw the same seeds in the same order
        Problem p = referenceProblem(SpaceKind::R2);
        ob::PlannerPtr planner = makePlanner(algo, p.si);
        if (gnat && algo == Algo::BGORRT)
            planner->as<bgonav::BGORRT>()->setNearestNeighbors<ompl::NearestNeighborsGNATNoThreadSafety>();
        else if (gnat)
            planner->as<bgonav::BGORRTConnect>()->setNearestNeighbors<ompl::NearestNeighborsGNATNoThreadSafety>();
        for (const auto &[key, value] : params)
        {
            EXPECT_TRUE(planner->params().setParam(key, value)) << key;
        }
        planner->setProblemDefinition(p.pdef);
        EXPECT_EQ(planner->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
        og::PathGeometric path = solutionOf(p.pdef);
        std::vector<P3> states;
        for (const ob::State *s : path.getStates())
            states.push_back(positionOf(SpaceKind::R2, s));
        EXPECT_TRUE(p.world->pathFree(path));
        ob::PlannerData data(p.si);
        planner->getPlannerData(data);
        return {states, data.numVertices()};
    }
}  // namespace

TEST_P(EveryPlanner, DefaultTreeStructureGrowsTheSameTreesAsOmplsGnatSeedForSeed)
{
    using Params = std::vector<std::pair<const char *, const char *>>;
    auto samePositions = [](const std::vector<P3> &a, const std::vector<P3> &b)
    {
        return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                          [](const P3 &u, const P3 &v) { return u.x == v.x && u.y == v.y; });
    };
    std::vector<Params> settings{{{"range", "2"}}};
    if (GetParam() == Algo::BGORRTConnect)
        // nearestK for the explored graph, and trees past the hand-over to the GNAT
        settings.push_back({{"range", "2"}, {"graph_neighbors", "6"}, {"explore_factor", "12"}});
    for (const Params &params : settings)
        for (const std::uint_fast32_t seed : {3u, 11u})
        {
            const auto [gnatPath, gnatStates] = seededSolve(GetParam(), seed, true, params);
            const auto [ownPath, ownStates] = seededSolve(GetParam(), seed, false, params);
            EXPECT_EQ(ownStates, gnatStates) << "seed " << seed << ", " << params.size() << " parameters";
            EXPECT_EQ(ownPath.size(), gnatPath.size()) << "seed " << seed;
            EXPECT_TRUE(samePositions(ownPath, gnatPath)) << "seed " << seed << ", " << params.size() << " parameters";
            if (params.size() > 1)
            {
                EXPECT_GT(ownStates, 2 * bgonav::EuclideanNearestNeighbors<int>::kDefaultGnatThreshold);
            }
        }
    // Another seed grows other trees, so the comparison can fail.
    const auto [three, threeStates] = seededSolve(GetParam(), 3, false, settings.front());
    const auto [four, fourStates] = seededSolve(GetParam(), 4, false, settings.front());
    EXPECT_FALSE(threeStates == fourStates && samePositions(three, four));
}

TEST_P(EveryPlanner, PruneFalseByStringKeepsTheRawTreeBranch)
{
    Problem p = referenceProblem(SpaceKind::R2);
    auto planner = makePlanner(GetParam(), p.si);
    ASSERT_TRUE(planner->params().setParam("range", "2"));
    ASSERT_TRUE(planner->params().setParam("prune", "false"));
    ASSERT_TRUE(planner->params().setParam("smooth", "false"));
    planner->setProblemDefinition(p.pdef);
    ASSERT_EQ(planner->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    og::PathGeometric raw = solutionOf(p.pdef);
    for (std::size_t i = 0; i + 1 < raw.getStateCount(); ++i)
        EXPECT_LE(p.si->distance(raw.getState(i), raw.getState(i + 1)), 2. + 1e-9);
    EXPECT_GE(raw.getStateCount(), static_cast<std::size_t>(std::ceil(dist(p.start, p.goal) / 2.)));

    ASSERT_TRUE(planner->params().setParam("prune", "true"));
    planner->clear();
    p.pdef->clearSolutionPaths();
    ASSERT_EQ(planner->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    og::PathGeometric pruned = solutionOf(p.pdef);
    EXPECT_LT(pruned.getStateCount(), 12u);
    EXPECT_LT(pruned.getStateCount(), raw.getStateCount());
    EXPECT_TRUE(p.world->pathFree(pruned));
}

TEST_P(EveryPlanner, RefusedValuesKeepTheOldValue)
{
    Problem p = referenceProblem(SpaceKind::R2);
    auto planner = makePlanner(GetParam(), p.si);
    auto &params = planner->params();
    ASSERT_TRUE(params.setParam("range", "2.5"));
    // A refused value makes setParam return false. Text that is no number makes OMPL 1.5.2's ompl::stod throw
    // ompl::Exception, which SpecificParam does not catch; either way the value must not change.
    auto refused = [&params](const char *name, const char *value)
    {
        try
        {
            return !params.setParam(name, value);
        }
        catch (const std::exception &)
        {
            return true;
        }
    };
    for (const char *bad : {"nan", "-1", "inf", "abc"})
        EXPECT_TRUE(refused("range", bad)) << bad;
    EXPECT_FALSE(params.setParam("range", "-1"));
    std::string value;
    ASSERT_TRUE(params.getParam("range", value));
    EXPECT_DOUBLE_EQ(std::stod(value), 2.5);
    EXPECT_FALSE(params.setParam("goal_bias", "1.5"));
    EXPECT_FALSE(params.setParam("attraction", "-2"));
    EXPECT_FALSE(params.setParam("attraction_decay", "0"));
    EXPECT_FALSE(params.setParam("max_turn_angle", "200"));
    EXPECT_TRUE(refused("min_segment_length", "nan"));
    EXPECT_FALSE(params.setParam("max_climb_angle", "90"));
    params.getParam("goal_bias", value);
    EXPECT_DOUBLE_EQ(std::stod(value), 0.05);
    ASSERT_TRUE(params.setParam("max_turn_angle", "45"));
    EXPECT_FALSE(params.setParam("max_turn_angle", "-5"));
    params.getParam("max_turn_angle", value);
    EXPECT_DOUBLE_EQ(std::stod(value), 45.);
    for (const char *name : {"range", "attraction", "goal_bias", "attraction_decay", "prune", "smooth",
                             "max_turn_angle", "min_segment_length", "max_climb_angle"})
        EXPECT_TRUE(params.hasParam(name)) << name;
    // Direct setters take the same path.
    if (GetParam() == Algo::BGORRT)
    {
        auto *bgo = planner->as<bgonav::BGORRT>();
        bgo->setRange(-3.);
        EXPECT_DOUBLE_EQ(bgo->getRange(), 2.5);
    }
    else
    {
        auto *bgo = planner->as<bgonav::BGORRTConnect>();
        bgo->setAttraction(std::nan(""));
        EXPECT_DOUBLE_EQ(bgo->getAttraction(), 0.);
        EXPECT_FALSE(params.setParam("attraction_target", "sideways"));
        EXPECT_EQ(bgo->getAttractionTarget(), "root");
        EXPECT_TRUE(params.setParam("attraction_target", "nearest"));
        EXPECT_EQ(bgo->getAttractionTarget(), "nearest");
    }
}

TEST_P(EveryPlanner, SetupWithoutProblemAutoConfiguresRange)
{
    Problem p = referenceProblem(SpaceKind::R2);
    auto planner = makePlanner(GetParam(), p.si);
    planner->setup();  // no problem definition
    std::string value;
    planner->params().getParam("range", value);
    EXPECT_NEAR(std::stod(value), 0.2 * std::sqrt(2.) * 100., 1e-3);
}

TEST_P(EveryPlanner, SolveClearSolveAndRepeatedSolve)
{
    Problem p = referenceProblem(SpaceKind::R2);
    auto planner = makePlanner(GetParam(), p.si);
    planner->params().setParam("range", "2");
    planner->setProblemDefinition(p.pdef);
    ASSERT_EQ(planner->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData first(p.si);
    planner->getPlannerData(first);
    // Continue without clear: the tree is kept and grows.
    p.pdef->clearSolutionPaths();
    ASSERT_EQ(planner->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData second(p.si);
    planner->getPlannerData(second);
    EXPECT_GE(second.numVertices(), first.numVertices());
    EXPECT_TRUE(p.world->pathFree(solutionOf(p.pdef)));
    // clear() empties the trees and the planner works again without setup().
    planner->clear();
    ob::PlannerData empty(p.si);
    planner->getPlannerData(empty);
    EXPECT_EQ(empty.numVertices(), 0u);
    p.pdef->clearSolutionPaths();
    ASSERT_EQ(planner->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(p.world->pathFree(solutionOf(p.pdef)));
    // An immediately terminating condition returns at once.
    planner->clear();
    EXPECT_NE(planner->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
}

TEST_P(EveryPlanner, TerminatesWhenOnlyStartAndGoalAreValid)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0., 10.);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(
        [](const ob::State *s)
        {
            const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
            return (v[0] == 1. && v[1] == 1.) || (v[0] == 9. && v[1] == 9.);
        });
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> a(si), b(si);
    a[0] = a[1] = 1.;
    b[0] = b[1] = 9.;
    pdef->setStartAndGoalStates(a, b);
    auto planner = makePlanner(GetParam(), si);
    planner->setProblemDefinition(pdef);
    EXPECT_EQ(planner->solve(0.1), ob::PlannerStatus::TIMEOUT);
}

TEST_P(EveryPlanner, InvalidStartIsReported)
{
    Problem p = referenceProblem(SpaceKind::R2);
    auto pdef = std::make_shared<ob::ProblemDefinition>(p.si);
    pdef->setStartAndGoalStates(stateAt(p.si, SpaceKind::R2, {25, 30, 0}), stateAt(p.si, SpaceKind::R2, p.goal));
    auto planner = makePlanner(GetParam(), p.si);
    planner->setProblemDefinition(pdef);
    EXPECT_EQ(planner->solve(0.2), ob::PlannerStatus::INVALID_START);
}

TEST_P(EveryPlanner, SolvesATrapWhoseOpeningFacesAwayFromTheGoal)
{
    // U-shaped wall around the start (20, 50); it opens toward -x, the goal is at +x.
    const std::vector<AABB> trap{{{22, 40, 0}, {24, 60, 0}}, {{10, 58, 0}, {24, 60, 0}}, {{10, 40, 0}, {24, 42, 0}}};
    BoxWorld world(SpaceKind::R2, trap, {0, 0, 0}, {100, 100, 0});
    auto si = world.makeSpaceInformation();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(stateAt(si, SpaceKind::R2, {20, 50, 0}), stateAt(si, SpaceKind::R2, {80, 50, 0}));
    auto planner = makePlanner(GetParam(), si);
    planner->params().setParam("range", "2");
    planner->params().setParam("attraction", "2");
    planner->setProblemDefinition(pdef);
    for (int run = 0; run < 5; ++run)
    {
        planner->clear();
        pdef->clearSolutionPaths();
        ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_TRUE(world.pathFree(solutionOf(pdef)));
    }
}

TEST(BGORRTTrap, WithoutDecayTheThesisAttractionCannotLeaveTheTrap)
{
    // The reason for AttractionSchedule: with α = μ and no decay every step has a non-negative component
    // toward the goal, so the tree can never go around the wall. This documents that the mechanism matters.
    const std::vector<AABB> trap{{{22, 30, 0}, {24, 70, 0}}, {{4, 68, 0}, {24, 70, 0}}, {{4, 30, 0}, {24, 32, 0}}};
    BoxWorld world(SpaceKind::R2, trap, {0, 0, 0}, {100, 100, 0});
    auto si = world.makeSpaceInformation();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(stateAt(si, SpaceKind::R2, {20, 50, 0}), stateAt(si, SpaceKind::R2, {80, 50, 0}));
    auto planner = std::make_shared<bgonav::BGORRT>(si);
    planner->setRange(2.);
    planner->setAttraction(2.);
    planner->setAttractionDecay(1.);
    planner->setProblemDefinition(pdef);
    EXPECT_NE(planner->solve(0.3), ob::PlannerStatus::EXACT_SOLUTION);
    planner->setAttractionDecay(0.5);
    planner->clear();
    pdef->clearSolutionPaths();
    EXPECT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(world.pathFree(solutionOf(pdef)));
}

TEST_P(EveryPlanner, GoalStatesEndsAtOneOfTheGoals)
{
    Problem p = referenceProblem(SpaceKind::R2);
    auto goals = std::make_shared<ob::GoalStates>(p.si);
    goals->addState(stateAt(p.si, SpaceKind::R2, {85, 30, 0}));
    goals->addState(stateAt(p.si, SpaceKind::R2, {90, 90, 0}));
    auto pdef = std::make_shared<ob::ProblemDefinition>(p.si);
    pdef->addStartState(stateAt(p.si, SpaceKind::R2, p.start));
    pdef->setGoal(goals);
    auto planner = makePlanner(GetParam(), p.si);
    planner->setProblemDefinition(pdef);
    ASSERT_EQ(planner->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    og::PathGeometric path = solutionOf(pdef);
    const P3 end = positionOf(SpaceKind::R2, path.getStates().back());
    EXPECT_TRUE(dist(end, {85, 30, 0}) < 1e-9 || dist(end, {90, 90, 0}) < 1e-9);
    EXPECT_TRUE(p.world->pathFree(path));
}

namespace
{
    /** A disc goal region that can be sampled. */
    class DiscGoal : public ob::GoalSampleableRegion
    {
    public:
        DiscGoal(const ob::SpaceInformationPtr &si, double x, double y, double r)
          : ob::GoalSampleableRegion(si), x_(x), y_(y)
        {
            setThreshold(r);
        }
        double distanceGoal(const ob::State *s) const override
        {
            const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
            return std::hypot(v[0] - x_, v[1] - y_);
        }
        void sampleGoal(ob::State *s) const override
        {
            double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
            const double a = rng_.uniformReal(0, 2 * M_PI), r = rng_.uniformReal(0, threshold_ * 0.9);
            v[0] = x_ + r * std::cos(a);
            v[1] = y_ + r * std::sin(a);
        }
        unsigned int maxSampleCount() const override { return 1000; }

    private:
        double x_, y_;
        mutable ompl::RNG rng_;
    };

    /** A goal region that cannot be sampled. */
    class DiscRegion : public ob::GoalRegion
    {
    public:
        DiscRegion(const ob::SpaceInformationPtr &si, double x, double y, double r) : ob::GoalRegion(si), x_(x), y_(y)
        {
            setThreshold(r);
        }
        double distanceGoal(const ob::State *s) const override
        {
            const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
            return std::hypot(v[0] - x_, v[1] - y_);
        }

    private:
        double x_, y_;
    };
}  // namespace

TEST_P(EveryPlanner, SampleableRegionGoalIsReached)
{
    Problem p = referenceProblem(SpaceKind::R2);
    auto pdef = std::make_shared<ob::ProblemDefinition>(p.si);
    pdef->addStartState(stateAt(p.si, SpaceKind::R2, p.start));
    pdef->setGoal(std::make_shared<DiscGoal>(p.si, 85, 30, 3.));
    auto planner = makePlanner(GetParam(), p.si);
    planner->setProblemDefinition(pdef);
    ASSERT_EQ(planner->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    og::PathGeometric path = solutionOf(pdef);
    EXPECT_LE(dist(positionOf(SpaceKind::R2, path.getStates().back()), {85, 30, 0}), 3.);
    EXPECT_TRUE(p.world->pathFree(path));
}

TEST(GoalFallback, NonSampleableGoalFallsBackToPlainRRTInBGORRTAndIsRefusedByConnect)
{
    Problem p = referenceProblem(SpaceKind::R2);
    auto pdef = std::make_shared<ob::ProblemDefinition>(p.si);
    pdef->addStartState(stateAt(p.si, SpaceKind::R2, p.start));
    pdef->setGoal(std::make_shared<DiscRegion>(p.si, 85, 30, 3.));
    auto rrt = std::make_shared<bgonav::BGORRT>(p.si);
    rrt->setRange(2.);
    rrt->setProblemDefinition(pdef);
    ASSERT_EQ(rrt->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    og::PathGeometric path = solutionOf(pdef);
    EXPECT_LE(dist(positionOf(SpaceKind::R2, path.getStates().back()), {85, 30, 0}), 3.);
    EXPECT_TRUE(p.world->pathFree(path));

    auto connect = std::make_shared<bgonav::BGORRTConnect>(p.si);
    connect->setProblemDefinition(pdef);
    EXPECT_EQ(connect->solve(0.2), ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
}

TEST(BGORRTConnectData, TreesAreTaggedAndBridged)
{
    Problem p = referenceProblem(SpaceKind::R2);
    auto planner = std::make_shared<bgonav::BGORRTConnect>(p.si);
    planner->setRange(2.);
    planner->setProblemDefinition(p.pdef);
    ASSERT_EQ(planner->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData data(p.si);
    planner->getPlannerData(data);
    EXPECT_EQ(data.numStartVertices(), 1u);
    EXPECT_EQ(data.numGoalVertices(), 1u);
    EXPECT_EQ(data.getStartVertex(0).getTag(), 1);
    EXPECT_EQ(data.getGoalVertex(0).getTag(), 2);
    int bridges = 0;
    for (unsigned int i = 0; i < data.numVertices(); ++i)
    {
        std::vector<unsigned int> out;
        data.getEdges(i, out);
        for (unsigned int j : out)
            if (data.getVertex(i).getTag() == 1 && data.getVertex(j).getTag() == 2)
                ++bridges;
    }
    EXPECT_EQ(bridges, 1);
}

INSTANTIATE_TEST_SUITE_P(Planners, EveryPlanner, ::testing::Values(Algo::BGORRT, Algo::BGORRTConnect));
