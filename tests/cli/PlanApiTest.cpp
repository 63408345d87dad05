// The harness API behind `bgonav plan`: PlanRunner, the path figures, SvgWriter's y-up transform and
// OmplPathAdapter, used directly (sim, bench and reproduce build on them).

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "CliTestSupport.h"
#include "bgonav/harness/OmplPathAdapter.h"
#include "bgonav/harness/PlanRunner.h"
#include "bgonav/harness/SvgWriter.h"
#include "bgonav/world/Errors.h"

namespace
{
    bgonav::Scenario wallScenario()
    {
        bgonav::Scenario scenario;
        scenario.dimension = 2;
        scenario.bounds.min = {0, 0, 0};
        scenario.bounds.max = {30, 30, 0};
        scenario.boxes.push_back({{10, 0, 0}, {12, 25, 0}});
        scenario.start = {2, 2, 0};
        scenario.goal = {25, 2, 0};
        scenario.uavRadius = 0.5;
        scenario.inflation = 0.5;
        return scenario;
    }
}  // namespace

TEST(PathFigures, LengthAndTurnOfKnownPolylines)
{
    const std::vector<Eigen::Vector3d> square{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    EXPECT_DOUBLE_EQ(bgonav::polylineLength(square), 3.0);
    EXPECT_NEAR(bgonav::polylineTurnDegrees(square), 180.0, 1e-9);
    // A left then a right turn add up; a repeated point does not count as a turn.
    const std::vector<Eigen::Vector3d> zigzag{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 1, 0}, {3, 1, 0}};
    EXPECT_NEAR(bgonav::polylineTurnDegrees(zigzag), 90.0, 1e-9);
    const std::vector<Eigen::Vector3d> straight{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}};
    EXPECT_NEAR(bgonav::polylineTurnDegrees(straight), 0.0, 1e-9);
    EXPECT_NEAR(bgonav::polylineLength(straight), 2.0 * std::sqrt(3.0), 1e-12);
}

TEST(PlanRunner, SolvesAroundAWallWithTheWallKeptAtThePlanningRadius)
{
    const bgonav::PlanRunner runner(wallScenario());
    bgonav::PlanRequest request;
    request.planner = "rrt-connect";
    request.timeLimit = 2.0;
    request.keepTree = true;
    const bgonav::PlanResult result = runner.run(request, 3);
    ASSERT_TRUE(result.solved) << result.statusText;
    EXPECT_EQ(result.seed, 3u);
    EXPECT_TRUE(result.pathValid);
    EXPECT_TRUE(result.path.front().isApprox(Eigen::Vector3d(2, 2, 0)));
    EXPECT_TRUE(result.path.back().isApprox(Eigen::Vector3d(25, 2, 0)));
    const cli_test::Rect wall{10, 0, 12, 25};
    bool overTheWall = false;
    for (std::size_t i = 1; i < result.path.size(); ++i)
    {
        const auto &a = result.path[i - 1], &b = result.path[i];
        EXPECT_GT(cli_test::segmentRectDistance(a.x(), a.y(), b.x(), b.y(), wall), 1.0);
        overTheWall = overTheWall || b.y() > 26.0;
    }
    EXPECT_TRUE(overTheWall);  // the only way round
    EXPECT_NEAR(result.length, bgonav::polylineLength(result.path), 1e-12);
    EXPECT_EQ(result.tree.size(), result.edges);
    EXPECT_GT(result.vertices, 2u);
    EXPECT_EQ(result.params.at("range") != "", true);
}

TEST(PlanRunner, StartAndGoalOverridesAndRefusedRequests)
{
    const bgonav::PlanRunner runner(wallScenario());
    bgonav::PlanRequest request;
    request.planner = "rrt-connect";
    request.start = Eigen::Vector3d(2, 20, 0);
    request.goal = Eigen::Vector3d(5, 5, 0);
    const auto result = runner.run(request, 5);
    ASSERT_TRUE(result.solved);
    EXPECT_TRUE(result.path.front().isApprox(Eigen::Vector3d(2, 20, 0)));
    EXPECT_TRUE(result.path.back().isApprox(Eigen::Vector3d(5, 5, 0)));

    EXPECT_THROW(runner.run(request, 0), bgonav::InputError);
    request.params["no_such_parameter"] = "1";
    EXPECT_THROW(runner.run(request, 1), bgonav::InputError);
    request.params.clear();
    request.defaults["no_such_parameter"] = "1";  // defaults apply only where the planner has the key
    EXPECT_TRUE(runner.run(request, 1).solved);
    request.planner = "no-such-planner";
    EXPECT_THROW(runner.run(request, 1), bgonav::InputError);
}

TEST(PlanRunner, InvalidOverridesAreReportedByThePlannerNotThrown)
{
    const bgonav::PlanRunner runner(wallScenario());
    bgonav::PlanRequest request;
    request.planner = "rrt-connect";
    request.timeLimit = 0.5;
    request.start = Eigen::Vector3d(11, 5, 0);  // inside the wall
    bgonav::PlanResult result;
    ASSERT_NO_THROW(result = runner.run(request, 3));
    EXPECT_FALSE(result.solved);
    EXPECT_EQ(result.status, ompl::base::PlannerStatus::INVALID_START);

    // RRTConnect keeps trying to sample the goal until the time limit (TIMEOUT): a failed run all the same.
    request.start.reset();
    request.goal = Eigen::Vector3d(11, 5, 0);
    request.timeLimit = 0.1;
    ASSERT_NO_THROW(result = runner.run(request, 3));
    EXPECT_FALSE(result.solved);
    EXPECT_TRUE(result.path.empty());
}

TEST(PlanRunner, SameSeedSamePathInOneProcess)
{
    const bgonav::PlanRunner runner(wallScenario());
    bgonav::PlanRequest request;
    request.planner = "rrt";
    const auto first = runner.run(request, 21);
    runner.run(request, 22);
    const auto again = runner.run(request, 21);
    ASSERT_TRUE(first.solved && again.solved);
    ASSERT_EQ(first.path.size(), again.path.size());
    for (std::size_t i = 0; i < first.path.size(); ++i)
        EXPECT_EQ(first.path[i], again.path[i]);
}

TEST(PlannerSettings, ReadsThePlannerBlock)
{
    cli_test::ScratchDir dir;
    cli_test::writeText(dir.file("s.yaml"), "bounds: [0, 0, 1, 1]\nplanner: {name: bgo-rrt, range: 2, attraction: 1.5}\n");
    const auto settings = bgonav::readPlannerSettings(dir.file("s.yaml"));
    ASSERT_TRUE(settings.name.has_value());
    EXPECT_EQ(*settings.name, "bgo-rrt");
    EXPECT_EQ(settings.params.size(), 2u);
    EXPECT_EQ(settings.params.at("attraction"), "1.5");
    cli_test::writeText(dir.file("n.yaml"), "bounds: [0, 0, 1, 1]\n");
    EXPECT_TRUE(bgonav::readPlannerSettings(dir.file("n.yaml")).params.empty());
    cli_test::writeText(dir.file("bad.yaml"), "planner: [1, 2]\n");
    EXPECT_THROW(bgonav::readPlannerSettings(dir.file("bad.yaml")), bgonav::InputError);
}

TEST(PlannerSettings, AKeyOfAnotherPlannerIsKeptAndAKeyOfNoPlannerIsAnError)
{
    cli_test::ScratchDir dir;
    // `ants` belongs to aco only: a default for that planner, kept though the block names bgo-rrt.
    cli_test::writeText(dir.file("other.yaml"), "bounds: [0, 0, 1, 1]\nplanner: {name: bgo-rrt, ants: 5}\n");
    EXPECT_EQ(bgonav::readPlannerSettings(dir.file("other.yaml")).params.at("ants"), "5");
    cli_test::writeText(dir.file("typo.yaml"), "bounds: [0, 0, 1, 1]\nplanner: {name: bgo-rrt, rnage: 2}\n");
    try
    {
        bgonav::readPlannerSettings(dir.file("typo.yaml"));
        ADD_FAILURE() << "a parameter no planner declares was accepted";
    }
    catch (const bgonav::InputError &e)
    {
        EXPECT_EQ(e.file(), dir.file("typo.yaml"));
        EXPECT_EQ(e.field(), "planner.rnage");
        EXPECT_NE(std::string(e.what()).find("no planner has a parameter 'rnage' (did you mean 'range'?)"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find(", range,"), std::string::npos) << e.what();
    }
}

TEST(SvgWriter, MapsWorldToPixelsWithYUp)
{
    bgonav::Box view;
    view.min = {0, 0, 0};
    view.max = {100, 50, 0};
    const bgonav::SvgWriter svg(view, 200.0, 0.0);
    EXPECT_DOUBLE_EQ(svg.pixelsPerMetre(), 2.0);
    EXPECT_TRUE(svg.toPixels({0, 0}).isApprox(Eigen::Vector2d(0, 100)));   // bottom left
    EXPECT_TRUE(svg.toPixels({100, 50}).isApprox(Eigen::Vector2d(200, 0)));  // top right
}

TEST(SvgWriter, WritesEveryShapeAndEscapesText)
{
    bgonav::Box view;
    view.min = {0, 0, 0};
    view.max = {10, 10, 0};
    bgonav::SvgWriter svg(view);
    bgonav::Box box;
    box.min = {1, 1, 0};
    box.max = {2, 3, 0};
    svg.addBox(box, {"black", 1.0, "gray"}, 0.5);
    svg.addPolyline(std::vector<Eigen::Vector2d>{{0, 0}, {5, 5}}, {"blue", 2.0});
    svg.addSegments({{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 0)}}, {"red", 0.5});
    svg.addCircle({5, 5}, 1.0, {"green"});
    svg.addText({1, 1}, "a < b & c");
    svg.addCaption("caption");
    const std::string text = svg.str();
    EXPECT_EQ(text.rfind("<svg", 0), 0u);
    for (const char *part : {"<rect", "rx=", "<polyline", "<path d=\"M", "<circle", "a &lt; b &amp; c", "caption",
                             "</svg>"})
        EXPECT_NE(text.find(part), std::string::npos) << part;
    cli_test::ScratchDir dir;
    svg.write(dir.file("x.svg"));
    EXPECT_EQ(cli_test::readText(dir.file("x.svg")), text);
    EXPECT_THROW(svg.write("/nonexistent_dir/x.svg"), bgonav::InputError);
}

TEST(OmplPathAdapter, RoundTripThroughPathGeometric)
{
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(3);
    space->setBounds(-10, 10);
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    const std::vector<Eigen::Vector3d> points{{0, 0, 0}, {1, 2, 3}, {-4, 5, 6}};
    const auto path = bgonav::toPathGeometric(si, points);
    ASSERT_EQ(path.getStateCount(), 3u);
    EXPECT_EQ(bgonav::pathPoints3(path), points);
    const auto planar = bgonav::pathPoints2(path);
    EXPECT_TRUE(planar[2].isApprox(Eigen::Vector2d(-4, 5)));
    EXPECT_EQ(bgonav::toSpatial(planar)[1], Eigen::Vector3d(1, 2, 0));
}
