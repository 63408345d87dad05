#pragma once

// The clearance of a straight segment from an axis-aligned box, computed without the library's geometry, for
// the tests that audit 3D paths. The distance from a point moving along a line to a convex set is a convex
// function of the line parameter, so a golden-section search on [0, 1] converges to the segment's true
// distance (to 1e-12 of the parameter), with no sampling gap.

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "bgonav/world/Geometry.h"

namespace box_clearance
{
    inline double pointBoxDistance(const Eigen::Vector3d &p, const bgonav::Box &b)
    {
        return (p - p.cwiseMax(b.min).cwiseMin(b.max)).norm();
    }

    inline double segmentBoxDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const bgonav::Box &box)
    {
        auto at = [&](double t) { return pointBoxDistance(a + (b - a) * t, box); };
        const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
        double lo = 0.0, hi = 1.0;
        double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
        double f1 = at(x1), f2 = at(x2);
        while (hi - lo > 1e-12)
        {
            if (f1 <= f2)
            {
                hi = x2;
                x2 = x1;
                f2 = f1;
                x1 = hi - ratio * (hi - lo);
                f1 = at(x1);
            }
            else
            {
                lo = x1;
                x1 = x2;
                f1 = f2;
                x2 = lo + ratio * (hi - lo);
                f2 = at(x2);
            }
        }
        return std::min({at(0.0), at(1.0), f1, f2});
    }
}  // namespace box_clearance
