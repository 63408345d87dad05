#pragma once

// Helpers of the bench test suite: run the built `bgonav` tool and OMPL's ompl_benchmark_statistics in a scratch
// folder (support/ToolProcess.h), and read the resulting SQLite database through Debian's python3 (its sqlite3
// module), so the checks go through exactly the files a user gets.

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/ToolProcess.h"

namespace bench_test
{
    using tool_test::readText;
    using tool_test::runShell;
    using tool_test::runTool;
    using tool_test::ScratchDir;
    using tool_test::sourceFile;
    using tool_test::ToolRun;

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
