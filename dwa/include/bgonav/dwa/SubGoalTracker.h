#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace bgonav::dwa
{
    /** \brief Feeds key points to the local planner one by one (thesis 4.4, steps 3 and 8). */
    class SubGoalTracker
    {
    public:
        SubGoalTracker(double reachRadius = 1.0, double goalTolerance = 0.5, double passRadius = 0.0)
          : reach_radius_(reachRadius), goal_tolerance_(goalTolerance), pass_radius_(passRadius) {}

        void setKeyPoints(std::vector<Eigen::Vector2d> keyPoints);
        void reset() { index_ = 0; }

        /** \brief Advances past every key point (except the last) within reach of position, or passed:
            within passRadius and beyond the line through it perpendicular to its incoming leg, or behind:
            position is nearer the key point's outgoing leg than its incoming one and projects inside the
            outgoing leg. Within reach of a later key point, the goal included, the ones before it are skipped
            too. Never goes back. */
        void update(const Eigen::Vector2d &position);
        /** \brief Skips to the next key point; false when already at the last. */
        bool advance();

        bool empty() const { return key_points_.empty(); }
        bool atLast() const { return key_points_.empty() || index_ + 1 >= key_points_.size(); }
        std::size_t index() const { return index_; }
        const Eigen::Vector2d &current() const { return key_points_.at(index_); }
        /** \brief The key point after the current one, or the current one when it is the last. */
        const Eigen::Vector2d &next() const { return key_points_.at(atLast() ? index_ : index_ + 1); }
        const std::vector<Eigen::Vector2d> &keyPoints() const { return key_points_; }
        bool goalReached(const Eigen::Vector2d &position) const;

    private:
        std::vector<Eigen::Vector2d> key_points_;
        std::size_t index_{0};
        double reach_radius_;
        double goal_tolerance_;
        double pass_radius_;
    };
}  // namespace bgonav::dwa
