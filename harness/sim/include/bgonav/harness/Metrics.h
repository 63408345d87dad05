#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace bgonav::harness
{
    /** \brief One row of the flown trajectory: the state at time t and the command held from t on. */
    struct TrajectorySample
    {
        double t{0.0};
        double x{0.0};
        double y{0.0};
        double heading{0.0};  ///< radians, not wrapped
        double v{0.0};
        double w{0.0};
        /// what the controller aimed at and saw on the step taken from this sample (the last sample repeats
        /// the step before it): for replays (ReplayHtml)
        double subGoalX{0.0};
        double subGoalY{0.0};
        int zone{0};              ///< dwa::DangerZone as int: 0 safe, 1 controllable (r2 < d <= r1), 2 extreme
        double clearance{0.0};    ///< m, UAV disc to the nearest static or moving box at this sample
    };

    /** \brief Sum of the distances between successive positions. */
    double pathLength(const std::vector<TrajectorySample> &trajectory);
    /** \brief Total turning angle (docs/thesis.md 12): sum of |delta heading| between successive samples, degrees;
        each delta is wrapped to (-180, 180] so that a heading stored wrapped still counts the real turn. */
    double totalTurnDegrees(const std::vector<TrajectorySample> &trajectory);
    /** \brief Turning that following `polyline` exactly takes, starting at `initialHeading`: the turn into its
        first segment plus the turn at every corner (each wrapped to (-180, 180], zero-length segments skipped),
        degrees. A vehicle that turned on the spot at each vertex would turn this much; what a flight turns beyond
        it is the controller's (overshoot at corners, dodges). */
    double polylineTurnDegrees(const std::vector<Eigen::Vector2d> &polyline, double initialHeading);
    double median(std::vector<double> values);

    /** \brief Everything measured in one simulated run. */
    struct RunResult
    {
        std::uint64_t seed{0};
        bool success{false};      ///< reached the goal within the time limit without a collision
        bool reachedGoal{false};
        std::string outcome;      ///< "goal", "collision", "timeout", "no_global_path"
        int collisions{0};        ///< contact episodes (rising edges), static + moving
        int staticCollisions{0};
        int dynamicCollisions{0};
        double simTime{0.0};      ///< simulated seconds until the goal (or the end of the run)
        double globalComputeTime{0.0};  ///< s, wall clock (steady_clock) of the global planner
        double localComputeTime{0.0};   ///< s, sum over control steps
        double stepMedianMs{0.0};
        double stepMaxMs{0.0};
        double pathLength{0.0};
        double totalTurnDeg{0.0};
        /// polylineTurnDegrees() of the route the controller is given (start, then the key points) from the start
        /// heading: the turning the map and the global planner demand
        double routeTurnDeg{0.0};
        double minStaticClearance{0.0};   ///< m, UAV disc surface to static box surface, over the steps
        double minDynamicClearance{0.0};  ///< m, to moving boxes; +inf without movers
        int stops{0};     ///< steps on which the controller stopped (extreme danger zone)
        int replans{0};   ///< steps on which it re-targeted the sub-goal
        int stepsInR1{0}; ///< steps in the controllable zone r2 < d <= r1
        int stepsInR2{0}; ///< steps in the extreme zone d <= r2
        int steps{0};
        int commandClamps{0};  ///< commands the simulator had to clamp to the UAV's limits

        std::vector<TrajectorySample> trajectory;
        std::vector<std::vector<Eigen::Vector2d>> obstacleTracks;  ///< per obstacle, centre at every sample
        std::vector<Eigen::Vector2d> globalPath;
        std::vector<Eigen::Vector2d> keyPoints;

        double minClearance() const { return std::min(minStaticClearance, minDynamicClearance); }
    };

    /** \brief Aggregate over runs; means over all runs, and over successful runs where marked. */
    struct Summary
    {
        int runs{0};
        int successes{0};
        int failures{0};
        int collisionRuns{0};  ///< runs with at least one collision
        int totalCollisions{0};
        int timeouts{0};
        double meanPathLength{0.0};    ///< successful runs
        double meanSimTime{0.0};       ///< successful runs
        double meanTotalTurnDeg{0.0};  ///< successful runs
        double meanPathLengthAll{0.0};
        double meanTotalTurnDegAll{0.0};
        double minClearance{0.0};      ///< over all runs
        double meanStops{0.0};
        double meanReplans{0.0};
        double stepMedianMs{0.0};  ///< median of the runs' medians
        double stepMaxMs{0.0};     ///< max over runs
        double meanGlobalComputeTime{0.0};
    };

    Summary summarize(const std::vector<RunResult> &runs);
}  // namespace bgonav::harness
