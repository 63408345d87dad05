#pragma once

#include <vector>

#include <Eigen/Core>

#include "bgonav/dwa/LocalPlanner.h"

namespace bgonav::dwa
{
    /** \brief Artificial potential field controller (thesis 2.3). Force F = alpha (g - p) toward the
        sub-goal, plus for the static obstacles (clearance c from the ClearanceSource minus radius,
        gradient by central differences) and every mover (nearest box point) within D0:
        lambda (1/d - 1/D0) / d^2 along the outward direction. Converted to a command: desired heading
        = direction of F, w = clamp(k_w * heading error), v = min(max_speed, |F|) * max(0, cos(error)),
        then limited by the accelerations over dt. */
    class ApfController : public LocalPlanner
    {
    public:
        ApfController(const Config &config, const ClearanceSource &statics);

        std::string name() const override { return "apf"; }
        ControlOutput step(const UavState &state, const std::vector<PerceivedObstacle> &movers) override;

        /** \brief The total force at p toward sub-goal goal. */
        Eigen::Vector2d force(const Eigen::Vector2d &p, const Eigen::Vector2d &goal,
                              const std::vector<PerceivedObstacle> &movers) const;
    };
}  // namespace bgonav::dwa
