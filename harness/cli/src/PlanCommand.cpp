// `bgonav plan`: global planning runs on a scenario, with a summary line per run, JSON and SVG output.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bgonav/harness/BenchSetup.h"
#include "bgonav/harness/Commands.h"
#include "bgonav/harness/JsonOutput.h"
#include "bgonav/harness/OutputFile.h"
#include "bgonav/harness/PlanRunner.h"
#include "bgonav/harness/ReplayHtml.h"
#include "bgonav/harness/SvgWriter.h"
#include "bgonav/world/Errors.h"
#include "bgonav/world/Scenario.h"

namespace
{
    struct PlanOptions
    {
        std::string scenarioFile;
        std::string planner;
        int runs{1};
        long long seed{42};
        double timeLimit{5.0};
        std::string jsonFile;
        std::string svgFile;
        std::string htmlFile;
        int svgRun{0};
        std::vector<std::string> params;
        bool quiet{false};
    };

    std::string format(const char *pattern, double value)
    {
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, pattern, value);
        return buffer;
    }

    /** "5 s", "0.5 s", "250 ms": the time limit as the user typed it, roughly. */
    std::string describeSeconds(double seconds)
    {
        return seconds >= 1.0 ? format("%g s", seconds) : format("%g ms", seconds * 1000.0);
    }

    std::string runLine(std::size_t index, const bgonav::PlanResult &r)
    {
        std::string line = "run " + std::to_string(index) + " seed " + std::to_string(r.seed) + ": ";
        if (r.solved)
        {
            line += "solved in " + format("%.3f", r.solveTime * 1000.0) + " ms, length " + format("%.1f", r.length) +
                    " m, " + std::to_string(r.vertices) + " vertices, turn " + format("%.1f", r.turnDegrees) + " deg";
            if (!r.pathValid)
                line += " (WARNING: the path fails the exact collision check)";
        }
        else
            line += "no path (" + r.statusText + ") after " + format("%.3f", r.solveTime * 1000.0) + " ms, " +
                    std::to_string(r.vertices) + " vertices";
        return line;
    }

    void writeSvg(const std::string &file, const bgonav::Scenario &scenario, const bgonav::PlanRequest &request,
                  const bgonav::PlanResult &shown, std::size_t shownIndex)
    {
        bgonav::SvgWriter svg(scenario.bounds);
        bgonav::drawScenario(svg, scenario);
        std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> startTree, goalTree;
        for (const auto &edge : shown.tree)
            (edge.tag == 2 ? goalTree : startTree).emplace_back(edge.from, edge.to);
        svg.addSegments(startTree, {"#6baed6", 0.7});
        svg.addSegments(goalTree, {"#fd8d3c", 0.7});
        svg.addPolyline(shown.path, {"#08306b", 2.5});
        drawStartGoal(svg, request.start.value_or(scenario.start), request.goal.value_or(scenario.goal));
        svg.addCaption(request.planner + " on " + bgonav::scenarioCaptionName(scenario.file) + ", run " +
                       std::to_string(shownIndex) + " (seed " + std::to_string(shown.seed) + ")");
        svg.addCaption(shown.solved ? "length " + format("%.1f", shown.length) + " m, " +
                                          std::to_string(shown.vertices) + " vertices, turn " +
                                          format("%.1f", shown.turnDegrees) + " deg"
                                    : "no path: " + shown.statusText);
        svg.write(file);
    }

    // Trees take most of a page's size: only the first runs keep theirs.
    constexpr int kHtmlTreeRuns = 10;

    void writeHtml(const std::string &file, const bgonav::Scenario &scenario, const bgonav::PlanRequest &request,
                   const std::vector<bgonav::PlanResult> &results)
    {
        bgonav::harness::ReplayPage page(scenario, request.planner);
        for (std::size_t i = 0; i < results.size(); ++i)
        {
            const std::string note = int(i) < kHtmlTreeRuns
                                         ? request.planner + " exports no graph edges in its PlannerData"
                                         : "only the first " + std::to_string(kHtmlTreeRuns) + " runs keep their tree";
            page.addPlanRun(results[i], "run " + std::to_string(i) + ", seed " + std::to_string(results[i].seed), note);
        }
        page.write(file);
    }

    void runPlan(const PlanOptions &options)
    {
        const bgonav::Scenario scenario = bgonav::loadScenario(options.scenarioFile);
        const bgonav::PlannerSettings settings = bgonav::readPlannerSettings(options.scenarioFile);

        bgonav::PlanRequest request;
        request.planner = !options.planner.empty() ? options.planner : settings.name.value_or("bgo-rrt-connect");
        request.defaults = settings.params;
        request.defaultsSource = options.scenarioFile;
        request.params = bgonav::parseParamAssignments(options.params, "--param");
        request.timeLimit = options.timeLimit;
        bgonav::requireTimeLimit(request.timeLimit, "--time-limit");
        bgonav::requireSeedRange(options.seed, options.runs, "--seed");
        if (!options.svgFile.empty() && (options.svgRun < 0 || options.svgRun >= options.runs))
            throw bgonav::InputError("", "--svg-run", "must name one of the runs, 0 to " +
                                                          std::to_string(options.runs - 1));

        bgonav::checkOutputs(scenario.inputFiles(), {{options.jsonFile, "--json"}, {options.svgFile, "--svg"}, {options.htmlFile, "--html"}});

        const bgonav::PlanRunner runner(scenario);
        std::vector<bgonav::PlanResult> results;
        for (int i = 0; i < options.runs; ++i)
        {
            const bool svgTree = !options.svgFile.empty() && i == options.svgRun;
            const bool htmlTree = !options.htmlFile.empty() && i < kHtmlTreeRuns;
            request.keepTree = svgTree || htmlTree;
            results.push_back(runner.run(request, std::uint32_t(options.seed + i)));
            if (!options.quiet)
                std::cout << runLine(std::size_t(i), results.back()) << std::endl;
            if (!request.keepTree)
                results.back().tree.clear();
        }

        const bgonav::PlanSummary summary = bgonav::summarize(results);
        std::cout << request.planner << " on " << scenario.file << ": " << summary.solved << "/" << summary.runs
                  << " solved";
        if (summary.solved > 0)
            std::cout << "; median time " << format("%.3f", summary.medianTime * 1000.0) << " ms, length "
                      << format("%.1f", summary.medianLength) << " m, " << format("%.0f", summary.medianVertices)
                      << " vertices, turn " << format("%.1f", summary.medianTurnDegrees) << " deg";
        std::cout << std::endl;

        // Outputs only for a run that succeeded: a failed one leaves existing files as they were.
        if (summary.solved > 0 && !options.jsonFile.empty())
            bgonav::writeJsonFile(options.jsonFile, bgonav::planReportJson(scenario, request, results));
        if (summary.solved > 0 && !options.svgFile.empty())
            writeSvg(options.svgFile, scenario, request, results[std::size_t(options.svgRun)],
                     std::size_t(options.svgRun));
        if (summary.solved > 0 && !options.htmlFile.empty())
            writeHtml(options.htmlFile, scenario, request, results);

        if (summary.solved == 0)
        {
            bool allTimedOut = true;
            for (const auto &r : results)
                allTimedOut = allTimedOut && (r.status == ompl::base::PlannerStatus::TIMEOUT ||
                                              r.status == ompl::base::PlannerStatus::APPROXIMATE_SOLUTION);
            std::cerr << "bgonav: error: " << scenario.file << ": no path found"
                      << (allTimedOut ? " within the time limit of " + describeSeconds(options.timeLimit)
                                      : " (planner status: " + results.front().statusText + ")")
                      << (options.runs > 1 ? " in any of " + std::to_string(options.runs) + " runs" : std::string())
                      << std::endl;
            throw CLI::RuntimeError(1);
        }
    }
}  // namespace

void bgonav::addPlanCommand(CLI::App &app)
{
    auto options = std::make_shared<PlanOptions>();
    auto *command = app.add_subcommand("plan", "Plan a global path on a scenario, optionally several runs");
    command->add_option("scenario", options->scenarioFile, "Scenario YAML file (see maps/README.md)")->required();
    command->add_option("-p,--planner", options->planner,
                        "Planner: bgo-rrt, bgo-rrt-connect, rrt, rrt-connect, rrt-star, prm, ... "
                        "(default: the scenario's planner.name, else bgo-rrt-connect)");
    command->add_option("-n,--runs", options->runs, "Number of runs")->capture_default_str()->check(
        CLI::Range(1, 1000000));
    command->add_option("-s,--seed", options->seed, "OMPL seed of the first run; run i uses seed+i")
        ->capture_default_str();
    command->add_option("-t,--time-limit", options->timeLimit, "Seconds of planning per run")
        ->capture_default_str();
    command->add_option("--json", options->jsonFile, "Write every run (path, status, figures) as JSON");
    command->add_option("--svg", options->svgFile, "Draw the map, the planner's tree and the path as SVG");
    command->add_option("--html", options->htmlFile,
                        "Write a self-contained HTML page of every run: map, path, the trees of the first runs");
    command->add_option("--svg-run", options->svgRun, "Which run the SVG shows")->capture_default_str();
    command->add_option("--param", options->params,
                        "Planner parameter key=value (repeatable); overrides the scenario's planner: block")
        ->take_all()
        ->expected(1)
        ->allow_extra_args(false);  // one key=value per --param, so a scenario after it stays positional
    command->add_flag("-q,--quiet", options->quiet, "Print only the summary line");
    command->callback([options] { runPlan(*options); });
}
