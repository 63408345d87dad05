#pragma once

namespace CLI
{
    class App;
}

namespace bgonav
{
    /** \brief The subcommands of the `bgonav` tool. Each function adds one subcommand (with its options and
        callback) to the top-level app; bgonav_main.cpp calls all of them.

        How a command's callback ends, and what the tool then does:
        - returns normally: exit code 0;
        - throws bgonav::InputError or another std::exception: the tool prints `bgonav: error: <what>` (one
          line) to stderr and exits with 1;
        - throws CLI::RuntimeError(code) after printing its own diagnosis: the tool exits with `code` silently
          (e.g. `plan` uses 1 when no run found a path);
        - a CLI usage error (unknown option, missing argument): one line to stderr, exit code 2. */

    /** \brief `bgonav plan SCENARIO --planner NAME ...`: global planning runs, JSON and SVG output
        (harness/cli/src/PlanCommand.cpp). */
    void addPlanCommand(CLI::App &app);

    /** \brief `bgonav sim SCENARIO ...`: global plan plus local controller in closed loop
        (harness/cli/src/SimCommand.cpp, owned by the simulation side). */
    void addSimCommand(CLI::App &app);

    /** \brief `bgonav bench ...`: benchmark tables over several planners/controllers
        (harness/cli/src/BenchCommand.cpp). */
    void addBenchCommand(CLI::App &app);

    /** \brief `bgonav reproduce ...`: re-runs the thesis experiments T1-T6 (harness/cli/src/ReproduceCommand.cpp). */
    void addReproduceCommand(CLI::App &app);

    /** \brief `bgonav generate FAMILY --count N --seed S --out DIR`: scenario files of a generated family
        (harness/cli/src/GenerateCommand.cpp). */
    void addGenerateCommand(CLI::App &app);

    /** \brief `bgonav oracle SCENARIO --seed S --runs N`: the feasibility oracle on one scenario
        (harness/cli/src/OracleCommand.cpp). */
    void addOracleCommand(CLI::App &app);
}  // namespace bgonav
