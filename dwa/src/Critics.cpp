#include "bgonav/dwa/Critics.h"

#include <algorithm>
#include <cmath>

#include "bgonav/dwa/Geometry2D.h"

namespace bgonav::dwa
{
    Eigen::Vector2d HeadingCritic::target(const Eigen::Vector2d &p) const
    {
        const std::vector<Eigen::Vector2d> &route = context_.route;
        if (lookahead_ <= 0.0 || route.size() < 2)
            return context_.subGoal;
        const Eigen::Vector2d leg = route[1] - route[0];
        const double legLength = leg.norm();
        // Arc length of p's projection on the current leg, then walk `lookahead` further along the route.
        double along = legLength > 1e-9 ? std::clamp((p - route[0]).dot(leg) / legLength, 0.0, legLength) : 0.0;
        double remaining = lookahead_ + along;
        for (std::size_t i = 1; i < route.size(); ++i)
        {
            const Eigen::Vector2d segment = route[i] - route[i - 1];
            const double length = segment.norm();
            if (remaining <= length && length > 1e-9)
                return route[i - 1] + segment * (remaining / length);
            remaining -= length;
        }
        return route.back();
    }

    bool HeadingCritic::arrives(const Trajectory &trajectory) const
    {
        if (arrival_radius_ <= 0.0)
            return false;
        const Eigen::Vector2d goal = context_.route.empty() ? context_.subGoal : context_.route.back();
        const double r2 = arrival_radius_ * arrival_radius_;
        return std::any_of(trajectory.poses.begin(), trajectory.poses.end(), [&](const Pose2D &p)
                           { return (Eigen::Vector2d(p.x, p.y) - goal).squaredNorm() <= r2; });
    }

    double HeadingCritic::scoreTrajectory(const Trajectory &trajectory) const
    {
        // The flight ends at the goal: the end pose of a rollout that gets there (beyond it, facing back) is
        // never flown.
        if (arrives(trajectory))
            return 1.0;
        const Pose2D &end = trajectory.poses.back();
        const Eigen::Vector2d goal = target(Eigen::Vector2d(end.x, end.y));
        const double dx = goal.x() - end.x;
        const double dy = goal.y() - end.y;
        if (dx == 0.0 && dy == 0.0)
            return 1.0;  // at the sub-goal every heading is as good
        const double error = std::abs(wrapAngle(std::atan2(dy, dx) - end.heading));
        return 1.0 - error / M_PI;
    }

    double ClearanceCritic::scoreTrajectory(const Trajectory &trajectory) const
    {
        return std::clamp(trajectory.minClearance, 0.0, cap_) / cap_;
    }

    double VelocityCritic::scoreTrajectory(const Trajectory &trajectory) const
    {
        return trajectory.v / max_speed_;
    }

    double AngularChangeCritic::scoreTrajectory(const Trajectory &trajectory) const
    {
        const double end = trajectory.poses.back().heading;
        const double turn = reference_ == AngularReference::Start
                                ? std::min(M_PI, std::abs(end - trajectory.poses.front().heading))
                                : std::abs(wrapAngle(end - (reference_ == AngularReference::Path
                                                                ? context_.pathHeading
                                                                : context_.lineOfSightHeading)));
        return (M_PI - turn) / M_PI;
    }

    void normalizeScoresInPlace(std::vector<double> &scores, Normalization kind)
    {
        if (scores.empty())
            return;
        if (kind == Normalization::MinMax)
        {
            const auto [lo, hi] = std::minmax_element(scores.begin(), scores.end());
            const double min = *lo, range = *hi - *lo;
            for (double &s : scores)
                s = range > 1e-12 ? (s - min) / range : 1.0;
            return;
        }
        double sum = 0.0;
        for (double s : scores)
            sum += s;
        for (double &s : scores)
            s = sum > 1e-12 ? s / sum : 1.0 / static_cast<double>(scores.size());
    }

    std::vector<double> normalizeScores(const std::vector<double> &raw, Normalization kind)
    {
        std::vector<double> out = raw;
        normalizeScoresInPlace(out, kind);
        return out;
    }
}  // namespace bgonav::dwa
