#include "bgonav/dwa/KeyPoints.h"

#include <cmath>

#include "bgonav/world/Errors.h"

namespace bgonav::dwa
{
    bool segmentKeepsClearance(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const ClearanceSource &statics,
                               double threshold, double step)
    {
        const double length = (b - a).norm();
        const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
        for (int i = 0; i <= n; ++i)
        {
            const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(i) / n);
            if (!(statics.distance(Eigen::Vector3d(p.x(), p.y(), 0.0)) > threshold))
                return false;
        }
        return true;
    }

    std::vector<Eigen::Vector2d> extractKeyPoints(const std::vector<Eigen::Vector2d> &path,
                                                  const ClearanceSource &statics, const KeyPointOptions &options)
    {
        if (!(options.checkStep > 0.0) || !std::isfinite(options.checkStep))
            throw InputError("", "keypoints", "check step must be > 0");
        if (!(options.safetyThreshold >= 0.0) || !(options.angleTolerance >= 0.0))
            throw InputError("", "keypoints", "safety threshold and angle tolerance must be >= 0");
        for (const auto &p : path)
            if (!p.allFinite())
                throw InputError("", "keypoints", "path has a non-finite point");

        // Pass 1: duplicates and near-collinear nodes.
        std::vector<Eigen::Vector2d> nodes;
        for (const auto &p : path)
            if (nodes.empty() || (p - nodes.back()).norm() > 1e-9)
                nodes.push_back(p);
        if (nodes.size() <= 2)
            return nodes;
        std::vector<Eigen::Vector2d> turning{nodes.front()};
        for (std::size_t i = 1; i + 1 < nodes.size(); ++i)
        {
            const Eigen::Vector2d in = nodes[i] - turning.back();
            const Eigen::Vector2d out = nodes[i + 1] - nodes[i];
            const double turn = std::abs(std::atan2(in.x() * out.y() - in.y() * out.x(), in.dot(out)));
            if (turn >= options.angleTolerance)
                turning.push_back(nodes[i]);
        }
        turning.push_back(nodes.back());

        // Pass 2: drop P_{i+1} while P_i -> P_{i+2} keeps clearance, P_i being the last key point.
        std::vector<Eigen::Vector2d> keys{turning.front()};
        std::size_t candidate = 1;  // P_{i+1}
        while (candidate + 1 < turning.size())
        {
            if (segmentKeepsClearance(keys.back(), turning[candidate + 1], statics, options.safetyThreshold,
                                      options.checkStep))
                ++candidate;  // P_{i+1} is redundant
            else
            {
                keys.push_back(turning[candidate]);
                ++candidate;
            }
        }
        keys.push_back(turning.back());
        return keys;
    }
}  // namespace bgonav::dwa
