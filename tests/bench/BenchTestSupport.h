#pragma once

// Helpers of the bench test suite: run the built `bgonav` tool and OMPL's ompl_benchmark_statistics in a scratch
// folder, and read the resulting SQLite database through Debian's python3 (its sqlite3 module), so the checks go
// through exactly the files a user gets.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace bench_test
{
    struct ToolRun
    {
        int exitCode{-1};
        std::string out;
        std::string err;
    };

    inline std::string readText(const std::filesystem::path &file)
    {
        std::ifstream in(file);
        std::stringstream buffer;
        buffer << in.rdbuf();
        return buffer.str();
    }

    class ScratchDir
    {
    public:
        ScratchDir()
        {
            const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
            path_ = std::filesystem::temp_directory_path() /
                    ("bgonav_bench_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
            std::filesystem::remove_all(path_);
            std::filesystem::create_directories(path_);
        }
        ~ScratchDir()
        {
            std::error_code ignored;
            std::filesystem::remove_all(path_, ignored);
        }
        const std::filesystem::path &path() const { return path_; }
        std::string file(const std::string &name) const { return (path_ / name).string(); }

    private:
        std::filesystem::path path_;
    };

    /** Runs a shell command in dir with a 120 s guard, capturing stdout and stderr. */
    inline ToolRun runShell(const ScratchDir &dir, const std::string &command)
    {
        const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
        const std::string line = "cd '" + dir.path().string() + "' && timeout 120 " + command + " >'" + out +
                                 "' 2>'" + err + "' </dev/null";
        const int status = std::system(line.c_str());
        ToolRun run;
        run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        run.out = readText(out);
        run.err = readText(err);
        return run;
    }

    /** `bgonav ARGS` (stderr is a file, so the tool prints no progress bar). */
    inline ToolRun runTool(const ScratchDir &dir, const std::string &args)
    {
        return runShell(dir, "'" + std::string(BGONAV_CLI) + "' " + args);
    }

    inline std::string sourceFile(const std::string &relative)
    {
        return std::string(BGONAV_SOURCE_DIR) + "/" + relative;
    }

    constexpr const char *kStatistics = "/usr/bin/ompl_benchmark_statistics";

    /** ompl_benchmark_statistics LOGS -d DB, run directly (its shebang is Debian's python3). */
    inline ToolRun makeDatabase(const ScratchDir &dir, const std::vector<std::string> &logs, const std::string &db)
    {
        std::string command = std::string(kStatistics);
        for (const auto &log : logs)
            command += " '" + log + "'";
        return runShell(dir, command + " -d '" + db + "'");
    }

    /** Rows of an SQL query on db, each row's columns joined by '|' (NULL as "NULL", newlines inside values dropped:
        plannerConfigs.settings holds "key = value\n;" items). */
    inline std::vector<std::string> query(const ScratchDir &dir, const std::string &db, const std::string &sql)
    {
        const std::string script = dir.file("query.py");
        {
            std::ofstream py(script);
            py << "import sqlite3, sys\n"
                  "con = sqlite3.connect(sys.argv[1])\n"
                  "for row in con.execute(open(sys.argv[2]).read()):\n"
                  "    print('|'.join('NULL' if v is None else str(v).replace('\\n', '') for v in row))\n";
            std::ofstream(dir.file("query.sql")) << sql;
        }
        const ToolRun run = runShell(dir, "/usr/bin/python3 '" + script + "' '" + db + "' '" + dir.file("query.sql") + "'");
        EXPECT_EQ(run.exitCode, 0) << sql << "\n" << run.err;
        std::vector<std::string> rows;
        std::istringstream lines(run.out);
        for (std::string line; std::getline(lines, line);)
            rows.push_back(line);
        return rows;
    }
}  // namespace bench_test
