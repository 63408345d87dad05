#include <gtest/gtest.h>

#include "ShuttleWorld.h"
#include "TestWorlds.h"
#include "bgonav/dwa/DwaController.h"

using namespace bgonav::dwa;
using bgonav::dwa::test::BoxClearance;
using bgonav::dwa::test::flyAmongShuttles;
using bgonav::dwa::test::Shuttle;
using bgonav::dwa::test::ShuttleRun;

namespace
{
    /** The thesis's T4 set-up (the defaults) with T4's UAV radius and goal tolerance. */
    Config t4(const std::string &preset = "ea-dwa")
    {
        Config c = makePreset(preset);
        c.radius = 0.25;
        c.goal_tolerance = 0.3;
        return c;
    }

    ShuttleRun fly(const Config &c, const BoxClearance &world, const Eigen::Vector2d &goal,
                   const std::vector<Shuttle> &shuttles, double heading, double timeLimit = 120.0)
    {
        DwaController controller(c, world);
        controller.setKeyPoints({goal});
        UavState start;
        start.heading = heading;
        return flyAmongShuttles(controller, start, shuttles, timeLimit);
    }
}  // namespace

// The frozen-robot case: the start is ringed by two tracks, so every place the UAV could stop is a place some
// mover reaches at some time. It must still leave, through a gap, and never touch a mover (checked against
// the shuttles' true motion at every sub-step).
TEST(SpaceTimeLayer, LeavesAStartRingedByTwoTracksWithoutContact)
{
    BoxClearance world;
    const std::vector<Shuttle> ring{{{1.9, -2.0}, {1.9, 5.0}, 0.8, 0.5, 0.0},
                                    {{-2.0, 1.9}, {5.0, 1.9}, 0.8, 0.5, 0.5},
                                    {{6.0, 2.0}, {6.0, 7.0}, 0.7, 0.4, 0.3}};
    const ShuttleRun run = fly(t4(), world, {10.0, 8.0}, ring, 0.67);
    EXPECT_TRUE(run.reached);
    EXPECT_GT(run.minDistance, 0.0);
}

// A shuttle patrols across a corridor too narrow to pass it: the UAV has to wait for the gap, then go.
TEST(SpaceTimeLayer, WaitsForTheGapAtACrossingAndGoes)
{
    BoxClearance world({{-5.0, 1.6, 15.0, 3.0}, {-5.0, -3.0, 15.0, -1.6}});
    const std::vector<Shuttle> crossing{{{5.0, 1.1}, {5.0, -1.1}, 1.0, 0.2, 0.0}};
    const ShuttleRun run = fly(t4(), world, {10.0, 0.0}, crossing, 0.0);
    ASSERT_TRUE(run.reached);
    EXPECT_GT(run.minDistance, 0.0);
    // Before it crossed the track it stood (almost) still at least once after it had got going.
    bool going = false, waited = false;
    for (std::size_t k = 0; k < run.states.size() && run.states[k].x < 4.0; ++k)
    {
        going = going || run.states[k].v > 0.4;
        waited = waited || (going && run.states[k].v < 0.15);
    }
    EXPECT_TRUE(waited);
}
