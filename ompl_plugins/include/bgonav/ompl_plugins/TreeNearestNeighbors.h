#pragma once

#include <typeinfo>

#include <ompl/base/Planner.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/tools/config/SelfConfig.h>

#include "bgonav/ompl_plugins/EuclideanNearestNeighbors.h"

namespace bgonav
{
    /** \brief The structure the BGO planners keep a tree in, unless the user chose one (setNearestNeighbors):
        EuclideanNearestNeighbors when the planner's space is exactly an ompl::base::RealVectorStateSpace, whose
        distance is the Euclidean distance of the coordinates; OMPL's own default for the space otherwise (a
        GNAT for a metric space, as SelfConfig gives RRTConnect). Motion: a tree node with a `state` member. */
    template <typename Motion>
    ompl::NearestNeighbors<Motion *> *allocTreeNearestNeighbors(const ompl::base::Planner *planner)
    {
        const ompl::base::StateSpacePtr &space = planner->getSpaceInformation()->getStateSpace();
        // A subclass could redefine distance(), so the exact type is asked for.
        if (typeid(*space) == typeid(ompl::base::RealVectorStateSpace))
            return new EuclideanNearestNeighbors<Motion *>(
                space->getDimension(), [](Motion *const &m)
                { return m->state->template as<ompl::base::RealVectorStateSpace::StateType>()->values; });
        return ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion *>(planner);
    }
}  // namespace bgonav
