#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace bgonav::dwa
{
    /** \brief What cornerSpeedLimit needs to know of the UAV and the sub-goal switching. */
    struct CornerSpeedOptions
    {
        double maxYawRate{0.0};   ///< rad/s
        double brakeDecel{0.0};   ///< m/s^2 the UAV slows down at
        double reachRadius{0.0};  ///< m: the sub-goal switches (and the turn begins) this far before a key point
        double maxSpeed{0.0};     ///< m/s: corners beyond the braking distance from it cannot bind
    };

    /** \brief Speed cap ahead of the route's corners (docs/thesis.md, deviations: corner speed): the UAV must be
        able to slow to each coming corner's speed before it reaches the point where its turn begins.

        The route is the key points from index `current` (the sub-goal) on, entered along the last leg into the
        sub-goal at least 2 reachRadius long, or the first leg (along the line from `position` when the sub-goal
        is the first key point). A corner is each
        later leg, turned by phi from the incoming direction, which a leg at least 2 reachRadius long resets:
        a bend spread over several close key points, as the B-spline gives them, counts by its whole turn. The sub-goal switches reachRadius before the key point,
        so an arc tangent to both legs that starts there has radius R = reachRadius / tan(phi / 2), flown at
        v_c = maxYawRate * R (0 for a U-turn). Then v <= sqrt(v_c^2 + 2 brakeDecel * max(0, s - reachRadius)),
        s the distance along the route to the corner. Corners farther than the braking distance from maxSpeed
        are not looked at. Returns +infinity when no corner binds (a straight route, the last leg). */
    double cornerSpeedLimit(const std::vector<Eigen::Vector2d> &keyPoints, std::size_t current,
                            const Eigen::Vector2d &position, const CornerSpeedOptions &options);


    /** \brief Speed cap for the last leg (docs/thesis.md, deviations: corner speed): a rollout is a constant arc
        over the horizon, and Ang measured against the line of sight is best for the arc that turns by the goal's
        bearing beta within the horizon. Through the goal (at distance d) goes the arc tangent to the heading of
        radius d / (2 sin beta); the one that turns by beta over the horizon has that radius at
        v = beta d / (2 horizon sin beta) (sin beta taken as 1 beyond 90 deg). Faster, the preferred arc passes
        beside the goal and the UAV spirals in. Never below d / horizon, at which the rollouts end short of the
        goal and the next steps correct the heading. +infinity when the straight line passes within goalTolerance
        of the goal (d sin beta <= goalTolerance), and within reachRadius of it, where the cap would tend to 0 and
        leave a UAV that must come round the goal turning on the spot. */
    double goalArcSpeedLimit(const Eigen::Vector2d &position, double heading, const Eigen::Vector2d &goal,
                             double horizon, double goalTolerance, double reachRadius);
}  // namespace bgonav::dwa
