#pragma once

// What the feasibility oracle and its checks measure (private to harness/scenarios): the UAV disc's clearance to the
// static boxes and to the movers' true boxes at a time, and the limits the simulation holds the UAV to.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "bgonav/harness/Metrics.h"
#include "bgonav/harness/MovingObstacle.h"
#include "bgonav/harness/SimConfig.h"
#include "bgonav/harness/SweptCollision.h"
#include "bgonav/world/World.h"

namespace bgonav::harness::oracle
{
    /** \brief The UAV's limits as the simulation clamps its commands (makeLocalConfig of the scenario). */
    struct UavLimits
    {
        double radius, maxSpeed, maxYawRate, maxAccel, brakeDecel, maxYawAccel, dt, goalTolerance;
        long maxSteps;  ///< the simulation's steps within the time limit

        static UavLimits of(const SimScenario &scenario, double timeLimit);
    };

    /** \brief Clearance of the UAV disc (surface to surface) to the statics and to the movers. */
    class ObstacleField
    {
    public:
        ObstacleField(const World &world, std::vector<MovingObstacle> movers, double radius);

        double staticClearance(const Eigen::Vector2d &p) const;
        double moverClearance(const Eigen::Vector2d &p, double t) const;
        bool inside(const Eigen::Vector2d &p) const;
        /** \brief Largest mover speed: with the UAV's speed it bounds how fast a clearance can change. */
        double moverSpeed() const { return moverSpeed_; }

    private:
        const World &world_;
        std::vector<MovingObstacle> movers_;
        double radius_;
        double moverSpeed_{0.0};
        bool directBoxes_;  ///< few boxes: exact distance by a loop instead of the broad phase
    };

    /** \brief Least clearance over one step (pose `from`, command (v, w) for dt from time t0) on n + 1 samples,
        each less the relative motion to its neighbour sample: positive means certainly free of contact. */
    struct StepClearance
    {
        double certified;  ///< min over samples of clearance - motion bound
        double sampled;    ///< min over samples of clearance
        bool outside;      ///< some sample left the bounds
    };
    StepClearance stepClearance(const ObstacleField &field, const Pose2 &from, double v, double w, double t0, double dt,
                                int samples);
}  // namespace bgonav::harness::oracle

namespace bgonav::harness::oracle
{
    /** \brief Flies the flight's commands through Simulation::run with a controller that plays them back:
        true when the simulator (its own swept collision checks) reports the goal without a collision. */
    bool simulatorAccepts(const SimScenario &scenario, const World &world, std::uint64_t seed,
                          const std::vector<TrajectorySample> &flight);
}  // namespace bgonav::harness::oracle

#include <unordered_map>

namespace bgonav::harness::oracle
{
    /** \brief Safe intervals (Phillips & Likhachev, SIPP, ICRA 2011) of the cells of a grid: the times at which
        a cell's centre switches between clear of every mover and not (clearance below `threshold`), sampled every
        dt up to the horizon and computed for a cell when it is first asked for. The oracle merges moving states
        that lie in the same cell during the same interval: what surrounds them is then the same. */
    class SafeIntervals
    {
    public:
        SafeIntervals(const ObstacleField &field, const Eigen::Vector2d &origin, double cell, double dt, double horizon,
                      double threshold);

        /** \brief How many switches the cell containing p has had up to time t. */
        int index(const Eigen::Vector2d &p, double t);

    private:
        const ObstacleField &field_;
        Eigen::Vector2d origin_;
        double cell_, dt_, horizon_, threshold_;
        std::unordered_map<std::uint64_t, std::vector<float>> switches_;
    };
}  // namespace bgonav::harness::oracle
