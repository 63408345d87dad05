// BGO-RRT-Connect's step adaptation (step_shrink, step_growth, step_floor): on a fixed random forest the first path is
// collision-free by the test's own geometry and close to the visibility-graph optimum, and the parameters set by
// string change the trees' steps.

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "bgonav/ompl_plugins/BGORRTConnect.h"
#include "bgonav/ompl_plugins/WorldValidity.h"
#include "bgonav/world/VisibilityGraph.h"

namespace
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    constexpr double kSide = 100.;
    constexpr double kRadius = 0.5;

    bgonav::Box box2(double x0, double y0, double x1, double y1)
    {
        bgonav::Box b;
        b.min = {x0, y0, 0.};
        b.max = {x1, y1, 0.};
        return b;
    }

    double distanceToBox(double x, double y, const bgonav::Box &b)
    {
        const double dx = std::max({b.min.x() - x, 0., x - b.max.x()});
        const double dy = std::max({b.min.y() - y, 0., y - b.max.y()});
        return std::hypot(dx, dy);
    }

    /** 80 boxes of 1-8 m on 100 x 100 m, none within 3 m of (2, 2) or (98, 98): the thesis's "complex
        obstacles" forest. */
    std::vector<bgonav::Box> forest(std::uint32_t seed)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> size(1., 8.), centre(0., kSide);
        std::vector<bgonav::Box> boxes;
        while (boxes.size() < 80)
        {
            const double cx = centre(rng), cy = centre(rng), w = size(rng), h = size(rng);
            const bgonav::Box b = box2(std::max(0., cx - w / 2), std::max(0., cy - h / 2),
                                       std::min(kSide, cx + w / 2), std::min(kSide, cy + h / 2));
            if (distanceToBox(2., 2., b) < 3. || distanceToBox(98., 98., b) < 3.)
                continue;
            boxes.push_back(b);
        }
        return boxes;
    }

    /** The test's own check: points every 1 cm along the segment keep the radius (less 1 mm) from every box. */
    bool segmentClear(const std::vector<bgonav::Box> &boxes, const double *a, const double *b)
    {
        const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
        const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.01)));
        for (int i = 0; i <= steps; ++i)
        {
            const double t = static_cast<double>(i) / steps;
            const double x = a[0] + t * (b[0] - a[0]), y = a[1] + t * (b[1] - a[1]);
            for (const auto &box : boxes)
                if (distanceToBox(x, y, box) < kRadius - 1e-3)
                    return false;
        }
        return true;
    }

    struct Problem
    {
        std::vector<bgonav::Box> boxes;
        std::shared_ptr<const bgonav::World> world;
        double reference{0.};
    };

    Problem makeProblem(std::uint32_t layoutSeed)
    {
        Problem p;
        p.boxes = forest(layoutSeed);
        p.world = std::make_shared<bgonav::World>(2, box2(0., 0., kSide, kSide), p.boxes);
        p.reference = bgonav::shortestPathLength2D(*p.world, {2., 2., 0.}, {98., 98., 0.}, kRadius);
        return p;
    }

    struct Solved
    {
        std::shared_ptr<bgonav::BGORRTConnect> planner;
        std::shared_ptr<ob::ProblemDefinition> pdef;
    };

    using Params = std::vector<std::pair<const char *, const char *>>;

    Solved solve(const Problem &problem, std::uint32_t seed, const Params &params)
    {
        const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        ompl::RNG::setSeed(seed);
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0., kSide);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        bgonav::useWorld(si, problem.world, kRadius);
        si->setup();
        Solved s;
        s.pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<> start(space), goal(space);
        start[0] = start[1] = 2.;
        goal[0] = goal[1] = 98.;
        s.pdef->setStartAndGoalStates(start, goal);
        s.planner = std::make_shared<bgonav::BGORRTConnect>(si);
        for (const auto &[key, value] : params)
            EXPECT_TRUE(s.planner->params().setParam(key, value)) << key << " = " << value;
        s.planner->setProblemDefinition(s.pdef);
        s.planner->setup();
        EXPECT_EQ(s.planner->solve(ob::timedPlannerTerminationCondition(10.)), ob::PlannerStatus::EXACT_SOLUTION);
        ompl::msg::setLogLevel(level);
        return s;
    }

    double median(std::vector<double> v)
    {
        std::sort(v.begin(), v.end());
        return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    }

    /** The step fractions of the range below 1 that shrinking by `shrink` and growing by `growth` can reach
        above the floor (a fraction of the range): shrink^k growth^j. */
    std::vector<double> stepFractions(double shrink, double growth, double floor)
    {
        std::vector<double> fractions;
        for (int k = 1; k <= 4; ++k)
            for (int j = 0; j < k; ++j)
            {
                const double f = std::pow(shrink, k) * std::pow(growth, j);
                if (f < 0.999 && f > floor)
                    fractions.push_back(f);
            }
        return fractions;
    }

    /** Tree edges whose length is one of `fractions` of the range: steps taken after the step shrank (a step that
        reaches its sample is shorter, at a length that no random sample hits exactly). */
    int edgesAtFractions(const Solved &s, const std::vector<double> &fractions)
    {
        ob::PlannerData data(s.pdef->getSpaceInformation());
        s.planner->getPlannerData(data);
        int count = 0;
        for (unsigned int v = 0; v < data.numVertices(); ++v)
        {
            std::vector<unsigned int> out;
            data.getEdges(v, out);
            for (unsigned int w : out)
            {
                const double length = s.pdef->getSpaceInformation()->distance(data.getVertex(v).getState(),
                                                                              data.getVertex(w).getState());
                for (double f : fractions)
                    if (std::abs(length - f * s.planner->getRange()) < 1e-6)
                        ++count;
            }
        }
        return count;
    }
}  // namespace

// Layouts 1, 4 and 10: with a fixed step (step_shrink 1) the median first path of these 11 seeds is 1.10, 1.12 and
// 1.10 times the reference (the trees connect around the wrong side of some boxes).
class ForestLayout : public ::testing::TestWithParam<std::uint32_t>
{
};

TEST_P(ForestLayout, PathsAreCollisionFreeAndWithinFivePercentOfTheOptimum)
{
    const Problem problem = makeProblem(GetParam());
    ASSERT_TRUE(std::isfinite(problem.reference));
    std::vector<double> relative;
    for (std::uint32_t seed = 1; seed <= 11; ++seed)
    {
        const Solved s = solve(problem, seed, {});
        const auto *path = s.pdef->getSolutionPath()->as<og::PathGeometric>();
        ASSERT_GE(path->getStateCount(), 2u);
        for (std::size_t i = 1; i < path->getStateCount(); ++i)
            ASSERT_TRUE(segmentClear(problem.boxes,
                                     path->getState(i - 1)->as<ob::RealVectorStateSpace::StateType>()->values,
                                     path->getState(i)->as<ob::RealVectorStateSpace::StateType>()->values))
                << "seed " << seed << ", segment " << i;
        // The shortest disc path is at most the reference (which goes round octagons containing the rounded boxes).
        EXPECT_GE(path->length(), 0.99 * problem.reference) << "seed " << seed;
        relative.push_back(path->length() / problem.reference);
    }
    EXPECT_LE(median(relative), 1.05);
}

INSTANTIATE_TEST_SUITE_P(StepAdaptation, ForestLayout, ::testing::Values(1u, 4u, 10u));

TEST(StepAdaptation, StepShrinkSetByStringChangesTheTreesSteps)
{
    const Problem problem = makeProblem(3);
    // Default (0.6, 2, floor 0.04 of the 141 m extent = 0.2 of the automatic 28 m range): after blocked
    // extensions the steps are 0.6^k 2^j of the range.
    const std::vector<double> byDefault = stepFractions(0.6, 2., 0.2), halving = stepFractions(0.5, 4., 0.2);
    const Solved adapted = solve(problem, 5, {});
    ASSERT_NEAR(adapted.planner->getRange(), 0.2 * std::sqrt(2.) * kSide, 1e-9);
    EXPECT_GT(edgesAtFractions(adapted, byDefault), 0);
    // Off: every step that does not reach its sample is the range itself.
    const Solved fixed = solve(problem, 5, {{"step_shrink", "1"}});
    EXPECT_DOUBLE_EQ(fixed.planner->getStepShrink(), 1.);
    EXPECT_EQ(edgesAtFractions(fixed, byDefault), 0);
    EXPECT_EQ(edgesAtFractions(fixed, halving), 0);
    // 0.5 and 4: the steps are 0.5, 0.25, the floor 0.2, 0.8, 0.4 of the range, none of the default's.
    const Solved half = solve(problem, 5, {{"step_shrink", "0.5"}, {"step_growth", "4"}});
    EXPECT_DOUBLE_EQ(half.planner->getStepGrowth(), 4.);
    EXPECT_GT(edgesAtFractions(half, halving), 0);
    EXPECT_EQ(edgesAtFractions(half, byDefault), 0);
    // A range at the floor is never adapted: range 5 m with a floor of 0.05 of the extent (7.1 m).
    const Solved small = solve(problem, 5, {{"range", "5"}, {"step_floor", "0.05"}});
    EXPECT_EQ(edgesAtFractions(small, stepFractions(0.6, 2., 0.)), 0);
    EXPECT_GT(edgesAtFractions(solve(problem, 5, {{"range", "5"}, {"step_floor", "0.01"}}), stepFractions(0.6, 2., 0.)),
              0);
}

TEST(StepAdaptation, RefusedValuesKeepTheOldValue)
{
    auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(2));
    bgonav::BGORRTConnect planner(si);
    const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    EXPECT_FALSE(planner.params().setParam("step_shrink", "0"));
    EXPECT_FALSE(planner.params().setParam("step_shrink", "1.5"));
    EXPECT_FALSE(planner.params().setParam("step_growth", "0.9"));
    EXPECT_FALSE(planner.params().setParam("step_floor", "0"));
    EXPECT_FALSE(planner.params().setParam("step_floor", "2"));
    ompl::msg::setLogLevel(level);
    EXPECT_DOUBLE_EQ(planner.getStepShrink(), bgonav::BGORRTConnect::kDefaultStepShrink);
    EXPECT_DOUBLE_EQ(planner.getStepGrowth(), bgonav::BGORRTConnect::kDefaultStepGrowth);
    EXPECT_DOUBLE_EQ(planner.getStepFloor(), bgonav::BGORRTConnect::kDefaultStepFloor);
}


