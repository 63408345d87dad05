#pragma once

#include <Eigen/Core>

#include "bgonav/dwa/Config.h"
#include "bgonav/world/ClearanceSource.h"

namespace bgonav::dwa
{
    /** \brief The way out of a pocket: a UAV pressed against a static obstacle, at rest, for which no forward
        motion is admissible, is a DWA local minimum (it faces its sub-goal across the obstacle, or along a wall
        too close to fly by). The escape gives the controller, for a while, a sub-goal up to 1 m
        away along the straight way out on which the clearance rises highest: the UAV turns on the spot to face
        it, flies out, and the DWA resumes from where it has room to turn. Safety stays with the DWA's admissibility test.

        Use: observe() once per control step with whether the UAV was stuck in it; while active(), point() is
        the sub-goal. */
    class StaticEscape
    {
    public:
        StaticEscape(const Config &config, const ClearanceSource &statics);

        /** \brief Records one control step at `position`; `stuck`: at rest, not asked to wait, and no
            admissible candidate with v > 0. */
        void observe(const Eigen::Vector2d &position, bool stuck);

        bool active() const { return active_; }
        const Eigen::Vector2d &point() const { return point_; }

        void reset()
        {
            active_ = false;
            stuck_steps_ = 0;
            escape_steps_ = 0;
        }

    private:
        /** Starts an escape from `position` when it is near a static obstacle and a way out exists. */
        void start(const Eigen::Vector2d &position);

        Config config_;
        const ClearanceSource &statics_;
        bool active_{false};
        int stuck_steps_{0};
        int escape_steps_{0};
        Eigen::Vector2d point_{Eigen::Vector2d::Zero()};
    };
}  // namespace bgonav::dwa
