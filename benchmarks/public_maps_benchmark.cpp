// Global planners on the public Moving AI grid benchmarks (data/movingai, see its README): success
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
// included, so the largest bucket is always measured; the MAPF files' lines are single-agent queries too. astar
// runs on the cell-centre lattice (resolution 1 m) and is deterministic; it gets its own time limit (default 10 s)
// so that it finishes every problem and checks the problem model against the octile optima (ratio 1). The sampling
// planners use OMPL seed (seed + problem index) and the common time limit, at which the "success within" column
// compares every planner. Time per query: steady_clock around Planner::solve() after setup(). rrt-connect's
// "+ simplify" row is the same paths after OMPL's simplifyMax loop (PathSimplifier::simplify, stopped after the
// time limit), timed as solve + simplify. The fragment (--out) starts with the command line and the commit.
//
// usage: public_maps_benchmark [--quick] [--problems N] [--time-limit S] [--astar-time-limit S] [--maps a,b]
//                              [--planners a,b] [--seed S] [--out FILE.md] [--csv FILE.csv]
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

#include "BenchmarkProvenance.h"
#include "BenchmarkStats.h"
#include "GridPathAudit.h"
#include "GridScenario.h"
#include "bgonav/harness/BenchSetup.h"
#include "bgonav/harness/OmplPathAdapter.h"
#include "bgonav/harness/Progress.h"
#include "bgonav/ompl_plugins/PlannerRegistry.h"
#include "bgonav/ompl_plugins/WorldValidity.h"
#include "bgonav/world/OccupancyGrid.h"
#include "bgonav/world/ProblemFiles.h"
#include "bgonav/world/Scenario.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    using bgonav::benchmark::median;
    using bgonav::benchmark::fmt;
    using bgonav::benchmark::splitList;

    using Problem = bgonav::GridProblem;

    /** Paths shorter than the octile optimum by more than this (m) are counted: bg512's optima have 2 decimals. */
    constexpr double kOptimumRounding = 0.01;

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
        // MAPF maps: every agent's line is a single-agent query with its own octile optimum (README).
        {"random-32-32-20", "mapf/random-32-32-20.map", "mapf/random-32-32-20-random-1.scen", "octile"},
        {"maze-32-32-2", "mapf/maze-32-32-2.map", "mapf/maze-32-32-2-random-1.scen", "octile"},
        {"room-32-32-4", "mapf/room-32-32-4.map", "mapf/room-32-32-4-random-1.scen", "octile"},
    };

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
        ob::PlannerStatus status{ob::PlannerStatus::UNKNOWN};
        bool solved{false};  ///< an exact solution path came back
        bool valid{false};   ///< ... and it passes both exact checks at the planning radius
        bool checkersDisagree{false};  ///< World::isSegmentFree and the grid audit judged a path differently
        double seconds{0.0};
        double length{0.0};
        double simplifySeconds{0.0};
        double simplifiedLength{0.0};
        bool simplifiedValid{false};
    };

    /** The path passes World::isSegmentFree (the FCL world the planners check) and the grid audit; a
        disagreement between the two is recorded, since it would mean one of them is wrong. */
    bool pathFree(const bgonav::World &world, const bgonav::OccupancyGrid &grid, const og::PathGeometric &path,
                  double radius, bool &disagree)
    {
        const std::vector<Eigen::Vector3d> points = bgonav::pathPoints3(path);
        const bool worldFree = points.size() >= 2 && world.isPolylineFree(points, radius);
        const bool gridFree = bgonav::benchmark::pathClearOfGrid(grid, bgonav::toPlanar(points), radius);
        disagree = disagree || worldFree != gridFree;
        return worldFree && gridFree;
    }

    Query runQuery(const bgonav::Scenario &scenario, const std::shared_ptr<const bgonav::World> &world,
                   const bgonav::OccupancyGrid &grid,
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
        q.status = p->solve(ob::timedPlannerTerminationCondition(timeLimit));
        q.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        q.solved = q.status == ob::PlannerStatus::EXACT_SOLUTION && setup->haveExactSolutionPath();
        if (!q.solved)
            return q;
        og::PathGeometric &path = setup->getSolutionPath();
        q.length = path.length();
        q.valid = pathFree(*world, grid, path, radius, q.checkersDisagree);
        if (simplify)
        {
            // simplifyMax's loop, stopped after the time limit (unbounded simplifyMax can run forever on long paths)
            const auto s0 = std::chrono::steady_clock::now();
            setup->getPathSimplifier()->simplify(path, ob::timedPlannerTerminationCondition(timeLimit));
            q.simplifySeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
            q.simplifiedLength = setup->getSolutionPath().length();
            q.simplifiedValid = pathFree(*world, grid, setup->getSolutionPath(), radius, q.checkersDisagree);
        }
        return q;
    }

    /** What one table row aggregates: one planner (or its simplified paths) on one map. */
    struct Tally
    {
        std::size_t problems{0}, success{0}, withinCommonLimit{0}, timeouts{0}, invalid{0}, other{0};
        std::size_t belowOptimum{0};
        std::vector<double> times, ratios;

        void add(const Query &q, bool valid, double seconds, double length, double optimum, double commonLimit)
        {
            ++problems;
            if (!q.solved)
            {
                // OMPL's RRTConnect reports its nearest approach as an approximate solution when time runs out
                const bool outOfTime = q.status == ob::PlannerStatus::TIMEOUT ||
                                       q.status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
                (outOfTime ? timeouts : other) += 1;
                return;
            }
            if (!valid)
            {
                ++invalid;
                return;
            }
            ++success;
            withinCommonLimit += seconds <= commonLimit ? 1 : 0;
            times.push_back(seconds);
            if (optimum > 0.0)
            {
                ratios.push_back(length / optimum);
                belowOptimum += length < optimum - kOptimumRounding ? 1 : 0;
            }
        }
    };

    std::string tableHeader(double commonLimit)
    {
        return "| map | size | reference | planner | success | success within " + fmt("%g", commonLimit) +
               " s | failures: time out / invalid path / other | median time (ms) | max time (ms) | median length / "
               "optimum | min - max length / optimum |\n|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
    }

    std::string tableRow(const std::string &map, const std::string &size, const std::string &reference,
                         const std::string &planner, const Tally &t)
    {
        const auto [lo, hi] = std::minmax_element(t.ratios.begin(), t.ratios.end());
        std::ostringstream row;
        row << "| " << map << " | " << size << " | " << reference << " | " << planner << " | " << t.success << "/"
            << t.problems << " | " << t.withinCommonLimit << "/" << t.problems << " | " << t.timeouts << " / "
            << t.invalid << " / " << t.other << " | "
            << fmt("%.2f", median(t.times) * 1000.0) << " | "
            << fmt("%.2f", t.times.empty() ? NAN : *std::max_element(t.times.begin(), t.times.end()) * 1000.0)
            << " | " << fmt("%.4f", median(t.ratios)) << " | "
            << (t.ratios.empty() ? std::string("-") : fmt("%.4f", *lo) + " - " + fmt("%.4f", *hi)) << " |\n";
        return row.str();
    }

    int usage(const char *error)
    {
        std::cerr << "public_maps_benchmark: " << error
                  << "\nusage: public_maps_benchmark [--quick] [--problems N] [--time-limit S] [--astar-time-limit S] "
                     "[--maps a,b] [--planners a,b] [--seed S] [--out FILE.md] [--csv FILE.csv]\n";
        return 2;
    }
    struct Options
    {
        std::size_t problemsPerMap = 100;
        double timeLimit = 1.0;
        // A* is the reference that checks this problem model against the octile optima, so by default it gets the
        // time to finish every problem (its slowest here is a few seconds); "success within" compares at the common
        // limit.
        double latticeTimeLimit = 10.0;
        std::vector<std::string> planners{"bgo-rrt-connect", "rrt-connect", "astar"};
        std::vector<std::string> mapFilter;
        std::uint32_t seed = 1;
        std::string outFile, csvFile;
    };

    /** Reads the command line into o; returns the exit code of a usage error, or -1. */
    int parseOptions(int argc, char **argv, Options &o)
    {
        bool quick = false;
        for (int i = 1; i < argc; ++i)
        {
            const std::string arg = argv[i];
            const bool hasValue = i + 1 < argc;
            if (arg == "--quick")
                quick = true;
            else if (arg == "--problems" && hasValue)
                o.problemsPerMap = std::size_t(std::max(1, std::atoi(argv[++i])));
            else if (arg == "--time-limit" && hasValue)
                o.timeLimit = std::atof(argv[++i]);
            else if (arg == "--astar-time-limit" && hasValue)
                o.latticeTimeLimit = std::atof(argv[++i]);
            else if (arg == "--maps" && hasValue)
                o.mapFilter = splitList(argv[++i]);
            else if (arg == "--planners" && hasValue)
                o.planners = splitList(argv[++i]);
            else if (arg == "--seed" && hasValue)
                o.seed = std::uint32_t(std::max(1, std::atoi(argv[++i])));
            else if (arg == "--out" && hasValue)
                o.outFile = argv[++i];
            else if (arg == "--csv" && hasValue)
                o.csvFile = argv[++i];
            else
                return usage(("unknown or incomplete option " + arg).c_str());
        }
        if (!(o.timeLimit > 0.0))
            return usage("--time-limit must be positive");
        if (!(o.latticeTimeLimit > 0.0))
            return usage("--astar-time-limit must be positive");
        for (const auto &name : o.mapFilter)
            if (std::none_of(kMaps.begin(), kMaps.end(), [&](const MapSet &m) { return m.label == name; }))
                return usage(("no map '" + name + "' (see kMaps for the labels)").c_str());
        if (quick)
        {
            o.problemsPerMap = std::min<std::size_t>(o.problemsPerMap, 5);
            if (o.mapFilter.empty())
                o.mapFilter = {"den312d", "AcrosstheCape (any-angle)"};
        }
        return -1;
    }

    /** Adds a map's row to the pooled row of the same name (a new one the first time). */
    void pool(std::vector<std::string> &rowNames, std::vector<Tally> &pooled, const std::string &name,
              const Tally &tally)
    {
        const auto index = std::size_t(std::find(rowNames.begin(), rowNames.end(), name) - rowNames.begin());
        if (index == rowNames.size())
        {
            rowNames.push_back(name);
            pooled.emplace_back();
        }
        Tally &all = pooled[index];
        all.problems += tally.problems, all.success += tally.success, all.timeouts += tally.timeouts;
        all.withinCommonLimit += tally.withinCommonLimit;
        all.invalid += tally.invalid, all.other += tally.other, all.belowOptimum += tally.belowOptimum;
        all.times.insert(all.times.end(), tally.times.begin(), tally.times.end());
        all.ratios.insert(all.ratios.end(), tally.ratios.begin(), tally.ratios.end());
    }

    bool isLattice(const std::string &planner) { return planner == "astar" || planner == "dijkstra"; }

    /** \brief What the runs of every map add up to: the table rows, the pooled octile rows and the audit count. */
    struct Results
    {
        std::ostringstream table;
        std::vector<std::string> rowNames;
        std::size_t checkerDisagreements{0};
        std::vector<Tally> pooled;  // per row name, over the octile maps
    };

    /** \brief With --csv: the file with its header line (closed when no file was asked for). */
    std::ofstream openCsv(const std::string &csvFile)
    {
        std::ofstream csv;
        if (!csvFile.empty())
        {
            csv.open(csvFile);
            csv << "map,problem,bucket,planner,status,solved,valid,seconds,length,optimum,simplify_seconds,"
                   "simplified_length,simplified_valid\n";
        }
        return csv;
    }

    /** \brief One planner on every problem of one map: its table rows (raw and, for RRTConnect, simplified). */
    void runPlanner(const MapSet &set, const std::string &size, const bgonav::OccupancyGrid &grid,
                    const bgonav::Scenario &scenario, const std::shared_ptr<const bgonav::World> &world,
                    const std::vector<Problem> &problems, const std::string &planner, const Options &o,
                    std::ofstream &csv, Results &results)
    {
        const bool simplify = planner == "rrt-connect";
        const double limit = isLattice(planner) ? o.latticeTimeLimit : o.timeLimit;
        Tally raw, simplified;
        const auto plannerBegin = std::chrono::steady_clock::now();
        bgonav::Progress progress(set.label + " " + planner, problems.size());
        for (std::size_t k = 0; k < problems.size(); ++k, progress.advance())
        {
            const Problem &p = problems[k];
            const Eigen::Vector2d s = bgonav::movingAiCellCenter(grid, p.start.x(), p.start.y());
            const Eigen::Vector2d g = bgonav::movingAiCellCenter(grid, p.goal.x(), p.goal.y());
            const Query q = runQuery(scenario, world, grid, {s.x(), s.y(), 0.0}, {g.x(), g.y(), 0.0}, planner, limit,
                                     o.seed + std::uint32_t(k), simplify);
            results.checkerDisagreements += q.checkersDisagree ? 1 : 0;
            raw.add(q, q.valid, q.seconds, q.length, p.optimalLength, o.timeLimit);
            if (simplify)
                simplified.add(q, q.simplifiedValid, q.seconds + q.simplifySeconds, q.simplifiedLength, p.optimalLength,
                               o.timeLimit);
            if (csv.is_open())
                csv << '"' << set.label << "\"," << k << ',' << p.bucket << ',' << planner << ','
                    << q.status.asString() << ',' << q.solved << ',' << q.valid << ',' << q.seconds << ','
                    << q.length << ',' << p.optimalLength << ',' << q.simplifySeconds << ',' << q.simplifiedLength << ','
                    << q.simplifiedValid << std::endl;
        }
        std::vector<std::pair<std::string, const Tally *>> rows{{planner, &raw}};
        if (simplify)
            rows.emplace_back(planner + " + simplify", &simplified);
        for (const auto &[name, tally] : rows)
        {
            results.table << tableRow(set.label, size, set.reference, name, *tally);
            if (set.reference != "octile")
                continue;
            pool(results.rowNames, results.pooled, name, *tally);
        }
        progress.finish();
        std::cerr << "  " << planner << ": " << raw.success << "/" << problems.size() << " in "
                  << fmt("%.0f",
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - plannerBegin).count())
                  << " s" << std::endl;
    }

    /** \brief Loads one map and its scenario file, picks the problems and runs every planner on them. */
    void runMap(const MapSet &set, const Options &o, std::ofstream &csv, Results &results)
    {
        const std::string dataDir = std::string(BGONAV_DATA_DIR) + "/movingai/";
        const bgonav::OccupancyGrid grid = bgonav::loadMovingAiMap(dataDir + set.mapFile, 1.0);
        const bgonav::Scenario scenario = bgonav::benchmark::gridScenario(grid, set.mapFile);
        auto world = std::make_shared<const bgonav::World>(scenario.makeWorld());
        std::vector<Problem> all = bgonav::loadMovingAiProblems(dataDir + set.scenFile);
        bgonav::requireProblemsOnGrid(all, grid, dataDir + set.scenFile,
                                      set.reference == "octile" ? bgonav::GridPoints::CellCentres
                                                                : bgonav::GridPoints::CellCorners);
        const std::vector<Problem> problems = spread(std::move(all), o.problemsPerMap);
        const std::string size = std::to_string(grid.width) + "x" + std::to_string(grid.height);
        std::cerr << set.label << ": " << size << ", " << scenario.boxes.size() << " boxes, " << problems.size()
                  << " problems (buckets " << problems.front().bucket << ".." << problems.back().bucket << ")"
                  << std::endl;
        for (const auto &planner : o.planners)
            runPlanner(set, size, grid, scenario, world, problems, planner, o, csv, results);
    }

    /** \brief The pooled octile table and the notes on paths below the optimum and checker disagreements. */
    std::string notesText(const Results &results, const Options &o)
    {
        std::ostringstream notes;
        notes << "\nAll octile maps pooled (the any-angle rows are left out: their reference is a different optimum):\n\n"
              << tableHeader(o.timeLimit);
        for (std::size_t i = 0; i < results.rowNames.size(); ++i)
            notes << tableRow("all octile maps", "-", "octile", results.rowNames[i], results.pooled[i]);
        notes << "\nPaths shorter than the octile optimum by more than " << kOptimumRounding
              << " m (the scenario files round it to 2-8 decimals): any-angle paths leave the 8-connected lattice and "
                 "may pass a blocked cell's corner at the planning radius, so the octile optimum bounds only lattice "
                 "paths from below:";
        for (std::size_t i = 0; i < results.rowNames.size(); ++i)
            notes << (i ? ";" : "") << " " << results.rowNames[i] << " " << results.pooled[i].belowOptimum << " of "
                  << results.pooled[i].ratios.size();
        notes << ". Queries where World::isSegmentFree and the grid audit judged a returned path differently: "
              << results.checkerDisagreements << ".\n";
        return notes.str();
    }

    /** \brief The provenance line and the method: problems, limits, what counts as success, time and length. */
    std::string headerText(const std::string &provenance, const Options &o)
    {
        std::ostringstream header;
        header << provenance << "\n\nMoving AI maps: " << o.problemsPerMap
               << " problems per map spread over the buckets sorted by length (the smallest and the largest bucket "
                  "always included), time limit "
               << o.timeLimit << " s per query";
        if (o.latticeTimeLimit != o.timeLimit)
            header << " (astar: " << o.latticeTimeLimit << " s, so that the reference planner finishes every problem; "
                   << "\"success within " << o.timeLimit << " s\" compares all planners at the same budget)";
        header << ", planning radius 1 mm, 1 cell = 1 m, start and goal at cell centres, seed " << o.seed
               << " (problem k uses seed + k).\n\n"
               << "Success = an exact path within the time limit that passes two exact collision checks at the "
                  "planning radius: World::isSegmentFree on the merged boxes the planners use, and an audit against "
                  "the grid's blocked cells (exact segment-square distance); a returned path that fails either counts "
                  "as \"invalid path\"; \"time out\" = no exact path when the limit ran out (RRTConnect then returns "
                  "an approximate one). Time = Planner::solve() wall time of the successful queries; for \"rrt-connect "
                  "+ simplify\" solve + OMPL PathSimplifier::simplify (the simplifyMax loop, stopped after the time "
                  "limit). Length / optimum over the successful queries, against the scenario's octile optimum "
                  "(8-connected, no corner cutting) or, for \"AcrosstheCape (any-angle)\", the GPPC any-angle optimum "
                  "(defined between cell corners, so a cell-centre path can be slightly above it even when "
                  "optimal).\n\n";
        return header.str();
    }
}  // namespace

int main(int argc, char **argv)
{
    const bgonav::benchmark::RunStart start;
    Options o;
    if (const int code = parseOptions(argc, argv, o); code >= 0)
        return code;
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    std::ofstream csv = openCsv(o.csvFile);

    Results results;
    results.table << tableHeader(o.timeLimit);
    for (const auto &set : kMaps)
        if (o.mapFilter.empty() || std::find(o.mapFilter.begin(), o.mapFilter.end(), set.label) != o.mapFilter.end())
            runMap(set, o, csv, results);
    const std::string notes = notesText(results, o);

    const double wall = start.wallSeconds();
    const std::string text = headerText(start.provenance(argc, argv, wall), o) + results.table.str() + notes;
    std::cout << text;
    if (!o.outFile.empty() && !bgonav::benchmark::writeText(o.outFile, text, "public_maps_benchmark"))
        return 1;
    std::cerr << "done in " << fmt("%.0f", wall) << " s" << std::endl;
    return 0;
}
