// PostProcessingTimes: filled stage by stage when a caller passes one, through postProcessPath and the planners.

#include <memory>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "bgonav/ompl_plugins/BGORRTConnect.h"
#include "bgonav/ompl_plugins/PathPostProcessing.h"
#include "bgonav/ompl_plugins/WorldValidity.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    ob::SpaceInformationPtr wallWorld()
    {
        auto world = std::make_shared<bgonav::World>(
            2, bgonav::Box{{0., 0., 0.}, {20., 20., 0.}},
            std::vector<bgonav::Box>{{{8., 0., 0.}, {12., 15., 0.}}});
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0., 20.);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        bgonav::useWorld(si, world, 0.5);
        si->setup();
        return si;
    }

    ob::State *at(const ob::SpaceInformationPtr &si, double x, double y)
    {
        ob::State *s = si->allocState();
        auto *v = s->as<ob::RealVectorStateSpace::StateType>();
        v->values[0] = x;
        v->values[1] = y;
        return s;
    }
}  // namespace

TEST(PostProcessingTimes, PostProcessPathChargesEveryStageItRuns)
{
    const ob::SpaceInformationPtr si = wallWorld();
    // A valid detour over the wall with redundant vertices: pruning, tightening and the spline all have work.
    og::PathGeometric path(si);
    for (const auto &[x, y] : std::vector<std::pair<double, double>>{
             {2., 2.}, {3., 8.}, {4., 14.}, {6., 17.}, {10., 18.}, {14., 17.}, {16., 12.}, {17., 6.}, {18., 2.}})
    {
        ob::State *s = at(si, x, y);
        path.append(s);
        si->freeState(s);
    }
    ASSERT_TRUE(bgonav::isPathValidInOrder(path));
    const double before = path.length();
    bgonav::PostProcessingTimes times;
    bgonav::PostProcessingSteps steps;
    steps.times = &times;
    bgonav::postProcessPath(path, steps);
    EXPECT_LT(path.length(), before);
    EXPECT_TRUE(bgonav::isPathValidInOrder(path));
    EXPECT_EQ(times.calls, 1u);
    EXPECT_GT(times.prune, 0.);
    EXPECT_GT(times.tighten, 0.);
    EXPECT_GT(times.spline, 0.);
    EXPECT_GT(times.splineValidity, 0.);
    EXPECT_EQ(times.revalidation, 0.);  // exact validation: no re-check of the whole path
    EXPECT_DOUBLE_EQ(times.total(), times.prune + times.tighten + times.spline + times.splineValidity +
                                        times.repair + times.revalidation);

    // A stage that is switched off is not charged.
    bgonav::PostProcessingTimes pruneOnly;
    steps = {true, false, false, &pruneOnly};
    og::PathGeometric again(path);
    bgonav::postProcessPath(again, steps);
    EXPECT_EQ(pruneOnly.calls, 1u);
    EXPECT_EQ(pruneOnly.tighten, 0.);
    EXPECT_EQ(pruneOnly.spline + pruneOnly.splineValidity + pruneOnly.repair, 0.);
}

TEST(PostProcessingTimes, PlannerAddsOneCallPerProcessedPath)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const ob::SpaceInformationPtr si = wallWorld();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
    start[0] = 2.;
    start[1] = 2.;
    goal[0] = 18.;
    goal[1] = 2.;
    pdef->setStartAndGoalStates(start, goal);
    bgonav::BGORRTConnect planner(si);
    bgonav::PostProcessingTimes times;
    planner.setPostProcessingTimes(&times);
    planner.setProblemDefinition(pdef);
    planner.setup();
    ASSERT_EQ(planner.solve(ob::timedPlannerTerminationCondition(5.)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(times.calls, 1u);
    EXPECT_GT(times.total(), 0.);
    planner.setPostProcessingTimes(nullptr);
    planner.clear();
    pdef->clearSolutionPaths();
    ASSERT_EQ(planner.solve(ob::timedPlannerTerminationCondition(5.)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(times.calls, 1u);  // no longer attached
}
