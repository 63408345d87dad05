// Placeholder written by the "cli" helper so that the tool links and its shape is fixed; the owner of
// `bgonav reproduce` replaces this file with the real command.
#include <iostream>

#include <CLI/CLI.hpp>

#include "bgonav/harness/Commands.h"

void bgonav::addReproduceCommand(CLI::App &app)
{
    auto *command = app.add_subcommand("reproduce", "Re-run the thesis experiments T1-T6 (not yet available)");
    command->allow_extras();
    command->callback([] {
        std::cerr << "bgonav: error: 'reproduce' is not yet available in this build\n";
        throw CLI::RuntimeError(2);
    });
}
