#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <ompl/tools/benchmark/Benchmark.h>

#include "bgonav/harness/PlanRunner.h"

namespace bgonav
{
    /** \brief Which part of the runs one process does: run indices r with r % count == index. */
    struct Shard
    {
        unsigned index{0};
        unsigned count{1};
    };

    /** \brief Reads "I/N" (0 <= I < N). Throws InputError("", field, ...) otherwise. */
    Shard parseShard(const std::string &text, const std::string &field = "--shard");

    /** \brief The run indices of a shard of `runs` runs, ascending. */
    std::vector<std::uint64_t> shardRuns(const Shard &shard, std::uint64_t runs);

    /** \brief One `bgonav bench` experiment. */
    struct BenchRequest
    {
        std::string scenarioFile;
        std::vector<std::string> planners;  ///< registry names; each becomes one configuration, named so in the log
        /** \brief Per planner, parameters that must exist (from `--param planner.key=value`). */
        std::map<std::string, ParamMap> params;
        std::uint64_t runs{10};  ///< runs per planner in the whole experiment (all shards together)
        double timeLimit{5.0};   ///< seconds per run
        double memoryLimit{4096.0};  ///< MB per run
        Shard shard;
        std::uint32_t seed{42};  ///< run r uses OMPL seed seed + r
        /** \brief After each solved run, OMPL's PathSimplifier::simplify loop (what simplifyMax runs) stopped after
            timeLimit seconds, recorded in Benchmark's "simplified ..." columns plus "simplification stopped". */
        bool simplify{true};
        bool recordProgress{false};
        std::string experimentName;  ///< default: the scenario file's stem
        std::string logFile;
    };

    /** \brief Checks everything that can be checked before a long run: planner names (known, not repeated),
        parameters, run count, time and memory limits, shard, seeds (seed + runs - 1 must fit in 32 bits), and that
        logFile can be written (without leaving a file behind). Throws InputError naming the option. */
    void validateBenchRequest(const BenchRequest &request);

    /** \brief What the progress display is told. */
    struct BenchProgressEvent
    {
        enum class Kind
        {
            PlannerStart,
            RunStart,
            RunEnd,
            Done
        } kind;
        std::string planner;
        std::size_t plannerIndex{0}, plannerCount{0};
        std::size_t runIndex{0}, runCount{0};  ///< run within this shard's runs of the planner
        double runTime{0.0};
        bool solved{false};
    };
    using BenchProgressFn = std::function<void(const BenchProgressEvent &)>;

    /** \brief Per planner: solved runs, median time and length of the solved runs (NaN if none). */
    struct BenchPlannerSummary
    {
        std::string planner;
        std::size_t runs{0}, solved{0};
        double medianTime{0.0}, medianLength{0.0}, medianSimplifiedLength{0.0};
        std::vector<double> times;    ///< s, of every run (as Planner Arena's time box plot)
        std::vector<double> lengths;  ///< of every solved run
    };

    /** \brief Runs the experiment with ompl::tools::Benchmark and writes OMPL's log to request.logFile.

        Seeding: run r (0-based, counted over the whole experiment) of every planner uses OMPL seed `seed + r`, with
        a freshly built planner and path simplifier (BenchPlanner), so the run does not depend on the shard, on the
        other runs or on the other planners, and equals `bgonav plan --seed (seed + r)` with the same planner and
        parameters. Each run records `seed INTEGER` and `run INTEGER`; the experiment records `base_seed`, `shard`,
        `total_runs`, `scenario`, `planning_radius` and `progress_properties`. */
    std::vector<BenchPlannerSummary> runBench(const BenchRequest &request, const BenchProgressFn &progress = {});
}  // namespace bgonav
