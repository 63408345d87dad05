// Bad input to `bgonav plan` ends in a non-zero exit code and exactly one line on stderr that names the file and
// the field; an unreachable goal ends within the time limit with "no path".

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include "CliTestSupport.h"

using cli_test::expectOneLineError;

using cli_test::runTool;
using cli_test::ScratchDir;

namespace
{
    std::string replaced(std::string text, const std::string &from, const std::string &to)
    {
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos)
            text.replace(at, from.size(), to);
        return text;
    }

    /** The tool failed with one line on stderr starting "bgonav: error: " that contains every given word. */
}  // namespace

TEST(PlanErrors, TheValidBaseScenarioPlans)
{
    ScratchDir dir;
    cli_test::writeText(dir.file("ok.yaml"), cli_test::kValidScenario);
    const auto run = runTool(dir, "plan ok.yaml -q");
    EXPECT_EQ(run.exitCode, 0) << run.err;
    EXPECT_TRUE(run.err.empty()) << run.err;
}

TEST(PlanErrors, MissingFile)
{
    ScratchDir dir;
    expectOneLineError(runTool(dir, "plan no_such_scenario.yaml"), {"no_such_scenario.yaml"});
}

TEST(PlanErrors, MalformedYaml)
{
    ScratchDir dir;
    cli_test::writeText(dir.file("broken.yaml"), "bounds: [0, 0, 40\nboxes: [[1, 2\n");
    expectOneLineError(runTool(dir, "plan broken.yaml"), {"broken.yaml"});
}

TEST(PlanErrors, NegativeRadius)
{
    ScratchDir dir;
    cli_test::writeText(dir.file("negative.yaml"), replaced(cli_test::kValidScenario, "radius: 0.5", "radius: -1"));
    expectOneLineError(runTool(dir, "plan negative.yaml"), {"negative.yaml", "radius"});
}

TEST(PlanErrors, StartInsideAnObstacle)
{
    ScratchDir dir;
    cli_test::writeText(dir.file("start_inside.yaml"), replaced(cli_test::kValidScenario, "start: [2, 2]", "start: [12, 5]"));
    expectOneLineError(runTool(dir, "plan start_inside.yaml"), {"start_inside.yaml", "start"});
}

TEST(PlanErrors, UnknownPlanner)
{
    ScratchDir dir;
    cli_test::writeText(dir.file("ok.yaml"), cli_test::kValidScenario);
    expectOneLineError(runTool(dir, "plan ok.yaml --planner no-such-planner"), {"planner", "no-such-planner"});
}

TEST(PlanErrors, UnknownParamKey)
{
    ScratchDir dir;
    cli_test::writeText(dir.file("ok.yaml"), cli_test::kValidScenario);
    expectOneLineError(runTool(dir, "plan ok.yaml --param no_such_key=1"), {"--param", "no_such_key"});
}

TEST(PlanErrors, RefusedParamValues)
{
    ScratchDir dir;
    cli_test::writeText(dir.file("ok.yaml"), cli_test::kValidScenario);
    expectOneLineError(runTool(dir, "plan ok.yaml --param range=fast"), {"--param range", "fast"});
    expectOneLineError(runTool(dir, "plan ok.yaml --planner bgo-rrt --param range=-2"), {"--param range", "-2"});
    expectOneLineError(runTool(dir, "plan ok.yaml --param range"), {"--param", "key=value"});
}

TEST(PlanErrors, RefusedValueInTheScenarioPlannerBlockNamesFileAndField)
{
    ScratchDir dir;
    cli_test::writeText(dir.file("block.yaml"), std::string(cli_test::kValidScenario) + "planner: {range: -3}\n");
    expectOneLineError(runTool(dir, "plan block.yaml --planner bgo-rrt"), {"block.yaml", "planner.range"});
}

TEST(PlanErrors, UsageErrorsExitWithTwo)
{
    ScratchDir dir;
    expectOneLineError(runTool(dir, "plan"), {"scenario"}, 2);
    cli_test::writeText(dir.file("ok.yaml"), cli_test::kValidScenario);
    expectOneLineError(runTool(dir, "plan ok.yaml --no-such-option"), {"--no-such-option"}, 2);
    expectOneLineError(runTool(dir, "plan ok.yaml --runs 0"), {"runs"}, 2);
}

TEST(PlanErrors, UnreachableGoalReportsNoPathWithinTheTimeLimitAndWritesNoJson)
{
    ScratchDir dir;
    // The goal sits in a closed room: four walls around (35, 35).
    cli_test::writeText(dir.file("enclosed.yaml"), cli_test::kEnclosedGoalScenario);
    for (const std::string planner : {"bgo-rrt-connect", "rrt"})
    {
        SCOPED_TRACE(planner);
        const auto run =
            runTool(dir, "plan enclosed.yaml --planner " + planner + " --time-limit 0.2 --runs 2 --json out.json");
        expectOneLineError(run, {"enclosed.yaml", "no path found within the time limit of 200 ms"});
        // A failed run writes no output (issue 22: a failure must not replace an earlier report).
        EXPECT_FALSE(std::filesystem::exists(dir.file("out.json")));
    }
}

TEST(PlanErrors, UnwritableOutputFile)
{
    ScratchDir dir;
    cli_test::writeText(dir.file("ok.yaml"), cli_test::kValidScenario);
    expectOneLineError(runTool(dir, "plan ok.yaml -q --json /nonexistent_dir/out.json"), {"/nonexistent_dir/out.json"});
}

TEST(PlanErrors, ATimeLimitThatIsNoPositiveFiniteNumberNamesTheOption)
{
    ScratchDir dir;
    cli_test::writeText(dir.file("ok.yaml"), cli_test::kValidScenario);
    for (const char *value : {"-1", "0", "nan", "inf"})
        expectOneLineError(runTool(dir, std::string("plan ok.yaml --time-limit ") + value),
                           {"--time-limit", "must be a positive number of seconds (finite)"});
}

TEST(PlanErrors, AMisspeltScenarioKeyNamesTheKeyAndTheClosestKnownOne)
{
    ScratchDir dir;
    cli_test::writeText(dir.file("typo.yaml"), replaced(cli_test::kValidScenario, "inflation: 1.0", "inflaton: 1.0"));
    expectOneLineError(runTool(dir, "plan typo.yaml"), {"typo.yaml", "inflaton", "did you mean 'inflation'?"});
    cli_test::writeText(dir.file("param.yaml"), std::string(cli_test::kValidScenario) + "planner: {rnage: 2}\n");
    expectOneLineError(runTool(dir, "plan param.yaml"), {"param.yaml", "planner.rnage", "no planner has"});
}
