#include "bgonav/dwa/DangerGovernor.h"

#include <algorithm>
#include <cmath>

#include "bgonav/dwa/Geometry2D.h"

namespace bgonav::dwa
{
    DangerAssessment DangerGovernor::assess(const UavState &state, const std::vector<PerceivedObstacle> &movers) const
    {
        DangerAssessment result;
        const Eigen::Vector2d p = state.position();
        for (std::size_t i = 0; i < movers.size(); ++i)
        {
            const double d = moverClearance(p, config_.radius, movers[i]);
            if (d < result.distance)
            {
                result.distance = d;
                result.nearest = i;
            }
        }
        if (!movers.empty())
        {
            const double t = config_.dt;
            const Eigen::Vector2d ahead =
                p + std::max(0.0, state.v) * t * Eigen::Vector2d(std::cos(state.heading), std::sin(state.heading));
            result.closing = moverClearance(ahead, config_.radius, movers[result.nearest], t) < result.distance;
        }
        if (!config_.danger_ranges)
            return result;
        if (result.distance <= config_.r2)
            result.zone = DangerZone::Extreme;
        else if (result.distance <= config_.r1)
            result.zone = DangerZone::Controllable;
        return result;
    }

    VelocityWindow DangerGovernor::limitWindow(const VelocityWindow &window, DangerZone zone) const
    {
        VelocityWindow limited = window;
        if (zone == DangerZone::Controllable)
        {
            const double half = 0.5 * config_.max_speed;
            limited.vMax = std::min(window.vMax, std::max(window.vMin, half));
        }
        else if (zone == DangerZone::Extreme)
        {
            limited.vMin = 0.0;
            limited.vMax = 0.0;
        }
        return limited;
    }
}  // namespace bgonav::dwa
