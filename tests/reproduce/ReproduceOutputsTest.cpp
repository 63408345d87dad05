// reproduce --out never destroys an input (issue 22): an output file that is one of the scenarios it reads (here a
// hard link, the only way two names can be one file) is refused before any experiment runs, and the file is left
// byte-identical.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "support/ToolProcess.h"

namespace fs = std::filesystem;

TEST(ReproduceOutputs, AnOutputThatIsAnInputIsRefusedBeforeAnyWork)
{
    tool_test::ScratchDir dir;
    fs::create_directories(dir.path() / "maps");
    fs::create_directories(dir.path() / "out");
    for (const auto &entry : fs::directory_iterator(tool_test::sourceFile("maps")))
        if (entry.path().extension() == ".yaml")
            fs::copy_file(entry.path(), dir.path() / "maps" / entry.path().filename());
    const fs::path scenario = dir.path() / "maps" / "t1_narrow_corridor.yaml";
    const std::string before = tool_test::readText(scenario);
    fs::create_hard_link(scenario, dir.path() / "out" / "results.md");

    const tool_test::ToolRun run = tool_test::runTool(dir, "reproduce --quick --out out --maps maps");
    EXPECT_EQ(run.exitCode, 1) << run.err;
    EXPECT_NE(run.err.find("results.md: --out: is one of the inputs"), std::string::npos) << run.err;
    EXPECT_EQ(run.out.find("T1"), std::string::npos) << "no experiment may run: " << run.out;
    EXPECT_EQ(tool_test::readText(scenario), before);
}
