// `bgonav reproduce`: re-runs the thesis's experiments T1-T6 in process and writes results.md (ending with the
// benchmark programs' fragments found in the output folder), results.json and one SVG per scenario. Options are
// checked, and the output folder is tried for writing, before any run.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>

#include <sys/resource.h>

#include <CLI/CLI.hpp>

#include "bgonav/harness/BenchSetup.h"
#include "bgonav/harness/OutputFile.h"
#include "bgonav/harness/Commands.h"
#include "bgonav/harness/GitDescribe.h"
#include "bgonav/harness/Progress.h"
#include "bgonav/harness/Reproduce.h"
#include "bgonav/world/Errors.h"

namespace bgonav::reproduce
{
    namespace
    {
        namespace fs = std::filesystem;

        std::string firstLine(const std::string &file)
        {
            std::ifstream in(file);
            std::string line;
            std::getline(in, line);
            return line;
        }

        std::string cpuModel()
        {
            std::ifstream in("/proc/cpuinfo");
            std::string line;
            while (std::getline(in, line))
                if (line.rfind("model name", 0) == 0)
                {
                    const auto colon = line.find(':');
                    return colon == std::string::npos ? line : line.substr(colon + 2);
                }
            return "unknown CPU";
        }

        /** git describe of the tree the maps come from; empty when git or the repository is not there. */
        std::string mapsCommit(const std::string &mapsDir)
        {
            std::string out = gitDescribe(fs::absolute(mapsDir).string());
            if (out.size() > 8 && out.compare(out.size() - 6, 6, "-dirty") == 0)
                out += " (the tree had uncommitted changes)";
            return out;
        }

        double processCpuSeconds()
        {
            rusage usage{};
            ::getrusage(RUSAGE_SELF, &usage);
            auto seconds = [](const timeval &t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
            return seconds(usage.ru_utime) + seconds(usage.ru_stime);
        }

        std::string utcNow()
        {
            const std::time_t now = std::time(nullptr);
            std::tm tm{};
            ::gmtime_r(&now, &tm);
            char buffer[32];
            std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S UTC", &tm);
            return buffer;
        }

        void writeText(const std::string &file, const std::string &text) { writeOutputFile(file, text, "--out"); }

        void checkWritable(const fs::path &dir)
        {
            std::error_code error;
            fs::create_directories(dir, error);
            if (error || !fs::is_directory(dir))
                throw InputError("", "--out", "cannot create the folder '" + dir.string() + "'" +
                                                  (error ? ": " + error.message() : std::string()));
            const fs::path probe = dir / ".bgonav_reproduce_probe";
            {
                std::ofstream out(probe);
                if (!(out << "probe"))
                    throw InputError("", "--out", "the folder '" + dir.string() + "' is not writable");
            }
            fs::remove(probe, error);
        }
    }  // namespace

    void validate(const Options &options)
    {
        if (options.runsStatic < 1)
            throw InputError("", "--runs-static", "expected at least 1 run, got " + std::to_string(options.runsStatic));
        if (options.runsDynamic < 1)
            throw InputError("", "--runs-dynamic",
                             "expected at least 1 run, got " + std::to_string(options.runsDynamic));
        const long long runs = std::max(options.runsStatic, options.runsDynamic);
        requireSeedRange(options.seed, runs, "--seed");
        requireTimeLimit(options.timeLimit, "--time-limit");
        for (const Table &t : thesisTables())
            if (!fs::is_regular_file(fs::path(options.mapsDir) / t.mapFile))
                throw InputError("", "--maps", "no scenario '" + t.mapFile + "' in '" + options.mapsDir +
                                                   "' (run from the repository root or pass --maps DIR)");
        checkWritable(options.outDir);
        checkWritable(fs::path(options.outDir) / "figures");
        // --out must not be --maps with a file of the same name: refuse before any work.
        std::vector<std::string> inputs;
        for (const Table &t : thesisTables())
            inputs.push_back((fs::path(options.mapsDir) / t.mapFile).string());
        std::vector<OutputOption> outputs{{(fs::path(options.outDir) / "results.md").string(), "--out"},
                                          {(fs::path(options.outDir) / "results.json").string(), "--out"}};
        for (const Table &t : thesisTables())
            outputs.push_back({(fs::path(options.outDir) / "figures" / t.figure).string(), "--out"});
        checkOutputs(inputs, outputs);
    }

    void reproduceAll(const Options &options, std::ostream &progress)
    {
        validate(options);
        const auto begin = std::chrono::steady_clock::now();
        RunInfo info;
        info.date = utcNow();
        info.machine = std::to_string(std::thread::hardware_concurrency()) + " logical CPUs (nproc), " + cpuModel();
        info.commit = mapsCommit(options.mapsDir);
        info.loadBefore = firstLine("/proc/loadavg");

        std::vector<Table> tables = thesisTables();
        std::size_t totalRuns = 0;
        for (const Table &t : tables)
            totalRuns += t.rows.size() * std::size_t(t.simulated ? options.runsDynamic : options.runsStatic);
        Progress bar("reproduce", totalRuns);
        for (Table &t : tables)
        {
            runTable(t, options, t.simulated ? options.runsDynamic : options.runsStatic, &progress, &bar);
            bar.clearLine();
            progress << t.id << " done in " << t.wallSeconds << " s" << std::endl;
        }
        bar.finish();
        // Every output once every table has run: a failed run leaves the files of the last one as they were.
        for (Table &t : tables)
        {
            writeFigure(t, options, (fs::path(options.outDir) / "figures" / t.figure).string());
            writePlots(t, (fs::path(options.outDir) / "figures").string());
        }
        info.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        info.loadAfter = firstLine("/proc/loadavg");
        info.cpuSeconds = processCpuSeconds();
        const fs::path out(options.outDir);
        writeText((out / "results.md").string(),
                  resultsMarkdown(tables, options, info) + fragmentsMarkdown(options.outDir));
        writeText((out / "results.json").string(), resultsJson(tables, options, info));
        progress << "wrote " << (out / "results.md").string() << " in " << info.wallSeconds << " s (CPU "
                 << info.cpuSeconds << " s)" << std::endl;
    }
}  // namespace bgonav::reproduce

void bgonav::addReproduceCommand(CLI::App &app)
{
    auto options = std::make_shared<reproduce::Options>();
    auto quick = std::make_shared<bool>(false);
    auto *command = app.add_subcommand(
        "reproduce", "Re-run the thesis experiments T1-T6 and write results.md, results.json and figures/*.svg");
    command->add_option("--out", options->outDir, "Output folder")->capture_default_str();
    command->add_option("--maps", options->mapsDir, "Folder of the t1..t6 scenario files")->capture_default_str();
    auto *runsStatic = command->add_option("--runs-static", options->runsStatic, "Runs per algorithm of T1-T3")
                           ->capture_default_str();
    auto *runsDynamic = command->add_option("--runs-dynamic", options->runsDynamic, "Runs per algorithm of T4-T6")
                            ->capture_default_str();
    command->add_option("--seed", options->seed, "Seed of the first run; run i of every algorithm uses seed+i")
        ->capture_default_str();
    command->add_option("--time-limit", options->timeLimit,
                        "Seconds of global planning per run (a run without a path is a failure)")
        ->capture_default_str();
    command->add_flag("--quick", *quick, "3 runs per algorithm everywhere (a smoke run)")
        ->excludes(runsStatic)
        ->excludes(runsDynamic);
    command->callback([options, quick] {
        if (*quick)
            options->runsStatic = options->runsDynamic = 3;
        std::ostringstream line;
        line << "bgonav reproduce --out " << options->outDir << " --maps " << options->mapsDir;
        if (*quick)
            line << " --quick";
        else
            line << " --runs-static " << options->runsStatic << " --runs-dynamic " << options->runsDynamic;
        line << " --seed " << options->seed << " --time-limit " << options->timeLimit;
        options->command = line.str();
        reproduce::reproduceAll(*options, std::cout);
    });
}
