#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace bgonav::dwa
{
    /** \brief The UAV's state as the controller sees it: planar pose and current body velocities. */
    struct UavState
    {
        double x{0.0};
        double y{0.0};
        double heading{0.0};  ///< radians, counter-clockwise from +x
        double v{0.0};        ///< forward speed, m/s
        double w{0.0};        ///< yaw rate, rad/s

        Eigen::Vector2d position() const { return {x, y}; }
    };

    /** \brief A moving obstacle as the sensor reports it: an axis-aligned box and a velocity estimate.
        The controller predicts it with a constant-velocity model, centre(t) = centre + velocity * t. */
    struct PerceivedObstacle
    {
        Eigen::Vector2d centre{Eigen::Vector2d::Zero()};
        Eigen::Vector2d halfSize{Eigen::Vector2d::Zero()};
        Eigen::Vector2d velocity{Eigen::Vector2d::Zero()};
        /** \brief The sensor's track id, stable across steps (-1: unknown); lets MoverTracker learn its track. */
        int id{-1};

        Eigen::Vector2d centreAt(double t) const { return centre + velocity * t; }
    };

    /** \brief A pose of a predicted trajectory. heading is not wrapped (it accumulates the turn). */
    struct Pose2D
    {
        double x{0.0};
        double y{0.0};
        double heading{0.0};
    };

    /** \brief One rollout of a sampled target velocity (v, w) from the current state.
        poses[0] is the start pose; poses[k] is the pose at time k * timeStep. */
    struct Trajectory
    {
        double v{0.0};  ///< sampled target forward speed (times the share of the horizon a continued plan holds it)
        double w{0.0};  ///< sampled target yaw rate
        double timeStep{0.0};
        std::vector<Pose2D> poses;
        /** \brief Smallest surface-to-surface distance to any obstacle (static or predicted moving)
            along the rollout, capped at the clearance critic's cap. */
        double minClearance{0.0};
    };

    /** \brief Where the nearest moving obstacle is relative to the dual danger ranges r1 > r2. */
    enum class DangerZone
    {
        Safe,          ///< d > r1 (or danger ranges disabled, or no mover)
        Controllable,  ///< r2 < d <= r1: the speed is halved
        Extreme        ///< d <= r2: stop and replan toward the next key point
    };

    std::string toString(DangerZone zone);

    /** \brief The dynamic window of target velocities sampled in one step. */
    struct VelocityWindow
    {
        double vMin{0.0};
        double vMax{0.0};
        double wMin{0.0};
        double wMax{0.0};
    };

    /** \brief What one control step returns: the command and diagnostics for logs and metrics. */
    struct ControlOutput
    {
        /** \brief Velocity to hold over the next control period. It respects the acceleration limits
            from the state given to step(): |v - state.v| <= max_accel*dt (brake_decel*dt when braking),
            |w - state.w| <= max_yaw_accel*dt, and lies in [0, max_speed] x [-max_yaw_rate, max_yaw_rate]. */
        double v{0.0};
        double w{0.0};
        double targetV{0.0};  ///< the chosen sample (window target); equals v, w when reachable in dt
        double targetW{0.0};

        DangerZone zone{DangerZone::Safe};
        double nearestMoverDistance{0.0};  ///< surface-to-surface; +inf without movers
        bool stopped{false};       ///< extreme danger zone: commanded a stop
        bool replanned{false};     ///< extreme danger zone: the sub-goal was re-targeted this step
        bool evasive{false};       ///< danger zone, but slowing/stopping was predicted to collide: full window searched
        bool noAdmissible{false};  ///< every candidate collided within the horizon: braking
        bool goalReached{false};   ///< within goal_tolerance of the last key point: braking

        std::size_t candidates{0};  ///< sampled (v, w) pairs
        std::size_t admissible{0};  ///< of which did not collide within the horizon
        VelocityWindow window;      ///< after the danger governor's caps
        double score{0.0};          ///< total normalised score of the chosen candidate (DWA only)

        Eigen::Vector2d subGoal{Eigen::Vector2d::Zero()};
        std::size_t subGoalIndex{0};
        /** \brief The chosen rollout (empty when braking without an admissible candidate; for APF the
            short prediction of the command held over the horizon). */
        Trajectory chosen;
    };
}  // namespace bgonav::dwa
