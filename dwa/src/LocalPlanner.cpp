#include "bgonav/dwa/LocalPlanner.h"

#include <algorithm>
#include <limits>

#include "bgonav/dwa/ApfController.h"
#include "bgonav/dwa/DwaController.h"
#include "bgonav/dwa/Geometry2D.h"

namespace bgonav::dwa
{
    LocalPlanner::LocalPlanner(const Config &config, const ClearanceSource &statics)
      : config_((validate(config), config)), statics_(statics), tracker_(config.reach_radius, config.goal_tolerance, config.pass_radius)
    {
    }

    void LocalPlanner::setKeyPoints(std::vector<Eigen::Vector2d> keyPoints)
    {
        tracker_.setKeyPoints(std::move(keyPoints));
        reset();
    }

    void LocalPlanner::reset() { tracker_.reset(); }

    ControlOutput LocalPlanner::brakingOutput(const UavState &state) const
    {
        ControlOutput out;
        const double v0 = std::clamp(state.v, 0.0, config_.max_speed);
        const double w0 = std::clamp(state.w, -config_.max_yaw_rate, config_.max_yaw_rate);
        out.v = std::max(0.0, v0 - config_.effectiveBrakeDecel() * config_.dt);
        out.w = approach(w0, 0.0, config_.max_yaw_accel * config_.dt);
        out.targetV = 0.0;
        out.targetW = 0.0;
        out.nearestMoverDistance = std::numeric_limits<double>::infinity();
        if (!tracker_.empty())
        {
            out.subGoal = tracker_.current();
            out.subGoalIndex = tracker_.index();
        }
        return out;
    }

    std::unique_ptr<LocalPlanner> makeLocalPlanner(const Config &config, const ClearanceSource &statics)
    {
        validate(config);
        if (config.method == Method::Apf)
            return std::make_unique<ApfController>(config, statics);
        return std::make_unique<DwaController>(config, statics);
    }
}  // namespace bgonav::dwa
