// Placeholder written by the "cli" helper so that the tool links and its shape is fixed; the owner of
// `bgonav bench` replaces this file with the real command.
#include <iostream>

#include <CLI/CLI.hpp>

#include "bgonav/harness/Commands.h"

void bgonav::addBenchCommand(CLI::App &app)
{
    auto *command = app.add_subcommand("bench", "Benchmark planners and controllers (not yet available)");
    command->allow_extras();
    command->callback([] {
        std::cerr << "bgonav: error: 'bench' is not yet available in this build\n";
        throw CLI::RuntimeError(2);
    });
}
