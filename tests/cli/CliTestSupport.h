#pragma once

// Helpers of the cli test suite: run the built `bgonav` tool in a scratch folder (support/ToolProcess.h), and check
// a path against boxes with an analytic segment-box distance that shares no code with the tool.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/ToolProcess.h"

namespace cli_test
{
    using tool_test::readText;
    using tool_test::runTool;
    using tool_test::ScratchDir;
    using tool_test::sourceFile;
    using tool_test::ToolRun;
    using tool_test::writeText;

    /** A 40 x 40 m scenario with one wall between start and goal: every planner solves it quickly. */
    inline const char *const kValidScenario = R"(bounds: [0, 0, 40, 40]
uav: {radius: 0.5}
inflation: 1.0
start: [2, 2]
goal: [35, 35]
boxes:
  - [10, 0, 14, 30]
)";

    /** The goal (40, 40) sits in a closed room: no planner finds a path, every run ends at its time limit. */
    inline const char *const kEnclosedGoalScenario = R"(bounds: [0, 0, 50, 50]
start: [5, 5]
goal: [40, 40]
boxes:
  - [30, 30, 50, 32]
  - [30, 48, 50, 50]
  - [30, 30, 32, 50]
  - [48, 30, 50, 50]
)";

    /** The tool's error contract: exit code, exactly one line on stderr starting "bgonav: error: ", holding every
        one of `words`. */
    inline void expectOneLineError(const ToolRun &run, const std::vector<std::string> &words, int exitCode = 1)
    {
        EXPECT_EQ(run.exitCode, exitCode) << run.err;
        EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
        EXPECT_EQ(run.err.rfind("bgonav: error: ", 0), 0u) << run.err;
        for (const auto &word : words)
            EXPECT_NE(run.err.find(word), std::string::npos) << "'" << word << "' missing from: " << run.err;
    }

    struct Rect
    {
        double xmin, ymin, xmax, ymax;
    };

    inline double pointRectDistance(double px, double py, const Rect &r)
    {
        const double dx = std::max({r.xmin - px, 0.0, px - r.xmax});
        const double dy = std::max({r.ymin - py, 0.0, py - r.ymax});
        return std::hypot(dx, dy);
    }

    inline double pointSegmentDistance(double px, double py, double ax, double ay, double bx, double by)
    {
        const double vx = bx - ax, vy = by - ay, length2 = vx * vx + vy * vy;
        const double t = length2 == 0.0 ? 0.0 : std::clamp(((px - ax) * vx + (py - ay) * vy) / length2, 0.0, 1.0);
        return std::hypot(ax + t * vx - px, ay + t * vy - py);
    }

    /** Liang-Barsky clipping: does the closed segment meet the closed rectangle? */
    inline bool segmentMeetsRect(double ax, double ay, double bx, double by, const Rect &r)
    {
        double t0 = 0.0, t1 = 1.0;
        const double dx = bx - ax, dy = by - ay;
        const double p[4] = {-dx, dx, -dy, dy};
        const double q[4] = {ax - r.xmin, r.xmax - ax, ay - r.ymin, r.ymax - ay};
        for (int i = 0; i < 4; ++i)
        {
            if (p[i] == 0.0)
            {
                if (q[i] < 0.0)
                    return false;
                continue;
            }
            const double t = q[i] / p[i];
            if (p[i] < 0.0)
                t0 = std::max(t0, t);
            else
                t1 = std::min(t1, t);
            if (t0 > t1)
                return false;
        }
        return true;
    }

    /** Exact distance between a segment and a rectangle in the plane (0 when they meet). */
    inline double segmentRectDistance(double ax, double ay, double bx, double by, const Rect &r)
    {
        if (segmentMeetsRect(ax, ay, bx, by, r))
            return 0.0;
        double d = std::min(pointRectDistance(ax, ay, r), pointRectDistance(bx, by, r));
        const double corners[4][2] = {{r.xmin, r.ymin}, {r.xmin, r.ymax}, {r.xmax, r.ymin}, {r.xmax, r.ymax}};
        for (const auto &c : corners)
            d = std::min(d, pointSegmentDistance(c[0], c[1], ax, ay, bx, by));
        return d;
    }
}  // namespace cli_test
