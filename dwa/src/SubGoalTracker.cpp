#include "bgonav/dwa/SubGoalTracker.h"

#include "bgonav/dwa/Geometry2D.h"

namespace bgonav::dwa
{
    void SubGoalTracker::setKeyPoints(std::vector<Eigen::Vector2d> keyPoints)
    {
        key_points_ = std::move(keyPoints);
        index_ = 0;
    }

    void SubGoalTracker::update(const Eigen::Vector2d &position)
    {
        if (key_points_.empty())
            return;
        // Within reach of a later key point: the UAV is already that far along the route, and the key points
        // before it are behind it. It can get there without taking them when it went round an obstacle on the
        // other side, farther than pass_radius from its key point; turning back for it would undo the way made.
        for (std::size_t later = key_points_.size(); later-- > index_ + 1;)
            if ((key_points_[later] - position).norm() <= reach_radius_)
            {
                index_ = later;
                break;
            }
        // Beside the next leg rather than the current one, and past the current key point along it: the UAV
        // went round that key point (on the far side of an obstacle) and must not turn back for it.
        while (index_ > 0 && !atLast())
        {
            const Eigen::Vector2d &k = key_points_[index_];
            const Eigen::Vector2d next = key_points_[index_ + 1] - k;
            const double along = (position - k).dot(next);
            if (along <= 0.0 || along >= next.squaredNorm() ||
                pointSegmentDistance(position, k, key_points_[index_ + 1]) >=
                    pointSegmentDistance(position, key_points_[index_ - 1], k))
                break;
            ++index_;
        }
        while (!atLast())
        {
            const Eigen::Vector2d &k = key_points_[index_];
            const double d = (k - position).norm();
            bool passed = false;
            if (pass_radius_ > 0.0 && index_ > 0 && d <= pass_radius_)
                passed = (position - k).dot(k - key_points_[index_ - 1]) >= 0.0;
            if (d > reach_radius_ && !passed)
                break;
            ++index_;
        }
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
