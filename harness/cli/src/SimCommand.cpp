// `bgonav sim`: global plan + local controller in closed loop against moving obstacles; a summary line per
// run and an aggregate, JSON and SVG output. Exit code 0 whenever the simulation ran, whatever the runs'
// outcomes (failures are results, in the summary and the JSON); 1 for bad input (InputError) or errors.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bgonav/harness/BenchSetup.h"
#include "bgonav/harness/Commands.h"
#include "bgonav/harness/JsonOutput.h"
#include "bgonav/harness/OutputFile.h"
#include "bgonav/harness/Progress.h"
#include "bgonav/harness/ReplayHtml.h"
#include "bgonav/harness/SimRunner.h"
#include "bgonav/harness/Simulation.h"
#include "bgonav/harness/SvgWriter.h"
#include "bgonav/world/Errors.h"

namespace
{
    using bgonav::harness::RunResult;

    struct SimOptions
    {
        std::string scenarioFile;
        std::string global;
        std::string local;
        int runs{1};
        long long seed{1};
        double globalTime{5.0};
        std::string jsonFile;
        std::string svgFile;
        std::string htmlFile;
        int svgRun{0};
        std::vector<std::string> sets;
        bool quiet{false};
    };

    std::string fmt(const char *pattern, double value)
    {
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, pattern, value);
        return buffer;
    }

    // JSON has no infinity: a clearance to no obstacle at all is null.
    nlohmann::json finiteOrNull(double value)
    {
        return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
    }

    nlohmann::json points(const std::vector<Eigen::Vector2d> &pts)
    {
        nlohmann::json out = nlohmann::json::array();
        for (const auto &p : pts)
            out.push_back({p.x(), p.y()});
        return out;
    }

    nlohmann::json runJson(const RunResult &r)
    {
        nlohmann::json trajectory = nlohmann::json::array();
        for (const auto &s : r.trajectory)
            trajectory.push_back({s.t, s.x, s.y, s.heading, s.v, s.w});
        nlohmann::json obstacles = nlohmann::json::array();
        for (const auto &track : r.obstacleTracks)
            obstacles.push_back(points(track));
        return {{"seed", r.seed},
                {"success", r.success},
                {"outcome", r.outcome},
                {"reached_goal", r.reachedGoal},
                {"collisions", r.collisions},
                {"static_collisions", r.staticCollisions},
                {"dynamic_collisions", r.dynamicCollisions},
                {"sim_time_s", r.simTime},
                {"steps", r.steps},
                {"compute_time_s", {{"global", r.globalComputeTime}, {"local_total", r.localComputeTime}}},
                {"step_time_ms", {{"median", r.stepMedianMs}, {"max", r.stepMaxMs}}},
                {"path_length_m", r.pathLength},
                {"total_turn_deg", r.totalTurnDeg},
                {"route_turn_deg", r.routeTurnDeg},
                {"min_clearance_m", finiteOrNull(r.minClearance())},
                {"min_static_clearance_m", finiteOrNull(r.minStaticClearance)},
                {"min_dynamic_clearance_m", finiteOrNull(r.minDynamicClearance)},
                {"stops", r.stops},
                {"replans", r.replans},
                {"steps_in_r1", r.stepsInR1},
                {"steps_in_r2", r.stepsInR2},
                {"command_clamps", r.commandClamps},
                {"trajectory", trajectory},
                {"obstacles", obstacles},
                {"global_path", points(r.globalPath)},
                {"key_points", points(r.keyPoints)}};
    }

    nlohmann::json summaryJson(const bgonav::harness::Summary &s)
    {
        return {{"runs", s.runs},
                {"successes", s.successes},
                {"failures", s.failures},
                {"collision_runs", s.collisionRuns},
                {"total_collisions", s.totalCollisions},
                {"timeouts", s.timeouts},
                {"mean_success", {{"path_length_m", s.meanPathLength},
                                  {"sim_time_s", s.meanSimTime},
                                  {"total_turn_deg", s.meanTotalTurnDeg}}},
                {"mean_all", {{"path_length_m", s.meanPathLengthAll}, {"total_turn_deg", s.meanTotalTurnDegAll}}},
                {"min_clearance_m", finiteOrNull(s.minClearance)},
                {"mean_stops", s.meanStops},
                {"mean_replans", s.meanReplans},
                {"step_time_ms", {{"median_of_medians", s.stepMedianMs}, {"max", s.stepMaxMs}}},
                {"mean_global_compute_s", s.meanGlobalComputeTime}};
    }

    std::string runLine(int index, const RunResult &r)
    {
        std::string line = "run " + std::to_string(index) + " seed " + std::to_string(r.seed) + ": " +
                           (r.success ? "success" : "FAIL (" + r.outcome + ")");
        if (r.outcome == "no_global_path")
            return line;
        line += ", sim " + fmt("%.1f", r.simTime) + " s, length " + fmt("%.2f", r.pathLength) + " m, turn " +
                fmt("%.1f", r.totalTurnDeg) + " deg, collisions " + std::to_string(r.collisions) + ", min clearance " +
                fmt("%.2f", r.minClearance()) + " m, stops " + std::to_string(r.stops) + ", replans " +
                std::to_string(r.replans) + ", step median " + fmt("%.3f", r.stepMedianMs) + " ms (max " +
                fmt("%.3f", r.stepMaxMs) + "), global " + fmt("%.1f", r.globalComputeTime * 1000.0) + " ms";
        return line;
    }

    void writeSvg(const std::string &file, const bgonav::harness::SimRunner &runner, const RunResult &r)
    {
        const bgonav::Scenario &scenario = runner.scenario().scenario;
        bgonav::SvgWriter svg(scenario.bounds);
        bgonav::drawScenario(svg, scenario);
        for (std::size_t i = 0; i < r.obstacleTracks.size(); ++i)
        {
            const auto &mover = runner.scenario().movers[i];
            svg.addBox(mover.trackBounds(), {"#e6550d", 0.8, "#fdd0a2", 0.35, "3 3"});
            svg.addPolyline(r.obstacleTracks[i], {"#e6550d", 1.2, "none", 1.0, ""});
            if (!r.obstacleTracks[i].empty())
            {
                const Eigen::Vector2d c = r.obstacleTracks[i].back(), h = mover.halfExtents();
                bgonav::Box b;
                b.min = Eigen::Vector3d(c.x() - h.x(), c.y() - h.y(), 0.0);
                b.max = Eigen::Vector3d(c.x() + h.x(), c.y() + h.y(), 0.0);
                svg.addBox(b, {"#a63603", 1.0, "#fd8d3c", 0.8, ""});
            }
        }
        svg.addPolyline(r.globalPath, {"#6baed6", 1.5, "none", 1.0, "5 3"});
        std::vector<Eigen::Vector2d> flown;
        for (const auto &s : r.trajectory)
            flown.emplace_back(s.x, s.y);
        svg.addPolyline(flown, {r.success ? "#08306b" : "#cb181d", 2.0, "none", 1.0, ""});
        for (const auto &k : r.keyPoints)
            svg.addMarker(k, 3.5, {"#08519c", 1.0, "#9ecae1", 1.0, ""});
        bgonav::drawStartGoal(svg, scenario.start, scenario.goal);
        svg.addCaption(runner.request().global + " + " + runner.localConfig().preset + " on " +
                       bgonav::scenarioCaptionName(scenario.file) + ", seed " + std::to_string(r.seed));
        svg.addCaption((r.success ? "success" : "failure: " + r.outcome) + ", sim " + fmt("%.1f", r.simTime) +
                       " s, length " + fmt("%.1f", r.pathLength) + " m, turn " + fmt("%.0f", r.totalTurnDeg) +
                       " deg, collisions " + std::to_string(r.collisions));
        svg.write(file);
    }

    /** Every run in one replay page, labelled with its index and seed. */
    void writeHtml(const std::string &file, const bgonav::harness::SimRunner &runner,
                   const std::vector<RunResult> &results)
    {
        const auto &sc = runner.scenario();
        const auto &config = runner.localConfig();
        bgonav::harness::ReplayPage page(sc.scenario, runner.request().global + " + " + config.preset);
        const bgonav::harness::Simulation simulation(sc, runner.world());
        for (std::size_t i = 0; i < results.size(); ++i)
            page.addSimRun(results[i], simulation.moversForSeed(results[i].seed), sc.sim.dt,
                           {config.danger_ranges, config.r1, config.r2},
                           "run " + std::to_string(i) + ", seed " + std::to_string(results[i].seed));
        page.write(file);
    }

    void runSim(const SimOptions &options)
    {
        bgonav::harness::SimScenario scenario = bgonav::harness::loadSimScenario(options.scenarioFile);
        bgonav::harness::SimRequest request;
        request.global = options.global;
        if (request.global.empty())
            request.global = bgonav::readPlannerSettings(options.scenarioFile).name.value_or("bgo-rrt-connect");
        request.local = options.local;
        request.globalTimeLimit = options.globalTime;
        for (const auto &text : options.sets)
            request.overrides.push_back(bgonav::harness::parseSetting(text));
        bgonav::requireSeedRange(options.seed, options.runs, "--seed");
        if (!options.svgFile.empty() && (options.svgRun < 0 || options.svgRun >= options.runs))
            throw bgonav::InputError("", "--svg-run", "must name one of the runs, 0 to " +
                                                          std::to_string(options.runs - 1));

        bgonav::checkOutputs(scenario.scenario.inputFiles(),
                             {{options.jsonFile, "--json"}, {options.svgFile, "--svg"}, {options.htmlFile, "--html"}});

        bgonav::harness::SimRunner runner(std::move(scenario), request);
        std::vector<RunResult> results;
        bgonav::Progress progress("sim", std::size_t(options.runs));
        for (int i = 0; i < options.runs; ++i)
        {
            results.push_back(runner.run(std::uint64_t(options.seed + i)));
            progress.clearLine();
            if (!options.quiet)
                std::cout << runLine(i, results.back()) << std::endl;
            progress.advance();
        }
        progress.finish();
        const bgonav::harness::Summary s = bgonav::harness::summarize(results);
        std::cout << request.global << " + " << runner.localConfig().preset << " on " << options.scenarioFile << ": "
                  << s.successes << "/" << s.runs << " succeeded, " << s.failures << " failed (" << s.collisionRuns
                  << " with collisions, " << s.timeouts << " timeouts)";
        if (s.successes > 0)
            std::cout << "; mean over successes: length " << fmt("%.2f", s.meanPathLength) << " m, sim time "
                      << fmt("%.1f", s.meanSimTime) << " s, turn " << fmt("%.1f", s.meanTotalTurnDeg) << " deg";
        std::cout << "; step median " << fmt("%.3f", s.stepMedianMs) << " ms, max " << fmt("%.3f", s.stepMaxMs)
                  << " ms" << std::endl;

        if (!options.jsonFile.empty())
        {
            nlohmann::json runs = nlohmann::json::array();
            for (const auto &r : results)
                runs.push_back(runJson(r));
            const auto &sc = runner.scenario();
            nlohmann::json doc = {{"scenario", options.scenarioFile},
                                  {"global", request.global},
                                  {"local", runner.localConfig().preset},
                                  {"overrides", options.sets},
                                  {"dt", sc.sim.dt},
                                  {"uav_radius", sc.scenario.uavRadius},
                                  {"start", {sc.scenario.start.x(), sc.scenario.start.y()}},
                                  {"goal", {sc.scenario.goal.x(), sc.scenario.goal.y()}},
                                  {"runs", runs},
                                  {"summary", summaryJson(s)}};
            bgonav::writeJsonFile(options.jsonFile, doc);
        }
        if (!options.svgFile.empty())
            writeSvg(options.svgFile, runner, results[std::size_t(options.svgRun)]);
        if (!options.htmlFile.empty())
            writeHtml(options.htmlFile, runner, results);
    }
}  // namespace

void bgonav::addSimCommand(CLI::App &app)
{
    auto options = std::make_shared<SimOptions>();
    auto *command = app.add_subcommand(
        "sim", "Fly a global plan with a local controller among moving obstacles (exit 0 whenever it ran; "
               "failed runs are results)");
    command->add_option("scenario", options->scenarioFile, "Scenario YAML file")->required();
    command->add_option("-g,--global", options->global,
                        "Global planner (bgo-rrt-connect, rrt-connect, ...) or none for the straight line "
                        "(default: the scenario's planner.name, else bgo-rrt-connect)");
    command->add_option("-l,--local", options->local, "Local controller: dwa, ea-dwa or apf "
                                                      "(default: the scenario's local.preset, else ea-dwa)");
    command->add_option("-n,--runs", options->runs, "Number of runs")->capture_default_str()->check(
        CLI::Range(1, 1000000));
    command->add_option("-s,--seed", options->seed,
                        "Seed of the first run (global planner, obstacle phases, sensor noise); run i uses seed+i")
        ->capture_default_str();
    command->add_option("--global-time", options->globalTime, "Seconds of global planning per run")
        ->capture_default_str();
    command->add_option("--json", options->jsonFile, "Write every run (metrics, trajectory, obstacles) as JSON");
    command->add_option("--svg", options->svgFile, "Draw map, global path, key points, flight and obstacles");
    command->add_option("--html", options->htmlFile,
                        "Write a self-contained replay page of every run (time slider, movers, danger ranges, "
                        "sub-goal, speed / yaw rate / clearance plots)");
    command->add_option("--svg-run", options->svgRun, "Which run the SVG shows")->capture_default_str();
    command->add_option("--set", options->sets, "Controller parameter key=value (repeatable); overrides local:")
        ->take_all()
        ->expected(1);
    command->add_flag("-q,--quiet", options->quiet, "Print only the summary line");
    command->callback([options] { runSim(*options); });
}
