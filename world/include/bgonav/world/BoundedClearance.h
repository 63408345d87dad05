#pragma once

#include <algorithm>

#include <Eigen/Core>

#include "bgonav/world/ClearanceSource.h"

namespace bgonav
{
    /** \brief A ClearanceSource whose workspace bounds are walls: the distance is the smaller of the wrapped
        source's and the distance to the outside of the bounds grown by `margin` (0 outside). A local controller
        flies the UAV inside the map with it; the planners never leave it anyway (the state space is bounded).
        Grow the bounds by the UAV's radius plus the controller's collision margin to let the UAV's centre reach
        the edge itself (the thesis's T4 goal, (10, 8) in a 10 x 10 map, lies on it). 2D: z is ignored.

        Beyond the wall (outside the grown bounds) the distance is minus the depth, unlike ClearanceSource's 0
        inside an obstacle: a controller carried out there (an evasion from a mover) still sees which way is
        back in, where a flat 0 would leave every move as bad as standing still. */
    class BoundedClearance : public ClearanceSource
    {
    public:
        BoundedClearance(const ClearanceSource &inner, const Eigen::Vector2d &low, const Eigen::Vector2d &high,
                         double margin)
          : inner_(inner), low_(low.array() - margin), high_(high.array() + margin)
        {
        }

        double distance(const Eigen::Vector3d &p) const override
        {
            const double toEdge = std::min({p.x() - low_.x(), high_.x() - p.x(), p.y() - low_.y(), high_.y() - p.y()});
            return toEdge <= 0.0 ? toEdge : std::min(toEdge, inner_.distance(p));
        }

    private:
        const ClearanceSource &inner_;
        Eigen::Vector2d low_;
        Eigen::Vector2d high_;
    };
}  // namespace bgonav
