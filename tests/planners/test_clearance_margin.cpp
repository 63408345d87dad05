// Clearance margin of post-processing (PostProcessingSteps::clearanceMargin, parameter clearance_margin): with
// OMPL's discrete motion validator the paths of BGO-RRT-Connect must stay valid when their motions are sampled
// more finely than the validator did; with the exact world validator the margin is kept exactly.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "bgonav/ompl_plugins/BGORRTConnect.h"
#include "bgonav/ompl_plugins/ClearanceMargin.h"
#include "bgonav/ompl_plugins/WorldValidity.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    struct Rect
    {
        double x0, y0, x1, y1;
    };

    // A 10 x 10 room with a staggered set of pillars the robot has to weave through.
    const std::vector<Rect> kPillars{{2., 0., 3., 6.}, {5., 4., 6., 10.}, {7.5, 1., 8.5, 5.},
                                     {3.8, 7., 4.4, 8.5}, {0.8, 7.5, 1.6, 8.3}};
    constexpr double kHalfLength = 0.4, kHalfWidth = 0.15;

    /** The oriented rectangle of the robot at (x, y, yaw) overlaps none of the pillars (separating axes). */
    bool robotFree(double x, double y, double yaw)
    {
        const double c = std::cos(yaw), s = std::sin(yaw);
        const double ex = std::abs(c) * kHalfLength + std::abs(s) * kHalfWidth;  // half extent along x
        const double ey = std::abs(s) * kHalfLength + std::abs(c) * kHalfWidth;
        for (const Rect &r : kPillars)
        {
            const double cx = 0.5 * (r.x0 + r.x1), cy = 0.5 * (r.y0 + r.y1);
            const double hx = 0.5 * (r.x1 - r.x0), hy = 0.5 * (r.y1 - r.y0);
            const double dx = cx - x, dy = cy - y;
            if (std::abs(dx) > ex + hx || std::abs(dy) > ey + hy)
                continue;  // separated along a world axis
            // the robot's own axes
            const double alongL = std::abs(dx * c + dy * s), alongW = std::abs(-dx * s + dy * c);
            const double boxOnL = hx * std::abs(c) + hy * std::abs(s), boxOnW = hx * std::abs(s) + hy * std::abs(c);
            if (alongL > kHalfLength + boxOnL || alongW > kHalfWidth + boxOnW)
                continue;
            return false;
        }
        return true;
    }

    ob::SpaceInformationPtr se2Room()
    {
        auto space = std::make_shared<ob::SE2StateSpace>();
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0.);
        bounds.setHigh(10.);
        space->setBounds(bounds);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker(
            // The space, not si: a checker holding si would keep it alive for ever (a shared_ptr cycle).
            [space](const ob::State *state)
            {
                const auto *se2 = state->as<ob::SE2StateSpace::StateType>();
                return space->satisfiesBounds(state) && robotFree(se2->getX(), se2->getY(), se2->getYaw());
            });
        si->setStateValidityCheckingResolution(0.01);  // OMPL's default, with its DiscreteMotionValidator
        si->setup();
        return si;
    }

    /** Motions of the path sampled at `spacing` (in the space's distance), every sample checked. */
    int invalidSamples(const og::PathGeometric &path, double spacing)
    {
        const ob::SpaceInformationPtr &si = path.getSpaceInformation();
        ob::State *probe = si->allocState();
        int invalid = 0;
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const double d = si->distance(path.getState(i), path.getState(i + 1));
            const int steps = std::max(1, static_cast<int>(std::ceil(d / spacing)));
            for (int k = 0; k <= steps; ++k)
            {
                si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1),
                                                 static_cast<double>(k) / steps, probe);
                invalid += si->isValid(probe) ? 0 : 1;
            }
        }
        si->freeState(probe);
        return invalid;
    }

    /** Restarts OMPL's seed sequence without its "already started" message. */
    void reseed(std::uint32_t seed)
    {
        const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        ompl::RNG::setSeed(seed);
        ompl::msg::setLogLevel(level);
    }

    /** BGO-RRT-Connect's path from the lower left to the upper right corner of the room, or none; processed =
        false returns the trees' own path (post-processing draws no random numbers, so it is the same tree). */
    std::shared_ptr<og::PathGeometric> planRoom(const ob::SpaceInformationPtr &si, std::uint32_t seed,
                                                double margin, bool processed = true)
    {
        reseed(seed);
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<ob::SE2StateSpace> start(si), goal(si);
        start->setXY(1., 1.);
        start->setYaw(0.);
        goal->setXY(9.2, 9.2);
        goal->setYaw(1.57);
        pdef->setStartAndGoalStates(start, goal);
        bgonav::BGORRTConnect planner(si);
        planner.setClearanceMargin(margin);
        planner.setPrune(processed);
        planner.setSmooth(processed);
        planner.setProblemDefinition(pdef);
        planner.setup();
        if (planner.solve(ob::timedPlannerTerminationCondition(10.)) != ob::PlannerStatus::EXACT_SOLUTION)
            return nullptr;
        return std::make_shared<og::PathGeometric>(*pdef->getSolutionPath()->as<og::PathGeometric>());
    }
}  // namespace

TEST(ClearanceMargin, DiscreteValidatorPathsStayValidWhenResampledFinely)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const ob::SpaceInformationPtr si = se2Room();
    // The automatic margin with a discrete validator is half its longest valid segment.
    EXPECT_DOUBLE_EQ(bgonav::resolvedClearanceMargin(*si, bgonav::kAutoClearanceMargin),
                     0.5 * si->getStateSpace()->getLongestValidSegmentLength());
    // The test's own re-check: every motion sampled at 1/7 of the validator's spacing. Post-processing keeps the
    // trees' segments where it finds no shortcut, so a path is held to this where its raw tree path passes it.
    const double spacing = si->getStateSpace()->getLongestValidSegmentLength() / 7.;
    int compared = 0;
    for (std::uint32_t seed = 1; seed <= 10; ++seed)
    {
        const auto raw = planRoom(si, seed, bgonav::kAutoClearanceMargin, false);
        const auto path = planRoom(si, seed, bgonav::kAutoClearanceMargin);
        ASSERT_TRUE(raw && path) << "seed " << seed;
        if (invalidSamples(*raw, spacing) > 0)
            continue;
        ++compared;
        EXPECT_EQ(invalidSamples(*path, spacing), 0) << "seed " << seed;
        EXPECT_LT(path->length(), raw->length()) << "seed " << seed;
    }
    EXPECT_GE(compared, 8);
}

TEST(ClearanceMargin, ExactWorldValidationKeepsTheMarginExactly)
{
    auto world = std::make_shared<bgonav::World>(
        2, bgonav::Box{{0., 0., 0.}, {20., 20., 0.}},
        std::vector<bgonav::Box>{{{4., 0., 0.}, {6., 14., 0.}}, {{10., 6., 0.}, {12., 20., 0.}},
                                 {{14., 2., 0.}, {17., 9., 0.}}});
    constexpr double radius = 0.3, margin = 0.4;
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0., 20.);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    bgonav::useWorld(si, world, radius);
    si->setup();
    EXPECT_EQ(bgonav::resolvedClearanceMargin(*si, bgonav::kAutoClearanceMargin), 0.);
    auto solve = [&](std::uint32_t seed, bool processed)
    {
        reseed(seed);
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<> start(space), goal(space);
        start[0] = 1.;
        start[1] = 1.;
        goal[0] = 19.;
        goal[1] = 19.;
        pdef->setStartAndGoalStates(start, goal);
        bgonav::BGORRTConnect planner(si);
        EXPECT_TRUE(planner.params().setParam("clearance_margin", "0.4"));
        planner.setPrune(processed);
        planner.setSmooth(processed);
        planner.setProblemDefinition(pdef);
        planner.setup();
        EXPECT_EQ(planner.solve(ob::timedPlannerTerminationCondition(10.)), ob::PlannerStatus::EXACT_SOLUTION);
        std::vector<Eigen::Vector3d> points;
        for (const ob::State *state : pdef->getSolutionPath()->as<og::PathGeometric>()->getStates())
            points.push_back(bgonav::statePosition(*space, state));
        return points;
    };
    auto onSegment = [](const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b)
    {
        const Eigen::Vector3d ab = b - a;
        const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-18), 0., 1.);
        return (a + t * ab - p).norm() < 1e-6;
    };
    int closeSegments = 0;
    for (std::uint32_t seed = 1; seed <= 5; ++seed)
    {
        const std::vector<Eigen::Vector3d> raw = solve(seed, false), path = solve(seed, true);
        ASSERT_GE(path.size(), 2u);
        // Every segment keeps the radius; one that does not keep the margin too is a part of a segment of the
        // trees' own path (post-processing keeps those where no shortcut keeps the margin).
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
        {
            ASSERT_TRUE(world->isSegmentFree(path[i], path[i + 1], radius)) << "seed " << seed;
            if (world->isSegmentFree(path[i], path[i + 1], radius + margin - 1e-9))
                continue;
            ++closeSegments;
            bool onTree = false;
            for (std::size_t j = 0; j + 1 < raw.size() && !onTree; ++j)
                onTree = onSegment(path[i], raw[j], raw[j + 1]) && onSegment(path[i + 1], raw[j], raw[j + 1]);
            EXPECT_TRUE(onTree) << "seed " << seed << ", segment " << i << " of " << path.size() - 1;
        }
    }
    std::printf("segments closer than the margin (all on tree segments): %d\n", closeSegments);
}

TEST(ClearanceMargin, ParameterIsValidated)
{
    const ob::SpaceInformationPtr si = se2Room();
    bgonav::BGORRTConnect planner(si);
    EXPECT_DOUBLE_EQ(planner.getClearanceMargin(), bgonav::kAutoClearanceMargin);
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    EXPECT_FALSE(planner.params().setParam("clearance_margin", "-0.5"));
    EXPECT_FALSE(planner.params().setParam("clearance_margin", "-2"));
    EXPECT_FALSE(planner.setClearanceMargin(std::numeric_limits<double>::quiet_NaN()));
    EXPECT_FALSE(planner.setClearanceMargin(std::numeric_limits<double>::infinity()));
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    EXPECT_DOUBLE_EQ(planner.getClearanceMargin(), bgonav::kAutoClearanceMargin);
    EXPECT_TRUE(planner.params().setParam("clearance_margin", "0.05"));
    EXPECT_DOUBLE_EQ(planner.getClearanceMargin(), 0.05);
    EXPECT_TRUE(planner.params().setParam("clearance_margin", "-1"));
    EXPECT_DOUBLE_EQ(planner.getClearanceMargin(), bgonav::kAutoClearanceMargin);
    EXPECT_EQ(bgonav::resolvedClearanceMargin(*si, 0.25), 0.25);
}
