// bgonav: the command-line front end of bgo-nav. Every failure ends in one line on stderr and a non-zero exit
// code: 1 for bad input or a failed run, 2 for a usage error; never a crash.
#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <ompl/util/Console.h>

#include "bgonav/harness/Commands.h"
#include "bgonav/world/Errors.h"

namespace
{
    std::string oneLine(std::string text)
    {
        for (char &c : text)
            if (c == '\n' || c == '\r')
                c = ' ';
        while (!text.empty() && text.back() == ' ')
            text.pop_back();
        return text;
    }
}  // namespace

int main(int argc, char **argv)
{
    CLI::App app{"bgo-nav: UAV path planning with BGO-RRT / BGO-RRT-Connect and EA-DWA", "bgonav"};
    app.require_subcommand(1);
    app.set_version_flag("--version", "bgonav 0.1.0");
    std::string omplLog = "warn";
    app.add_option("--ompl-log", omplLog, "OMPL console messages: none, error, warn, info, debug")
        ->capture_default_str()
        ->check(CLI::IsMember({"none", "error", "warn", "info", "debug"}));
    app.parse_complete_callback([&omplLog] {
        using namespace ompl::msg;
        const LogLevel level = omplLog == "none"    ? LOG_NONE
                               : omplLog == "error" ? LOG_ERROR
                               : omplLog == "info"  ? LOG_INFO
                               : omplLog == "debug" ? LOG_DEBUG
                                                    : LOG_WARN;
        setLogLevel(level);
    });

    bgonav::addPlanCommand(app);
    bgonav::addSimCommand(app);
    bgonav::addBenchCommand(app);
    bgonav::addReproduceCommand(app);
    bgonav::addGenerateCommand(app);
    bgonav::addOracleCommand(app);

    try
    {
        app.parse(argc, argv);
    }
    catch (const CLI::Success &e)
    {
        return app.exit(e);  // --help, --version
    }
    catch (const CLI::RuntimeError &e)
    {
        return e.get_exit_code();  // the command has printed its diagnosis
    }
    catch (const CLI::ParseError &e)
    {
        std::cerr << "bgonav: error: " << oneLine(e.what()) << " (see bgonav --help)" << std::endl;
        return 2;
    }
    catch (const bgonav::InputError &e)
    {
        std::cerr << "bgonav: error: " << oneLine(e.what()) << std::endl;
        return 1;
    }
    catch (const std::exception &e)
    {
        std::cerr << "bgonav: error: " << oneLine(e.what()) << std::endl;
        return 1;
    }
    catch (...)
    {
        std::cerr << "bgonav: error: unknown failure" << std::endl;
        return 1;
    }
    return 0;
}
