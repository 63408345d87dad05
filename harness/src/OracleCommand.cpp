// `bgonav oracle SCENARIO --seed S --runs N`: the feasibility oracle (FeasibilityOracle.h) on one scenario file,
// one line per run seed, optionally the witness flights as JSON.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bgonav/harness/Commands.h"
#include "bgonav/harness/FeasibilityOracle.h"
#include "bgonav/harness/JsonOutput.h"
#include "bgonav/world/Errors.h"

namespace
{
    struct OracleCommandOptions
    {
        std::string scenarioFile;
        long long seed{1};
        int runs{1};
        std::string jsonFile;
        bgonav::harness::OracleOptions oracle;
    };

    std::string fmt(const char *pattern, double value)
    {
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, pattern, value);
        return buffer;
    }

    nlohmann::json witnessJson(const bgonav::harness::OracleResult &r)
    {
        nlohmann::json flight = nlohmann::json::array();
        for (const auto &s : r.witness)
            flight.push_back({s.t, s.x, s.y, s.heading, s.v, s.w});
        return flight;
    }

    void runOracle(const OracleCommandOptions &options)
    {
        using namespace bgonav::harness;
        if (options.seed < 1 || options.seed + options.runs - 1 > 0xffffffffLL)
            throw bgonav::InputError("", "--seed", "must be between 1 and 4294967295 for every run");
        if (options.oracle.maxExpansions < 1)
            throw bgonav::InputError("", "--max-expansions", "expected at least 1");
        const SimScenario scenario = loadSimScenario(options.scenarioFile);
        const bgonav::World world = scenario.scenario.makeWorld();
        nlohmann::json runs = nlohmann::json::array();
        int solvable = 0;
        for (int i = 0; i < options.runs; ++i)
        {
            const std::uint64_t seed = std::uint64_t(options.seed + i);
            const auto begin = std::chrono::steady_clock::now();
            const OracleResult r = findWitness(scenario, world, seed, options.oracle);
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
            solvable += r.feasibility == Feasibility::Solvable;
            std::string line = "seed " + std::to_string(seed) + ": " + feasibilityName(r.feasibility) + ", " +
                               std::to_string(r.expansions) + " expansions, " + fmt("%.0f", ms) + " ms";
            if (r.feasibility == Feasibility::Solvable)
                line += ", arrival " + fmt("%.1f", r.arrivalTime) + " s, longest wait " + fmt("%.1f", r.longestWait) +
                        " s, witness clearance " + fmt("%.3f", r.witnessClearance) + " m";
            else
                line += r.budgetExhausted ? " (expansion budget reached)" : " (every state within the time limit expanded)";
            if (!r.rejectedWitness.empty())
                line += "; a witness was refused: " + r.rejectedWitness;
            std::cout << line << std::endl;
            runs.push_back({{"seed", seed}, {"label", feasibilityName(r.feasibility)}, {"expansions", r.expansions},
                            {"arrival_s", r.arrivalTime}, {"longest_wait_s", r.longestWait},
                            {"witness", witnessJson(r)}});
        }
        std::cout << options.scenarioFile << ": " << solvable << "/" << options.runs << " seeds solvable within "
                  << fmt("%.0f", oracleTimeLimit(scenario)) << " s" << std::endl;
        if (!options.jsonFile.empty())
            bgonav::writeJsonFile(options.jsonFile, {{"scenario", options.scenarioFile}, {"runs", runs}});
    }
}  // namespace

void bgonav::addOracleCommand(CLI::App &app)
{
    auto options = std::make_shared<OracleCommandOptions>();
    auto *command = app.add_subcommand(
        "oracle", "Label a scenario and run seeds solvable (with a verified witness flight) or no_witness_found");
    command->add_option("scenario", options->scenarioFile, "Scenario YAML file")->required();
    command->add_option("-s,--seed", options->seed, "Seed of the first run (the movers' phases, as sim --seed)")
        ->capture_default_str();
    command->add_option("-n,--runs", options->runs, "Number of run seeds")->capture_default_str()->check(
        CLI::Range(1, 1000000));
    command->add_option("--max-expansions", options->oracle.maxExpansions, "Search budget per seed")
        ->capture_default_str();
    command->add_option("--weight", options->oracle.heuristicWeight, "Heuristic weight of the search")
        ->capture_default_str();
    command->add_option("--json", options->jsonFile, "Write labels and witness flights as JSON");
    command->callback([options] { runOracle(*options); });
}
