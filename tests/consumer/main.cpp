// Plain OMPL usage with the installed package: SimpleSetup, a lambda validity checker of the user's own,
// and BGO-RRT-Connect dropped in where RRTConnect would be. Exits 0 only if the path is exactly valid.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/RandomNumbers.h>

#include <bgonav/ompl_plugins/BGORRTConnect.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main()
{
    // Before any planner or sampler exists, as OMPL requires; the same seed gives the same path every run.
    ompl::RNG::setSeed(42);
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(10.0);
    space->setBounds(bounds);

    // A wall x in [4, 6], y in [0, 8]: the path has to go around its top end.
    auto inWall = [](double x, double y) { return x >= 4.0 && x <= 6.0 && y <= 8.0; };
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker([&](const ob::State *s) {
        const auto *p = s->as<ob::RealVectorStateSpace::StateType>();
        return !inWall(p->values[0], p->values[1]);
    });
    ss.getSpaceInformation()->setStateValidityCheckingResolution(0.001);

    ob::ScopedState<> start(space), goal(space);
    start[0] = 1.0;
    start[1] = 1.0;
    goal[0] = 9.0;
    goal[1] = 1.0;
    ss.setStartAndGoalStates(start, goal);
    ss.setPlanner(std::make_shared<bgonav::BGORRTConnect>(ss.getSpaceInformation()));

    const ob::PlannerStatus status = ss.solve(5.0);
    if (status != ob::PlannerStatus::EXACT_SOLUTION)
    {
        std::cerr << "consumer: no exact solution: " << status.asString() << "\n";
        return 1;
    }
    og::PathGeometric path = ss.getSolutionPath();
    const auto si = ss.getSpaceInformation();
    // The planner promises validity under the problem's own motion validator: here OMPL's discrete one.
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        if (!si->checkMotion(path.getState(i), path.getState(i + 1)))
        {
            std::cerr << "consumer: segment " << i << " fails the problem's motion validator\n";
            return 1;
        }
    // Independently of OMPL, sample densely: a discrete validator can only miss intrusions shallower than
    // its sampling step, so anything deeper is a planner bug.
    const double step = si->getStateValidityCheckingResolution() * si->getMaximumExtent();
    double deepest = 0.0;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        const auto *a = path.getState(i)->as<ob::RealVectorStateSpace::StateType>();
        const auto *b = path.getState(i + 1)->as<ob::RealVectorStateSpace::StateType>();
        for (int k = 0; k <= 2000; ++k)
        {
            const double t = k / 2000.0;
            const double x = a->values[0] + t * (b->values[0] - a->values[0]);
            const double y = a->values[1] + t * (b->values[1] - a->values[1]);
            if (inWall(x, y))
                deepest = std::max(deepest, std::min({x - 4.0, 6.0 - x, 8.0 - y}));
        }
    }
    if (deepest > step)
    {
        std::cerr << "consumer: path enters the wall " << deepest << " m deep (validator step " << step << ")\n";
        return 1;
    }
    std::cout << "consumer: BGO-RRT-Connect solved with " << path.getStateCount() << " states, length "
              << path.length() << "\n";
    return 0;
}
