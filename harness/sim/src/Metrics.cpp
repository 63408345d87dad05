#include "bgonav/harness/Metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bgonav::harness
{
    double pathLength(const std::vector<TrajectorySample> &trajectory)
    {
        double length = 0.0;
        for (std::size_t i = 1; i < trajectory.size(); ++i)
            length += std::hypot(trajectory[i].x - trajectory[i - 1].x, trajectory[i].y - trajectory[i - 1].y);
        return length;
    }

    double totalTurnDegrees(const std::vector<TrajectorySample> &trajectory)
    {
        double turn = 0.0;
        for (std::size_t i = 1; i < trajectory.size(); ++i)
        {
            const double d = trajectory[i].heading - trajectory[i - 1].heading;
            turn += std::abs(std::remainder(d, 2.0 * M_PI));
        }
        return turn * 180.0 / M_PI;
    }

    double polylineTurnDegrees(const std::vector<Eigen::Vector2d> &polyline, double initialHeading)
    {
        double turn = 0.0, heading = initialHeading;
        for (std::size_t i = 1; i < polyline.size(); ++i)
        {
            const Eigen::Vector2d d = polyline[i] - polyline[i - 1];
            if (d.squaredNorm() == 0.0)
                continue;
            const double next = std::atan2(d.y(), d.x());
            turn += std::abs(std::remainder(next - heading, 2.0 * M_PI));
            heading = next;
        }
        return turn * 180.0 / M_PI;
    }

    double median(std::vector<double> values)
    {
        if (values.empty())
            return 0.0;
        const std::size_t n = values.size();
        std::nth_element(values.begin(), values.begin() + n / 2, values.end());
        const double upper = values[n / 2];
        if (n % 2 == 1)
            return upper;
        const double lower = *std::max_element(values.begin(), values.begin() + n / 2);
        return 0.5 * (lower + upper);
    }

    Summary summarize(const std::vector<RunResult> &runs)
    {
        Summary s;
        s.runs = int(runs.size());
        s.minClearance = std::numeric_limits<double>::infinity();
        std::vector<double> medians;
        for (const RunResult &r : runs)
        {
            if (r.success)
            {
                ++s.successes;
                s.meanPathLength += r.pathLength;
                s.meanSimTime += r.simTime;
                s.meanTotalTurnDeg += r.totalTurnDeg;
            }
            if (r.collisions > 0)
                ++s.collisionRuns;
            if (r.outcome == "timeout")
                ++s.timeouts;
            s.totalCollisions += r.collisions;
            s.meanPathLengthAll += r.pathLength;
            s.meanTotalTurnDegAll += r.totalTurnDeg;
            s.minClearance = std::min(s.minClearance, r.minClearance());
            s.meanStops += r.stops;
            s.meanReplans += r.replans;
            s.meanGlobalComputeTime += r.globalComputeTime;
            s.stepMaxMs = std::max(s.stepMaxMs, r.stepMaxMs);
            medians.push_back(r.stepMedianMs);
        }
        s.failures = s.runs - s.successes;
        if (s.successes > 0)
        {
            s.meanPathLength /= s.successes;
            s.meanSimTime /= s.successes;
            s.meanTotalTurnDeg /= s.successes;
        }
        if (s.runs > 0)
        {
            s.meanPathLengthAll /= s.runs;
            s.meanTotalTurnDegAll /= s.runs;
            s.meanStops /= s.runs;
            s.meanReplans /= s.runs;
            s.meanGlobalComputeTime /= s.runs;
        }
        s.stepMedianMs = median(medians);
        return s;
    }
}  // namespace bgonav::harness
