#pragma once

// Shared by the test suites that run the built `bgonav` tool as a user would (cli, bench): a scratch folder per
// test, a shell command run there with a time guard, its exit code and output captured through files.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

namespace tool_test
{
    struct ToolRun
    {
        int exitCode{-1};  ///< -1 when the process did not exit normally (killed by the guard or a signal)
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

    inline void writeText(const std::filesystem::path &file, const std::string &text)
    {
        std::ofstream(file) << text;
    }

    /** A fresh folder per test, named after the process and the test, removed at the end. */
    class ScratchDir
    {
    public:
        ScratchDir()
        {
            const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
            path_ = std::filesystem::temp_directory_path() /
                    ("bgonav_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
            std::filesystem::remove_all(path_);
            std::filesystem::create_directories(path_);
        }
        ~ScratchDir()
        {
            std::error_code ignored;
            std::filesystem::remove_all(path_, ignored);
        }
        ScratchDir(const ScratchDir &) = delete;
        ScratchDir &operator=(const ScratchDir &) = delete;

        const std::filesystem::path &path() const { return path_; }
        std::string file(const std::string &name) const { return (path_ / name).string(); }

    private:
        std::filesystem::path path_;
    };

    /** Runs a shell command in dir with a 120 s guard (a hanging command fails its test instead of blocking the
        suite), stdin from /dev/null; stdout and stderr go to files there (so the tool sees no terminal and draws no
        progress bar) and are read back. */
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

    /** `bgonav ARGS` in dir (BGONAV_CLI is the built tool, set by the suite's CMake). */
    inline ToolRun runTool(const ScratchDir &dir, const std::string &args)
    {
        return runShell(dir, "'" + std::string(BGONAV_CLI) + "' " + args);
    }

    /** A file of the source tree, e.g. sourceFile("maps/t1_static.yaml"). */
    inline std::string sourceFile(const std::string &relative)
    {
        return std::string(BGONAV_SOURCE_DIR) + "/" + relative;
    }
}  // namespace tool_test
