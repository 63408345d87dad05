#pragma once

#include <Eigen/Core>

#include "bgonav/harness/MovingObstacle.h"
#include "bgonav/world/World.h"

namespace bgonav::harness
{
    /** \brief Planar pose of the UAV: position and heading (radians). */
    struct Pose2
    {
        double x{0.0};
        double y{0.0};
        double heading{0.0};

        Eigen::Vector2d position() const { return {x, y}; }
    };

    /** \brief Exact Euclidean distance between the segment a-b and the axis-aligned rectangle
        [lo, hi] (0 when they intersect). Closed form: when the two convex sets are disjoint their distance
        is attained between a vertex of one and the other, so it is the minimum of the endpoints' distances
        to the rectangle and the corners' distances to the segment. */
    double segmentRectangleDistance(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &lo,
                                    const Eigen::Vector2d &hi);

    double pointRectangleDistance(const Eigen::Vector2d &p, const Eigen::Vector2d &lo, const Eigen::Vector2d &hi);
    double pointSegmentDistance(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b);

    /** \brief Exact unicycle motion with constant (v, w) for time t: a straight line when w = 0, else an arc
        of radius v/w. */
    Pose2 integrateUnicycle(const Pose2 &start, double v, double w, double t);

    /** \brief Bound on how far the arc strays from the chord between the same two times when both are
        parametrised linearly in time: |p(t) - L(t)| <= (t - a)(b - t)/2 max|p''| <= |v w| dt^2 / 8
        (interpolation error of a C2 curve whose acceleration has norm |v w|). */
    double arcChordDeviation(double v, double w, double dt);

    /** \brief Swept collision checks over one control step: the UAV flies the exact arc from `start` with
        constant (v, w) for dt, its disc of `radius` (not inflated) touching counts.

        Arcs are handled by adaptive bisection: over a sub-interval the UAV is replaced by its chord with the
        radius grown by arcChordDeviation(), which is conservative; a sub-interval that this bound cannot
        clear is split until the bound is below `tolerance` (then it counts as a hit, so a reported clearance
        can be at most `tolerance` too pessimistic and a contact is never missed). */
    struct SweptCollision
    {
        double tolerance{1e-6};

        /** \brief Static boxes: the chord capsule via World::isSegmentFree (FCL, exact for a segment). */
        bool hitsStatic(const World &world, const Pose2 &start, double v, double w, double dt, double radius) const;

        /** \brief A moving box over [t0, t0 + dt]. Within a piece between the box's turning points both the
            chord and the box move linearly in time, so their relative motion is a segment and the test is the
            exact segment-to-rectangle distance against the radius (Minkowski sum, rounded corners). */
        bool hitsMoving(const MovingObstacle &obstacle, double t0, const Pose2 &start, double v, double w, double dt,
                        double radius) const;
    };
}  // namespace bgonav::harness
