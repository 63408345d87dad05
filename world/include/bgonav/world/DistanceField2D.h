#pragma once

#include <vector>

#include "bgonav/world/ClearanceSource.h"
#include "bgonav/world/World.h"

namespace bgonav
{
    /** \brief A precomputed 2D Euclidean distance field of a World's obstacles, for controllers that
        query clearance tens of thousands of times per control step. Values are sampled on a grid of the
        given resolution over the bounds and interpolated bilinearly; the error is at most about one
        resolution. Points outside the bounds are clamped to the border. */
    class DistanceField2D : public ClearanceSource
    {
    public:
        DistanceField2D(const World &world, double resolution);

        double distance(const Eigen::Vector3d &p) const override;
        double resolution() const { return resolution_; }

    private:
        double resolution_;
        Eigen::Vector2d origin_;
        int width_{0};
        int height_{0};
        std::vector<float> values_;
    };
}  // namespace bgonav
