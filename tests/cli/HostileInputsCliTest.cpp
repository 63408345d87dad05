// Hostile inputs through the `bgonav` tool (issue 22): each ends with one clear error line and exit 1, in bounded
// time and memory (every run here is capped at 2 GB of address space, so a size checked after its allocation
// fails the test instead of swapping); outputs never overwrite an input, and a failed run leaves existing outputs
// byte-identical.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "CliTestSupport.h"

using cli_test::expectOneLineError;
using cli_test::ScratchDir;

namespace
{
#if defined(__SANITIZE_ADDRESS__)
    constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
    constexpr bool kAddressSanitizer = true;
#else
    constexpr bool kAddressSanitizer = false;
#endif
#else
    constexpr bool kAddressSanitizer = false;
#endif

    /** `bgonav ARGS` with the address space capped at 2 GB (not under AddressSanitizer, whose shadow memory alone
        reserves terabytes of addresses; its own allocator reports an allocation that fails). */
    cli_test::ToolRun runCapped(const ScratchDir &dir, const std::string &args)
    {
        const std::string cap = kAddressSanitizer ? "" : "ulimit -v 2000000; ";
        return tool_test::runShell(dir, "sh -c \"" + cap + "exec '" + std::string(BGONAV_CLI) + "' " + args + "\"");
    }

}  // namespace

TEST(HostileCli, DevicesAndHugeHeadersEndWithAnErrorInBoundedMemory)
{
    ScratchDir dir;
    expectOneLineError(runCapped(dir, "plan /dev/zero"), {"/dev/zero", "is not a regular file"});
    cli_test::writeText(dir.file("zero.yaml"), "map: {movingai: /dev/zero}\nstart: [1, 1]\ngoal: [2, 2]\n");
    expectOneLineError(runCapped(dir, "plan zero.yaml"), {"zero.yaml: map.movingai", "is not a regular file"});
    cli_test::writeText(dir.file("huge.map"), "type octile\nheight 100000\nwidth 100000\nmap\n");
    cli_test::writeText(dir.file("huge.yaml"), "map: {movingai: huge.map}\nstart: [1, 1]\ngoal: [2, 2]\n");
    expectOneLineError(runCapped(dir, "plan huge.yaml"),
                       {"huge.map: height: height x width = 100000 x 100000 cells = 1e+10", "max_cells"});
}

TEST(HostileCli, AnOctoMapOfInnerNodesIsAnErrorNotACrash)
{
    ScratchDir dir;
    cli_test::writeText(dir.file("deep.bt"), "# Octomap OcTree binary file\nid OcTree\nsize 1000000\nres 0.1\ndata\n" +
                                                 std::string(400000, '\xff'));
    cli_test::writeText(dir.file("deep.yaml"), "map: {octomap: deep.bt}\nstart: [0, 0, 0]\ngoal: [1, 1, 1]\n");
    expectOneLineError(runCapped(dir, "plan deep.yaml"), {"deep.bt: data: an inner node at depth 16"});
}

TEST(HostileCli, SeedsAndTimeLimitsThatWouldOverflowAreRefused)
{
    ScratchDir dir;
    cli_test::writeText(dir.file("s.yaml"), cli_test::kValidScenario);
    for (const std::string command : {"plan", "sim"})
    {
        SCOPED_TRACE(command);
        expectOneLineError(runCapped(dir, command + " s.yaml --seed 9223372036854775807"),
                           {"--seed", "seed + runs - 1 <= 4294967295"});
        expectOneLineError(runCapped(dir, command + " s.yaml --seed 4294967295 --runs 2"), {"--seed"});
    }
    expectOneLineError(runCapped(dir, "plan s.yaml --time-limit 1e10"), {"--time-limit", "at most 1e7 s"});
    expectOneLineError(runCapped(dir, "sim s.yaml --global-time 1e10"), {"--global-time", "at most 1e7 s"});
    // The last seed a run may have still runs.
    const auto last = runCapped(dir, "plan s.yaml -q --seed 4294967295");
    EXPECT_EQ(last.exitCode, 0) << last.err;
}

TEST(HostileCli, HugePlannerParametersAndMoverSpeedsAreErrors)
{
    ScratchDir dir;
    cli_test::writeText(dir.file("s.yaml"), cli_test::kValidScenario);
    expectOneLineError(runCapped(dir, "plan s.yaml --param graph_neighbors=4000000000"),
                       {"graph_neighbors", "at most 100000"});
    cli_test::writeText(dir.file("fast.yaml"), std::string(cli_test::kValidScenario) +
                                                   "dynamic_obstacles:\n  - {size: [1, 1], from: [20, 30], to: [20, "
                                                   "36], speed: 1e300}\n");
    expectOneLineError(runCapped(dir, "sim fast.yaml"), {"fast.yaml: dynamic_obstacles[0].speed"});
    // A UAV this slow would need 1e300 steps under the default time limit: refused when the run starts.
    cli_test::writeText(dir.file("slow.yaml"), "bounds: [0, 0, 40, 40]\nuav: {radius: 0.5, max_speed: 1e-300}\n"
                                               "start: [2, 2]\ngoal: [35, 35]\n");
    const std::string before = "an earlier report\n";
    cli_test::writeText(dir.file("out.json"), before);
    expectOneLineError(runCapped(dir, "sim slow.yaml --global none --json out.json"),
                       {"slow.yaml: uav.max_speed", "max_steps"});
    EXPECT_EQ(cli_test::readText(dir.file("out.json")), before);  // the failed sim left it as it was
}

TEST(HostileCli, OutputsOntoInputsAreRefusedBeforeAnyWork)
{
    ScratchDir dir;
    cli_test::writeText(dir.file("s.yaml"), cli_test::kValidScenario);
    cli_test::writeText(dir.file("m.map"), "type octile\nheight 4\nwidth 4\nmap\n....\n....\n....\n....\n");
    cli_test::writeText(dir.file("m.yaml"), "map: {movingai: m.map}\nuav: {radius: 0.1}\ninflation: 0.1\n"
                                            "start: [0.5, 0.5]\ngoal: [3.5, 3.5]\n");
    const std::string scenario = cli_test::readText(dir.file("s.yaml"));
    const std::string map = cli_test::readText(dir.file("m.map"));
    struct Case
    {
        std::string args, words;
    };
    const std::vector<Case> cases{
        {"plan s.yaml --json s.yaml", "s.yaml: --json: is one of the inputs"},
        {"plan s.yaml --svg ./s.yaml", "--svg: is one of the inputs"},
        {"plan m.yaml --json m.map", "m.map: --json: is one of the inputs"},
        {"plan s.yaml --json out.x --svg out.x", "--svg: is also the --json file"},
        {"sim s.yaml --json s.yaml", "--json: is one of the inputs"},
        {"sim m.yaml --svg m.map", "--svg: is one of the inputs"},
        {"plan s.yaml --html s.yaml", "--html: is one of the inputs"},
        {"sim m.yaml --html m.map", "--html: is one of the inputs"},
        {"bench s.yaml --planners rrt-connect --runs 1 --log s.yaml", "--log: is one of the inputs"},
    };
    for (const Case &c : cases)
    {
        SCOPED_TRACE(c.args);
        const auto run = runCapped(dir, c.args + " -q");
        expectOneLineError(run, {c.words});
        EXPECT_EQ(run.out, "");  // refused before any run
        EXPECT_EQ(cli_test::readText(dir.file("s.yaml")), scenario);
        EXPECT_EQ(cli_test::readText(dir.file("m.map")), map);
    }
}

TEST(HostileCli, AFailedPlanLeavesExistingOutputsByteIdentical)
{
    ScratchDir dir;
    cli_test::writeText(dir.file("enclosed.yaml"), cli_test::kEnclosedGoalScenario);
    const std::string before = "{\"an earlier\": \"report\"}\n";
    cli_test::writeText(dir.file("out.json"), before);
    cli_test::writeText(dir.file("out.svg"), before);
    cli_test::writeText(dir.file("out.html"), before);
    const auto run = runCapped(
        dir, "plan enclosed.yaml --planner rrt --time-limit 0.2 --json out.json --svg out.svg --html out.html");
    expectOneLineError(run, {"no path found within the time limit of 200 ms"});
    EXPECT_EQ(cli_test::readText(dir.file("out.json")), before);
    EXPECT_EQ(cli_test::readText(dir.file("out.svg")), before);
    EXPECT_EQ(cli_test::readText(dir.file("out.html")), before);
    // A successful run replaces them, and leaves no temporary file beside them.
    cli_test::writeText(dir.file("s.yaml"), cli_test::kValidScenario);
    const auto ok = runCapped(dir, "plan s.yaml -q --json out.json");
    EXPECT_EQ(ok.exitCode, 0) << ok.err;
    EXPECT_NE(cli_test::readText(dir.file("out.json")), before);
    for (const auto &entry : std::filesystem::directory_iterator(dir.path()))
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST(HostileCli, DuplicateKeysAndDeepNestingAreErrors)
{
    ScratchDir dir;
    cli_test::writeText(dir.file("dup.yaml"), std::string(cli_test::kValidScenario) + "start: [3, 3]\n");
    expectOneLineError(runCapped(dir, "plan dup.yaml"), {"dup.yaml: start: duplicate key (line 8)"});
    cli_test::writeText(dir.file("simdup.yaml"), std::string(cli_test::kValidScenario) + "sim: {dt: 0.1, dt: 0.2}\n");
    expectOneLineError(runCapped(dir, "sim simdup.yaml"), {"simdup.yaml: sim.dt: duplicate key"});
    cli_test::writeText(dir.file("deep.yaml"), "a: " + std::string(100000, '['));
    expectOneLineError(runCapped(dir, "plan deep.yaml"), {"deep.yaml: line 1: malformed YAML: nested too deeply"});
}
