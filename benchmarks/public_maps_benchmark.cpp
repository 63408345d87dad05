// Global planners on the public Moving AI grid benchmarks (/work/shared/data/movingai, see its README): success
// within a time limit, median solve time, and median path length relative to the scenario's octile optimum and,
// for the 201 GPPC any-angle problems on AcrosstheCape, to the any-angle (Euclidean) optimum.
//
// Problem model. Each map becomes a bgonav::World of the merged blocked cells (1 cell = 1 m) checked by the same
// exact validity checker and motion validator as every other run (bgonav::useWorld). Start and goal are the centres
// of the scenario's cells (bgonav::movingAiCellCenter). The planning radius is 1 mm: the octile optimum is defined for
// a point moving between cell centres, and a point must not cut corners (a diagonal move past a blocked cell touches
// its corner, which counts as collision). With radius 0 that touch is decided by rounding (a maze512 diagonal through
// a corner passed as free); 1 mm makes it a clear collision and costs nothing elsewhere, since every legal octile
// move keeps at least 0.5 m from the blocked cells. The
// any-angle optimum is defined between cell corners; start and goal shift by the same (0.5, 0.5), so the Euclidean
// lower bound is unchanged, but the obstacles sit differently relative to the path and paths that touch a single
// blocked corner (allowed by GPPC) are refused here: ratios slightly above 1 are expected even for a perfect planner.
//
// Problems: N per map spread evenly over the scenario's problems sorted by bucket, smallest and largest bucket
// included, so the largest bucket is always measured. astar runs on the cell-centre lattice (resolution 1 m) and is
// deterministic; the sampling planners use OMPL seed (seed + problem index). Time per query: steady_clock around
// Planner::solve() after setup(). rrt-connect's "+ simplify" row reports the same paths after OMPL's simplifyMax
// loop (PathSimplifier::simplify, stopped after the time limit; untimed in the table).
//
// usage: public_maps_benchmark [--quick] [--problems N] [--time-limit S] [--maps a,b] [--planners a,b]
//                              [--seed S] [--out FILE.md]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "bgonav/harness/BenchSetup.h"
#include "bgonav/ompl_plugins/PlannerRegistry.h"
#include "bgonav/ompl_plugins/WorldValidity.h"
#include "bgonav/world/OccupancyGrid.h"
#include "bgonav/world/Scenario.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    struct Problem
    {
        int bucket{0};
        int sx{0}, sy{0}, gx{0}, gy{0};
        double optimum{0.0};
    };

    struct MapSet
    {
        std::string label;     // shown in the table
        std::string mapFile;   // relative to the movingai folder
        std::string scenFile;  // relative to the movingai folder
        std::string reference; // "octile" or "any-angle"
    };

    const std::vector<MapSet> kMaps{
        {"den312d", "dao/den312d.map", "dao/den312d.map.scen", "octile"},
        {"arena2", "dao/arena2.map", "dao/arena2.map.scen", "octile"},
        {"AR0011SR", "bg512/AR0011SR.map", "bg512/AR0011SR.map.scen", "octile"},
        {"8room_000", "room/8room_000.map", "room/8room_000.map.scen", "octile"},
        {"random512-10-0", "random/random512-10-0.map", "random/random512-10-0.map.scen", "octile"},
        {"maze512-1-0", "maze/maze512-1-0.map", "maze/maze512-1-0.map.scen", "octile"},
        {"Berlin_0_256", "street/Berlin_0_256.map", "street/Berlin_0_256.map.scen", "octile"},
        {"Berlin_0_512", "street/Berlin_0_512.map", "street/Berlin_0_512.map.scen", "octile"},
        {"AcrosstheCape", "sc1/AcrosstheCape.map", "sc1/AcrosstheCape.map.scen", "octile"},
        {"AcrosstheCape (any-angle)", "sc1/AcrosstheCape.map", "anyangle/AcrosstheCape.map.scen", "any-angle"},
    };

    std::vector<Problem> readScenario(const std::string &file)
    {
        std::ifstream in(file);
        if (!in)
            throw std::runtime_error("cannot open " + file);
        std::vector<Problem> problems;
        std::string line;
        while (std::getline(in, line))
        {
            if (line.rfind("version", 0) == 0 || line.find_first_not_of(" \t\r") == std::string::npos)
                continue;
            std::istringstream fields(line);
            Problem p;
            std::string map;
            int w = 0, h = 0;
            if (fields >> p.bucket >> map >> w >> h >> p.sx >> p.sy >> p.gx >> p.gy >> p.optimum)
                problems.push_back(p);
        }
        return problems;
    }

    /** count problems evenly spread over the problems sorted by bucket (stable; bg512's file is not sorted), the
        smallest and the largest bucket included. */
    std::vector<Problem> spread(std::vector<Problem> all, std::size_t count)
    {
        std::stable_sort(all.begin(), all.end(), [](const Problem &a, const Problem &b) { return a.bucket < b.bucket; });
        if (count >= all.size())
            return all;
        std::vector<Problem> picked;
        for (std::size_t i = 0; i < count; ++i)
            picked.push_back(all[count == 1 ? all.size() - 1 : (i * (all.size() - 1) + (count - 1) / 2) / (count - 1)]);
        return picked;
    }

    struct Query
    {
        bool solved{false};
        bool valid{false};
        double seconds{0.0};
        double length{0.0};
        double simplifiedLength{0.0};
        bool simplifiedValid{false};
    };

    bool pathFree(const bgonav::World &world, const og::PathGeometric &path, double radius)
    {
        const auto &space = *path.getSpaceInformation()->getStateSpace();
        for (std::size_t i = 1; i < path.getStateCount(); ++i)
            if (!world.isSegmentFree(bgonav::statePosition(space, path.getState(i - 1)),
                                     bgonav::statePosition(space, path.getState(i)), radius))
                return false;
        return path.getStateCount() >= 2;
    }

    Query runQuery(const bgonav::Scenario &scenario, const std::shared_ptr<const bgonav::World> &world,
                   const Eigen::Vector3d &start, const Eigen::Vector3d &goal, const std::string &planner,
                   double timeLimit, std::uint32_t seed, bool simplify)
    {
        bgonav::reseedOmpl(seed);
        const double radius = 1e-3;
        auto setup = bgonav::makeScenarioSetup(scenario, world, radius, start, goal);
        ob::PlannerPtr p = bgonav::allocatePlanner(planner, setup->getSpaceInformation());
        if (planner == "astar" || planner == "dijkstra")
            bgonav::applyPlannerParam(*p, planner, "resolution", "1", true, "", "resolution");
        setup->setPlanner(p);
        setup->setup();

        Query q;
        const auto t0 = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = p->solve(ob::timedPlannerTerminationCondition(timeLimit));
        q.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        q.solved = status == ob::PlannerStatus::EXACT_SOLUTION && setup->haveExactSolutionPath();
        if (!q.solved)
            return q;
        og::PathGeometric &path = setup->getSolutionPath();
        q.length = path.length();
        q.valid = pathFree(*world, path, radius);
        if (simplify)
        {
            // simplifyMax's loop, stopped after the time limit (unbounded simplifyMax can run forever on long paths)
            setup->getPathSimplifier()->simplify(path, ob::timedPlannerTerminationCondition(timeLimit));
            q.simplifiedLength = setup->getSolutionPath().length();
            q.simplifiedValid = pathFree(*world, setup->getSolutionPath(), radius);
        }
        return q;
    }

    double median(std::vector<double> v)
    {
        if (v.empty())
            return std::numeric_limits<double>::quiet_NaN();
        std::sort(v.begin(), v.end());
        return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    }

    std::string fmt(const char *pattern, double value)
    {
        if (!std::isfinite(value))
            return "-";
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, pattern, value);
        return buffer;
    }

    std::vector<std::string> splitList(const std::string &text)
    {
        std::vector<std::string> items;
        std::stringstream in(text);
        for (std::string item; std::getline(in, item, ',');)
            if (!item.empty())
                items.push_back(item);
        return items;
    }

    int usage(const char *error)
    {
        std::cerr << "public_maps_benchmark: " << error
                  << "\nusage: public_maps_benchmark [--quick] [--problems N] [--time-limit S] [--maps a,b] "
                     "[--planners a,b] [--seed S] [--out FILE.md]\n";
        return 2;
    }
}  // namespace

int main(int argc, char **argv)
{
    std::size_t problemsPerMap = 100;
    double timeLimit = 1.0;
    std::vector<std::string> planners{"bgo-rrt-connect", "rrt-connect", "astar"};
    std::vector<std::string> mapFilter;
    std::uint32_t seed = 1;
    std::string outFile;
    bool quick = false;
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        const bool hasValue = i + 1 < argc;
        if (arg == "--quick")
            quick = true;
        else if (arg == "--problems" && hasValue)
            problemsPerMap = std::size_t(std::max(1, std::atoi(argv[++i])));
        else if (arg == "--time-limit" && hasValue)
            timeLimit = std::atof(argv[++i]);
        else if (arg == "--maps" && hasValue)
            mapFilter = splitList(argv[++i]);
        else if (arg == "--planners" && hasValue)
            planners = splitList(argv[++i]);
        else if (arg == "--seed" && hasValue)
            seed = std::uint32_t(std::max(1, std::atoi(argv[++i])));
        else if (arg == "--out" && hasValue)
            outFile = argv[++i];
        else
            return usage(("unknown or incomplete option " + arg).c_str());
    }
    if (!(timeLimit > 0.0))
        return usage("--time-limit must be positive");
    if (quick)
    {
        problemsPerMap = std::min<std::size_t>(problemsPerMap, 5);
        if (mapFilter.empty())
            mapFilter = {"den312d", "AcrosstheCape (any-angle)"};
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const std::string dataDir = std::string(BGONAV_SHARED_DATA_DIR) + "/movingai/";

    std::ostringstream table;
    table << "| map | size | reference | planner | solved | median time (ms) | median length / optimum | "
             "max length / optimum | exact-valid |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto &set : kMaps)
    {
        if (!mapFilter.empty() && std::find(mapFilter.begin(), mapFilter.end(), set.label) == mapFilter.end())
            continue;
        const bgonav::OccupancyGrid grid = bgonav::loadMovingAiMap(dataDir + set.mapFile, 1.0);
        bgonav::Scenario scenario;
        scenario.file = set.mapFile;
        scenario.dimension = 2;
        scenario.bounds = grid.bounds();
        scenario.boxes = bgonav::mergeOccupiedCells(grid);
        scenario.uavRadius = 0.0;
        scenario.inflation = 0.0;
        scenario.grid = grid;
        auto world = std::make_shared<const bgonav::World>(scenario.makeWorld());
        const std::vector<Problem> problems = spread(readScenario(dataDir + set.scenFile), problemsPerMap);
        std::cerr << set.label << ": " << grid.width << "x" << grid.height << ", " << scenario.boxes.size()
                  << " boxes, " << problems.size() << " problems (buckets " << problems.front().bucket << ".."
                  << problems.back().bucket << ")" << std::endl;

        for (const auto &planner : planners)
        {
            const bool simplify = planner == "rrt-connect";
            std::vector<double> times, ratios, simplifiedRatios;
            std::size_t solved = 0, valid = 0, simplifiedValid = 0;
            for (std::size_t k = 0; k < problems.size(); ++k)
            {
                const Problem &p = problems[k];
                const Eigen::Vector2d s = bgonav::movingAiCellCenter(grid, p.sx, p.sy);
                const Eigen::Vector2d g = bgonav::movingAiCellCenter(grid, p.gx, p.gy);
                const Query q = runQuery(scenario, world, {s.x(), s.y(), 0.0}, {g.x(), g.y(), 0.0}, planner, timeLimit,
                                         seed + std::uint32_t(k), simplify);
                if (!q.solved)
                    continue;
                ++solved;
                valid += q.valid ? 1 : 0;
                times.push_back(q.seconds);
                if (p.optimum > 0.0)
                    ratios.push_back(q.length / p.optimum);
                if (simplify)
                {
                    simplifiedValid += q.simplifiedValid ? 1 : 0;
                    if (p.optimum > 0.0)
                        simplifiedRatios.push_back(q.simplifiedLength / p.optimum);
                }
            }
            auto row = [&](const std::string &name, const std::vector<double> &r, std::size_t v) {
                table << "| " << set.label << " | " << grid.width << "x" << grid.height << " | " << set.reference
                      << " | " << name << " | " << solved << "/" << problems.size() << " | "
                      << fmt("%.2f", median(times) * 1000.0) << " | " << fmt("%.4f", median(r)) << " | "
                      << fmt("%.4f", r.empty() ? NAN : *std::max_element(r.begin(), r.end())) << " | " << v << "/"
                      << solved << " |\n";
            };
            row(planner, ratios, valid);
            if (simplify)
                row(planner + " + simplify", simplifiedRatios, simplifiedValid);
            std::cerr << "  " << planner << ": " << solved << "/" << problems.size() << std::endl;
        }
    }
    std::ostringstream header;
    header << "Moving AI maps: " << problemsPerMap << " problems per map (spread over the buckets), time limit "
           << timeLimit << " s, planning radius 1 mm, seed " << seed << ".\n\n";
    std::cout << header.str() << table.str();
    if (!outFile.empty())
    {
        std::ofstream out(outFile);
        out << header.str() << table.str();
        if (!out)
        {
            std::cerr << "public_maps_benchmark: cannot write " << outFile << std::endl;
            return 1;
        }
    }
    return 0;
}
