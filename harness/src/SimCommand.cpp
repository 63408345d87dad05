// Placeholder written by the "cli" helper so that the tool links and its shape is fixed; the owner of
// `bgonav sim` replaces this file with the real command.
#include <iostream>

#include <CLI/CLI.hpp>

#include "bgonav/harness/Commands.h"

void bgonav::addSimCommand(CLI::App &app)
{
    auto *command = app.add_subcommand("sim", "Simulate a global plan flown by a local controller (not yet available)");
    command->allow_extras();
    command->callback([] {
        std::cerr << "bgonav: error: 'sim' is not yet available in this build\n";
        throw CLI::RuntimeError(2);
    });
}
