#include <gtest/gtest.h>

#include "ShuttleWorld.h"
#include "TestWorlds.h"
#include "bgonav/dwa/DwaController.h"
#include "bgonav/world/BoundedClearance.h"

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

    /** A generated layout's map edges (width x height from the origin) as the walls the controller sees, 0.45 m
        beyond them, with the layout's blocks. */
    BoxClearance edgeWalls(double width, double height, std::vector<BoxClearance::Rect> blocks = {})
    {
        const double far = std::max(width, height) + 5.0;
        blocks.push_back({-5.0, -5.0, far, -0.45});
        blocks.push_back({-5.0, height + 0.45, far, far});
        blocks.push_back({-5.0, -5.0, -0.45, far});
        blocks.push_back({width + 0.45, -5.0, far, far});
        return BoxClearance(std::move(blocks));
    }

    /** Flies the T4 set-up from a pose of a generated layout to its goal among its shuttles (120 s) and checks,
        by the test's own geometry, that it arrives without touching a shuttle or a wall. */
    void expectReachesTheGoalClear(const BoxClearance &world, const std::vector<Shuttle> &shuttles,
                                   const Eigen::Vector2d &goal, double x, double y, double heading)
    {
        DwaController controller(t4(), world);
        controller.setKeyPoints({goal});
        UavState start;
        start.x = x;
        start.y = y;
        start.heading = heading;
        const ShuttleRun run = flyAmongShuttles(controller, start, shuttles, 120.0);
        EXPECT_TRUE(run.reached);
        EXPECT_GT(run.minDistance, 0.0);
        for (const UavState &s : run.states)
            EXPECT_GT(bgonav::dwa::test::discToRects(world, s.x, s.y, 0.25), 0.0);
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

// The pocket of a generated layout (t4-like 38, run seed 4): the UAV came to rest beside a block's corner, its
// side 0.1 m from it, facing down the block's flank toward its sub-goal. Every forward rollout would scrape the
// corner and turning on the spot is all that is admissible, so the DWA stood there for the rest of the run. The
// escape turns it out of the pocket and it flies on among the layout's four shuttles.
TEST(SpaceTimeLayer, LeavesAPocketBesideABlockCorner)
{
    const BoxClearance world = edgeWalls(10.18, 10.0, {{7.22, 5.58, 8.30, 6.15}, {8.15, 2.12, 9.03, 3.02}});
    const std::vector<Shuttle> shuttles{{{5.96, 5.52}, {5.96, 8.85}, 0.64, 0.40, 0.985},
                                        {{3.16, 2.23}, {0.69, 4.55}, 0.82, 0.48, 0.089},
                                        {{6.53, 4.80}, {1.22, 4.80}, 0.77, 0.41, 0.537},
                                        {{4.71, 3.19}, {4.71, 9.36}, 0.79, 0.41, 0.425}};
    expectReachesTheGoalClear(world, shuttles, {0.89, 0.66}, 8.52, 6.42, -1.27);
}

// A generated layout's ringed start (t4-like 131, run seed 5, its movers' phases): after 20 s the UAV stood
// beside two tracks with its grid cell within the layer's reach of a mover, so the search had no start, and the
// DWA alone admitted no forward rollout: it stood there for the rest of the run. A UAV at rest now starts the
// search from its own position while that keeps the DWA's margin, leaving it along a move clear of the forecast.
TEST(SpaceTimeLayer, LeavesAPlaceWhoseCellIsUnsafeBesideTwoTracks)
{
    const std::vector<Shuttle> shuttles{{{9.46, 0.42}, {9.46, 3.75}, 0.81, 0.66, 0.714},
                                        {{11.94, 2.90}, {5.74, 2.90}, 0.95, 0.59, 0.648},
                                        {{8.58, 3.85}, {7.03, 6.53}, 0.70, 0.61, 0.765}};
    expectReachesTheGoalClear(edgeWalls(12.43, 10.0), shuttles, {1.32, 7.56}, 12.10, 0.70, 2.575);
}

// The same on t4-like 71, run seed 5: the UAV stood still from 20 s on beside two tracks.
TEST(SpaceTimeLayer, LeavesAPlaceWhoseCellIsUnsafeBetweenTwoCrossingTracks)
{
    const std::vector<Shuttle> shuttles{{{3.32, 9.59}, {3.32, 6.19}, 0.80, 0.59, 0.423},
                                        {{0.33, 6.61}, {4.07, 6.61}, 0.63, 0.64, 0.263},
                                        {{4.67, 7.77}, {4.67, 4.06}, 0.68, 0.61, 0.422},
                                        {{5.85, 5.25}, {11.64, 5.25}, 0.74, 0.58, 0.600}};
    expectReachesTheGoalClear(edgeWalls(13.93, 10.0), shuttles, {13.05, 0.94}, 0.58, 9.37, -0.594);
}

// A generated layout's evasion (t4-like 63, run seed 4, the state and the movers' phases at 40 s): a mover's
// evasion had carried the UAV past the map edge's wall, where a flat clearance of 0 made every move as bad as
// standing still, and it stood there for the rest of the run. With the depth beyond the wall as a negative
// distance the way back in is a move away from the wall: the UAV flies back into the map and on to its goal
// among the layout's three shuttles.
TEST(SpaceTimeLayer, ComesBackFromBeyondTheMapEdgesWall)
{
    const BoxClearance block({{2.78, 8.58, 4.84, 9.82}});  // the layout's block, inflated by 0.1 m
    const bgonav::BoundedClearance world(block, {0.0, 0.0}, {11.40, 10.0}, 0.45);
    const std::vector<Shuttle> shuttles{{{3.29, 0.43}, {3.29, 5.46}, 0.83, 0.65, 0.560},
                                        {{0.41, 2.64}, {7.15, 2.64}, 0.80, 0.45, 0.455},
                                        {{5.83, 7.08}, {10.86, 7.08}, 0.90, 0.43, 0.169}};
    DwaController controller(t4(), world);
    controller.setKeyPoints({{10.35, 9.86}});
    UavState start;
    start.x = 12.05;  // 0.2 m beyond the wall (11.40 + 0.45)
    start.y = 9.24;
    start.heading = 3.03;
    const ShuttleRun run = bgonav::dwa::test::flyAmongShuttles(controller, start, shuttles, 60.0);
    EXPECT_TRUE(run.reached);
    EXPECT_GT(run.minDistance, 0.0);
    // It never went deeper beyond the wall than where it was carried to.
    for (const UavState &s : run.states)
        EXPECT_LE(s.x, 12.05 + 1e-6);
}
