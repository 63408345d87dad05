#include "bgonav/ompl_plugins/KinematicConstraints.h"

#include <cmath>
#include <vector>

#include "bgonav/ompl_plugins/PositionAccess.h"

namespace
{
    // Constraints are compared with a small slack so that a segment built exactly at the limit
    // (e.g. a step of length L, or a turn of exactly θmax) is not refused by rounding.
    constexpr double kSlack = 1e-9;
}  // namespace

bool bgonav::KinematicConstraints::segmentAllowed(const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                                  bool exemptLength) const
{
    const Eigen::Vector3d d = b - a;
    if (!exemptLength && minSegmentLength > 0. && d.norm() < minSegmentLength - kSlack)
        return false;
    if (maxClimbAngle > 0.)
    {
        const double horizontal = std::hypot(d.x(), d.y());
        if (std::abs(d.z()) > horizontal * std::tan(maxClimbAngle) + kSlack)
            return false;
    }
    return true;
}

bool bgonav::KinematicConstraints::turnAllowed(const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                               const Eigen::Vector3d &c) const
{
    if (maxTurnAngle <= 0.)
        return true;
    const Eigen::Vector3d s1 = b - a;
    const Eigen::Vector3d s2 = c - b;
    const double n1 = s1.norm();
    const double n2 = s2.norm();
    if (n1 < 1e-12 || n2 < 1e-12)
        return true;
    return s1.dot(s2) / (n1 * n2) >= std::cos(maxTurnAngle) - kSlack;
}

bgonav::KinematicViolation bgonav::checkKinematics(const KinematicConstraints &constraints,
                                                   const ompl::geometric::PathGeometric &path, bool checkLength)
{
    KinematicViolation result;
    const PositionAccess access(*path.getSpaceInformation()->getStateSpace());
    std::vector<Eigen::Vector3d> p;
    p.reserve(path.getStateCount());
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
        p.push_back(access.get(path.getState(i)));
    for (std::size_t i = 0; i + 1 < p.size(); ++i)
        if (!constraints.segmentAllowed(p[i], p[i + 1], !checkLength || i + 2 == p.size()))
        {
            result.ok = false;
            result.index = i;
            result.what = "segment " + std::to_string(i) + " violates the minimum length or the climb angle";
            return result;
        }
    for (std::size_t i = 1; i + 1 < p.size(); ++i)
        if (!constraints.turnAllowed(p[i - 1], p[i], p[i + 1]))
        {
            result.ok = false;
            result.index = i;
            result.what = "turn at vertex " + std::to_string(i) + " exceeds the maximum turn angle";
            return result;
        }
    return result;
}
