#include "bgonav/dwa/SubGoalTracker.h"

namespace bgonav::dwa
{
    void SubGoalTracker::setKeyPoints(std::vector<Eigen::Vector2d> keyPoints)
    {
        key_points_ = std::move(keyPoints);
        index_ = 0;
    }

    void SubGoalTracker::update(const Eigen::Vector2d &position)
    {
        while (!atLast() && (key_points_[index_] - position).norm() <= reach_radius_)
            ++index_;
    }

    bool SubGoalTracker::advance()
    {
        if (atLast())
            return false;
        ++index_;
        return true;
    }

    bool SubGoalTracker::goalReached(const Eigen::Vector2d &position) const
    {
        return !key_points_.empty() && (key_points_.back() - position).norm() <= goal_tolerance_;
    }
}  // namespace bgonav::dwa
