// The BGO planners promise a path valid under the problem's own motion validator, whatever kind it is. With
// OMPL's default DiscreteMotionValidator a vertex moved by corner tightening or the spline can fall between
// two samples of an earlier check; the planners must still return a path that passes checkMotion in order.

#include <memory>

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/RandomNumbers.h>

#include "bgonav/ompl_plugins/BGORRT.h"
#include "bgonav/ompl_plugins/BGORRTConnect.h"
#include "bgonav/ompl_plugins/PathPostProcessing.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    template <typename Planner>
    void expectValidUnderDiscreteChecking()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0.0);
        bounds.setHigh(10.0);
        space->setBounds(bounds);
        og::SimpleSetup ss(space);
        // A wall with a corner the path has to round: the case where tightening pulls vertices onto the corner.
        ss.setStateValidityChecker([](const ob::State *s) {
            const auto *p = s->as<ob::RealVectorStateSpace::StateType>();
            return !(p->values[0] >= 4.0 && p->values[0] <= 6.0 && p->values[1] <= 8.0);
        });
        ss.getSpaceInformation()->setStateValidityCheckingResolution(0.001);
        ob::ScopedState<> start(space), goal(space);
        start[0] = 1.0;
        start[1] = 1.0;
        goal[0] = 9.0;
        goal[1] = 1.0;
        ss.setStartAndGoalStates(start, goal);
        ss.setPlanner(std::make_shared<Planner>(ss.getSpaceInformation()));
        ss.setup();
        for (int run = 0; run < 40; ++run)
        {
            ss.getPlanner()->clear();
            ss.getProblemDefinition()->clearSolutionPaths();
            ASSERT_EQ(ss.solve(2.0), ob::PlannerStatus::EXACT_SOLUTION) << "run " << run;
            const og::PathGeometric &path = ss.getSolutionPath();
            EXPECT_TRUE(bgonav::isPathValidInOrder(path)) << "run " << run;
            const auto *last = path.getState(path.getStateCount() - 1)->as<ob::RealVectorStateSpace::StateType>();
            EXPECT_DOUBLE_EQ(last->values[0], 9.0);
        }
    }
}  // namespace

TEST(DiscreteValidator, BGORRTConnectPathsPassTheProblemsOwnMotionValidator)
{
    expectValidUnderDiscreteChecking<bgonav::BGORRTConnect>();
}

TEST(DiscreteValidator, BGORRTPathsPassTheProblemsOwnMotionValidator)
{
    expectValidUnderDiscreteChecking<bgonav::BGORRT>();
}
