#include "bgonav/harness/ScenarioGenerator.h"

#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "GeneratorRandom.h"
#include "bgonav/harness/SweptCollision.h"
#include "bgonav/world/Errors.h"
#include "bgonav/world/World.h"

namespace bgonav::harness
{
    namespace
    {
        // T4 (maps/t4_dynamic_small.yaml) and T6 (maps/t6_fusion_dynamic.yaml), with a time limit that leaves
        // room to wait for a gap.
        const FamilyProfile kT4Like{0.25, 0.1, 0.1, 2.0, M_PI / 9.0, 0.2, 5.0 * M_PI / 18.0,
                                    {{"a1", "0.05"}, {"a2", "0.05"}, {"a3", "0.35"}, {"a4", "0.15"}, {"r1", "3.0"},
                                     {"r2", "2.0"}},
                                    10.0, 0.1, 0.3, 120.0, 1.5};
        const FamilyProfile kT6Like{0.5, 1.0, 1.0, 6.0, M_PI / 4.0, 1.0, 5.0 * M_PI / 18.0,
                                    {{"a1", "0.05"}, {"a2", "0.05"}, {"a3", "0.35"}, {"a4", "0.15"}, {"r1", "5.0"},
                                     {"r2", "2.0"}, {"reach_radius", "3.0"}, {"pass_radius", "10.0"},
                                     {"keypoint_safety", "2.0"}},
                                    20.0, 0.1, 1.0, 120.0, 5.0};

        constexpr int kMaxDraws = 10000;

        std::string number(double value, const char *pattern = "%.2f")
        {
            char buffer[64];
            std::snprintf(buffer, sizeof buffer, pattern, value);
            std::string text = buffer;
            return text == "-0.00" ? "0.00" : text;
        }

        std::string full(double value) { return number(value, "%.17g"); }

        std::string pair(const Eigen::Vector2d &p) { return "[" + number(p.x()) + ", " + number(p.y()) + "]"; }

        bool layoutValid(const GeneratedLayout &layout)
        {
            const FamilyProfile &profile = familyProfile(layout.family);
            const double planning = profile.uavRadius + profile.inflation;
            return staticPathExists(layout.boundsMin, layout.boundsMax, layout.boxes, layout.start, layout.goal,
                                    planning, profile.cellSize);
        }
    }  // namespace

    namespace generator
    {
        double boxTrackDistance(const Box &box, const MovingObstacle &mover)
        {
            // The track is the Minkowski sum of the segment and the mover's box; its distance to a box is the
            // segment's distance to the box grown by the mover's half extents.
            const Eigen::Vector2d h = mover.halfExtents();
            return segmentRectangleDistance(mover.from, mover.to, Eigen::Vector2d(box.min.head<2>()) - h,
                                            Eigen::Vector2d(box.max.head<2>()) + h);
        }

        bool trackInside(const MovingObstacle &mover, const Eigen::Vector2d &lo, const Eigen::Vector2d &hi)
        {
            const Box b = mover.trackBounds();
            return b.min.x() >= lo.x() && b.min.y() >= lo.y() && b.max.x() <= hi.x() && b.max.y() <= hi.y();
        }
    }  // namespace generator

    ScenarioFamily parseScenarioFamily(const std::string &name, const std::string &field)
    {
        if (name == "t4-like")
            return ScenarioFamily::T4Like;
        if (name == "t6-like")
            return ScenarioFamily::T6Like;
        throw InputError("", field, "unknown scenario family '" + name + "'" + didYouMean(name, familyNames()) +
                                        "; expected one of: " + joinNames(familyNames()));
    }

    std::string familyName(ScenarioFamily family) { return family == ScenarioFamily::T4Like ? "t4-like" : "t6-like"; }

    std::vector<std::string> familyNames() { return {"t4-like", "t6-like"}; }

    const FamilyProfile &familyProfile(ScenarioFamily family)
    {
        return family == ScenarioFamily::T4Like ? kT4Like : kT6Like;
    }

    double trackDistance(const MovingObstacle &mover, const Eigen::Vector2d &p)
    {
        const Eigen::Vector2d h = mover.halfExtents();
        return segmentRectangleDistance(mover.from - p, mover.to - p, -h, h);
    }

    GeneratedLayout generateLayout(ScenarioFamily family, std::uint64_t seed, int index)
    {
        generator::Random random(generator::mix(generator::mix(seed) ^ (std::uint64_t(index) * 2 + std::uint64_t(family))));
        for (int draw = 1; draw <= kMaxDraws; ++draw)
        {
            const std::optional<GeneratedLayout> layout = family == ScenarioFamily::T4Like
                                                              ? generator::drawT4Like(random, index % 4 == 3)
                                                              : generator::drawT6Like(random);
            if (layout && layoutValid(*layout))
            {
                GeneratedLayout out = *layout;
                out.index = index;
                out.seed = seed;
                out.attempts = draw;
                return out;
            }
        }
        throw InputError("", "--seed", "no valid " + familyName(family) + " layout in " + std::to_string(kMaxDraws) +
                                           " draws for layout " + std::to_string(index));
    }

    std::string layoutYaml(const GeneratedLayout &layout)
    {
        const FamilyProfile &p = familyProfile(layout.family);
        const std::string name = familyName(layout.family);
        std::ostringstream y;
        y << "# Generated by `bgonav generate " << name << " --seed " << layout.seed << "`: layout " << layout.index
          << " of the " << name << " family (docs/controller_families.md).\n";
        if (layout.startRinged)
            y << "# The start is ringed by tracks: every way out crosses one.\n";
        y << "bounds: [" << number(layout.boundsMin.x()) << ", " << number(layout.boundsMin.y()) << ", "
          << number(layout.boundsMax.x()) << ", " << number(layout.boundsMax.y()) << "]\n";
        y << "start: " << pair(layout.start) << "\ngoal: " << pair(layout.goal) << "\n";
        y << "boxes:" << (layout.boxes.empty() ? " []" : "") << "\n";
        for (const Box &b : layout.boxes)
            y << "  - [" << number(b.min.x()) << ", " << number(b.min.y()) << ", " << number(b.max.x()) << ", "
              << number(b.max.y()) << "]\n";
        y << "inflation: " << number(p.inflation) << "\ncell_size: " << number(p.cellSize) << "\n";
        y << "uav:\n  radius: " << number(p.uavRadius) << "\n  max_speed: " << number(p.maxSpeed)
          << "\n  max_yaw_rate: " << full(p.maxYawRate) << "\n  max_accel: " << number(p.maxAccel)
          << "\n  max_yaw_accel: " << full(p.maxYawAccel) << "\n";
        y << "dynamic_obstacles:\n";
        for (const MovingObstacle &o : layout.movers)
            y << "  - {size: " << pair(o.size) << ", from: " << pair(o.from) << ", to: " << pair(o.to)
              << ", speed: " << number(o.speed) << ", phase: " << number(o.phase, "%.3f") << "}\n";
        y << "local:\n";
        for (const auto &kv : p.local)
            y << "  " << kv.first << ": " << kv.second << "\n";
        y << "sensor:\n  range: " << number(p.sensorRange) << "\n";
        y << "sim:\n  dt: " << number(p.dt) << "\n  goal_tolerance: " << number(p.goalTolerance)
          << "\n  time_limit: " << number(p.timeLimit) << "\n";
        return y.str();
    }

    std::string generatedFileName(ScenarioFamily family, int index)
    {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "_%04d.yaml", index);
        return familyName(family) + buffer;
    }

    std::vector<std::string> writeGeneratedScenarios(ScenarioFamily family, int count, std::uint64_t seed,
                                                     const std::string &directory)
    {
        if (count < 1)
            throw InputError("", "--count", "expected at least 1 layout, got " + std::to_string(count));
        std::error_code error;
        std::filesystem::create_directories(directory, error);
        if (error || !std::filesystem::is_directory(directory))
            throw InputError(directory, "--out", "cannot create the directory: " + error.message());
        std::vector<std::string> files;
        for (int i = 0; i < count; ++i)
        {
            const std::string path = (std::filesystem::path(directory) / generatedFileName(family, i)).string();
            std::ofstream out(path, std::ios::binary);
            out << layoutYaml(generateLayout(family, seed, i));
            if (!out.flush())
                throw InputError(path, "--out", "cannot write the file");
            files.push_back(path);
        }
        return files;
    }

    bool staticPathExists(const Eigen::Vector2d &boundsMin, const Eigen::Vector2d &boundsMax,
                          const std::vector<Box> &boxes, const Eigen::Vector2d &start, const Eigen::Vector2d &goal,
                          double radius, double cell)
    {
        Bounds bounds;
        bounds.min = Eigen::Vector3d(boundsMin.x(), boundsMin.y(), -1.0);
        bounds.max = Eigen::Vector3d(boundsMax.x(), boundsMax.y(), 1.0);
        const World world(2, bounds, boxes);
        const auto at = [](const Eigen::Vector2d &p) { return Eigen::Vector3d(p.x(), p.y(), 0.0); };
        if (!world.isFree(at(start), radius) || !world.isFree(at(goal), radius))
            return false;
        const int nx = int(std::floor((boundsMax.x() - boundsMin.x()) / cell)) + 1;
        const int ny = int(std::floor((boundsMax.y() - boundsMin.y()) / cell)) + 1;
        const auto point = [&](int i, int j) { return Eigen::Vector2d(boundsMin.x() + i * cell, boundsMin.y() + j * cell); };
        const auto nearest = [&](const Eigen::Vector2d &p) {
            const int i = std::clamp(int(std::lround((p.x() - boundsMin.x()) / cell)), 0, nx - 1);
            const int j = std::clamp(int(std::lround((p.y() - boundsMin.y()) / cell)), 0, ny - 1);
            return std::make_pair(i, j);
        };
        const auto [si, sj] = nearest(start);
        const auto [gi, gj] = nearest(goal);
        if (!world.isSegmentFree(at(start), at(point(si, sj)), radius) ||
            !world.isSegmentFree(at(goal), at(point(gi, gj)), radius))
            return false;
        std::vector<char> seen(std::size_t(nx) * ny, 0);
        std::deque<std::pair<int, int>> open{{si, sj}};
        seen[std::size_t(sj) * nx + si] = 1;
        const int moves[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        while (!open.empty())
        {
            const auto [i, j] = open.front();
            open.pop_front();
            if (i == gi && j == gj)
                return true;
            for (const auto &m : moves)
            {
                const int a = i + m[0], b = j + m[1];
                if (a < 0 || b < 0 || a >= nx || b >= ny || seen[std::size_t(b) * nx + a])
                    continue;
                if (!world.isSegmentFree(at(point(i, j)), at(point(a, b)), radius))
                    continue;
                seen[std::size_t(b) * nx + a] = 1;
                open.emplace_back(a, b);
            }
        }
        return false;
    }
}  // namespace bgonav::harness
