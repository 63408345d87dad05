// `bgonav plan` end to end: the built tool is run on the scenario files, its JSON is read back and every path is
// checked against the scenario's boxes with the analytic check of CliTestSupport.h.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "CliTestSupport.h"
#include "support/BoxClearance.h"
#include "bgonav/world/Scenario.h"

using cli_test::runTool;
using cli_test::ScratchDir;
using nlohmann::json;

namespace
{
    const std::string kT3 = "maps/t3_bidirectional.yaml";

    std::string quoted(const std::string &path)
    {
        return "'" + path + "'";
    }

    json readJson(const std::string &file)
    {
        return json::parse(cli_test::readText(file));
    }

    std::vector<cli_test::Rect> rectsOf(const bgonav::Scenario &scenario)
    {
        std::vector<cli_test::Rect> rects;
        for (const auto &box : scenario.boxes)
            rects.push_back({box.min.x(), box.min.y(), box.max.x(), box.max.y()});
        return rects;
    }

    /** Every segment keeps more than the planning radius from every box, start and goal are the scenario's,
        and the reported length and turn match the path. */
    void expectValidRun(const json &run, const bgonav::Scenario &scenario)
    {
        ASSERT_TRUE(run.at("solved").get<bool>()) << run.dump();
        const auto &path = run.at("path");
        ASSERT_GE(path.size(), 2u);
        EXPECT_NEAR(path.front()[0].get<double>(), scenario.start.x(), 1e-9);
        EXPECT_NEAR(path.front()[1].get<double>(), scenario.start.y(), 1e-9);
        EXPECT_NEAR(path.back()[0].get<double>(), scenario.goal.x(), 1e-9);
        EXPECT_NEAR(path.back()[1].get<double>(), scenario.goal.y(), 1e-9);
        const double radius = scenario.planningRadius();
        const auto rects = rectsOf(scenario);
        double length = 0.0, turn = 0.0, previousHeading = 0.0;
        bool havePrevious = false;
        for (std::size_t i = 1; i < path.size(); ++i)
        {
            const double ax = path[i - 1][0], ay = path[i - 1][1], bx = path[i][0], by = path[i][1];
            EXPECT_GE(ax, scenario.bounds.min.x() - 1e-9);
            EXPECT_LE(ax, scenario.bounds.max.x() + 1e-9);
            EXPECT_GE(ay, scenario.bounds.min.y() - 1e-9);
            EXPECT_LE(ay, scenario.bounds.max.y() + 1e-9);
            for (const auto &rect : rects)
                ASSERT_GT(cli_test::segmentRectDistance(ax, ay, bx, by, rect), radius - 1e-9)
                    << "segment " << i << " (" << ax << ", " << ay << ") -> (" << bx << ", " << by
                    << ") comes within the planning radius of box [" << rect.xmin << ", " << rect.ymin << ", "
                    << rect.xmax << ", " << rect.ymax << "]";
            const double segment = std::hypot(bx - ax, by - ay);
            length += segment;
            if (segment < 1e-12)
                continue;
            const double heading = std::atan2(by - ay, bx - ax);
            if (havePrevious)
                turn += std::fabs(std::remainder(heading - previousHeading, 2.0 * M_PI));
            previousHeading = heading;
            havePrevious = true;
        }
        EXPECT_NEAR(run.at("length").get<double>(), length, 1e-6 * std::max(1.0, length));
        EXPECT_NEAR(run.at("turn_deg").get<double>(), turn * 180.0 / M_PI, 1e-6 * std::max(1.0, turn));
        EXPECT_TRUE(run.at("path_valid").get<bool>());
        EXPECT_GT(run.at("vertices").get<int>(), 1);
        EXPECT_GE(run.at("time_s").get<double>(), 0.0);
    }

    std::vector<std::vector<double>> pathOf(const json &run)
    {
        return run.at("path").get<std::vector<std::vector<double>>>();
    }
}  // namespace

TEST(PlanCommand, T3WithBgoRrtConnectWritesJsonAndSvg)
{
    ScratchDir dir;
    const auto scenario = bgonav::loadScenario(cli_test::sourceFile(kT3));
    const auto run = runTool(dir, "plan " + quoted(cli_test::sourceFile(kT3)) +
                                      " --planner bgo-rrt-connect --runs 3 --seed 7 --json plan.json --svg plan.svg");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_NE(run.out.find("run 2 seed 9: solved in"), std::string::npos) << run.out;

    const json report = readJson(dir.file("plan.json"));
    EXPECT_EQ(report.at("planner"), "bgo-rrt-connect");
    EXPECT_NE(report.at("scenario").get<std::string>().find("t3_bidirectional.yaml"), std::string::npos);
    EXPECT_DOUBLE_EQ(report.at("planning_radius").get<double>(), scenario.planningRadius());
    // The scenario's planner: block gives the thesis's u = 2, alpha = 2.
    EXPECT_DOUBLE_EQ(report.at("params").at("range").get<double>(), 2.0);
    EXPECT_DOUBLE_EQ(report.at("params").at("attraction").get<double>(), 2.0);
    ASSERT_EQ(report.at("runs").size(), 3u);
    for (std::size_t i = 0; i < 3; ++i)
    {
        SCOPED_TRACE("run " + std::to_string(i));
        const json &r = report.at("runs")[i];
        EXPECT_EQ(r.at("seed").get<int>(), 7 + int(i));
        EXPECT_EQ(r.at("status"), "Exact solution");
        expectValidRun(r, scenario);
    }
    const json &summary = report.at("summary");
    EXPECT_EQ(summary.at("solved").get<int>(), 3);
    EXPECT_EQ(summary.at("failures").get<int>(), 0);
    std::vector<double> lengths;
    for (const auto &r : report.at("runs"))
        lengths.push_back(r.at("length").get<double>());
    std::sort(lengths.begin(), lengths.end());
    EXPECT_DOUBLE_EQ(summary.at("median").at("length").get<double>(), lengths[1]);

    const std::string svg = cli_test::readText(dir.file("plan.svg"));
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_NE(svg.find("<polyline"), std::string::npos);
    EXPECT_NE(svg.find("<path d=\"M"), std::string::npos);  // the tree
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    // The caption names the scenario by its file name, not by the folder it was given in.
    EXPECT_NE(svg.find(">bgo-rrt-connect on t3_bidirectional.yaml, run "), std::string::npos) << svg;
    EXPECT_EQ(svg.find(cli_test::sourceFile("maps")), std::string::npos);
    // One <rect> per obstacle plus its inflated outline, the bounds and the background.
    std::size_t rects = 0;
    for (auto at = svg.find("<rect"); at != std::string::npos; at = svg.find("<rect", at + 1))
        ++rects;
    EXPECT_EQ(rects, 2 * scenario.boxes.size() + 2);
}

TEST(PlanCommand, SameSeedGivesTheSamePathsAndEachRunDependsOnlyOnItsSeed)
{
    ScratchDir dir;
    const std::string base = "plan " + quoted(cli_test::sourceFile(kT3)) + " -q";
    ASSERT_EQ(runTool(dir, base + " --runs 3 --seed 11 --json a.json").exitCode, 0);
    ASSERT_EQ(runTool(dir, base + " --runs 3 --seed 11 --json b.json").exitCode, 0);
    ASSERT_EQ(runTool(dir, base + " --runs 1 --seed 13 --json c.json").exitCode, 0);
    const json a = readJson(dir.file("a.json")), b = readJson(dir.file("b.json")), c = readJson(dir.file("c.json"));
    for (std::size_t i = 0; i < 3; ++i)
    {
        EXPECT_EQ(pathOf(a["runs"][i]), pathOf(b["runs"][i])) << "run " << i;
        EXPECT_EQ(a["runs"][i]["vertices"], b["runs"][i]["vertices"]);
    }
    EXPECT_EQ(pathOf(a["runs"][2]), pathOf(c["runs"][0]));  // seed 13 either way
    EXPECT_NE(pathOf(a["runs"][0]), pathOf(a["runs"][1]));  // different seeds explore differently
}

TEST(PlanCommand, ParamOverridesTheScenarioDefaultAndTakesEffect)
{
    ScratchDir dir;
    const auto scenario = bgonav::loadScenario(cli_test::sourceFile(kT3));
    const std::string base = "plan " + quoted(cli_test::sourceFile(kT3)) + " -q --planner rrt-connect --runs 2";
    ASSERT_EQ(runTool(dir, base + " --json default.json").exitCode, 0);
    const auto run = runTool(dir, base + " --param range=3 --json range3.json");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const json byDefault = readJson(dir.file("default.json")), withRange3 = readJson(dir.file("range3.json"));
    EXPECT_DOUBLE_EQ(byDefault.at("params").at("range").get<double>(), 2.0);
    EXPECT_DOUBLE_EQ(withRange3.at("params").at("range").get<double>(), 3.0);

    // RRT-Connect's raw path is made of tree edges, none longer than the range; with range 3 some are longer
    // than the default 2.
    auto longestSegment = [](const json &report)
    {
        double longest = 0.0;
        for (const auto &r : report.at("runs"))
        {
            const auto path = pathOf(r);
            for (std::size_t i = 1; i < path.size(); ++i)
                longest = std::max(longest, std::hypot(path[i][0] - path[i - 1][0], path[i][1] - path[i - 1][1]));
        }
        return longest;
    };
    EXPECT_LE(longestSegment(byDefault), 2.0 + 1e-9);
    EXPECT_LE(longestSegment(withRange3), 3.0 + 1e-9);
    EXPECT_GT(longestSegment(withRange3), 2.0 + 1e-6);
    for (const auto &r : withRange3.at("runs"))
        expectValidRun(r, scenario);
}

class PlanWithPlanner : public ::testing::TestWithParam<std::string>
{
};

TEST_P(PlanWithPlanner, SolvesT3WithACollisionFreePath)
{
    ScratchDir dir;
    const auto scenario = bgonav::loadScenario(cli_test::sourceFile(kT3));
    const auto run = runTool(dir, "plan " + quoted(cli_test::sourceFile(kT3)) + " -q --planner " + GetParam() +
                                      " --runs 2 --time-limit 0.5 --json plan.json --svg plan.svg");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const json report = readJson(dir.file("plan.json"));
    EXPECT_EQ(report.at("planner"), GetParam());
    for (const auto &r : report.at("runs"))
        expectValidRun(r, scenario);
    EXPECT_NE(cli_test::readText(dir.file("plan.svg")).find("<polyline"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Planners, PlanWithPlanner,
                         ::testing::Values("bgo-rrt", "bgo-rrt-connect", "rrt", "rrt-connect", "rrt-star", "prm"),
                         [](const auto &info)
                         {
                             std::string name = info.param;
                             std::replace(name.begin(), name.end(), '-', '_');
                             return name;
                         });

TEST(PlanCommand, EveryScenarioOfTheThesisIsSolvedByItsDefaultPlanner)
{
    for (const std::string map :
         {"maps/t1_narrow_corridor.yaml", "maps/t2_complex_obstacles.yaml", "maps/t3_bidirectional.yaml"})
    {
        SCOPED_TRACE(map);
        ScratchDir dir;
        const auto scenario = bgonav::loadScenario(cli_test::sourceFile(map));
        const auto run = runTool(dir, "plan " + quoted(cli_test::sourceFile(map)) + " -q --runs 2 --json p.json");
        ASSERT_EQ(run.exitCode, 0) << run.err;
        const json report = readJson(dir.file("p.json"));
        for (const auto &r : report.at("runs"))
            expectValidRun(r, scenario);
    }
}

TEST(PlanCommand, A3DMapScenarioPlansRepeatablyInItsVoxelsAndDrawsATopView)
{
    ScratchDir dir;
    const std::string forest = cli_test::sourceFile("maps/forest0.yaml");
    const bgonav::Scenario scenario = bgonav::loadScenario(forest);
    const std::string base = "plan " + quoted(forest) + " -q --runs 2 --seed 5";
    const auto first = runTool(dir, base + " --json a.json --svg a.svg");
    ASSERT_EQ(first.exitCode, 0) << first.err;
    EXPECT_EQ(first.err, "");  // liboctomap's progress line is not passed on
    ASSERT_EQ(runTool(dir, base + " --json b.json").exitCode, 0);
    const json a = readJson(dir.file("a.json")), b = readJson(dir.file("b.json"));
    for (std::size_t i = 0; i < 2; ++i)
    {
        ASSERT_TRUE(a["runs"][i]["solved"].get<bool>());
        const auto path = pathOf(a["runs"][i]);
        EXPECT_EQ(path, pathOf(b["runs"][i])) << "run " << i;
        ASSERT_EQ(path.front().size(), 3u);
        for (int k = 0; k < 3; ++k)
        {
            EXPECT_NEAR(path.front()[k], scenario.start[k], 1e-9);
            EXPECT_NEAR(path.back()[k], scenario.goal[k], 1e-9);
        }
        // Every segment keeps the planning radius from every box of the scenario (checked without the World).
        for (std::size_t j = 1; j < path.size(); ++j)
        {
            const Eigen::Vector3d a(path[j - 1][0], path[j - 1][1], path[j - 1][2]);
            const Eigen::Vector3d b(path[j][0], path[j][1], path[j][2]);
            for (const bgonav::Box &box : scenario.boxes)
                ASSERT_GE(box_clearance::segmentBoxDistance(a, b, box), scenario.planningRadius() - 1e-9)
                    << "run " << i << " segment " << j;
        }
    }
    const std::string svg = cli_test::readText(dir.file("a.svg"));
    // One rectangle per merged box besides the white background and the bounds' outline; the in-band ones dark.
    std::size_t rects = 0;
    for (std::size_t at = svg.find("<rect"); at != std::string::npos; at = svg.find("<rect", at + 1))
        ++rects;
    EXPECT_EQ(rects, scenario.boxes.size() + 2);
    EXPECT_NE(svg.find("#404040"), std::string::npos);

    const auto sim = runTool(dir, "sim " + quoted(forest) + " --global bgo-rrt-connect --local ea-dwa --runs 1");
    EXPECT_EQ(sim.exitCode, 1);
    EXPECT_NE(sim.err.find("forest0.yaml: map: the simulation flies in the plane, but this scenario's map is 3D"),
              std::string::npos)
        << sim.err;
}
