#include "bgonav/harness/OmplPathAdapter.h"

#include <stdexcept>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "bgonav/ompl_plugins/WorldValidity.h"

std::vector<Eigen::Vector3d> bgonav::pathPoints3(const ompl::geometric::PathGeometric &path)
{
    const auto &space = *path.getSpaceInformation()->getStateSpace();
    std::vector<Eigen::Vector3d> points;
    points.reserve(path.getStateCount());
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
        points.push_back(statePosition(space, path.getState(static_cast<unsigned int>(i))));
    return points;
}

std::vector<Eigen::Vector2d> bgonav::pathPoints2(const ompl::geometric::PathGeometric &path)
{
    return toPlanar(pathPoints3(path));
}

std::vector<Eigen::Vector2d> bgonav::toPlanar(const std::vector<Eigen::Vector3d> &points)
{
    std::vector<Eigen::Vector2d> planar;
    planar.reserve(points.size());
    for (const auto &p : points)
        planar.push_back(p.head<2>());
    return planar;
}

std::vector<Eigen::Vector3d> bgonav::toSpatial(const std::vector<Eigen::Vector2d> &points)
{
    std::vector<Eigen::Vector3d> spatial;
    spatial.reserve(points.size());
    for (const auto &p : points)
        spatial.emplace_back(p.x(), p.y(), 0.0);
    return spatial;
}

ompl::geometric::PathGeometric bgonav::toPathGeometric(const ompl::base::SpaceInformationPtr &si,
                                                       const std::vector<Eigen::Vector3d> &points)
{
    const unsigned int dimension = si->getStateDimension();
    if (dynamic_cast<const ompl::base::RealVectorStateSpace *>(si->getStateSpace().get()) == nullptr ||
        (dimension != 2 && dimension != 3))
        throw std::invalid_argument("toPathGeometric: needs a RealVectorStateSpace of dimension 2 or 3");
    ompl::geometric::PathGeometric path(si);
    ompl::base::State *state = si->allocState();
    for (const auto &p : points)
    {
        auto *values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        for (unsigned int i = 0; i < dimension; ++i)
            values[i] = p[i];
        path.append(state);  // copies the state
    }
    si->freeState(state);
    return path;
}
