#include "bgonav/harness/BenchExperiment.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <set>
#include <sstream>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathSimplifier.h>

#include "bgonav/harness/BenchPlanner.h"
#include "bgonav/harness/BenchSetup.h"
#include "bgonav/harness/OutputFile.h"
#include "bgonav/ompl_plugins/PlannerRegistry.h"
#include "bgonav/world/Errors.h"
#include "bgonav/world/Scenario.h"
#include "RunStatistics.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

namespace
{
    bool readUnsigned(const std::string &text, unsigned &value)
    {
        if (text.empty() || text.size() > 9 || !std::all_of(text.begin(), text.end(), ::isdigit))
            return false;
        value = unsigned(std::stoul(text));
        return true;
    }

    double numberAt(const ot::Benchmark::RunProperties &run, const std::string &key)
    {
        const auto it = run.find(key);
        if (it == run.end() || it->second.empty())
            return std::numeric_limits<double>::quiet_NaN();
        try
        {
            return std::stod(it->second);
        }
        catch (const std::exception &)
        {
            return std::numeric_limits<double>::quiet_NaN();
        }
    }

    std::string text(double value)
    {
        std::ostringstream out;
        out.precision(std::numeric_limits<double>::max_digits10);
        out << value;
        return out.str();
    }

    /** What Benchmark records with req.simplify (same column names, so Planner Arena shows them as usual), but with
        OMPL's full simplification loop stopped after `limit` seconds instead of simplifyMax's unbounded one. */
    void simplifyAndRecord(og::SimpleSetup &setup, double limit, ot::Benchmark::RunProperties &run)
    {
        og::PathGeometric &path = setup.getSolutionPath();
        const auto start = std::chrono::steady_clock::now();
        setup.getPathSimplifier()->simplify(path, ob::timedPlannerTerminationCondition(limit));
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        run["simplification time REAL"] = text(seconds);
        run["simplification stopped BOOLEAN"] = seconds >= limit ? "1" : "0";
        run["simplified solution length REAL"] = text(path.length());
        run["simplified solution smoothness REAL"] = text(path.smoothness());
        run["simplified solution clearance REAL"] = text(path.clearance());
        run["simplified solution segments INTEGER"] = std::to_string(path.getStateCount() - 1);
        run["simplified correct solution BOOLEAN"] = path.check() ? "1" : "0";
        const auto &space = setup.getStateSpace();
        const unsigned factor = space->getValidSegmentCountFactor();
        space->setValidSegmentCountFactor(factor * 4);
        run["simplified correct solution strict BOOLEAN"] = path.check() ? "1" : "0";
        space->setValidSegmentCountFactor(factor);
    }

    std::string stemOf(const std::string &file)
    {
        return std::filesystem::path(file).stem().string();
    }
}  // namespace

bgonav::Shard bgonav::parseShard(const std::string &text, const std::string &field)
{
    const auto slash = text.find('/');
    Shard shard;
    if (slash == std::string::npos || !readUnsigned(text.substr(0, slash), shard.index) ||
        !readUnsigned(text.substr(slash + 1), shard.count))
        throw InputError("", field, "expected I/N with 0 <= I < N, e.g. 0/4; got '" + text + "'");
    if (shard.count == 0 || shard.index >= shard.count)
        throw InputError("", field, "expected I/N with 0 <= I < N, e.g. 0/4; got '" + text + "'");
    return shard;
}

std::vector<std::uint64_t> bgonav::shardRuns(const Shard &shard, std::uint64_t runs)
{
    std::vector<std::uint64_t> indices;
    for (std::uint64_t r = shard.index; r < runs; r += shard.count)
        indices.push_back(r);
    return indices;
}

void bgonav::validateBenchRequest(const BenchRequest &request)
{
    if (request.planners.empty())
        throw InputError("", "--planners", "expected a comma-separated list of planners, e.g. bgo-rrt-connect,rrt-connect");
    const std::vector<std::string> known = plannerNames();
    std::set<std::string> seen;
    for (const auto &name : request.planners)
    {
        if (std::find(known.begin(), known.end(), name) == known.end())
            throw InputError("", "--planners", "unknown planner '" + name + "'" + didYouMean(name, known) +
                                                   "; expected one of: " + joinNames(known));
        if (!seen.insert(name).second)
            throw InputError("", "--planners", "planner '" + name + "' is listed twice");
    }
    for (const auto &[planner, params] : request.params)
        if (!seen.count(planner))
            throw InputError("", "--param " + planner + "." + (params.empty() ? "" : params.begin()->first),
                             "planner '" + planner + "' is not in --planners");
    if (request.runs == 0)
        throw InputError("", "--runs", "must be at least 1");
    requireTimeLimit(request.timeLimit, "--time-limit");
    if (!(request.memoryLimit > 0.0) || !std::isfinite(request.memoryLimit))
        throw InputError("", "--memory-limit", "must be a positive number of MB");
    if (request.shard.count == 0 || request.shard.index >= request.shard.count)
        throw InputError("", "--shard", "expected I/N with 0 <= I < N");
    if (request.shard.index >= request.runs)
        throw InputError("", "--shard",
                         "shard " + std::to_string(request.shard.index) + "/" + std::to_string(request.shard.count) +
                             " gets none of the " + std::to_string(request.runs) + " runs");
    if (request.seed == 0 || std::uint64_t(request.seed) + request.runs - 1 > 0xffffffffULL)
        throw InputError("", "--seed", "must be at least 1 and seed + runs - 1 at most 4294967295");
    requireWritableOutput(request.logFile, "--log");
}

std::vector<bgonav::BenchPlannerSummary> bgonav::runBench(const BenchRequest &request, const BenchProgressFn &progress)
{
    validateBenchRequest(request);
    reseedOmpl(request.seed);  // only for the log's "is the random seed" line; every run reseeds

    const Scenario scenario = loadScenario(request.scenarioFile);
    checkOutputs(scenario.inputFiles(), {{request.logFile, "--log"}});
    const PlannerSettings settings = readPlannerSettings(request.scenarioFile);
    auto world = std::make_shared<const World>(scenario.makeWorld());
    const auto setup = makeScenarioSetup(scenario, world, scenario.planningRadius(), scenario.start, scenario.goal);
    const ob::SpaceInformationPtr &si = setup->getSpaceInformation();

    std::vector<std::shared_ptr<BenchPlanner>> planners;
    for (const auto &name : request.planners)
    {
        const auto it = request.params.find(name);
        planners.push_back(std::make_shared<BenchPlanner>(si, name, settings.params, request.scenarioFile,
                                                          it == request.params.end() ? ParamMap() : it->second,
                                                          request.recordProgress));
    }
    setup->setPlanner(planners.front());  // else SimpleSetup::setup() would build a default planner

    const std::vector<std::uint64_t> runs = shardRuns(request.shard, request.runs);
    ot::Benchmark benchmark(*setup, request.experimentName.empty() ? stemOf(request.scenarioFile)
                                                                   : request.experimentName);
    benchmark.addExperimentParameter("scenario", "TEXT", request.scenarioFile);
    benchmark.addExperimentParameter("planning_radius", "REAL", std::to_string(scenario.planningRadius()));
    benchmark.addExperimentParameter("base_seed", "INTEGER", std::to_string(request.seed));
    benchmark.addExperimentParameter("total_runs", "INTEGER", std::to_string(request.runs));
    benchmark.addExperimentParameter("shard", "TEXT",
                                     std::to_string(request.shard.index) + "/" + std::to_string(request.shard.count));
    benchmark.addExperimentParameter("progress_properties", "BOOLEAN", request.recordProgress ? "1" : "0");
    for (const auto &planner : planners)
        benchmark.addPlanner(planner);

    std::size_t plannerIndex = 0;
    std::string failure;  // Benchmark swallows exceptions from events; they end the command afterwards
    BenchProgressEvent event;
    event.plannerCount = planners.size();
    event.runCount = runs.size();

    benchmark.setPlannerSwitchEvent([&](const ob::PlannerPtr &planner) {
        for (std::size_t i = 0; i < planners.size(); ++i)
            if (planners[i] == planner)
                plannerIndex = i;
        event.kind = BenchProgressEvent::Kind::PlannerStart;
        event.planner = planner->getName();
        event.plannerIndex = plannerIndex;
        event.runIndex = 0;
        if (progress)
            progress(event);
    });
    benchmark.setPreRunEvent([&](const ob::PlannerPtr &planner) {
        const std::size_t local = benchmark.getStatus().activeRun;
        const std::uint64_t r = runs.at(local);
        try
        {
            // SimpleSetup builds its simplifier once (OMPL 1.5.2: in setStartAndGoalStates, before any planner
            // exists); a fresh one per run, created in that same order, keeps the simplified path a function of the
            // run's seed too, and the run identical to `bgonav plan` with that seed.
            static_cast<BenchPlanner &>(*planner).prepareRun(std::uint32_t(request.seed + r), r, [&] {
                setup->getPathSimplifier() =
                    std::make_shared<og::PathSimplifier>(si, setup->getProblemDefinition()->getGoal());
            });
        }
        catch (const std::exception &e)
        {
            if (failure.empty())
                failure = planner->getName() + ", run " + std::to_string(r) + ": " + e.what();
        }
        event.kind = BenchProgressEvent::Kind::RunStart;
        event.runIndex = local;
        if (progress)
            progress(event);
    });
    benchmark.setPostRunEvent([&](const ob::PlannerPtr &, ot::Benchmark::RunProperties &run) {
        const std::size_t local = benchmark.getStatus().activeRun;
        const std::uint64_t r = runs.at(local);
        run["seed INTEGER"] = std::to_string(request.seed + r);
        run["run INTEGER"] = std::to_string(r);
        if (request.simplify && setup->haveSolutionPath())
            simplifyAndRecord(*setup, request.timeLimit, run);
        event.kind = BenchProgressEvent::Kind::RunEnd;
        event.runIndex = local;
        event.runTime = numberAt(run, "time REAL");
        event.solved = run.count("solved BOOLEAN") && run.at("solved BOOLEAN") == "1";
        if (progress)
            progress(event);
    });

    // Benchmark's own simplification is simplifyMax, which can fail to return on B-spline paths of the BGO
    // planners; the post-run event simplifies instead, bounded in time.
    ot::Benchmark::Request benchRequest(request.timeLimit, request.memoryLimit, unsigned(runs.size()),
                                        0.05 /* s between progress samples */, false /* displayProgress */,
                                        false /* saveConsoleOutput */, false /* simplify */);
    benchmark.benchmark(benchRequest);
    if (!failure.empty())
        throw std::runtime_error("bench: " + failure);

    {
        std::ostringstream log;
        if (!benchmark.saveResultsToStream(log))
            throw InputError(request.logFile, "--log", "writing the benchmark log failed");
        writeOutputFile(request.logFile, log.str(), "--log");
    }

    event.kind = BenchProgressEvent::Kind::Done;
    if (progress)
        progress(event);

    std::vector<BenchPlannerSummary> summaries;
    for (const auto &experiment : benchmark.getRecordedExperimentData().planners)
    {
        BenchPlannerSummary summary;
        summary.planner = experiment.name;
        summary.runs = experiment.runs.size();
        std::vector<double> times, lengths, simplified;
        for (const auto &run : experiment.runs)
        {
            summary.times.push_back(numberAt(run, "time REAL"));
            if (!(run.count("solved BOOLEAN") && run.at("solved BOOLEAN") == "1"))
                continue;
            ++summary.solved;
            times.push_back(numberAt(run, "time REAL"));
            lengths.push_back(numberAt(run, "solution length REAL"));
            if (request.simplify)
                simplified.push_back(numberAt(run, "simplified solution length REAL"));
        }
        summary.medianTime = detail::medianOrNaN(times);
        summary.medianLength = detail::medianOrNaN(lengths);
        summary.medianSimplifiedLength = detail::medianOrNaN(simplified);
        summary.lengths = lengths;
        summaries.push_back(summary);
    }
    return summaries;
}
