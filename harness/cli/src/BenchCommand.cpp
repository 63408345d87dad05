// `bgonav bench`: OMPL's Benchmark over registry planners on one scenario, written as OMPL's standard log (for
// ompl_benchmark_statistics and Planner Arena), with shards for batch array jobs and a progress bar on a terminal.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "bgonav/harness/BenchExperiment.h"
#include "bgonav/harness/BenchSetup.h"
#include "bgonav/harness/Commands.h"
#include "bgonav/harness/Progress.h"
#include "bgonav/harness/SvgPlot.h"
#include "bgonav/world/Errors.h"

namespace
{
    struct BenchOptions
    {
        std::string scenarioFile;
        std::string planners;
        long long runs{10};
        double timeLimit{5.0};
        double memoryLimit{4096.0};
        std::string logFile;
        std::string shard{"0/1"};
        long long seed{42};
        std::vector<std::string> params;
        bool noSimplify{false};
        std::string progressProperties{"off"};
        std::string name;
        std::string svgPrefix;
        bool quiet{false};
    };

    std::vector<std::string> splitList(const std::string &text)
    {
        std::vector<std::string> items;
        std::string item;
        for (char c : text + ",")
        {
            if (c == ',')
            {
                if (!item.empty())
                    items.push_back(item);
                item.clear();
            }
            else if (c != ' ')
                item += c;
        }
        return items;
    }

    /** `planner.key=value`; the planner name is everything before the first dot (registry names have none). */
    void addParam(std::map<std::string, bgonav::ParamMap> &params, const std::string &item)
    {
        const auto equals = item.find('=');
        const auto dot = item.find('.');
        if (equals == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 >= equals)
            throw bgonav::InputError("", "--param " + item,
                                     "expected planner.key=value, e.g. --param bgo-rrt-connect.range=2");
        params[item.substr(0, dot)][item.substr(dot + 1, equals - dot - 1)] = item.substr(equals + 1);
    }

    std::string format(const char *pattern, double value)
    {
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, pattern, value);
        return buffer;
    }

    /** On a terminal: one bar redrawn in place on stderr (planner, run, solved so far, elapsed, ETA). Otherwise (a
        file, a pipe, or CI set): one line per planner and none per run, so logs of batch jobs stay short. */
    class ProgressDisplay
    {
    public:
        ProgressDisplay(bool enabled)
          : enabled_(enabled), tty_(enabled && ::isatty(STDERR_FILENO) && std::getenv("CI") == nullptr)
        {
        }

        void operator()(const bgonav::BenchProgressEvent &e)
        {
            using Kind = bgonav::BenchProgressEvent::Kind;
            if (!enabled_)
                return;
            if (e.kind == Kind::PlannerStart)
            {
                if (started_ == Clock::time_point())
                    started_ = Clock::now();
                solved_ = 0;
                if (!tty_)
                    std::cerr << "bench: " << e.planner << " (" << e.plannerIndex + 1 << "/" << e.plannerCount
                              << "): " << e.runCount << " runs" << std::endl;
                return;
            }
            if (e.kind == Kind::RunEnd)
                solved_ += e.solved ? 1 : 0;
            if (e.kind == Kind::Done)
            {
                if (tty_)
                    std::cerr << "\r\033[K" << std::flush;
                return;
            }
            if (!tty_)
                return;
            // at most 10 redraws a second: fast runs (well under a millisecond) must not wait for the terminal
            const auto now = Clock::now();
            const bool last = e.kind == Kind::RunEnd && e.runIndex + 1 == e.runCount;
            if (!last && now - lastDraw_ < std::chrono::milliseconds(100))
                return;
            lastDraw_ = now;
            const std::size_t total = e.plannerCount * e.runCount;
            const std::size_t done = e.plannerIndex * e.runCount + e.runIndex + (e.kind == Kind::RunEnd ? 1 : 0);
            const double fraction = total ? double(done) / double(total) : 1.0;
            const double elapsed = std::chrono::duration<double>(Clock::now() - started_).count();
            const double eta = done > 0 ? elapsed * double(total - done) / double(done) : NAN;
            const int width = 24, filled = int(std::lround(fraction * width));
            std::string bar(std::size_t(filled), '#');
            bar += std::string(std::size_t(width - filled), '.');
            const std::size_t runsDone = e.runIndex + (e.kind == Kind::RunEnd ? 1 : 0);
            std::cerr << "\r\033[K[" << bar << "] " << format("%3.0f", 100.0 * fraction) << "%  " << e.planner << " ("
                      << e.plannerIndex + 1 << "/" << e.plannerCount << ") run " << runsDone << "/" << e.runCount
                      << ", " << solved_ << " solved  " << bgonav::Progress::clock(elapsed) << " elapsed, ETA " << bgonav::Progress::clock(eta)
                      << std::flush;
        }

    private:
        using Clock = std::chrono::steady_clock;
        bool enabled_;
        bool tty_;
        Clock::time_point started_{};
        Clock::time_point lastDraw_{};
        std::size_t solved_{0};
    };

    /** PREFIX_time.svg, PREFIX_length.svg, PREFIX_solved.svg: the summary's figures as Planner Arena plots them. */
    void writePlots(const std::string &prefix, const bgonav::BenchRequest &request,
                    const std::vector<bgonav::BenchPlannerSummary> &summaries)
    {
        const std::string name = request.experimentName.empty()
                                     ? std::filesystem::path(request.scenarioFile).stem().string()
                                     : request.experimentName;
        bgonav::SvgPlot time("time per run, " + name, "time (s)"), length("solution length of solved runs, " + name,
                                                                           "length (m)");
        bgonav::SvgPlot solved("solved runs, " + name, "solved (%)");
        solved.setYRange(0.0, 100.0);
        for (const auto &s : summaries)
        {
            time.addBox(s.planner, s.times);
            length.addBox(s.planner, s.lengths);
            solved.addBar(s.planner, s.runs ? 100.0 * double(s.solved) / double(s.runs) : 0.0,
                          std::to_string(s.solved) + "/" + std::to_string(s.runs));
        }
        time.write(prefix + "_time.svg");
        length.write(prefix + "_length.svg");
        solved.write(prefix + "_solved.svg");
    }

    void runBenchCommand(const BenchOptions &options)
    {
        bgonav::BenchRequest request;
        request.scenarioFile = options.scenarioFile;
        request.planners = splitList(options.planners);
        for (const auto &item : options.params)
            addParam(request.params, item);
        if (options.runs < 1)
            throw bgonav::InputError("", "--runs", "must be at least 1");
        request.runs = std::uint64_t(options.runs);
        request.timeLimit = options.timeLimit;
        request.memoryLimit = options.memoryLimit;
        request.shard = bgonav::parseShard(options.shard);
        bgonav::requireSeedRange(options.seed, options.runs, "--seed");
        request.seed = std::uint32_t(options.seed);
        request.simplify = !options.noSimplify;
        request.recordProgress = options.progressProperties == "on";
        request.experimentName = options.name;
        request.logFile = options.logFile;

        ProgressDisplay display(!options.quiet);
        const auto summaries = bgonav::runBench(request, std::ref(display));

        const auto runs = bgonav::shardRuns(request.shard, request.runs);
        std::cout << "bench " << request.scenarioFile << ": " << runs.size() << " of " << request.runs
                  << " runs per planner (shard " << request.shard.index << "/" << request.shard.count << ", seeds "
                  << request.seed + runs.front() << ".." << request.seed + runs.back() << "), log " << request.logFile
                  << std::endl;
        for (const auto &s : summaries)
        {
            std::cout << "  " << s.planner << ": " << s.solved << "/" << s.runs << " solved";
            if (s.solved > 0)
            {
                std::cout << ", median time " << format("%.3f", s.medianTime * 1000.0) << " ms, length "
                          << format("%.1f", s.medianLength);
                if (request.simplify)
                    std::cout << " (simplified " << format("%.1f", s.medianSimplifiedLength) << ")";
            }
            std::cout << std::endl;
        }
        if (!options.svgPrefix.empty())
            writePlots(options.svgPrefix, request, summaries);
    }
}  // namespace

void bgonav::addBenchCommand(CLI::App &app)
{
    auto options = std::make_shared<BenchOptions>();
    auto *command = app.add_subcommand(
        "bench",
        "Benchmark planners on a scenario with OMPL's Benchmark and write its log "
        "(ompl_benchmark_statistics LOG -d DB makes the Planner Arena database)");
    command->add_option("scenario", options->scenarioFile, "Scenario YAML file")->required();
    command->add_option("-p,--planners", options->planners,
                        "Comma-separated planners, e.g. bgo-rrt-connect,rrt-connect,astar (see bgonav plan --help)")
        ->required();
    command->add_option("-n,--runs", options->runs, "Runs per planner in the whole experiment (all shards)")
        ->capture_default_str();
    command->add_option("-t,--time-limit", options->timeLimit, "Seconds per run")->capture_default_str();
    command->add_option("--memory-limit", options->memoryLimit, "MB per run (OMPL's termination condition)")
        ->capture_default_str();
    command->add_option("--log", options->logFile, "OMPL benchmark log to write")->required();
    command->add_option("--shard", options->shard,
                        "I/N: do only the runs r with r % N == I (a batch array job's part); logs merge with "
                        "ompl_benchmark_statistics a.log b.log -d all.db")
        ->capture_default_str();
    command->add_option("-s,--seed", options->seed,
                        "Run r of every planner uses OMPL seed seed+r (same as bgonav plan --seed seed+r)")
        ->capture_default_str();
    command->add_option("--param", options->params,
                        "planner.key=value (repeatable), e.g. bgo-rrt-connect.range=2; overrides the scenario's "
                        "planner: block, which applies to every listed planner that has the key")
        ->take_all()
        ->expected(1)
        ->allow_extra_args(false);
    command->add_flag("--no-simplify", options->noSimplify, "Skip the path simplification after each solved run (OMPL's simplifyMax loop, stopped after the time limit)");
    command->add_option("--progress-properties", options->progressProperties,
                        "off: no planner records progress properties (no collector thread, fair times); on: record "
                        "them, every planner then pays the same collector-thread cost")
        ->capture_default_str()
        ->check(CLI::IsMember({"off", "on"}));
    command->add_option("--name", options->name, "Experiment name in the log (default: the scenario file's stem)");
    command->add_option("--svg", options->svgPrefix,
                        "Also draw PREFIX_time.svg, PREFIX_length.svg (box plots per planner) and PREFIX_solved.svg");
    command->add_flag("-q,--quiet", options->quiet, "No progress display on stderr");
    command->callback([options] { runBenchCommand(*options); });
}
