// Closed-loop runs on small scenarios, checked independently of the simulator's own collision code.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "TestScenario.h"
#include "bgonav/harness/SimRunner.h"
#include "bgonav/harness/Simulation.h"
#include "bgonav/world/DistanceField2D.h"
#include "bgonav/world/Errors.h"

using namespace bgonav;
using namespace bgonav::harness;

namespace
{
    const char *kOpen = R"(
bounds: [0, 0, 10, 10]
start: [1, 1]
goal: [9, 9]
boxes: [[2.5, 5.5, 3.5, 6.5]]
inflation: 0.1
uav: {radius: 0.3, max_speed: 1.5, max_yaw_rate: 0.8, max_accel: 0.8, max_yaw_accel: 1.5}
dynamic_obstacles:
  - {size: [0.5, 0.5], from: [8.5, 2], to: [8.5, 4], speed: 0.3}
sensor: {range: 5}
sim: {dt: 0.1, goal_tolerance: 0.3, time_limit: 60}
)";

    double boxDistance(double px, double py, const Eigen::Vector2d &lo, const Eigen::Vector2d &hi)
    {
        const double dx = std::max({lo.x() - px, 0.0, px - hi.x()});
        const double dy = std::max({lo.y() - py, 0.0, py - hi.y()});
        return std::hypot(dx, dy);
    }

    // Exact-by-construction check of one flown step, independent of SweptCollision: the unicycle with
    // constant (v, w) is sampled 2000 times per step (arc between samples <= 2 m/s * 0.1 s / 2000 = 0.1 mm),
    // and the clearance must exceed that sampling gap. Returns the smallest clearance seen.
    double stepClearance(const SimScenario &s, const std::vector<MovingObstacle> &movers,
                         const TrajectorySample &a, const TrajectorySample &b)
    {
        const double dt = b.t - a.t, v = b.v, w = b.w;
        double best = 1e9;
        const int n = 2000;
        for (int i = 0; i <= n; ++i)
        {
            const double t = dt * i / n;
            double x, y;
            if (std::abs(w) < 1e-12)
            {
                x = a.x + v * t * std::cos(a.heading);
                y = a.y + v * t * std::sin(a.heading);
            }
            else
            {
                x = a.x + v / w * (std::sin(a.heading + w * t) - std::sin(a.heading));
                y = a.y - v / w * (std::cos(a.heading + w * t) - std::cos(a.heading));
            }
            for (const Box &box : s.scenario.boxes)
                best = std::min(best, boxDistance(x, y, box.min.head<2>(), box.max.head<2>()) - s.scenario.uavRadius);
            for (const MovingObstacle &o : movers)
            {
                const Eigen::Vector2d c = o.centre(a.t + t), h = o.halfExtents();
                best = std::min(best, boxDistance(x, y, c - h, c + h) - s.scenario.uavRadius);
            }
        }
        return best;
    }

    /** Smallest stepClearance over a whole run, against the movers of its seed. */
    double runClearance(const SimRunner &runner, const Simulation &sim, const RunResult &r)
    {
        const std::vector<MovingObstacle> movers = sim.moversForSeed(r.seed);
        double minClearance = 1e9;
        for (std::size_t i = 1; i < r.trajectory.size(); ++i)
            minClearance = std::min(minClearance, stepClearance(runner.scenario(), movers, r.trajectory[i - 1],
                                                                r.trajectory[i]));
        return minClearance;
    }

    /** The closed-loop runner of a scenario in maps/, and its simulator for the movers' true motion. */
    struct MapRunner
    {
        MapRunner(const std::string &map, const std::string &global)
          : runner(loadSimScenario(std::string(BGONAV_SOURCE_DIR) + "/maps/" + map), request(global))
          , sim(runner.scenario(), runner.world())
        {
        }
        static SimRequest request(const std::string &global)
        {
            SimRequest r;
            r.global = global;
            r.local = "ea-dwa";
            return r;
        }
        SimRunner runner;
        Simulation sim;
    };
}  // namespace

TEST(Simulation, OpenScenarioReachesTheGoalWithoutContactCheckedStepByStep)
{
    const SimScenario scenario = loadSimScenario(writeScenario("open", kOpen));
    for (const char *local : {"ea-dwa"})  // classic dwa orbits this goal (velocity term vs overshoot): see report
    {
        SimRequest request;
        request.global = "none";
        request.local = local;
        SimRunner runner(scenario, request);
        const RunResult r = runner.run(3);
        EXPECT_TRUE(r.success) << local << ": " << r.outcome;
        EXPECT_EQ(r.collisions, 0) << local;
        ASSERT_GE(r.trajectory.size(), 2u);
        const auto &last = r.trajectory.back();
        EXPECT_LE(std::hypot(last.x - 9.0, last.y - 9.0), 0.3 + 1e-9);
        EXPECT_NEAR(r.simTime, last.t, 1e-9);
        // Without a global planner the route is the straight line to the goal, which the start heading faces.
        EXPECT_NEAR(r.routeTurnDeg, 0.0, 1e-9);

        const Simulation sim(runner.scenario(), runner.world());
        const std::vector<MovingObstacle> movers = sim.moversForSeed(3);
        double minClearance = 1e9;
        for (std::size_t i = 1; i < r.trajectory.size(); ++i)
        {
            const auto &a = r.trajectory[i - 1], &b = r.trajectory[i];
            // The flown velocities respect the UAV's limits.
            EXPECT_LE(b.v, 1.5 + 1e-12);
            EXPECT_GE(b.v, 0.0);
            EXPECT_LE(std::abs(b.w), 0.8 + 1e-12);
            EXPECT_LE(std::abs(b.v - a.v), 0.8 * 0.1 + 1e-9);
            EXPECT_LE(std::abs(b.w - a.w), 1.5 * 0.1 + 1e-9);
            minClearance = std::min(minClearance, stepClearance(runner.scenario(), movers, a, b));
            // The recorded obstacle track is the obstacle's true motion.
            EXPECT_NEAR(r.obstacleTracks[0][i].y(), movers[0].centre(b.t).y(), 1e-12);
        }
        EXPECT_GT(minClearance, 1e-4) << local;
        EXPECT_NEAR(r.pathLength, pathLength(r.trajectory), 1e-12);
        EXPECT_GT(r.pathLength, std::hypot(8.0, 8.0) - 0.3 - 1e-6);
    }
}

TEST(Simulation, SameSeedGivesTheSameRunAndSeedsVaryThePhases)
{
    // With a noisy camera so that the sensor's random stream matters too.
    const std::string file = writeScenario("seeded", std::string(kOpen) + R"(
local: {preset: ea-dwa}
)" + "");
    SimScenario scenario = loadSimScenario(file);
    PinholeCamera cam;
    cam.fx = cam.fy = 300;
    cam.cx = 320;
    cam.cy = 240;
    scenario.sensor.camera = cam;
    scenario.sensor.pixelNoise = 3.0;
    SimRequest request;
    request.global = "none";
    SimRunner runner(scenario, request);
    const RunResult a = runner.run(11), b = runner.run(11), c = runner.run(12);
    ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
    for (std::size_t i = 0; i < a.trajectory.size(); ++i)
    {
        // Byte-identical: exact equality of every double.
        EXPECT_EQ(a.trajectory[i].x, b.trajectory[i].x);
        EXPECT_EQ(a.trajectory[i].y, b.trajectory[i].y);
        EXPECT_EQ(a.trajectory[i].heading, b.trajectory[i].heading);
        EXPECT_EQ(a.trajectory[i].v, b.trajectory[i].v);
        EXPECT_EQ(a.trajectory[i].w, b.trajectory[i].w);
    }
    EXPECT_NE(a.obstacleTracks[0][0].y(), c.obstacleTracks[0][0].y());  // phases differ across seeds
    const Simulation sim(runner.scenario(), runner.world());
    EXPECT_EQ(sim.moversForSeed(5)[0].phase, sim.moversForSeed(5)[0].phase);
    EXPECT_NE(sim.moversForSeed(5)[0].phase, sim.moversForSeed(6)[0].phase);
}

TEST(Simulation, BlockedGoalTimesOutAsAFailure)
{
    // The goal sits in a closed room; the straight line start -> goal runs into its wall.
    const std::string file = writeScenario("blocked", R"(
bounds: [0, 0, 10, 10]
start: [1, 1]
goal: [8, 8]
boxes: [[6, 6, 10, 6.3], [6, 6, 6.3, 10], [9.7, 6, 10, 10], [6, 9.7, 10, 10]]
inflation: 0.1
uav: {radius: 0.3, max_speed: 1.5, max_yaw_rate: 0.8, max_accel: 0.8, max_yaw_accel: 1.5}
sim: {dt: 0.1, time_limit: 15, stop_on_collision: false}
)");
    SimRequest request;
    request.global = "none";
    SimRunner runner(loadSimScenario(file), request);
    const RunResult r = runner.run(1);
    EXPECT_FALSE(r.success);
    EXPECT_FALSE(r.reachedGoal);
    EXPECT_EQ(r.outcome, "timeout");
    EXPECT_NEAR(r.simTime, 15.0, 1e-9);
    EXPECT_EQ(r.steps, 150);
}

TEST(Simulation, ContactIsCountedOncePerEpisodeAndStopsTheRunByDefault)
{
    // A mover sweeps across the start at 4 m/s while the UAV barely moves: one pass, about 3 steps in contact.
    const std::string text = R"(
bounds: [0, 0, 10, 10]
start: [2, 2]
goal: [9, 9]
inflation: 0.1
uav: {radius: 0.3, max_speed: 0.01, max_yaw_rate: 0.1, max_accel: 0.01, max_yaw_accel: 0.1}
dynamic_obstacles:
  - {size: [0.5, 0.5], heading: 0, from: [-20, 2], speed: 4}
sim: {dt: 0.1, time_limit: 12, stop_on_collision: STOP}
)";
    std::string keep = text;
    keep.replace(keep.find("STOP"), 4, "false");
    SimRequest request;
    request.global = "none";
    {
        SimRunner runner(loadSimScenario(writeScenario("episode_keep", keep)), request);
        const RunResult r = runner.run(1);
        EXPECT_EQ(r.dynamicCollisions, 1);  // one pass, several steps in contact, one episode
        EXPECT_FALSE(r.success);
        EXPECT_EQ(r.outcome, "timeout");
    }
    std::string stop = text;
    stop.replace(stop.find("STOP"), 4, "true");
    {
        SimRunner runner(loadSimScenario(writeScenario("episode_stop", stop)), request);
        const RunResult r = runner.run(1);
        EXPECT_EQ(r.collisions, 1);
        EXPECT_EQ(r.outcome, "collision");
        EXPECT_LT(r.simTime, 6.0);  // reaches x = 2 after 5.5 s
    }
}

// The shuttles of T4 reverse at the ends of their tracks; EA-DWA's track-learning forecast and its safe stop among
// movers must keep every run free of contact (counted by the simulator's swept check) and bring it to the goal.
TEST(Simulation, EaDwaFliesT4AmongReversingShuttlesWithoutContact)
{
    MapRunner t4("t4_dynamic_small.yaml", "none");
    for (std::uint64_t seed = 1; seed <= 8; ++seed)
    {
        const RunResult r = t4.runner.run(seed);
        EXPECT_EQ(r.collisions, 0) << "seed " << seed;
        EXPECT_TRUE(r.success) << "seed " << seed << ": " << r.outcome;
        // Checked independently of the simulator: every flown step against the movers' true motion, and the end.
        ASSERT_GE(r.trajectory.size(), 2u);
        EXPECT_GT(runClearance(t4.runner, t4.sim, r), 1e-4) << "seed " << seed;
        const auto &last = r.trajectory.back();
        EXPECT_LE(std::hypot(last.x - 10.0, last.y - 8.0), 0.3 + 1e-9) << "seed " << seed;
    }
}

TEST(Simulation, EaDwaFliesT6WithoutFlyingFarBeyondItsGlobalPath)
{
    // Seeds on which EA-DWA once flew 2.2-2.7 times its global path's length (a U-turn it could not make in
    // the corridor, a key point it had gone round) and seed 7, which a yield without the closing test kept
    // waiting for good beside a shuttling mover. All 100 seeds of T6 now stay within 1.33 times.
    MapRunner t6("t6_fusion_dynamic.yaml", "bgo-rrt-connect");
    for (std::uint64_t seed : {7, 16, 71, 74, 92, 97})
    {
        const RunResult r = t6.runner.run(seed);
        EXPECT_TRUE(r.success) << "seed " << seed << ": " << r.outcome;
        ASSERT_GE(r.globalPath.size(), 2u) << "seed " << seed;
        double planned = 0.0;
        for (std::size_t i = 1; i < r.globalPath.size(); ++i)
            planned += (r.globalPath[i] - r.globalPath[i - 1]).norm();
        EXPECT_LE(r.pathLength, 1.5 * planned) << "seed " << seed << ": flew " << r.pathLength << " m for a "
                                                << planned << " m path";
        // Checked independently of the simulator: the length of the flown samples, every flown step against the
        // movers' true motion, and the end.
        ASSERT_GE(r.trajectory.size(), 2u) << "seed " << seed;
        double flown = 0.0;
        for (std::size_t i = 1; i < r.trajectory.size(); ++i)
            flown += std::hypot(r.trajectory[i].x - r.trajectory[i - 1].x, r.trajectory[i].y - r.trajectory[i - 1].y);
        EXPECT_LE(flown, 1.5 * planned) << "seed " << seed << ": flew " << flown << " m for a " << planned
                                        << " m path";
        EXPECT_GT(runClearance(t6.runner, t6.sim, r), 1e-4) << "seed " << seed;
        const auto &last = r.trajectory.back();
        EXPECT_LE(std::hypot(last.x - 50.0, last.y - 90.0), 1.0 + 1e-9) << "seed " << seed;
    }
}

TEST(Simulation, AGlobalTimeLimitThatIsNoPositiveFiniteNumberIsRefusedUpFront)
{
    const SimScenario scenario = loadSimScenario(writeScenario("limits", kOpen));
    for (double limit : {-1.0, 0.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    {
        SimRequest request;
        request.globalTimeLimit = limit;
        try
        {
            SimRunner runner(scenario, request);
            ADD_FAILURE() << "accepted --global-time " << limit;
        }
        catch (const InputError &e)
        {
            EXPECT_EQ(e.field(), "--global-time") << e.what();
        }
    }
}
