#include "bgonav/dwa/CornerSpeed.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bgonav::dwa
{
    double cornerSpeedLimit(const std::vector<Eigen::Vector2d> &keyPoints, std::size_t current,
                            const Eigen::Vector2d &position, const CornerSpeedOptions &options)
    {
        constexpr double kNoCap = std::numeric_limits<double>::infinity();
        if (current >= keyPoints.size() || !(options.brakeDecel > 0.0))
            return kNoCap;
        const Eigen::Vector2d &subGoal = keyPoints[current];
        // The way the route comes in: the last leg into the sub-goal long enough to be more than a step of a
        // bend (the B-spline spreads a bend over several close key points, and the short leg into the
        // sub-goal would hide the part of the bend already behind it); the line from the UAV on the first leg.
        Eigen::Vector2d incoming = subGoal - position;
        for (std::size_t j = current; j > 0; --j)
        {
            const Eigen::Vector2d leg = keyPoints[j] - keyPoints[j - 1];
            if (leg.norm() >= 2.0 * options.reachRadius || j == 1)
            {
                incoming = leg;
                break;
            }
        }
        if (incoming.squaredNorm() <= 1e-18)
            incoming = subGoal - position;
        if (incoming.squaredNorm() <= 1e-18)
            return kNoCap;
        incoming.normalize();
        // Beyond this distance even a stop at the corner is reached by braking from the top speed.
        const double lookAhead =
            options.maxSpeed * options.maxSpeed / (2.0 * options.brakeDecel) + options.reachRadius;
        double along = (subGoal - position).norm();  // route distance from the UAV to the corner keyPoints[j]
        double limit = kNoCap;
        for (std::size_t j = current; j + 1 < keyPoints.size() && along <= lookAhead; ++j)
        {
            const Eigen::Vector2d leg = keyPoints[j + 1] - keyPoints[j];
            const double length = leg.norm();
            if (length <= 1e-9)
                continue;
            const double phi = std::atan2(std::abs(incoming.x() * leg.y() - incoming.y() * leg.x()), incoming.dot(leg));
            if (phi > 1e-6)
            {
                const double half = phi / 2.0;
                const double cornerSpeed =
                    half >= M_PI / 2.0 - 1e-9 ? 0.0 : options.maxYawRate * options.reachRadius / std::tan(half);
                const double room = std::max(0.0, along - options.reachRadius);
                limit = std::min(limit, std::sqrt(cornerSpeed * cornerSpeed + 2.0 * options.brakeDecel * room));
            }
            along += length;
            // A leg long enough for the UAV to come out of one turn and into the next: the bend after it counts
            // from its direction. Shorter legs are steps of one bend.
            if (length >= 2.0 * options.reachRadius)
                incoming = leg / length;
        }
        return limit;
    }

    double goalArcSpeedLimit(const Eigen::Vector2d &position, double heading, const Eigen::Vector2d &goal,
                             double horizon, double goalTolerance, double reachRadius)
    {
        const Eigen::Vector2d sight = goal - position;
        const double d = sight.norm();
        if (d <= reachRadius)
            return std::numeric_limits<double>::infinity();
        const double bearing = std::abs(std::remainder(std::atan2(sight.y(), sight.x()) - heading, 2.0 * M_PI));
        const double sine = std::sin(std::min(bearing, M_PI / 2.0));
        if (!(horizon > 0.0) || d * sine <= goalTolerance)
            return std::numeric_limits<double>::infinity();
        // At d / horizon or slower the rollouts end short of the goal and the next steps correct the heading.
        return std::max(bearing * d / (2.0 * horizon * sine), d / horizon);
    }
}  // namespace bgonav::dwa
