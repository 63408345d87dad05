#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bgonav/dwa/Config.h"
#include "bgonav/dwa/SubGoalTracker.h"
#include "bgonav/dwa/Types.h"
#include "bgonav/world/ClearanceSource.h"

namespace bgonav::dwa
{
    /** \brief A local controller: follows key points one by one and avoids static obstacles (through a
        ClearanceSource) and perceived moving obstacles. The ClearanceSource must outlive the planner. */
    class LocalPlanner
    {
    public:
        LocalPlanner(const Config &config, const ClearanceSource &statics);
        virtual ~LocalPlanner() = default;

        virtual std::string name() const = 0;

        /** \brief Key points from the global path (see extractKeyPoints); the first is the first sub-goal. */
        void setKeyPoints(std::vector<Eigen::Vector2d> keyPoints);
        /** \brief Back to the first key point and a fresh internal state. */
        virtual void reset();

        /** \brief One control step. Switches sub-goals (reach_radius), then computes the command.
            With no key points it brakes. */
        virtual ControlOutput step(const UavState &state, const std::vector<PerceivedObstacle> &movers) = 0;

        const Config &config() const { return config_; }
        const SubGoalTracker &subGoals() const { return tracker_; }

    protected:
        /** \brief Output for braking at brake_decel and yaw rate toward 0, with sub-goal fields filled. */
        ControlOutput brakingOutput(const UavState &state) const;

        Config config_;
        const ClearanceSource &statics_;
        SubGoalTracker tracker_;
    };

    /** \brief Builds the controller that config.method names (validates config first; throws InputError). */
    std::unique_ptr<LocalPlanner> makeLocalPlanner(const Config &config, const ClearanceSource &statics);
}  // namespace bgonav::dwa
