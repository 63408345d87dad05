// The feasibility oracle: impossible layouts get no witness, a crossing that needs a wait gets one that waits, a
// start ringed by tracks gets one that crosses a track; every witness is checked here with this test's own
// unicycle and the movers' true motion (IndependentGeometry.h), not with the oracle's code.
#include <cmath>

#include <gtest/gtest.h>

#include "IndependentGeometry.h"
#include "TestScenario.h"
#include "bgonav/harness/FeasibilityOracle.h"
#include "bgonav/harness/ScenarioGenerator.h"
#include "bgonav/harness/Simulation.h"

using namespace bgonav;
using namespace bgonav::harness;

namespace
{
    const char *kLimits = R"(
inflation: 0.1
uav: {radius: 0.25, max_speed: 1.0, max_yaw_rate: 1.0, max_accel: 0.5, max_yaw_accel: 2.0}
sensor: {range: 5}
)";

    std::string scenario(const std::string &name, const std::string &body, double timeLimit)
    {
        return writeScenario("oracle_" + name, body + kLimits + "sim: {dt: 0.1, goal_tolerance: 0.3, time_limit: " +
                                                   std::to_string(timeLimit) + ", randomize_phase: false}\n");
    }

    // The mover's centre, computed here: back and forth between from and to at constant speed.
    Eigen::Vector2d moverCentre(const MovingObstacle &o, double t)
    {
        const double length = (o.to - o.from).norm();
        if (o.speed == 0.0 || length == 0.0)
            return o.from;
        const double period = 2.0 * length / o.speed;
        const double s = std::fmod(o.phase * period + t, period) * o.speed;
        return o.from + (o.to - o.from) / length * (s <= length ? s : 2.0 * length - s);
    }

    struct OwnCheck
    {
        double minClearance{1e18};
        bool withinLimits{true};
    };

    // Flies the witness's commands with the closed-form unicycle, 200 samples a step, from the start at rest.
    OwnCheck checkOwn(const SimScenario &s, const std::vector<MovingObstacle> &movers,
                      const std::vector<TrajectorySample> &flight)
    {
        OwnCheck out;
        const dwa::Config c = makeLocalConfig(s);
        double x = s.scenario.start.x(), y = s.scenario.start.y(), th = s.startHeading(), v0 = 0.0, w0 = 0.0;
        for (std::size_t k = 1; k < flight.size(); ++k)
        {
            const double v = flight[k].v, w = flight[k].w, dt = s.sim.dt;
            out.withinLimits = out.withinLimits && v >= 0.0 && v <= c.max_speed + 1e-9 &&
                               std::abs(w) <= c.max_yaw_rate + 1e-9 && v - v0 <= c.max_accel * dt + 1e-9 &&
                               v0 - v <= c.effectiveBrakeDecel() * dt + 1e-9 &&
                               std::abs(w - w0) <= c.max_yaw_accel * dt + 1e-9;
            for (int i = 1; i <= 200; ++i)
            {
                const double tau = dt * i / 200.0, t = (k - 1) * dt + tau;
                const double px = std::abs(w) < 1e-12 ? x + v * tau * std::cos(th) : x + v / w * (std::sin(th + w * tau) - std::sin(th));
                const double py = std::abs(w) < 1e-12 ? y + v * tau * std::sin(th) : y - v / w * (std::cos(th + w * tau) - std::cos(th));
                const Eigen::Vector2d p(px, py);
                for (const Box &b : s.scenario.boxes)
                    out.minClearance = std::min(out.minClearance, independent::pointRect(p, {b.min.head<2>(), b.max.head<2>()}) - s.scenario.uavRadius);
                for (const MovingObstacle &o : movers)
                {
                    const Eigen::Vector2d m = moverCentre(o, t), h = 0.5 * o.size;
                    out.minClearance = std::min(out.minClearance, independent::pointRect(p, {m - h, m + h}) - s.scenario.uavRadius);
                }
            }
            const double nx = std::abs(w) < 1e-12 ? x + v * dt * std::cos(th) : x + v / w * (std::sin(th + w * dt) - std::sin(th));
            const double ny = std::abs(w) < 1e-12 ? y + v * dt * std::sin(th) : y - v / w * (std::cos(th + w * dt) - std::cos(th));
            x = nx;
            y = ny;
            th += w * dt;
            v0 = v;
            w0 = w;
            EXPECT_NEAR(x, flight[k].x, 1e-6);
            EXPECT_NEAR(y, flight[k].y, 1e-6);
        }
        EXPECT_LE(std::hypot(x - s.scenario.goal.x(), y - s.scenario.goal.y()), s.sim.goalTolerance);
        return out;
    }

    OracleResult label(const SimScenario &s, std::uint64_t seed = 1)
    {
        const World world = s.scenario.makeWorld();
        return findWitness(s, world, seed);
    }

    void expectVerifiedWitness(const SimScenario &s, const OracleResult &r, std::uint64_t seed = 1)
    {
        ASSERT_EQ(r.feasibility, Feasibility::Solvable) << r.rejectedWitness;
        const World world = s.scenario.makeWorld();
        const OwnCheck own = checkOwn(s, Simulation(s, world).moversForSeed(seed), r.witness);
        EXPECT_TRUE(own.withinLimits);
        EXPECT_GT(own.minClearance, 0.0);
        EXPECT_LE(r.arrivalTime, *s.sim.timeLimit);
    }

    // A wall across the map at x = 5.5-6.5 with one gap at y 4-6; the goal is behind it.
    const std::string kWall = "bounds: [0, 0, 10, 10]\nstart: [1, 5]\ngoal: [9, 5]\n"
                              "boxes: [[5.5, 0, 6.5, 4], [5.5, 6, 6.5, 10]]\n";
}  // namespace

TEST(FeasibilityOracle, AGapAMoverBlocksForEverHasNoWitnessAndOneThatOpensHasOne)
{
    // 1.0 x 2.4 m, back and forth by 0.4 m inside the 2 m gap: it always covers it.
    const SimScenario blocked = loadSimScenario(scenario(
        "blocked_gap", kWall + "dynamic_obstacles: [{size: [1.0, 2.4], from: [5.8, 5], to: [6.2, 5], speed: 0.2}]\n", 20));
    const OracleResult none = label(blocked);
    EXPECT_EQ(none.feasibility, Feasibility::NoWitnessFound);
    EXPECT_TRUE(none.witness.empty());
    EXPECT_TRUE(none.budgetExhausted || none.searchExhausted);

    // A 1 m block patrolling along the wall through the gap: it leaves it open most of the time.
    const SimScenario open = loadSimScenario(scenario(
        "open_gap", kWall + "dynamic_obstacles: [{size: [1.0, 1.0], from: [6, 1], to: [6, 9], speed: 0.3}]\n", 20));
    expectVerifiedWitness(open, label(open));
}

TEST(FeasibilityOracle, AMoverThatAlwaysCoversTheGoalHasNoWitness)
{
    const SimScenario s = loadSimScenario(scenario(
        "goal_covered", "bounds: [0, 0, 10, 10]\nstart: [1, 5]\ngoal: [8, 5]\nboxes: []\n"
                        "dynamic_obstacles: [{size: [3, 3], from: [7.6, 5], to: [8.4, 5], speed: 0.3}]\n", 20));
    const OracleResult r = label(s);
    EXPECT_EQ(r.feasibility, Feasibility::NoWitnessFound);
    EXPECT_EQ(feasibilityName(r.feasibility), "no_witness_found");
}

TEST(FeasibilityOracle, ACrossingThatNeedsAWaitGetsAWitnessThatWaitsForTheGap)
{
    // A corridor y 4-6; a 1 x 2.2 m block starts across it at x = 5 and rises slowly into a slot in the upper
    // wall: the UAV can pass under it only from t = 14 s on.
    const SimScenario s = loadSimScenario(scenario(
        "wait", "bounds: [0, 0, 10, 10]\nstart: [1, 5]\ngoal: [9, 5]\n"
                "boxes: [[2, 0, 8, 4], [2, 6, 4.4, 10], [5.6, 6, 8, 10]]\n"
                "dynamic_obstacles: [{size: [1.0, 2.2], from: [5, 5], to: [5, 9], speed: 0.05}]\n", 60));
    const OracleResult r = label(s);
    expectVerifiedWitness(s, r);
    EXPECT_GE(r.longestWait, 2.0);  // it stands still for the gap
    double crossing = -1.0;  // when the UAV's centre passes the block's line x = 5
    for (const TrajectorySample &p : r.witness)
        if (crossing < 0.0 && p.x >= 5.0)
            crossing = p.t;
    EXPECT_GE(crossing, 14.0);
    const World world = s.scenario.makeWorld();
    EXPECT_TRUE(checkWitness(s, world, Simulation(s, world).moversForSeed(1), r.witness).valid);
}

TEST(FeasibilityOracle, ARingedGeneratedStartGetsAWitnessThatCrossesATrack)
{
    const std::string file = writeScenario("oracle_ringed", layoutYaml(generateLayout(ScenarioFamily::T4Like, 5, 3)));
    const SimScenario s = loadSimScenario(file);
    for (std::uint64_t seed : {1u, 2u})
    {
        const OracleResult r = label(s, seed);
        expectVerifiedWitness(s, r, seed);
        bool crossed = false;
        for (const TrajectorySample &p : r.witness)
            for (int m = 0; m < 2; ++m)
            {
                const MovingObstacle &o = s.movers[std::size_t(m)];
                const Eigen::Vector2d lo = o.from.cwiseMin(o.to) - 0.5 * o.size, hi = o.from.cwiseMax(o.to) + 0.5 * o.size;
                crossed = crossed || independent::pointRect({p.x, p.y}, {lo, hi}) == 0.0;
            }
        EXPECT_TRUE(crossed);
    }
}

TEST(FeasibilityOracle, TheWitnessCheckRefusesAFlightBeyondTheLimitsOrIntoAMover)
{
    const SimScenario s = loadSimScenario(scenario(
        "tamper", kWall + "dynamic_obstacles: [{size: [1.0, 1.0], from: [6, 1], to: [6, 9], speed: 0.3}]\n", 20));
    const World world = s.scenario.makeWorld();
    const std::vector<MovingObstacle> movers = Simulation(s, world).moversForSeed(1);
    const OracleResult r = label(s);
    ASSERT_EQ(r.feasibility, Feasibility::Solvable);
    EXPECT_TRUE(checkWitness(s, world, movers, r.witness).valid);

    std::vector<TrajectorySample> jump = r.witness;
    jump[1].v = 0.9;  // from rest to 0.9 m/s in one step
    EXPECT_FALSE(checkWitness(s, world, movers, jump).valid);

    // The same flight against a mover parked where it passes the wall.
    std::vector<MovingObstacle> parked = movers;
    parked[0].speed = 0.0;
    parked[0].from = Eigen::Vector2d(6.0, 5.0);
    for (const TrajectorySample &p : r.witness)
        if (std::abs(p.x - 6.0) < 0.3)
            parked[0].from = Eigen::Vector2d(6.0, p.y);
    const WitnessCheck hit = checkWitness(s, world, parked, r.witness);
    EXPECT_FALSE(hit.valid);
    EXPECT_LE(hit.minClearance, 0.0);
}
