#pragma once

#include <Eigen/Core>

namespace bgonav
{
    /** \brief What a local controller asks of the static world: how far a point is from the nearest
        obstacle. Implemented exactly by World (FCL) and approximately, but fast, by DistanceField2D. */
    class ClearanceSource
    {
    public:
        virtual ~ClearanceSource() = default;

        /** \brief Distance in metres from point p to the nearest obstacle surface; 0 when p is inside
            an obstacle. Obstacles only: the workspace bounds are not walls here. */
        virtual double distance(const Eigen::Vector3d &p) const = 0;
    };
}  // namespace bgonav
