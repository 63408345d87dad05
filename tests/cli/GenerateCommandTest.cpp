// `bgonav generate` as a user runs it: files that `bgonav sim` takes, the same bytes for the same seed, and a
// clear error for a bad argument.
#include <filesystem>

#include <gtest/gtest.h>

#include "CliTestSupport.h"

using namespace cli_test;

TEST(GenerateCommand, WritesFilesThatSimRunsAndRepeatsThemForTheSameSeed)
{
    ScratchDir dir;
    const ToolRun first = runTool(dir, "generate t4-like --count 3 --seed 11 --out one");
    ASSERT_EQ(first.exitCode, 0) << first.err;
    EXPECT_NE(first.out.find("wrote 3 t4-like layouts"), std::string::npos) << first.out;
    ASSERT_EQ(runTool(dir, "generate t4-like -n 3 -s 11 -o two").exitCode, 0);
    for (const char *name : {"t4-like_0000.yaml", "t4-like_0001.yaml", "t4-like_0002.yaml"})
    {
        const std::string a = readText(dir.path() / "one" / name);
        EXPECT_FALSE(a.empty()) << name;
        EXPECT_EQ(a, readText(dir.path() / "two" / name)) << name;
    }
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "one" / "t4-like_0003.yaml"));

    const ToolRun sim = runTool(dir, "sim one/t4-like_0001.yaml --global bgo-rrt-connect --runs 1 --quiet");
    EXPECT_EQ(sim.exitCode, 0) << sim.err;
    EXPECT_NE(sim.out.find("/1 succeeded"), std::string::npos) << sim.out;
    ASSERT_EQ(runTool(dir, "generate t6-like --count 1 --out six").exitCode, 0);
    const ToolRun sim6 = runTool(dir, "sim six/t6-like_0000.yaml --global bgo-rrt-connect --runs 1 --quiet");
    EXPECT_EQ(sim6.exitCode, 0) << sim6.err;
}

TEST(GenerateCommand, BadArgumentsFailWithAClearMessage)
{
    ScratchDir dir;
    const ToolRun family = runTool(dir, "generate t5-like --out x");
    EXPECT_EQ(family.exitCode, 1);
    EXPECT_NE(family.err.find("FAMILY: unknown scenario family 't5-like'"), std::string::npos) << family.err;
    EXPECT_NE(family.err.find("t4-like, t6-like"), std::string::npos) << family.err;
    const ToolRun count = runTool(dir, "generate t4-like --count 0 --out x");
    EXPECT_EQ(count.exitCode, 1);
    EXPECT_NE(count.err.find("--count"), std::string::npos) << count.err;
    const ToolRun seed = runTool(dir, "generate t4-like --seed -3 --out x");
    EXPECT_EQ(seed.exitCode, 1);
    EXPECT_NE(seed.err.find("--seed"), std::string::npos) << seed.err;
    const ToolRun noOut = runTool(dir, "generate t4-like");
    EXPECT_EQ(noOut.exitCode, 2);
    EXPECT_NE(noOut.err.find("--out"), std::string::npos) << noOut.err;
    writeText(dir.path() / "taken", "a file");
    const ToolRun blocked = runTool(dir, "generate t4-like --out taken/sub");
    EXPECT_EQ(blocked.exitCode, 1);
    EXPECT_NE(blocked.err.find("--out"), std::string::npos) << blocked.err;
}
