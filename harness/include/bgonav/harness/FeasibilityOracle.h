#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "bgonav/harness/Metrics.h"
#include "bgonav/harness/MovingObstacle.h"
#include "bgonav/harness/SimConfig.h"
#include "bgonav/world/World.h"

namespace bgonav::harness
{
    /** \brief What the oracle can say about a layout and seed. Only Solvable is certain (it comes with a
        verified witness); NoWitnessFound means that the bounded search below found none, not that none
        exists. */
    enum class Feasibility
    {
        Solvable,
        NoWitnessFound
    };

    std::string feasibilityName(Feasibility feasibility);  ///< "solvable", "no_witness_found"

    /** \brief The bounds of the oracle's search (docs/controller_families.md). */
    struct OracleOptions
    {
        double primitiveDuration{1.0};  ///< s, one motion primitive (a whole number of sim.dt)
        /// m, position grid of the duplicate detection; 0: max(0.25, UAV radius, max_speed primitiveDuration / 8)
        double cellSize{0.0};
        int headingBins{32};            ///< heading grid of the duplicate detection
        std::size_t maxExpansions{60000};  ///< the search gives up (NoWitnessFound) after this many expansions
        /// f = t + weight h: above 1 the search goes for a witness faster and gives up optimal arrival
        double heuristicWeight{3.0};
        double margin{0.05};            ///< m of clearance the search keeps beyond the UAV disc
        double sampleMotion{0.05};      ///< m, the search checks samples at most this much relative motion apart
    };

    /** \brief A label and its evidence. */
    struct OracleResult
    {
        Feasibility feasibility{Feasibility::NoWitnessFound};
        /// Solvable: the flight as Simulation records one: sample 0 is the start at rest, sample k (k >= 1)
        /// holds the pose at t_k = k dt and the command (v, w) flown over [t_{k-1}, t_k]; the last sample is
        /// within sim.goal_tolerance of the goal.
        std::vector<TrajectorySample> witness;
        double arrivalTime{0.0};       ///< s, the witness's last sample
        double witnessClearance{0.0};  ///< m, least clearance of the witness (checkWitness)
        double longestWait{0.0};       ///< s, longest stretch of the witness at speed 0
        double timeLimit{0.0};         ///< s, the time limit searched within (the simulation's)
        std::size_t expansions{0};
        bool budgetExhausted{false};   ///< NoWitnessFound because maxExpansions was reached
        bool searchExhausted{false};   ///< NoWitnessFound because every state within the time limit was expanded
        /// Not empty when a witness was found but a check refused it (a defect of the oracle, reported, never
        /// labelled Solvable)
        std::string rejectedWitness;
    };

    /** \brief The verdict of checkWitness. */
    struct WitnessCheck
    {
        bool valid{false};
        double minClearance{0.0};  ///< m, least sampled distance of the UAV disc to an obstacle
        std::string problem;       ///< why it is not valid ("" when valid)
    };

    /** \brief Searches for a flight from the start (at rest, scenario start heading) to the goal within the
        time limit that touches neither the static world nor any mover, knowing the movers' true motion for
        this seed (Simulation::moversForSeed).

        The UAV is the simulation's unicycle with its limits (makeLocalConfig): v in [0, max_speed],
        |w| <= max_yaw_rate, dv per step in [-brake_decel dt, max_accel dt], |dw| <= max_yaw_accel dt, the
        command held for each sim.dt. The search is A* on arrival time over (x, y, heading, v, w, t): each
        primitive holds for primitiveDuration an acceleration in {max, 0, -brake} and steers w toward one of
        {0, +-max_yaw_rate / 2, +-max_yaw_rate} as fast as allowed (so it waits, at v = 0, for as long as it
        needs); states are merged on a grid of cellSize, headingBins, the speed and yaw-rate levels and the
        primitive index; the heuristic is the least time to cover the static shortest distance to the goal
        (a grid search on the UAV radius) at max_accel and max_speed. A primitive is kept when every sample
        of it keeps the UAV disc farther than margin plus the motion between samples from every obstacle.

        A witness found is then checked twice before Solvable is returned: by checkWitness (fine steps, this
        code's own bound) and by flying it through Simulation::run with a scripted controller (the
        simulator's swept collision checks): both must pass. Thread-safe (no shared state). */
    OracleResult findWitness(const SimScenario &scenario, const World &world, std::uint64_t seed,
                             const OracleOptions &options = {});

    /** \brief Checks a flight (samples as in OracleResult::witness) against the scenario's limits and the
        given movers' true motion: every command within the UAV's limits, each pose the exact unicycle arc of
        its command from the one before, no contact over every step (20 samples per step, each requiring a
        clearance larger than the relative motion to the next sample, so nothing is missed between them),
        the centre inside the bounds, the last sample within the goal tolerance and the time limit. */
    WitnessCheck checkWitness(const SimScenario &scenario, const World &world,
                              const std::vector<MovingObstacle> &movers, const std::vector<TrajectorySample> &flight);

    /** \brief The least clearance of a flight over every step (20 samples per step) and whether it is
        certainly free of contact (each sample's clearance exceeds the motion to its neighbours); used to
        verify simulated runs independently of the simulator's collision count. */
    struct FlightClearance
    {
        double minClearance{0.0};
        bool certainlyFree{false};
        bool contact{false};  ///< some sample has clearance <= 0: a contact certainly happened
    };
    FlightClearance flightClearance(const SimScenario &scenario, const World &world,
                                    const std::vector<MovingObstacle> &movers,
                                    const std::vector<TrajectorySample> &flight);

    /** \brief The time limit a run of this scenario has (sim.time_limit, else the simulation's default for
        the straight start-goal line). */
    double oracleTimeLimit(const SimScenario &scenario);
}  // namespace bgonav::harness
