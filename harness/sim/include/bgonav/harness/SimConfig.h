#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bgonav/dwa/Config.h"
#include "bgonav/harness/MovingObstacle.h"
#include "bgonav/harness/SensorModel.h"
#include "bgonav/world/Scenario.h"

namespace bgonav::harness
{
    /** \brief Scenario `sim:` block. */
    struct SimSettings
    {
        double dt{0.1};                    ///< s, control period (also the controller's dt)
        std::optional<double> timeLimit;   ///< s; default 3 x global path length / max_speed + 30 s
        double goalTolerance{0.5};         ///< m, UAV centre to goal
        bool stopOnCollision{true};        ///< end the run at the first contact
        bool randomizePhase{true};         ///< the run seed shifts every back-and-forth obstacle's phase
        double clearanceResolution{0.0};   ///< m, controller's distance field; 0: largest extent / 400
    };

    /** \brief A `key: value` of the `local:` block or of `--set`, kept as text so that it can be applied
        with dwa::setParameter in order on top of whichever preset is chosen. */
    using LocalSetting = std::pair<std::string, std::string>;

    /** \brief A whole simulation scenario: the static scenario (world/Scenario.h) plus
        - `uav: {radius, max_speed, max_yaw_rate, max_accel, max_yaw_accel, brake_decel}` (m/s, rad/s, m/s^2,
          rad/s^2; brake_decel 0 = max_accel; missing keys keep the controller defaults),
        - `dynamic_obstacles: [{size: [w, h], from: [x, y], to: [x, y], speed, phase}, ...]` or
          `{size, from, heading, speed}` for a constant heading,
        - `local: {preset: dwa|ea-dwa|apf, <any dwa::Config name>: value, ...}`,
        - `sim: {dt, time_limit, goal_tolerance, stop_on_collision, randomize_phase, clearance_resolution}`,
        - `sensor: {range, track_timeout, camera: {fx, fy, cx, cy, width, height, noise_px, offset: [x, y, z],
          pitch_deg, flight_height, obstacle_height}}`. */
    struct SimScenario
    {
        Scenario scenario;
        std::vector<MovingObstacle> movers;
        SensorConfig sensor;
        SimSettings sim;
        std::string preset{"ea-dwa"};          ///< `local.preset`
        std::vector<LocalSetting> uavSettings;  ///< the `uav:` block in dwa::Config names
        std::vector<LocalSetting> localSettings;

        double startHeading() const;  ///< scenario start heading, or toward the goal
        /** \brief The controller's distance-field resolution: sim.clearance_resolution, else the bounds' largest
            extent / 400. */
        double clearanceResolution() const;
    };

    /** \brief Reads and checks a scenario file. Throws InputError naming the file and the field: zero or
        negative obstacle size, a segment of zero length with a speed, a negative speed, a phase outside
        [0, 1), negative UAV limits, a sensor range <= 0, bad camera intrinsics, dt <= 0, ..., and a start
        whose disc touches a moving obstacle's track (the box swept along its whole segment). */
    SimScenario loadSimScenario(const std::string &file);

    /** \brief The controller's configuration: preset (`method` when not empty, else `local.preset`), then the
        `uav:` limits, `sim.dt` and `sim.goal_tolerance`, then the `local:` keys, then `overrides` (`--set`),
        then dwa::validate. Errors name the scenario file and the key. */
    dwa::Config makeLocalConfig(const SimScenario &scenario, const std::string &method = "",
                                const std::vector<LocalSetting> &overrides = {});

    /** \brief Parses `key=value` (the `--set` syntax). Throws InputError("", "--set", ...). */
    LocalSetting parseSetting(const std::string &text);
}  // namespace bgonav::harness
