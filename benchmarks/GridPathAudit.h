// An audit of planar paths against the occupancy grid itself, independent of the FCL world (merged boxes) that
// the planners and World::isSegmentFree use: every blocked cell that a segment comes near is tested with an exact
// segment-rectangle distance. A path shorter than a scenario's octile optimum is only credible if it passes this.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "bgonav/world/OccupancyGrid.h"

namespace bgonav::benchmark
{
    /** Exact distance between segment ab and the axis-aligned rectangle [lo, hi] (0 when they meet). */
    inline double segmentRectangleDistance(const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                                           const Eigen::Vector2d &lo, const Eigen::Vector2d &hi)
    {
        // Clip the segment's parameter range to the rectangle's slabs: a non-empty range means they meet.
        double t0 = 0.0, t1 = 1.0;
        bool meets = true;
        for (int axis = 0; axis < 2 && meets; ++axis)
        {
            const double d = b[axis] - a[axis];
            if (d == 0.0)
                meets = a[axis] >= lo[axis] && a[axis] <= hi[axis];
            else
            {
                double enter = (lo[axis] - a[axis]) / d, leave = (hi[axis] - a[axis]) / d;
                if (enter > leave)
                    std::swap(enter, leave);
                t0 = std::max(t0, enter);
                t1 = std::min(t1, leave);
                meets = t0 <= t1;
            }
        }
        if (meets)
            return 0.0;
        // Apart: the closest pair involves an end point of the segment or a corner of the rectangle.
        auto pointToRectangle = [&](const Eigen::Vector2d &p) {
            return (p.cwiseMax(lo).cwiseMin(hi) - p).norm();
        };
        auto pointToSegment = [&](const Eigen::Vector2d &p) {
            const Eigen::Vector2d ab = b - a;
            const double l2 = ab.squaredNorm();
            const double t = l2 == 0.0 ? 0.0 : std::clamp((p - a).dot(ab) / l2, 0.0, 1.0);
            return (a + t * ab - p).norm();
        };
        double d = std::min(pointToRectangle(a), pointToRectangle(b));
        for (const Eigen::Vector2d &corner : {lo, hi, Eigen::Vector2d(lo.x(), hi.y()), Eigen::Vector2d(hi.x(), lo.y())})
            d = std::min(d, pointToSegment(corner));
        return d;
    }

    /** True when segment ab stays inside the grid and keeps at least radius (<= a quarter cell) from every
        blocked cell. Candidates: the 3x3 cells around samples a quarter cell apart, which contain every cell
        within a quarter cell of the segment. */
    inline bool segmentClearOfGrid(const OccupancyGrid &grid, const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                                   double radius)
    {
        const double res = grid.resolution;
        const Eigen::Vector2d size(grid.width * res, grid.height * res);
        for (const Eigen::Vector2d &p : {a, b})
        {
            const Eigen::Vector2d local = p - grid.origin;
            if (!(local.x() >= 0.0 && local.y() >= 0.0 && local.x() <= size.x() && local.y() <= size.y()))
                return false;
        }
        const int samples = 1 + int(std::ceil((b - a).norm() / (0.25 * res)));
        int lastCol = -2, lastRow = -2;
        for (int i = 0; i <= samples; ++i)
        {
            const Eigen::Vector2d p = a + (b - a) * (double(i) / samples);
            const int col = int(std::floor((p.x() - grid.origin.x()) / res));
            const int row = int(std::floor((p.y() - grid.origin.y()) / res));
            if (col == lastCol && row == lastRow)
                continue;
            lastCol = col, lastRow = row;
            for (int r = row - 1; r <= row + 1; ++r)
                for (int c = col - 1; c <= col + 1; ++c)
                {
                    if (c < 0 || r < 0 || c >= grid.width || r >= grid.height || !grid.isOccupied(c, r))
                        continue;
                    const Eigen::Vector2d lo = grid.origin + res * Eigen::Vector2d(c, r);
                    if (segmentRectangleDistance(a, b, lo, lo + Eigen::Vector2d(res, res)) < radius)
                        return false;
                }
        }
        return true;
    }

    inline bool pathClearOfGrid(const OccupancyGrid &grid, const std::vector<Eigen::Vector2d> &points, double radius)
    {
        for (std::size_t i = 1; i < points.size(); ++i)
            if (!segmentClearOfGrid(grid, points[i - 1], points[i], radius))
                return false;
        return points.size() >= 2;
    }
}  // namespace bgonav::benchmark
