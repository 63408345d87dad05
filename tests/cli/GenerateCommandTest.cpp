// `bgonav generate` as a user runs it: files that `bgonav sim` takes, the same bytes for the same seed, and a
// clear error for a bad argument.
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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

TEST(GenerateCommand, LabelsWriteOneVerdictPerLayoutAndSeedAndOracleLabelsOneFile)
{
    ScratchDir dir;
    const ToolRun run = runTool(dir, "generate t4-like --count 2 --seed 4 --out four --label --label-seeds 2 --jobs 2");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_NE(run.out.find("of 4 layout-seeds solvable"), std::string::npos) << run.out;
    const nlohmann::json labels = nlohmann::json::parse(readText(dir.path() / "four" / "labels.json"));
    ASSERT_EQ(labels["layouts"].size(), 2u);
    EXPECT_EQ(labels["layouts"][1]["file"], "t4-like_0001.yaml");
    for (const auto &layout : labels["layouts"])
    {
        ASSERT_EQ(layout["runs"].size(), 2u);
        for (const auto &r : layout["runs"])
            EXPECT_TRUE(r["label"] == "solvable" || r["label"] == "no_witness_found") << r.dump();
    }
    // The same verdict, one file at a time.
    const ToolRun oracle = runTool(dir, "oracle four/t4-like_0001.yaml --seed 2 --runs 1 --json w.json");
    ASSERT_EQ(oracle.exitCode, 0) << oracle.err;
    EXPECT_NE(oracle.out.find("seed 2: " + labels["layouts"][1]["runs"][1]["label"].get<std::string>()),
              std::string::npos) << oracle.out;
    const nlohmann::json witness = nlohmann::json::parse(readText(dir.path() / "w.json"));
    EXPECT_EQ(witness["runs"][0]["label"], labels["layouts"][1]["runs"][1]["label"]);

    const ToolRun badSeed = runTool(dir, "oracle four/t4-like_0001.yaml --seed 0");
    EXPECT_EQ(badSeed.exitCode, 1);
    EXPECT_NE(badSeed.err.find("--seed"), std::string::npos) << badSeed.err;
    const ToolRun badJobs = runTool(dir, "generate t4-like --count 1 --out x --label --jobs 0");
    EXPECT_EQ(badJobs.exitCode, 1);
    EXPECT_NE(badJobs.err.find("--jobs"), std::string::npos) << badJobs.err;
}
