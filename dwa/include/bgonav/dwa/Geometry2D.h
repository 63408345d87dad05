#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "bgonav/dwa/Types.h"
#include "bgonav/world/ClearanceSource.h"

namespace bgonav::dwa
{
    /** \brief Angle wrapped to (-pi, pi]. */
    double wrapAngle(double angle);

    /** \brief Moves current toward target by at most maxStep (as Nav2's projectVelocity). */
    inline double approach(double current, double target, double maxStep)
    {
        if (target > current)
            return std::min(target, current + maxStep);
        return std::max(target, current - maxStep);
    }

    /** \brief Surface clearance of a disc of the given radius at p from the static obstacles:
        ClearanceSource::distance(p) - radius. <= 0 means collision. */
    inline double staticClearance(const ClearanceSource &statics, const Eigen::Vector2d &p, double radius)
    {
        return statics.distance(Eigen::Vector3d(p.x(), p.y(), 0.0)) - radius;
    }

    /** \brief Distance from point p to an axis-aligned box (0 inside). */
    inline double pointBoxDistance(double px, double py, double cx, double cy, double hx, double hy)
    {
        const double dx = std::max(std::abs(px - cx) - hx, 0.0);
        const double dy = std::max(std::abs(py - cy) - hy, 0.0);
        return std::sqrt(dx * dx + dy * dy);
    }

    /** \brief Distance from point p to the segment a-b. */
    inline double pointSegmentDistance(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
    {
        const Eigen::Vector2d ab = b - a;
        const double lengthSquared = ab.squaredNorm();
        const double t = lengthSquared > 0.0 ? std::clamp((p - a).dot(ab) / lengthSquared, 0.0, 1.0) : 0.0;
        return (a + t * ab - p).norm();
    }

    /** \brief Surface-to-surface distance from a disc (p, radius) to a mover predicted at time t with
        the constant-velocity model; <= 0 means collision. */
    inline double moverClearance(const Eigen::Vector2d &p, double radius, const PerceivedObstacle &mover,
                                 double t = 0.0)
    {
        const Eigen::Vector2d c = mover.centreAt(t);
        return pointBoxDistance(p.x(), p.y(), c.x(), c.y(), mover.halfSize.x(), mover.halfSize.y()) - radius;
    }
}  // namespace bgonav::dwa
