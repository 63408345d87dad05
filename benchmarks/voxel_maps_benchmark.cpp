// Global planners on the public 3D maps (data/3d, see its README): success within a time limit,
// median solve time, and median path length relative to a reference, beside each other in one run. The maps and
// radii are those of maps/warframe_complex.yaml and maps/forest0.yaml; the problems come from the data folder.
//
// Complex (Moving AI voxel benchmark, 246 x 154 x 205 voxels of 1 m): N problems of Complex.3dmap.3dscen spread
// evenly over the problems sorted by optimal length, shortest and longest included. The reference is the file's
// 26-connected optimum without corner cutting, which astar on the voxel-centre lattice (resolution 1 m, radius
// 1 mm so that touching a blocked voxel is a collision) must reproduce (ratio 1). Any-angle planners may go below
// it: the 26-connected optimum is only an upper bound of the shortest path.
// forest0 (ETH ASL Poisson forest, OctoMap at 0.1 m): N trials of start_and_end.csv's map 0, with the scenario
// file's sphere (0.4 m + one 0.1 m voxel). There is no published optimum; the reference is astar's length on the
// 0.1 m lattice anchored at the start, in the same run (a 26-connected length, again an upper bound).
//
// Every planner runs through bgonav::makeScenarioSetup (the project's exact validity on the merged FCL boxes);
// a path counts when it is an exact solution, World::isSegmentFree accepts every segment at the radius, and a
// sampled voxel audit that shares no code with the World agrees.
// Sampling planners use OMPL seed (seed + problem index). rrt-connect's "+ simplify" row is the same paths after
// OMPL's simplify loop, timed as solve + simplify. The fragment (--out) starts with the command line and commit.
//
// usage: voxel_maps_benchmark [--problems N] [--time-limit S] [--astar-time-limit S] [--planners a,b] [--seed S]
//                             [--out FILE.md]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "BenchmarkProvenance.h"
#include "BenchmarkStats.h"
#include "VoxelProblems.h"
#include "bgonav/harness/Progress.h"
#include "bgonav/harness/BenchSetup.h"
#include "bgonav/harness/OmplPathAdapter.h"
#include "bgonav/ompl_plugins/PlannerRegistry.h"
#include "bgonav/ompl_plugins/WorldValidity.h"
#include "bgonav/world/Scenario.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    using bgonav::benchmark::median;
    using bgonav::benchmark::fmt;
    using bgonav::benchmark::splitList;

    /** The published optimum is the reference; forest0 has none, and astar's length in the run becomes it. */
    using Problem = bgonav::benchmark::VoxelQuery;

    struct Query
    {
        bool solved{false}, valid{false}, timedOut{false};
        double seconds{0.0}, length{0.0};
        double simplifySeconds{0.0}, simplifiedLength{0.0};
        bool simplifiedValid{false};
    };

    /** \brief The voxel audit, which shares no code with the World: points every 1 % of a voxel along the path
        keep at least the radius (less 1e-9) from every occupied voxel around them. A necessary condition only
        (a sampled check); World::isSegmentFree is the exact one. */
    bool voxelAuditPasses(const bgonav::VoxelGrid &grid, const std::vector<Eigen::Vector3d> &points, double radius)
    {
        const int reach = 1 + int(std::ceil(radius / grid.resolution));
        for (std::size_t i = 1; i < points.size(); ++i)
        {
            const Eigen::Vector3d a = points[i - 1], b = points[i];
            const int samples = std::max(1, int(std::ceil((b - a).norm() / (0.01 * grid.resolution))));
            for (int k = 0; k <= samples; ++k)
            {
                const Eigen::Vector3d p = a + (b - a) * (double(k) / samples);
                const Eigen::Vector3d local = (p - grid.origin) / grid.resolution;
                const int cx = int(std::floor(local.x())), cy = int(std::floor(local.y())), cz = int(std::floor(local.z()));
                for (int z = cz - reach; z <= cz + reach; ++z)
                    for (int y = cy - reach; y <= cy + reach; ++y)
                        for (int x = cx - reach; x <= cx + reach; ++x)
                        {
                            if (x < 0 || y < 0 || z < 0 || x >= grid.nx || y >= grid.ny || z >= grid.nz ||
                                !grid.isOccupied(x, y, z))
                                continue;
                            const Eigen::Vector3d lo = grid.origin + grid.resolution * Eigen::Vector3d(x, y, z);
                            const Eigen::Vector3d hi = lo + Eigen::Vector3d::Constant(grid.resolution);
                            if ((p - p.cwiseMax(lo).cwiseMin(hi)).norm() < radius - 1e-9)
                                return false;
                        }
            }
        }
        return true;
    }

    /** \brief World::isSegmentFree (the exact check the planners use) accepts every segment, and the voxel audit
        agrees; a disagreement is counted, since it would mean one of the two is wrong. */
    bool pathFree(const bgonav::World &world, const bgonav::VoxelGrid &grid, const og::PathGeometric &path,
                  double radius, std::size_t &disagreements)
    {
        const std::vector<Eigen::Vector3d> points = bgonav::pathPoints3(path);
        const bool worldFree = points.size() >= 2 && world.isPolylineFree(points, radius);
        const bool audited = voxelAuditPasses(grid, points, radius);
        // The audit is only necessary: it may pass a path the exact check refuses, never the other way round.
        disagreements += worldFree && !audited ? 1 : 0;
        return worldFree && audited;
    }

    Query runQuery(const bgonav::Scenario &scenario, const std::shared_ptr<const bgonav::World> &world,
                   const Problem &problem, const std::string &planner, double timeLimit, std::uint32_t seed,
                   bool simplify, std::size_t &disagreements)
    {
        bgonav::reseedOmpl(seed);
        const double radius = scenario.planningRadius();
        auto setup = bgonav::makeScenarioSetup(scenario, world, radius, problem.start, problem.goal);
        ob::PlannerPtr p = bgonav::allocatePlanner(planner, setup->getSpaceInformation());
        if (planner == "astar" || planner == "dijkstra")
        {
            char cell[32];
            std::snprintf(cell, sizeof cell, "%.17g", scenario.cellSize);
            bgonav::applyPlannerParam(*p, planner, "resolution", cell, true, "", "resolution");
        }
        setup->setPlanner(p);
        setup->setup();
        Query q;
        const auto t0 = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = p->solve(ob::timedPlannerTerminationCondition(timeLimit));
        q.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        q.solved = status == ob::PlannerStatus::EXACT_SOLUTION && setup->haveExactSolutionPath();
        q.timedOut = !q.solved && (status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::APPROXIMATE_SOLUTION);
        if (!q.solved)
            return q;
        og::PathGeometric &path = setup->getSolutionPath();
        q.length = path.length();
        q.valid = pathFree(*world, *scenario.voxels, path, radius, disagreements);
        if (simplify)
        {
            const auto s0 = std::chrono::steady_clock::now();
            setup->getPathSimplifier()->simplify(path, ob::timedPlannerTerminationCondition(timeLimit));
            q.simplifySeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
            q.simplifiedLength = setup->getSolutionPath().length();
            q.simplifiedValid = pathFree(*world, *scenario.voxels, setup->getSolutionPath(), radius, disagreements);
        }
        return q;
    }

    struct Tally
    {
        std::size_t problems{0}, success{0}, timeouts{0}, invalid{0}, other{0}, below{0};
        std::vector<double> times, ratios;
        void add(const Query &q, bool valid, double seconds, double length, double reference)
        {
            ++problems;
            if (!q.solved)
            {
                (q.timedOut ? timeouts : other) += 1;
                return;
            }
            if (!valid)
            {
                ++invalid;
                return;
            }
            ++success;
            times.push_back(seconds);
            if (reference > 0.0)
            {
                ratios.push_back(length / reference);
                below += length < reference - 1e-6 ? 1 : 0;
            }
        }
        std::string row(const std::string &map, const std::string &planner) const
        {
            const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
            std::ostringstream r;
            r << "| " << map << " | " << planner << " | " << success << "/" << problems << " | " << timeouts << " / "
              << invalid << " / " << other << " | " << fmt("%.2f", median(times) * 1000.0) << " | "
              << fmt("%.4f", median(ratios)) << " | "
              << (ratios.empty() ? std::string("-") : fmt("%.4f", *lo) + " - " + fmt("%.4f", *hi)) << " | " << below
              << " |\n";
            return r.str();
        }
    };

    std::vector<Problem> spreadByReference(std::vector<Problem> all, std::size_t count)
    {
        std::stable_sort(all.begin(), all.end(), [](const Problem &a, const Problem &b) { return a.reference < b.reference; });
        count = std::min(count, all.size());
        std::vector<Problem> picked;
        for (std::size_t i = 0; i < count; ++i)
            picked.push_back(all[count == 1 ? all.size() - 1 : (i * (all.size() - 1) + (count - 1) / 2) / (count - 1)]);
        return picked;
    }

    int usage(const char *error)
    {
        std::cerr << "voxel_maps_benchmark: " << error
                  << "\nusage: voxel_maps_benchmark [--problems N] [--time-limit S] [--astar-time-limit S] "
                     "[--planners a,b] [--seed S] [--out FILE.md]\n";
        return 2;
    }

    struct Options
    {
        std::size_t problemCount = 100;
        double timeLimit = 1.0, astarLimit = 30.0;
        std::uint32_t seed = 1;
        std::vector<std::string> planners{"astar", "bgo-rrt-connect", "bgo-rrt", "rrt-connect"};
        std::string outFile;
    };

    /** \brief Reads the command line into \a o; returns the exit code of a usage error, or -1 to go on. */
    int parseOptions(int argc, char **argv, Options &o)
    {
        for (int i = 1; i < argc; ++i)
        {
            const std::string a = argv[i];
            auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
            if (a == "--problems")
                o.problemCount = std::size_t(std::max(1L, std::atol(next().c_str())));
            else if (a == "--time-limit")
                o.timeLimit = std::atof(next().c_str());
            else if (a == "--astar-time-limit")
                o.astarLimit = std::atof(next().c_str());
            else if (a == "--planners")
                o.planners = splitList(next());
            else if (a == "--seed")
                o.seed = std::uint32_t(std::max(1L, std::atol(next().c_str())));
            else if (a == "--out")
                o.outFile = next();
            else
                return usage(("unknown or incomplete option " + a).c_str());
        }
        if (!(o.timeLimit > 0.0) || !(o.astarLimit > 0.0))
            return usage("time limits must be positive");
        return -1;
    }

    /** \brief One map: its scenario, the problems on it and what their reference length is. */
    struct Set
    {
        std::string label;
        std::shared_ptr<const bgonav::Scenario> scenario;
        std::vector<Problem> problems;
        std::string reference;
    };

    /** \brief The scenario files of maps/ (their radii and inflation), the problem files from the data folder. */
    std::vector<Set> buildSets(const Options &o)
    {
        const std::string data = std::string(BGONAV_DATA_DIR) + "/3d/";
        auto complex = std::make_shared<const bgonav::Scenario>(
            bgonav::loadScenario(std::string(BGONAV_SOURCE_DIR) + "/maps/warframe_complex.yaml"));
        auto forest = std::make_shared<const bgonav::Scenario>(
            bgonav::loadScenario(std::string(BGONAV_SOURCE_DIR) + "/maps/forest0.yaml"));
        std::vector<Set> sets{
            {"Complex (246x154x205 voxels, " + std::to_string(complex->boxes.size()) + " boxes)", complex,
             spreadByReference(bgonav::benchmark::readWarframeScenarios(
                                   data + "movingai_warframe/Complex.3dmap.3dscen", *complex->voxels),
                               o.problemCount),
             "the .3dscen 26-connected optimum"},
            {"forest0 (100x100x50 voxels of 0.1 m, " + std::to_string(forest->boxes.size()) + " boxes)", forest,
             bgonav::benchmark::readForestTrials(data + "forest_gen/start_and_end.csv", 0),
             "astar's 0.1 m lattice length in this run"}};
        if (sets[1].problems.size() > o.problemCount)
            sets[1].problems.resize(o.problemCount);
        return sets;
    }

    /** \brief Every planner on every problem of one map, appending its table rows. */
    void runSet(Set &set, const Options &o, std::ostringstream &table, std::size_t &disagreements)
    {
        auto world = std::make_shared<const bgonav::World>(set.scenario->makeWorld());
        std::cerr << set.label << ": " << set.problems.size() << " problems" << std::endl;
        for (const std::string &planner : o.planners)
        {
            const bool lattice = planner == "astar" || planner == "dijkstra";
            const bool simplify = planner == "rrt-connect";
            Tally raw, simplified;
            const auto t0 = std::chrono::steady_clock::now();
            bgonav::Progress progress(set.label + " " + planner, set.problems.size());
            for (std::size_t k = 0; k < set.problems.size(); ++k, progress.advance())
            {
                Problem &p = set.problems[k];
                const Query q = runQuery(*set.scenario, world, p, planner, lattice ? o.astarLimit : o.timeLimit,
                                         o.seed + std::uint32_t(k), simplify, disagreements);
                // forest0 has no published optimum: astar, run first, sets it.
                if (lattice && p.reference == 0.0 && q.solved && q.valid)
                    p.reference = q.length;
                raw.add(q, q.valid, q.seconds, q.length, p.reference);
                if (simplify)
                    simplified.add(q, q.simplifiedValid, q.seconds + q.simplifySeconds, q.simplifiedLength, p.reference);
            }
            table << raw.row(set.label, planner);
            if (simplify)
                table << simplified.row(set.label, planner + " + simplify");
            progress.finish();
            std::cerr << "  " << planner << ": " << raw.success << "/" << set.problems.size() << " in "
                      << fmt("%.0f", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count())
                      << " s" << std::endl;
        }
    }

    /** \brief The method paragraph above the table: problems, limits, references and the audit's count. */
    std::string methodText(const Options &o, const std::vector<Set> &sets, std::size_t disagreements)
    {
        std::ostringstream out;
        out << "Global planners on public 3D maps: " << o.problemCount << " problems per map, time limit "
            << fmt("%g", o.timeLimit) << " s (astar " << fmt("%g", o.astarLimit)
            << " s); references: Complex, " << sets[0].reference << "; forest0, " << sets[1].reference
            << ". Both references are 26-connected lattice lengths, upper bounds of the shortest path, so an any-angle "
               "path may be shorter (last column). Times are steady-clock solve() times on this machine. A path counts "
               "when it is an exact solution that World::isSegmentFree accepts at the radius and that keeps the radius "
               "from every occupied voxel at points every 1 % of a voxel (an audit that shares no code with the World; "
               "it refused "
            << disagreements << " path(s) the World accepted).\n\n";
        return out.str();
    }
}  // namespace

int main(int argc, char **argv)
{
    const bgonav::benchmark::RunStart start;
    Options o;
    if (const int code = parseOptions(argc, argv, o); code >= 0)
        return code;
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::vector<Set> sets = buildSets(o);

    std::size_t disagreements = 0;
    std::ostringstream table;
    table << "| map | planner | success | failures: time out / invalid path / other | median time (ms) | median "
             "length / reference | min - max length / reference | shorter than the reference |\n"
             "|---|---|---:|---:|---:|---:|---:|---:|\n";
    for (Set &set : sets)
        runSet(set, o, table, disagreements);
    const std::string text = start.provenance(argc, argv, start.wallSeconds()) + "\n\n" +
                             methodText(o, sets, disagreements) + table.str();
    std::cout << text;
    if (!o.outFile.empty() && !bgonav::benchmark::writeText(o.outFile, text, "voxel_maps_benchmark"))
        return 1;
    return 0;
}
