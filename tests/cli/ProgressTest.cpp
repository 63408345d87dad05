// The progress line of long commands: its text, drawn on a terminal only (a pty from script(1) in the CLI test),
// never into a file or a pipe.
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "bgonav/harness/Progress.h"
#include "support/ToolProcess.h"

namespace
{
    using tool_test::runShell;
    using tool_test::runTool;
    using tool_test::ScratchDir;
    using tool_test::sourceFile;

    TEST(Progress, LineSaysWhereItIsAndHowLongIsLeft)
    {
        EXPECT_EQ(bgonav::Progress::formatLine("sim", 3, 10, 12.0, "run 3"),
                  "sim  3/10 (30%)  00:12 elapsed, ETA 00:28  run 3");
        EXPECT_EQ(bgonav::Progress::formatLine("reproduce", 0, 4, 1.0, ""),
                  "reproduce  0/4 (0%)  00:01 elapsed, ETA --:--");
        EXPECT_EQ(bgonav::Progress::clock(3725.0), "1:02:05");
        EXPECT_EQ(bgonav::Progress::clock(-1.0), "--:--");
    }

    TEST(Progress, RewritesOneLineOnATerminalAndErasesItAtTheEnd)
    {
        std::ostringstream out;
        {
            bgonav::Progress progress("bench", 3, out, true);
            progress.advance();
            progress.advance();
            progress.advance(1, "last");
            EXPECT_NE(out.str().find("\r\033[Kbench  3/3 (100%)"), std::string::npos) << out.str();
            EXPECT_NE(out.str().find("last"), std::string::npos);
            progress.finish();
        }
        EXPECT_EQ(out.str().find('\n'), std::string::npos) << "a progress line never scrolls";
        const std::string erase = "\r\033[K";
        EXPECT_EQ(out.str().substr(out.str().size() - erase.size()), erase);
    }

    TEST(Progress, SilentWhenNotATerminal)
    {
        std::ostringstream out;
        bgonav::Progress progress("bench", 2, out, false);
        progress.advance();
        progress.setNote("x");
        progress.advance();
        progress.finish();
        EXPECT_TRUE(out.str().empty());
    }

    TEST(Progress, SimRunsShowItOnATerminalOnly)
    {
        ScratchDir dir;
        const std::string args = "sim '" + sourceFile("maps/t6_fusion_dynamic.yaml") + "' --runs 3 --quiet";
        const auto piped = runTool(dir, args);
        ASSERT_EQ(piped.exitCode, 0) << piped.err;
        EXPECT_EQ(piped.err.find("ETA"), std::string::npos) << piped.err;
        EXPECT_EQ(piped.err.find('\r'), std::string::npos);
        EXPECT_EQ(piped.out.find("ETA"), std::string::npos);

        // script(1) runs the tool on a pseudo-terminal and copies what it wrote there into typescript.txt.
        const auto tty = runShell(dir, "script -q -e -c \"'" + std::string(BGONAV_CLI) + "' " + args +
                                           "\" typescript.txt");
        ASSERT_EQ(tty.exitCode, 0) << tty.err;
        const std::string seen = tool_test::readText(dir.file("typescript.txt"));
        EXPECT_NE(seen.find("sim  3/3 (100%)"), std::string::npos) << seen;
        EXPECT_NE(seen.find("ETA"), std::string::npos);
        EXPECT_NE(seen.find("3/3 succeeded"), std::string::npos) << "the summary still reaches the terminal";
    }
}  // namespace
