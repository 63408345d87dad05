#include "bgonav/dwa/ApfController.h"

#include <algorithm>
#include <cmath>

#include "bgonav/dwa/DangerGovernor.h"
#include "bgonav/dwa/Geometry2D.h"
#include "bgonav/dwa/TrajectoryGenerator.h"

namespace bgonav::dwa
{
    namespace
    {
        constexpr double kGradientStep = 0.05;   // m, central differences on the ClearanceSource
        constexpr double kMinDistance = 1e-3;    // m, keeps the repulsion finite on contact

        Eigen::Vector2d repulsion(double d, const Eigen::Vector2d &outward, double gain, double influence)
        {
            if (d >= influence || outward.squaredNorm() == 0.0)
                return Eigen::Vector2d::Zero();
            d = std::max(d, kMinDistance);
            // -grad of 1/2 lambda (1/d - 1/D0)^2
            return gain * (1.0 / d - 1.0 / influence) / (d * d) * outward.normalized();
        }
    }  // namespace

    ApfController::ApfController(const Config &config, const ClearanceSource &statics) : LocalPlanner(config, statics) {}

    Eigen::Vector2d ApfController::force(const Eigen::Vector2d &p, const Eigen::Vector2d &goal,
                                         const std::vector<PerceivedObstacle> &movers) const
    {
        Eigen::Vector2d total = config_.apf_attractive_gain * (goal - p);

        const double d = staticClearance(statics_, p, config_.radius);
        if (d < config_.apf_influence)
        {
            const double e = kGradientStep;
            const Eigen::Vector2d gradient(
                (staticClearance(statics_, p + Eigen::Vector2d(e, 0), 0) -
                 staticClearance(statics_, p - Eigen::Vector2d(e, 0), 0)) / (2 * e),
                (staticClearance(statics_, p + Eigen::Vector2d(0, e), 0) -
                 staticClearance(statics_, p - Eigen::Vector2d(0, e), 0)) / (2 * e));
            total += repulsion(d, gradient, config_.apf_repulsive_gain, config_.apf_influence);
        }
        for (const PerceivedObstacle &m : movers)
        {
            const double dm = moverClearance(p, config_.radius, m);
            if (dm >= config_.apf_influence)
                continue;
            const Eigen::Vector2d lo = m.centre - m.halfSize, hi = m.centre + m.halfSize;
            const Eigen::Vector2d nearest = p.cwiseMax(lo).cwiseMin(hi);
            const Eigen::Vector2d outward = (p - nearest).squaredNorm() > 0.0 ? Eigen::Vector2d(p - nearest)
                                                                               : Eigen::Vector2d(p - m.centre);
            total += repulsion(dm, outward, config_.apf_repulsive_gain, config_.apf_influence);
        }
        return total;
    }

    ControlOutput ApfController::step(const UavState &state, const std::vector<PerceivedObstacle> &movers)
    {
        const Eigen::Vector2d position = state.position();
        if (tracker_.empty())
            return brakingOutput(state);
        tracker_.update(position);

        const DangerAssessment danger = DangerGovernor(config_).assess(state, movers);
        if (tracker_.goalReached(position))
        {
            ControlOutput out = brakingOutput(state);
            out.goalReached = true;
            out.zone = danger.zone;
            out.nearestMoverDistance = danger.distance;
            return out;
        }

        const Eigen::Vector2d f = force(position, tracker_.current(), movers);
        const double error = f.squaredNorm() > 0.0 ? wrapAngle(std::atan2(f.y(), f.x()) - state.heading) : 0.0;
        const double targetW = std::clamp(config_.apf_heading_gain * error, -config_.max_yaw_rate, config_.max_yaw_rate);
        double targetV = std::min(config_.max_speed, f.norm()) * std::max(0.0, std::cos(error));
        // A potential field commands a direction, not a safe speed: cap the speed so that the UAV can still brake
        // within its current clearance (static and moving), else its inertia carries it into what it turns from.
        double clearance = staticClearance(statics_, position, config_.radius);
        for (const PerceivedObstacle &m : movers)
            clearance = std::min(clearance, moverClearance(position, config_.radius, m));
        const double room = std::max(0.0, clearance - config_.collision_margin);
        targetV = std::min(targetV, std::sqrt(2.0 * config_.effectiveBrakeDecel() * room));

        ControlOutput out;
        out.zone = danger.zone;
        out.nearestMoverDistance = danger.distance;
        out.candidates = 1;
        out.targetV = targetV;
        out.targetW = targetW;
        const double v0 = std::clamp(state.v, 0.0, config_.max_speed);
        const double w0 = std::clamp(state.w, -config_.max_yaw_rate, config_.max_yaw_rate);
        out.v = approach(v0, targetV, config_.max_accel * config_.dt);
        out.w = approach(w0, targetW, config_.max_yaw_accel * config_.dt);
        out.subGoal = tracker_.current();
        out.subGoalIndex = tracker_.index();
        out.admissible = TrajectoryGenerator(config_, statics_).generate(state, targetV, targetW, movers, out.chosen) ? 1 : 0;
        return out;
    }
}  // namespace bgonav::dwa
