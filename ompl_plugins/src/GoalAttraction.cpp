#include "bgonav/ompl_plugins/GoalAttraction.h"

namespace
{
    Eigen::Vector3d unitOrZero(const Eigen::Vector3d &v)
    {
        const double n = v.norm();
        return n > 1e-12 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::Zero();
    }
}  // namespace

bool bgonav::attractedStep(const Eigen::Vector3d &near, const Eigen::Vector3d &rand, const Eigen::Vector3d &target,
                           double mu, double alpha, Eigen::Vector3d &out)
{
    const Eigen::Vector3d combined = mu * unitOrZero(rand - near) + alpha * unitOrZero(target - near);
    const double n = combined.norm();
    if (n < 1e-9 * (mu + alpha) || n < 1e-12)
        return false;
    out = near + combined * (mu / n);
    return true;
}
