// The problems of anytime_benchmark and their reference lengths: thesis maps T1-T3 and Moving AI problems of the
// largest bucket, and the public 3D maps. Best-known lengths are built from these references and from the paths found (anytime_benchmark.cpp).
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "GridScenario.h"
#include "VoxelProblems.h"
#include "bgonav/harness/OmplPathAdapter.h"
#include "bgonav/harness/PlanRunner.h"
#include "bgonav/world/OccupancyGrid.h"
#include "bgonav/world/ProblemFiles.h"
#include "bgonav/world/Scenario.h"
#include "bgonav/world/VisibilityGraph.h"
#include "bgonav/world/VoxelGrid.h"

namespace anytime
{
    struct Reference
    {
        std::string text;
        double length;
        bool feasible;   ///< a valid path of this length exists (or exists up to < 1 mm): may be the best known
        bool lowerBound; ///< no valid path is shorter; a shorter path found would reveal a bug
    };

    struct Problem
    {
        std::string label;
        bgonav::Scenario scenario;
        std::shared_ptr<const bgonav::World> world;
        double radius{0.};
        Eigen::Vector3d start, goal;
        bgonav::ParamMap bgoDefaults; ///< the scenario's `planner:` block without its name
        std::vector<Reference> references;
    };

    inline std::shared_ptr<const bgonav::World> worldOf(const bgonav::Scenario &s)
    {
        return std::make_shared<const bgonav::World>(s.makeWorld());
    }

    inline std::string lengthText(const char *what, double length)
    {
        char text[200];
        std::snprintf(text, sizeof text, "%s %.3f m", what, length);
        return text;
    }

    /** The visibility-graph references (world/VisibilityGraph.h). At the planning radius itself its segments may
        touch the grown boxes, so it may pass a gap exactly 2 r wide, which no valid path can use (T2 has such gaps):
        that length is shown, not used. At r + 1 mm such gaps close and the path keeps 1 mm to spare; it is used once
        every segment passes World::isSegmentFree at r. The inscribed-octagon length is a lower bound (not a path). */
    inline void addVisibilityReferences(Problem &p, bool withLowerBound)
    {
        constexpr double kSpare = 1e-3;
        const auto t0 = std::chrono::steady_clock::now();
        const bgonav::ReferencePath spare =
            bgonav::shortestReferencePath2D(*p.world, p.start, p.goal, p.radius + kSpare);
        const bool valid = spare.points.size() >= 2 && p.world->isPolylineFree(bgonav::toSpatial(spare.points), p.radius);
        p.references.push_back(
            {lengthText(valid ? "visibility graph at r + 1 mm (a path with 1 mm to spare, every "
                                "segment checked with World::isSegmentFree at r):"
                              : "visibility graph at r + 1 mm, FAILED World::isSegmentFree (not used):",
                        spare.length),
             spare.length, valid, false});
        const double touching = bgonav::shortestPathLength2D(*p.world, p.start, p.goal, p.radius);
        p.references.push_back({lengthText("visibility graph at r, touching allowed (may use gaps exactly 2 r wide; "
                                           "not used):",
                                           touching),
                                touching, false, false});
        if (withLowerBound)
        {
            const double lower = bgonav::shortestPathLowerBound2D(*p.world, p.start, p.goal, p.radius);
            p.references.push_back({lengthText("visibility graph, inscribed octagon (lower bound, not a path):", lower),
                                    lower, false, true});
        }
        std::cerr << p.label << ": visibility graphs in "
                  << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s" << std::endl;
    }

    inline Problem thesisProblem(const std::string &file, const std::string &name)
    {
        Problem p;
        const std::string path = std::string(BGONAV_SOURCE_DIR) + "/maps/" + file;
        p.scenario = bgonav::loadScenario(path);
        p.label = name + " (maps/" + file + ")";
        p.world = worldOf(p.scenario);
        p.radius = p.scenario.planningRadius();
        p.start = p.scenario.start;
        p.goal = p.scenario.goal;
        p.bgoDefaults = bgonav::readPlannerSettings(path).params;
        addVisibilityReferences(p, true);
        return p;
    }

    inline std::vector<bgonav::GridProblem> largestBucket(const std::string &file, std::size_t count,
                                                          std::size_t skip = 0)
    {
        const std::vector<bgonav::GridProblem> lines = bgonav::loadMovingAiProblems(file);
        if (lines.empty())
            throw std::runtime_error("no problems in " + file);
        const int top =
            std::max_element(lines.begin(), lines.end(), [](auto &a, auto &b) { return a.bucket < b.bucket; })->bucket;
        std::vector<bgonav::GridProblem> picked;
        std::size_t seen = 0;
        for (const auto &s : lines)
            if (s.bucket == top && seen++ >= skip && picked.size() < count)
                picked.push_back(s);
        return picked;
    }

    /** Moving AI problems of the largest bucket (count of them after the first `skip`), planning radius 1 mm (see
        public_maps_benchmark). `visibility`: add the visibility-graph references (cell-centre problems only; slow
        on maps of thousands of boxes). */
    inline std::vector<Problem> movingAiProblems(const std::string &label, const std::string &mapFile,
                                                 const std::string &scenFile, bool anyAngle, std::size_t count,
                                                 std::size_t skip = 0, bool visibility = true)
    {
        const std::string dir = std::string(BGONAV_DATA_DIR) + "/movingai/";
        const bgonav::OccupancyGrid grid = bgonav::loadMovingAiMap(dir + mapFile, 1.0);
        const bgonav::Scenario scenario = bgonav::benchmark::gridScenario(grid, "movingai/" + mapFile);
        auto world = worldOf(scenario);
        std::vector<Problem> problems;
        for (const bgonav::GridProblem &s : largestBucket(dir + scenFile, count, skip))
        {
            Problem p;
            std::ostringstream name;
            name << label << " bucket " << s.bucket << " (" << s.start.x() << "," << s.start.y() << ")->(" << s.goal.x() << "," << s.goal.y()
                 << "), " << grid.width << "x" << grid.height << ", " << scenario.boxes.size() << " boxes";
            p.label = name.str();
            p.scenario = scenario;
            p.world = world;
            p.radius = 1e-3;
            if (anyAngle)
            {
                // GPPC any-angle problems join cell corners: corner (x, y) of Moving AI is (x, H - y) here.
                p.start = {double(s.start.x()), double(grid.height - s.start.y()), 0.};
                p.goal = {double(s.goal.x()), double(grid.height - s.goal.y()), 0.};
                p.references.push_back(
                    {lengthText("GPPC any-angle optimum (corner to corner; that model lets paths touch blocked cells, "
                                "the 1 mm radius here forbids it, which adds well under 1 mm per corner):",
                                s.optimalLength),
                     s.optimalLength, true, true});
                problems.push_back(p);
                continue;
            }
            const Eigen::Vector2d a = bgonav::movingAiCellCenter(grid, s.start.x(), s.start.y());
            const Eigen::Vector2d b = bgonav::movingAiCellCenter(grid, s.goal.x(), s.goal.y());
            p.start = {a.x(), a.y(), 0.};
            p.goal = {b.x(), b.y(), 0.};
            if (visibility)
                addVisibilityReferences(p, false);
            p.references.push_back({lengthText("octile optimum (8-connected cell centres; upper bound):", s.optimalLength),
                                    s.optimalLength, true, false});
            problems.push_back(p);
        }
        return problems;
    }
    /** The `count` longest problems of Moving AI's Complex voxel map (.3dscen) and of ETH's forest0 (the longest
        straight distances among start_and_end.csv's map-0 trials), from the scenario files in maps/ (so with their
        radii). Complex's reference is the 26-connected optimum without corner cutting: a feasible length (astar
        reproduces it, WorldWarframeTest) but only an upper bound of the any-angle optimum. forest0 has none. */
    inline std::vector<Problem> voxelProblems(std::size_t count)
    {
        const std::string data = std::string(BGONAV_DATA_DIR) + "/3d/";
        std::vector<Problem> problems;
        auto base = [&](const std::string &mapsFile) {
            Problem p;
            p.scenario = bgonav::loadScenario(std::string(BGONAV_SOURCE_DIR) + "/maps/" + mapsFile);
            p.world = worldOf(p.scenario);
            p.radius = p.scenario.planningRadius();
            return p;
        };
        {
            const Problem complex = base("warframe_complex.yaml");
            const bgonav::VoxelGrid &grid = *complex.scenario.voxels;
            std::vector<bgonav::benchmark::VoxelQuery> all = bgonav::benchmark::readWarframeScenarios(
                data + "movingai_warframe/Complex.3dmap.3dscen", grid);
            std::stable_sort(all.begin(), all.end(), [](const auto &a, const auto &b) { return a.reference > b.reference; });
            for (std::size_t i = 0; i < std::min(count, all.size()); ++i)
            {
                Problem p = complex;
                p.start = all[i].start;
                p.goal = all[i].goal;
                const Eigen::Vector3i s = bgonav::benchmark::voxelOf(grid, p.start);
                const Eigen::Vector3i g = bgonav::benchmark::voxelOf(grid, p.goal);
                std::ostringstream name;
                name << "Complex 3D voxels (" << s.x() << "," << s.y() << "," << s.z() << ")->(" << g.x() << ","
                     << g.y() << "," << g.z() << "), " << p.scenario.boxes.size() << " boxes";
                p.label = name.str();
                p.references.push_back({lengthText("26-connected optimum without corner cutting (.3dscen; a path, "
                                                   "an upper bound of the any-angle optimum):",
                                                   all[i].reference),
                                        all[i].reference, true, false});
                problems.push_back(p);
            }
        }
        {
            const Problem forest = base("forest0.yaml");
            std::vector<bgonav::benchmark::VoxelQuery> all =
                bgonav::benchmark::readForestTrials(data + "forest_gen/start_and_end.csv", 0);
            std::stable_sort(all.begin(), all.end(), [](const auto &x, const auto &y) {
                return (x.goal - x.start).norm() > (y.goal - y.start).norm();
            });
            for (std::size_t i = 0; i < std::min(count, all.size()); ++i)
            {
                Problem p = forest;
                p.start = all[i].start;
                p.goal = all[i].goal;
                char name[200];
                std::snprintf(name, sizeof name, "forest0 3D OctoMap (%.2f,%.2f,%.2f)->(%.2f,%.2f,%.2f), %zu boxes",
                              p.start.x(), p.start.y(), p.start.z(), p.goal.x(), p.goal.y(), p.goal.z(),
                              p.scenario.boxes.size());
                p.label = name;
                problems.push_back(p);
            }
        }
        return problems;
    }

    /** The problem sets of anytime_benchmark: the main one (thesis maps T1-T3, den312d, AcrosstheCape), held-out
        problems, validation maps and the public 3D maps. */
    enum class ProblemSet
    {
        Main,
        HeldOut,
        Validation,
        Voxels
    };

    inline std::vector<Problem> problemSet(ProblemSet set, bool quick)
    {
        std::vector<Problem> problems;
        if (set == ProblemSet::Voxels)
        {
            for (auto &p : voxelProblems(2))
                problems.push_back(p);
        }
        else if (set == ProblemSet::Validation)
        {
            // Maps no setting of BGO-RRT-Connect was chosen on: a street map, a map of rooms and a random one, two
            // queries of each largest bucket (octile optimum as the reference; visibility graphs are too slow).
            for (auto &p : movingAiProblems("Berlin_0_256 (validation)", "street/Berlin_0_256.map",
                                                     "street/Berlin_0_256.map.scen", false, 2, 0, false))
                problems.push_back(p);
            for (auto &p : movingAiProblems("8room_000 (validation)", "room/8room_000.map",
                                                     "room/8room_000.map.scen", false, 2, 0, false))
                problems.push_back(p);
            for (auto &p : movingAiProblems("random512-10-0 (validation)", "random/random512-10-0.map",
                                                     "random/random512-10-0.map.scen", false, 2, 0, false))
                problems.push_back(p);
        }
        else if (set == ProblemSet::HeldOut)
        {
            // Problems the large-map setting was not chosen on: the third (last) AcrosstheCape query of the largest
            // bucket and two other large maps (octile optimum as the reference there, an upper bound; their
            // visibility graphs are too slow to build).
            for (auto &p : movingAiProblems("AcrosstheCape any-angle (held out)", "sc1/AcrosstheCape.map",
                                                     "anyangle/AcrosstheCape.map.scen", true, 1, 2))
                problems.push_back(p);
            for (auto &p : movingAiProblems("arena2 (held out)", "dao/arena2.map", "dao/arena2.map.scen",
                                                     false, 2, 0, false))
                problems.push_back(p);
            for (auto &p : movingAiProblems("AR0011SR (held out)", "bg512/AR0011SR.map",
                                                     "bg512/AR0011SR.map.scen", false, 2, 0, false))
                problems.push_back(p);
        }
        else
        {
            problems.push_back(thesisProblem("t1_narrow_corridor.yaml", "T1"));
            problems.push_back(thesisProblem("t2_complex_obstacles.yaml", "T2"));
            problems.push_back(thesisProblem("t3_bidirectional.yaml", "T3"));
            const std::size_t perMap = quick ? 1 : 2;
            for (auto &p :
                 movingAiProblems("den312d", "dao/den312d.map", "dao/den312d.map.scen", false, perMap))
                problems.push_back(p);
            for (auto &p : movingAiProblems("AcrosstheCape any-angle", "sc1/AcrosstheCape.map",
                                                     "anyangle/AcrosstheCape.map.scen", true, perMap))
                problems.push_back(p);
        }
        return problems;
    }
} // namespace anytime
