#pragma once

#include <cstddef>
#include <string>

#include <Eigen/Core>
#include <ompl/geometric/PathGeometric.h>

namespace bgonav
{
    /** \brief The UAV kinematic constraints of thesis §2.4 (docs/thesis.md §9), on positions. A value of 0 switches a
        constraint off. Angles are in radians here; the planners take them in degrees as parameters.

        - minSegmentLength L: every segment is at least L long.
        - maxTurnAngle θmax: the angle between consecutive segments s1, s2 satisfies
          s1·s2 / (|s1||s2|) >= cos θmax.
        - maxClimbAngle φmax (3D only): |Δz| / horizontal distance <= tan φmax; a vertical segment violates it. */
    struct KinematicConstraints
    {
        double minSegmentLength{0.};
        double maxTurnAngle{0.};
        double maxClimbAngle{0.};

        bool any() const { return minSegmentLength > 0. || maxTurnAngle > 0. || maxClimbAngle > 0.; }

        /** \brief Segment a -> b respects the climb angle and, unless exemptLength, the minimum length. */
        bool segmentAllowed(const Eigen::Vector3d &a, const Eigen::Vector3d &b, bool exemptLength = false) const;

        /** \brief The turn at b on the polyline a -> b -> c is within maxTurnAngle. Degenerate (zero-length)
            segments have no direction and pass. */
        bool turnAllowed(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c) const;
    };

    /** \brief Outcome of checking a whole path against KinematicConstraints. */
    struct KinematicViolation
    {
        bool ok{true};
        /** \brief Index of the offending segment (length/climb) or vertex (turn). */
        std::size_t index{0};
        std::string what;
    };

    /** \brief Checks every segment and every interior vertex of the path (positions via PositionAccess).
        The last segment (into the goal) is exempt from the minimum segment length: it ends the flight, and the
        planners allow it to be shorter. With checkLength false the minimum segment length is not checked at all
        (densely sampled splines). */
    KinematicViolation checkKinematics(const KinematicConstraints &constraints,
                                       const ompl::geometric::PathGeometric &path, bool checkLength = true);
}  // namespace bgonav
