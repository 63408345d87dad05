// `bgonav generate FAMILY --count N --seed S --out DIR`: writes N scenario files of a family
// (ScenarioGenerator.h), each valid input for `bgonav sim`.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bgonav/harness/Commands.h"
#include "bgonav/harness/FeasibilityOracle.h"
#include "bgonav/harness/JsonOutput.h"
#include "bgonav/harness/ParallelFor.h"
#include "bgonav/harness/ScenarioGenerator.h"
#include "bgonav/world/Errors.h"

namespace
{
    struct GenerateOptions
    {
        std::string family;
        int count{10};
        long long seed{1};
        std::string outDir;
        bool label{false};
        int labelSeeds{5};
        int jobs{1};
        std::size_t maxExpansions{bgonav::harness::OracleOptions{}.maxExpansions};
    };

    nlohmann::json runLabel(std::uint64_t seed, const bgonav::harness::OracleResult &r)
    {
        nlohmann::json j = {{"seed", seed}, {"label", bgonav::harness::feasibilityName(r.feasibility)},
                            {"expansions", r.expansions}};
        if (r.feasibility == bgonav::harness::Feasibility::Solvable)
        {
            j["arrival_s"] = r.arrivalTime;
            j["longest_wait_s"] = r.longestWait;
            j["witness_clearance_m"] = r.witnessClearance;
        }
        else
            j["search_end"] = r.budgetExhausted ? "expansion budget" : "every state within the time limit";
        if (!r.rejectedWitness.empty())
            j["rejected_witness"] = r.rejectedWitness;
        return j;
    }

    // Labels every file with the oracle for run seeds 1..labelSeeds (the seeds of `bgonav sim --runs K`) and writes
    // DIR/labels.json; returns the count of solvable runs.
    int writeLabels(const GenerateOptions &options, const std::vector<std::string> &files)
    {
        using namespace bgonav::harness;
        OracleOptions oracle;
        oracle.maxExpansions = options.maxExpansions;
        const std::size_t seeds = std::size_t(options.labelSeeds);
        std::vector<OracleResult> results(files.size() * seeds);
        std::vector<SimScenario> scenarios;
        for (const std::string &file : files)
            scenarios.push_back(loadSimScenario(file));
        std::vector<bgonav::World> worlds;
        for (const SimScenario &s : scenarios)
            worlds.push_back(s.scenario.makeWorld());
        parallelFor(results.size(), options.jobs, [&](std::size_t i) {
            results[i] = findWitness(scenarios[i / seeds], worlds[i / seeds], i % seeds + 1, oracle);
        });
        nlohmann::json layouts = nlohmann::json::array();
        int solvable = 0;
        for (std::size_t f = 0; f < files.size(); ++f)
        {
            nlohmann::json runs = nlohmann::json::array();
            for (std::size_t k = 0; k < seeds; ++k)
            {
                runs.push_back(runLabel(k + 1, results[f * seeds + k]));
                solvable += results[f * seeds + k].feasibility == Feasibility::Solvable;
            }
            layouts.push_back({{"file", std::filesystem::path(files[f]).filename().string()}, {"runs", runs}});
        }
        const nlohmann::json doc = {
            {"generated_by", "bgonav generate " + options.family + " --count " + std::to_string(options.count) +
                                 " --seed " + std::to_string(options.seed) + " --label --label-seeds " +
                                 std::to_string(options.labelSeeds)},
            {"meaning", "solvable: a witness flight within the time limit, verified against the movers' true motion; "
                        "no_witness_found: the bounded search found none (not a proof that none exists)"},
            {"oracle", {{"primitive_duration_s", oracle.primitiveDuration}, {"cell_size_m", oracle.cellSize},
                        {"heading_bins", oracle.headingBins}, {"max_expansions", oracle.maxExpansions},
                        {"margin_m", oracle.margin}}},
            {"layouts", layouts}};
        bgonav::writeJsonFile((std::filesystem::path(options.outDir) / "labels.json").string(), doc);
        return solvable;
    }

    void runGenerate(const GenerateOptions &options)
    {
        const bgonav::harness::ScenarioFamily family = bgonav::harness::parseScenarioFamily(options.family);
        if (options.count < 1)
            throw bgonav::InputError("", "--count", "expected at least 1 layout, got " + std::to_string(options.count));
        if (options.seed < 0)
            throw bgonav::InputError("", "--seed", "expected a seed >= 0, got " + std::to_string(options.seed));
        const auto files = bgonav::harness::writeGeneratedScenarios(family, options.count,
                                                                    std::uint64_t(options.seed), options.outDir);
        std::cout << "wrote " << files.size() << " " << options.family << " layouts (seed " << options.seed
                  << ") to " << options.outDir << ": " << bgonav::harness::generatedFileName(family, 0) << " ... "
                  << bgonav::harness::generatedFileName(family, options.count - 1) << std::endl;
        if (!options.label)
            return;
        if (options.labelSeeds < 1)
            throw bgonav::InputError("", "--label-seeds", "expected at least 1 seed, got " + std::to_string(options.labelSeeds));
        if (options.jobs < 1)
            throw bgonav::InputError("", "--jobs", "expected at least 1 job, got " + std::to_string(options.jobs));
        const int solvable = writeLabels(options, files);
        std::cout << "labels.json: " << solvable << " of " << files.size() * std::size_t(options.labelSeeds)
                  << " layout-seeds solvable (seeds 1-" << options.labelSeeds << "), the others without a witness"
                  << std::endl;
    }
}  // namespace

void bgonav::addGenerateCommand(CLI::App &app)
{
    auto options = std::make_shared<GenerateOptions>();
    auto *command = app.add_subcommand(
        "generate", "Write N scenario files of a family (t4-like, t6-like); same seed, same files");
    command->add_option("family", options->family, "Scenario family: t4-like or t6-like")->required();
    command->add_option("-n,--count", options->count, "Number of layouts")->capture_default_str();
    command->add_option("-s,--seed", options->seed, "Generator seed (layout i depends only on family, seed, i)")
        ->capture_default_str();
    command->add_option("-o,--out", options->outDir, "Output folder (created if missing)")->required();
    command->add_flag("--label", options->label,
                      "Label each file and run seed with the feasibility oracle into DIR/labels.json");
    command->add_option("--label-seeds", options->labelSeeds, "Run seeds 1..K to label (as sim --seed 1 --runs K)")
        ->capture_default_str();
    command->add_option("--max-expansions", options->maxExpansions, "Oracle search budget per layout-seed")
        ->capture_default_str();
    command->add_option("-j,--jobs", options->jobs, "Threads for labelling")->capture_default_str();
    command->callback([options] { runGenerate(*options); });
}
