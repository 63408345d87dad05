// Runs the rows of the thesis tables in process: PlanRunner for T1-T3, SimRunner (global planner + local
// controller + simulation) for T4-T6. Every algorithm of a table gets the same seeds (paired runs).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "bgonav/harness/Metrics.h"
#include "bgonav/harness/PlanRunner.h"
#include "bgonav/harness/Progress.h"
#include "bgonav/harness/Reproduce.h"
#include "bgonav/harness/SimRunner.h"
#include "bgonav/world/Scenario.h"

namespace bgonav::reproduce
{
    namespace
    {
        using Clock = std::chrono::steady_clock;

        double secondsSince(Clock::time_point begin)
        {
            return std::chrono::duration<double>(Clock::now() - begin).count();
        }

        std::string mapPath(const Options &options, const Table &table)
        {
            return options.mapsDir + "/" + table.mapFile;
        }

        /** Index of the value closest to the median (first such index): the representative run. */
        std::size_t closestToMedian(const std::vector<double> &values)
        {
            const double m = harness::median(values);
            std::size_t best = 0;
            for (std::size_t i = 1; i < values.size(); ++i)
                if (std::abs(values[i] - m) < std::abs(values[best] - m))
                    best = i;
            return best;
        }

        std::vector<Eigen::Vector2d> planar(const std::vector<Eigen::Vector3d> &points)
        {
            std::vector<Eigen::Vector2d> out;
            out.reserve(points.size());
            for (const auto &p : points)
                out.push_back(p.head<2>());
            return out;
        }

        void runPlanRow(Row &row, const PlanRunner &runner, const PlannerSettings &settings,
                        const std::string &file, const Options &options, int runs,
                        Progress *bar)
        {
            PlanRequest request;
            request.planner = row.planner;
            request.defaults = settings.params;
            request.defaultsSource = file;
            request.timeLimit = options.timeLimit;
            // The thesis plans on its occupancy grid: the lattice planners search at the map's cell size.
            if (row.planner == "astar" || row.planner == "aco")
            {
                char cell[32];
                std::snprintf(cell, sizeof cell, "%g", runner.scenario().cellSize);
                request.params["resolution"] = cell;
            }
            std::vector<double> nodes, times, lengths, turns;
            std::vector<PlanResult> solved;
            int failures = 0, invalid = 0;
            for (int i = 0; i < runs; ++i)
            {
                PlanResult result = runner.run(request, std::uint32_t(options.seed + i));
                if (bar)
                    bar->advance();
                // A path that fails the exact check is no solution: it counts as a failure.
                if (!result.solved || !result.pathValid)
                {
                    ++failures;
                    invalid += result.solved ? 1 : 0;
                    continue;
                }
                // ACO's graph is the best ant's path only: the thesis prints no node count for it, nor do we.
                if (row.planner != "aco")
                    nodes.push_back(double(result.vertices));
                times.push_back(result.solveTime * 1000.0);
                lengths.push_back(result.length);
                turns.push_back(result.turnDegrees);
                result.tree.clear();
                solved.push_back(std::move(result));
            }
            row.stats["nodes"] = statOf(nodes);
            row.stats["time_ms"] = statOf(times);
            row.stats["length"] = statOf(lengths);
            row.stats["turn"] = statOf(turns);
            row.samples["time_ms"] = times;
            row.samples["length"] = lengths;
            row.counts["failures"] = failures;
            row.counts["invalid_paths"] = invalid;
            if (!solved.empty())
            {
                const PlanResult &shown = solved[closestToMedian(lengths)];
                row.drawing.available = true;
                row.drawing.success = true;
                row.drawing.seed = shown.seed;
                row.drawing.path = planar(shown.path);
                row.drawing.length = shown.length;
            }
        }

        void runSimRow(Row &row, const std::string &file, const Options &options, int runs,
                        Progress *bar)
        {
            harness::SimRequest request;
            request.global = row.planner;
            request.local = row.local;
            request.globalTimeLimit = options.timeLimit;
            harness::SimRunner runner(harness::loadSimScenario(file), request);
            std::vector<harness::RunResult> results, successes;
            std::vector<double> lengths, simTimes, turns, routeTurns, compute, globalCompute;
            int failures = 0, collisionRuns = 0, timeouts = 0, noPath = 0;
            for (int i = 0; i < runs; ++i)
            {
                harness::RunResult r = runner.run(std::uint64_t(options.seed + i));
                if (bar)
                    bar->advance();
                failures += r.success ? 0 : 1;
                collisionRuns += r.collisions > 0 ? 1 : 0;
                timeouts += r.outcome == "timeout" ? 1 : 0;
                noPath += r.outcome == "no_global_path" ? 1 : 0;
                compute.push_back((r.globalComputeTime + r.localComputeTime) * 1000.0);
                if (r.success)
                {
                    lengths.push_back(r.pathLength);
                    simTimes.push_back(r.simTime);
                    turns.push_back(r.totalTurnDeg);
                    routeTurns.push_back(r.routeTurnDeg);
                    globalCompute.push_back(r.globalComputeTime * 1000.0);
                    successes.push_back(std::move(r));
                }
                else if (results.empty())
                    results.push_back(std::move(r));  // the first failure, drawn when nothing succeeded
            }
            row.stats["length"] = statOf(lengths);
            row.stats["sim_time"] = statOf(simTimes);
            row.stats["turn"] = statOf(turns);
            row.stats["route_turn"] = statOf(routeTurns);
            row.stats["compute_ms"] = statOf(compute);
            row.stats["global_compute_ms"] = statOf(globalCompute);
            row.samples["sim_time"] = simTimes;
            row.samples["length"] = lengths;
            row.counts["failures"] = failures;
            row.counts["collision_runs"] = collisionRuns;
            row.counts["timeouts"] = timeouts;
            row.counts["no_global_path"] = noPath;

            const harness::RunResult *shown = nullptr;
            if (!successes.empty())
                shown = &successes[closestToMedian(simTimes)];
            else if (!results.empty())
                shown = &results.front();
            if (shown)
            {
                row.drawing.available = !shown->trajectory.empty();
                row.drawing.success = shown->success;
                row.drawing.outcome = shown->outcome;
                row.drawing.seed = shown->seed;
                for (const auto &s : shown->trajectory)
                    row.drawing.path.emplace_back(s.x, s.y);
                row.drawing.globalPath = shown->globalPath;
                row.drawing.moverTracks = shown->obstacleTracks;
                row.drawing.length = shown->pathLength;
            }
        }
    }  // namespace

    Stat statOf(const std::vector<double> &values)
    {
        Stat s;
        s.n = values.size();
        if (values.empty())
            return s;
        double sum = 0.0;
        for (double v : values)
            sum += v;
        s.mean = sum / double(values.size());
        s.median = harness::median(values);
        return s;
    }

    void runTable(Table &table, const Options &options, int runs, std::ostream *progress, Progress *bar)
    {
        const auto tableBegin = Clock::now();
        table.runs = runs;
        const std::string file = mapPath(options, table);
        if (!table.simulated)
        {
            const PlanRunner runner(loadScenario(file));
            const PlannerSettings settings = readPlannerSettings(file);
            for (Row &row : table.rows)
            {
                const auto begin = Clock::now();
                if (bar)
                    bar->setNote(table.id + " " + row.algorithm);
                runPlanRow(row, runner, settings, file, options, runs, bar);
                row.wallSeconds = secondsSince(begin);
                if (bar)
                    bar->clearLine();
                if (progress)
                    *progress << table.id << " " << row.algorithm << ": " << runs << " runs, "
                              << row.counts["failures"] << " failures, " << row.wallSeconds << " s" << std::endl;
            }
        }
        else
        {
            for (Row &row : table.rows)
            {
                const auto begin = Clock::now();
                if (bar)
                    bar->setNote(table.id + " " + row.algorithm);
                runSimRow(row, file, options, runs, bar);
                row.wallSeconds = secondsSince(begin);
                if (bar)
                    bar->clearLine();
                if (progress)
                    *progress << table.id << " " << row.algorithm << ": " << runs << " runs, "
                              << row.counts["failures"] << " failures, " << row.wallSeconds << " s" << std::endl;
            }
        }
        table.wallSeconds = secondsSince(tableBegin);
    }
}  // namespace bgonav::reproduce
