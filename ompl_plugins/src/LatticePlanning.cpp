#include "bgonav/ompl_plugins/LatticePlanning.h"

#include <stdexcept>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace
{
    const ompl::base::RealVectorBounds &boundsOf(const ompl::base::SpaceInformationPtr &si)
    {
        return si->getStateSpace()->as<ompl::base::RealVectorStateSpace>()->getBounds();
    }

    bool supportedSpace(const ompl::base::Planner &planner)
    {
        return bgonav::Lattice::supports(*planner.getSpaceInformation()->getStateSpace());
    }

    void reportUnsupportedSpace(const ompl::base::Planner &planner)
    {
        OMPL_ERROR("%s: needs a RealVectorStateSpace of dimension 2 or 3", planner.getName().c_str());
    }
}  // namespace

bool bgonav::setupLatticePlanner(const ompl::base::Planner &planner, double &resolution,
                                 std::initializer_list<ompl::base::State **> scratch)
{
    if (!supportedSpace(planner))
    {
        reportUnsupportedSpace(planner);
        return false;
    }
    const ompl::base::SpaceInformationPtr &si = planner.getSpaceInformation();
    if (resolution <= 0.0)
        resolution = Lattice::autoResolution(boundsOf(si));
    for (ompl::base::State **state : scratch)
        if (!*state)
            *state = si->allocState();
    return true;
}

bool bgonav::latticePlannerReady(const ompl::base::Planner &planner, const ompl::base::State *scratch)
{
    // Without scratch states setup() found the space unsupported (or was never called): the same message.
    if (supportedSpace(planner) && scratch)
        return true;
    reportUnsupportedSpace(planner);
    return false;
}

ompl::base::PlannerStatus bgonav::anchorLattice(const ompl::base::Planner &planner, ompl::base::PlannerInputStates &pis,
                                                double resolution, const ompl::base::PlannerTerminationCondition &ptc,
                                                Lattice &lattice, LatticeGoal &goal, const ompl::base::State *&start)
{
    const char *name = planner.getName().c_str();
    pis.restart();
    start = pis.nextStart();
    if (!start)
    {
        OMPL_ERROR("%s: there is no valid start state", name);
        return ompl::base::PlannerStatus::INVALID_START;
    }
    const ompl::base::SpaceInformationPtr &si = planner.getSpaceInformation();
    const unsigned int dim = si->getStateDimension();
    const auto *values = start->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    if (resolution <= 0.0)
        resolution = Lattice::autoResolution(boundsOf(si));
    try
    {
        lattice = Lattice(boundsOf(si), std::vector<double>(values, values + dim), resolution);
    }
    catch (const std::invalid_argument &e)
    {
        OMPL_ERROR("%s: %s", name, e.what());
        return ompl::base::PlannerStatus::ABORT;
    }
    if (!goal.collect(pis, planner.getProblemDefinition(), dim, ptc))
    {
        OMPL_ERROR("%s: the goal yields no valid goal state", name);
        return ompl::base::PlannerStatus::INVALID_GOAL;
    }
    return ompl::base::PlannerStatus::UNKNOWN;
}
