#pragma once

#include <vector>

#include <Eigen/Core>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

namespace bgonav
{
    /** \brief Where OMPL meets the controller's point type: the positions of the states of a geometric path.
        Works for RealVectorStateSpace(2 or 3) and the position part of SE2/SE3 (via statePosition);
        z = 0 in 2D. Throws std::invalid_argument for any other space. */
    std::vector<Eigen::Vector3d> pathPoints3(const ompl::geometric::PathGeometric &path);

    /** \brief As pathPoints3, x and y only. */
    std::vector<Eigen::Vector2d> pathPoints2(const ompl::geometric::PathGeometric &path);

    /** \brief Drops z. */
    std::vector<Eigen::Vector2d> toPlanar(const std::vector<Eigen::Vector3d> &points);

    /** \brief Puts z = 0. */
    std::vector<Eigen::Vector3d> toSpatial(const std::vector<Eigen::Vector2d> &points);

    /** \brief The reverse direction, e.g. to validate or simplify a controller's key points with OMPL: a path of
        states of si's RealVectorStateSpace (dimension 2 uses x, y; dimension 3 uses x, y, z). Throws
        std::invalid_argument for any other space. */
    ompl::geometric::PathGeometric toPathGeometric(const ompl::base::SpaceInformationPtr &si,
                                                   const std::vector<Eigen::Vector3d> &points);
}  // namespace bgonav
