#include <gtest/gtest.h>

#include <cmath>

#include "ShuttleWorld.h"
#include "TestWorlds.h"
#include "bgonav/dwa/MoverTracker.h"
#include "bgonav/dwa/SpaceTimePlanner.h"

using namespace bgonav::dwa;
using bgonav::dwa::test::BoxClearance;
using bgonav::dwa::test::Shuttle;

namespace
{
    Config t4Config()
    {
        Config c = makePreset("ea-dwa");
        c.radius = 0.25;
        return c;
    }

    /** The forecast of a shuttle whose track is fully known (both ends seen), as the controller has it. */
    MoverForecast knownForecast(const Config &c, const Shuttle &s, double step, std::size_t count)
    {
        MoverTracker tracker(c);
        PerceivedObstacle o;
        o.id = 0;
        o.halfSize = Eigen::Vector2d::Constant(0.5 * s.size);
        TrackKnowledge k;
        k.axis = (s.to - s.from).normalized();
        k.hasAxis = true;
        k.low = std::min(s.from.dot(k.axis), s.to.dot(k.axis));
        k.high = std::max(s.from.dot(k.axis), s.to.dot(k.axis));
        k.lowIsEnd = k.highIsEnd = true;
        k.speed = s.speed;
        o.centre = s.centre(0.0);
        o.velocity = (s.centre(0.05) - s.centre(0.0)) / 0.05;
        k.direction = o.velocity.dot(k.axis) > 0.0 ? 1 : -1;
        return tracker.forecastOne(o, &k, step, count);
    }

    std::vector<MoverForecast> forecastsOf(const Config &c, const std::vector<Shuttle> &shuttles)
    {
        const auto count = static_cast<std::size_t>(std::ceil(c.spacetime_horizon / c.spacetime_step)) + 1;
        std::vector<MoverForecast> out;
        for (const Shuttle &s : shuttles)
            out.push_back(knownForecast(c, s, c.spacetime_step, count));
        return out;
    }
}  // namespace

TEST(SpaceTimePlanner, WithoutMoversGoesStraightWithoutWaiting)
{
    const Config c = t4Config();
    BoxClearance world;
    SpaceTimePlanner planner(c, world);
    const SpaceTimePlan plan = planner.plan({0.0, 0.0}, 0.0, {6.0, 0.0}, {});
    ASSERT_TRUE(plan.found);
    EXPECT_EQ(plan.waypoints.front().position, Eigen::Vector2d(0.0, 0.0));
    EXPECT_EQ(plan.waypoints.back().position, Eigen::Vector2d(6.0, 0.0));
    for (double t = 0.0; t < plan.arrival(); t += 0.1)
        EXPECT_FALSE(plan.waitingAt(t)) << t;
    // From rest at 0.2 m/s^2 the 6 m take at least sqrt(2 * 6 / 0.2) = 7.7 s.
    EXPECT_GE(plan.arrival(), std::sqrt(2.0 * 6.0 / c.max_accel) - 1e-6);
    for (const TimedWaypoint &w : plan.waypoints)
        EXPECT_LE(std::abs(w.position.y()), 0.5);
}

TEST(SpaceTimePlanner, LetsAShuttleCrossingTheWayPassAndStaysClearOfItsForecast)
{
    const Config c = t4Config();
    BoxClearance world({{-20.0, 3.0, 20.0, 5.0}, {-20.0, -5.0, 20.0, -3.0}});  // a corridor 6 m wide along x
    // A shuttle patrols across the corridor at x = 2.5, timed to be where the straight run crosses its track.
    const Shuttle s{{2.5, -1.5}, {2.5, 2.5}, 0.8, 0.3, 0.0};
    const auto forecasts = forecastsOf(c, {s});
    SpaceTimePlanner planner(c, world);
    const SpaceTimePlan free = planner.plan({0.0, 0.0}, 0.0, {6.0, 0.0}, {});
    const SpaceTimePlan plan = planner.plan({0.0, 0.0}, 0.0, {6.0, 0.0}, forecasts);
    ASSERT_TRUE(free.found);
    ASSERT_TRUE(plan.found);
    for (double t = 0.0; t <= plan.arrival(); t += 0.05)
    {
        const Eigen::Vector2d p = plan.positionAt(t);
        // Clear of the forecast box at that time, and of the true box, by the test's own geometry.
        const ForecastBox &box = forecasts[0].at(t);
        const double dx = std::max(std::abs(p.x() - box.centre.x()) - box.halfSize.x(), 0.0);
        const double dy = std::max(std::abs(p.y() - box.centre.y()) - box.halfSize.y(), 0.0);
        EXPECT_GT(std::hypot(dx, dy), c.radius) << "t = " << t;
        EXPECT_GT(bgonav::dwa::test::discToShuttle(p, c.radius, s, t), 0.0) << "t = " << t;
    }
    // The plan made without the shuttle would meet it: the search had something to decide.
    bool freeHits = false;
    for (double t = 0.0; t <= free.arrival(); t += 0.05)
        freeHits = freeHits || bgonav::dwa::test::discToShuttle(free.positionAt(t), c.radius, s, t) <= 0.0;
    EXPECT_TRUE(freeHits);
    EXPECT_EQ(plan.waypoints.back().position, Eigen::Vector2d(6.0, 0.0));
}

TEST(SpaceTimePlanner, FindsNothingWhenTheTargetIsNeverFree)
{
    const Config c = t4Config();
    BoxClearance world;
    // A shuttle whose track covers the target with a 3 m box: the target's cell is never safe.
    const Shuttle s{{5.8, 0.0}, {6.2, 0.0}, 3.0, 0.2, 0.0};
    SpaceTimePlanner planner(c, world);
    const SpaceTimePlan plan = planner.plan({0.0, 0.0}, 0.0, {6.0, 0.0}, forecastsOf(c, {s}));
    EXPECT_FALSE(plan.found);
    // No interval of the target lasts the goal hold: the search gives up before expanding anything.
    EXPECT_EQ(plan.expansions, 0u);
}

// The bound of a search without solution: a target walled off by statics is known unreachable from the static
// grid distance alone, so not one state is expanded (an unbounded search expands every state it can reach).
TEST(SpaceTimePlanner, StopsAtOnceWhenTheTargetIsWalledOff)
{
    const Config c = t4Config();
    BoxClearance world({{4.0, -2.0, 8.0, -1.2}, {4.0, 1.2, 8.0, 2.0}, {4.0, -2.0, 4.8, 2.0}, {7.2, -2.0, 8.0, 2.0}});
    SpaceTimePlanner planner(c, world);
    const Shuttle s{{2.0, -3.0}, {2.0, 3.0}, 0.8, 0.5, 0.0};
    const SpaceTimePlan plan = planner.plan({0.0, 0.0}, 0.0, {6.0, 0.0}, forecastsOf(c, {s}));
    EXPECT_FALSE(plan.found);
    EXPECT_EQ(plan.expansions, 0u);
    EXPECT_TRUE(std::isinf(plan.unhinderedArrival));
}

// A target safe only until some time that the UAV cannot reach by then even at full speed: nothing to search.
TEST(SpaceTimePlanner, StopsAtOnceWhenTheTargetCannotBeReachedWhileItIsSafe)
{
    Config c = t4Config();
    BoxClearance world;
    // A mover parked on nothing until 3 s, then standing on the target for ever (the last instant holds).
    MoverForecast parked;
    parked.step = c.spacetime_step;
    const auto count = static_cast<std::size_t>(std::ceil(c.spacetime_horizon / c.spacetime_step)) + 1;
    for (std::size_t k = 0; k < count; ++k)
    {
        ForecastBox b;
        b.centre = k * parked.step < 3.0 ? Eigen::Vector2d(20.0, 20.0) : Eigen::Vector2d(10.0, 0.0);
        b.halfSize = Eigen::Vector2d::Constant(1.0);
        parked.boxes.push_back(b);
    }
    SpaceTimePlanner planner(c, world);
    const SpaceTimePlan plan = planner.plan({0.0, 0.0}, 0.0, {10.0, 0.0}, {parked});
    EXPECT_FALSE(plan.found);
    EXPECT_EQ(plan.expansions, 0u);
    // 10 m from rest at 0.2 m/s^2 take sqrt(2 * 10 / 0.2) = 10 s.
    EXPECT_NEAR(plan.unhinderedArrival, 10.0, 1.0);
}

// A corridor closed for ever by a parked mover: no state past the forecast's end is searched (from then on the
// movers stand still and the target is cut off), so the search ends well inside its budget.
TEST(SpaceTimePlanner, GivesUpWithinTheForecastWhenTheWayIsClosedForEver)
{
    const Config c = t4Config();
    BoxClearance world({{-20.0, 1.5, 20.0, 3.0}, {-20.0, -3.0, 20.0, -1.5}});  // a corridor 3 m wide along x
    MoverForecast parked;
    parked.step = c.spacetime_step;
    const auto count = static_cast<std::size_t>(std::ceil(c.spacetime_horizon / c.spacetime_step)) + 1;
    parked.boxes.assign(count, ForecastBox{Eigen::Vector2d(5.0, 0.0), Eigen::Vector2d(0.5, 1.5)});
    SpaceTimePlanner planner(c, world);
    const SpaceTimePlan plan = planner.plan({0.0, 0.0}, 0.0, {10.0, 0.0}, {parked});
    EXPECT_FALSE(plan.found);
    EXPECT_GT(plan.expansions, 0u);
    EXPECT_LT(plan.expansions, SpaceTimePlanner::kMaxExpansions);
    EXPECT_TRUE(std::isfinite(plan.unhinderedArrival));
}

TEST(SpaceTimePlanner, AMovingStartKeepsItsSpeedBounds)
{
    const Config c = t4Config();
    BoxClearance world;
    SpaceTimePlanner planner(c, world);
    const SpaceTimePlan plan = planner.plan({0.0, 0.0}, c.max_speed, {8.0, 0.0}, {});
    ASSERT_TRUE(plan.found);
    // Already at full speed: no faster than max_speed, so no sooner than 8 m / 2 m/s.
    EXPECT_GE(plan.arrival(), 8.0 / c.max_speed - 1e-6);
    EXPECT_LT(plan.arrival(), 8.0 / c.max_speed + 1.0);
}
