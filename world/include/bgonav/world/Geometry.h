#pragma once

#include <Eigen/Core>

namespace bgonav
{
    /** \brief An axis-aligned box [min, max] in metres. In a 2D world only x and y matter: the box is
        an extruded rectangle. */
    struct Box
    {
        Eigen::Vector3d min{Eigen::Vector3d::Zero()};
        Eigen::Vector3d max{Eigen::Vector3d::Zero()};

        Eigen::Vector3d center() const { return 0.5 * (min + max); }
        Eigen::Vector3d size() const { return max - min; }
    };

    /** \brief The workspace: states outside it are invalid. */
    using Bounds = Box;
}  // namespace bgonav
