#pragma once

// Helpers of the cli test suite: run the built `bgonav` tool in a scratch folder, and check a path against
// boxes with an analytic segment-box distance that shares no code with the tool.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace cli_test
{
    struct ToolRun
    {
        int exitCode{-1};
        std::string out;
        std::string err;
    };

    inline std::string readText(const std::filesystem::path &file)
    {
        std::ifstream in(file);
        std::stringstream buffer;
        buffer << in.rdbuf();
        return buffer.str();
    }

    inline void writeText(const std::filesystem::path &file, const std::string &text)
    {
        std::ofstream(file) << text;
    }

    /** A fresh folder per test, removed at the end. */
    class ScratchDir
    {
    public:
        ScratchDir()
        {
            const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
            path_ = std::filesystem::temp_directory_path() /
                    ("bgonav_cli_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
            std::filesystem::remove_all(path_);
            std::filesystem::create_directories(path_);
        }
        ~ScratchDir()
        {
            std::error_code ignored;
            std::filesystem::remove_all(path_, ignored);
        }
        const std::filesystem::path &path() const { return path_; }
        std::string file(const std::string &name) const { return (path_ / name).string(); }

    private:
        std::filesystem::path path_;
    };

    /** Runs `bgonav ARGS` with a 120 s guard (so a hanging tool fails the test instead of blocking it). */
    inline ToolRun runTool(const ScratchDir &dir, const std::string &args)
    {
        const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
        const std::string command = "cd '" + dir.path().string() + "' && timeout 120 '" + std::string(BGONAV_CLI) +
                                    "' " + args + " >'" + out + "' 2>'" + err + "'";
        const int status = std::system(command.c_str());
        ToolRun run;
        run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        run.out = readText(out);
        run.err = readText(err);
        return run;
    }

    inline std::string sourceFile(const std::string &relative)
    {
        return std::string(BGONAV_SOURCE_DIR) + "/" + relative;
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
