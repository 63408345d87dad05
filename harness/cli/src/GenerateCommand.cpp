// `bgonav generate FAMILY --count N --seed S --out DIR`: writes N scenario files of a family
// (ScenarioGenerator.h), each valid input for `bgonav sim`.
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "bgonav/harness/Commands.h"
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
    };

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
    command->callback([options] { runGenerate(*options); });
}
