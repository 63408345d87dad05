#pragma once

#include <vector>

#include <Eigen/Core>

#include "bgonav/dwa/Config.h"
#include "bgonav/world/ClearanceSource.h"

namespace bgonav::dwa
{
    struct KeyPointOptions
    {
        double safetyThreshold{1.0};   ///< m: a shortcut segment must keep distance() > this everywhere
        double angleTolerance{0.0873}; ///< rad: a turn below this is collinear and its node dropped
        double checkStep{0.1};         ///< m: spacing of the clearance checks along a segment
    };

    /** \brief The keypoint_* fields of a Config. */
    inline KeyPointOptions keyPointOptions(const Config &config)
    {
        return KeyPointOptions{config.keypoint_safety, config.keypoint_angle_tolerance, config.keypoint_check_step};
    }

    /** \brief True when every point of segment a -> b, sampled at most step apart (ends included), has
        statics.distance() > threshold. */
    bool segmentKeepsClearance(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const ClearanceSource &statics,
                               double threshold, double step);

    /** \brief Key points of a global path (thesis 4.4, docs/thesis.md, decision 11): duplicates and nodes where the path
        turns by less than angleTolerance are dropped; then, from the last kept key point P_i, the next
        node P_{i+1} is dropped while the segment P_i -> P_{i+2} keeps clearance above safetyThreshold,
        otherwise P_{i+1} is kept as a key point. The first and last nodes are always kept.
        Throws InputError("", "keypoints", ...) on non-finite points or bad options. */
    std::vector<Eigen::Vector2d> extractKeyPoints(const std::vector<Eigen::Vector2d> &path,
                                                  const ClearanceSource &statics, const KeyPointOptions &options);
}  // namespace bgonav::dwa
