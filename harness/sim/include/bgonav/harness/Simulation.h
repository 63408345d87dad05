#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "bgonav/dwa/LocalPlanner.h"
#include "bgonav/harness/Metrics.h"
#include "bgonav/harness/SimConfig.h"
#include "bgonav/harness/SweptCollision.h"
#include "bgonav/world/World.h"

namespace bgonav::harness
{
    /** \brief The closed loop of thesis 4.4, steps 4-9, at a fixed control period sim.dt:
        sense the moving obstacles (SensorModel), ask the controller for (v, w), clamp the command to the UAV's
        limits (speed in [0, max_speed], |w| <= max_yaw_rate, dv in [-brake_decel dt, max_accel dt], |dw| <= max_yaw_accel dt:
        the flown velocities never exceed them, whatever the controller returns), fly the exact unicycle arc
        for dt, move the obstacles, and check the whole motion for contact (SweptCollision, the UAV disc of
        its real radius against the static boxes of `world` and against every moving box).

        A collision is counted once per contact episode (rising edge, per obstacle). The run ends at the goal
        (UAV centre within sim.goal_tolerance of it, tested at each step), at the first contact when
        sim.stop_on_collision, or at the time limit; it cannot hang. */
    class Simulation
    {
    public:
        /** \brief world holds the static obstacles as the simulator sees them (the truth). */
        Simulation(const SimScenario &scenario, const World &world);

        /** \brief The moving obstacles of a run with the given seed: phases shifted by a uniform draw in
            [0, 1) per back-and-forth obstacle when sim.randomize_phase. */
        std::vector<MovingObstacle> moversForSeed(std::uint64_t seed) const;

        /** \brief Time limit used for a global path of the given length (sim.time_limit, else
            3 length / max_speed + 30 s). */
        double timeLimit(double globalPathLength, double maxSpeed) const;

        /** \brief One run. The planner is reset and given keyPoints; globalPath is only recorded (and sets
            the default time limit). The start heading is the scenario's, else toward the goal. */
        RunResult run(dwa::LocalPlanner &planner, const std::vector<Eigen::Vector2d> &globalPath,
                      const std::vector<Eigen::Vector2d> &keyPoints, std::uint64_t seed) const;

    private:
        struct Flight;
        /** \brief Appends the flight's present state to the trajectory and obstacle tracks, and updates the
            clearances. */
        void record(const Flight &flight, RunResult &result) const;
        /** \brief Counts the contacts the UAV starts in. */
        void countStartContacts(Flight &flight, RunResult &result) const;
        /** \brief One control period: sense, ask the controller, clamp its command, check the swept motion for
            contact and fly it. Returns whether the UAV is in contact after it. */
        bool flyStep(dwa::LocalPlanner &planner, SensorModel &sensor, long step, Flight &flight,
                     RunResult &result) const;
        /** \brief The run's outcome and figures once it has ended. */
        void summarize(const Flight &flight, const Eigen::Vector2d &start, const std::vector<Eigen::Vector2d> &keyPoints,
                       RunResult &result) const;

        const SimScenario &scenario_;
        const World &world_;
        SweptCollision swept_;
    };
}  // namespace bgonav::harness
