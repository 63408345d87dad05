#include "bgonav/harness/SimConfig.h"

#include <cmath>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "bgonav/harness/SweptCollision.h"
#include "bgonav/world/DistanceField2D.h"
#include "bgonav/world/InputLimits.h"
#include "bgonav/world/ScenarioReader.h"
#include "bgonav/world/YamlFields.h"
#include "bgonav/world/Errors.h"

namespace bgonav::harness
{
    namespace
    {
        Eigen::Vector2d pair(const YamlFields &r, const YAML::Node &node, const std::string &field)
        {
            const std::vector<double> v = r.numbers(node, field, {2});
            return {v[0], v[1]};
        }

        void rejectUnknown(const YamlFields &r, const YAML::Node &block, const std::string &name,
                           std::initializer_list<const char *> known)
        {
            for (const auto &kv : block)
            {
                const std::string key = YamlFields::text(kv.first);
                requireKnownKey(r.file(), name + "." + key, key, known);
            }
        }

        /** \brief A mover's speed within +-kMaxCoordinate m/s and, going back and forth, turning at most
            limits.maxTurnsPerStep times within one step: each turn is a point the swept collision test visits. */
        void checkMoverCost(const YamlFields &r, const MovingObstacle &o, const std::string &field, double dt,
                            const InputLimits &limits)
        {
            if (o.speed > kMaxCoordinate)
                throw InputError(r.file(), field + ".speed", "expected at most " + formatCount(kMaxCoordinate) +
                                                               " m/s, got " + formatCount(o.speed));
            if (o.motion != MovingObstacle::Motion::BackAndForth || o.speed == 0.0)
                return;
            const double length = (o.to - o.from).norm();
            requireWithinLimit(r.file(), field + ".speed",
                               "turns per step = speed x sim.dt / (2 x segment) = " + formatCount(o.speed) + " x " +
                                   formatCount(dt) + " / (2 x " + formatCount(length) + ")",
                               o.speed * dt / (2.0 * length), limits.maxTurnsPerStep, "max_turns_per_step");
        }

        MovingObstacle readMover(const YamlFields &r, const YAML::Node &node, const std::string &field)
        {
            if (!node.IsMap())
                throw InputError(r.file(), field, "expected a map {size, from, to, speed, phase} or {size, from, heading, speed}");
            rejectUnknown(r, node, field, {"size", "from", "to", "speed", "phase", "heading"});
            MovingObstacle o;
            if (!node["size"])
                throw InputError(r.file(), field + ".size", "missing");
            o.size = pair(r, node["size"], field + ".size");
            if (!(o.size.x() > 0.0 && o.size.y() > 0.0))
                throw InputError(r.file(), field + ".size", "both extents must be > 0");
            if (!node["from"])
                throw InputError(r.file(), field + ".from", "missing");
            o.from = pair(r, node["from"], field + ".from");
            o.speed = node["speed"] ? r.nonNegative(node["speed"], field + ".speed") : 0.0;
            if (node["to"] && node["heading"])
                throw InputError(r.file(), field, "give either `to` (back and forth) or `heading` (constant heading)");
            if (node["heading"])
            {
                o.motion = MovingObstacle::Motion::ConstantHeading;
                o.heading = r.number(node["heading"], field + ".heading");
                o.to = o.from;
            }
            else
            {
                o.to = node["to"] ? pair(r, node["to"], field + ".to") : o.from;
                if (o.speed > 0.0 && (o.to - o.from).norm() == 0.0)
                    throw InputError(r.file(), field + ".to",
                                     "segment of zero length with a speed > 0 (give a distinct `to`, or speed 0)");
            }
            if (node["phase"])
            {
                o.phase = r.number(node["phase"], field + ".phase");
                if (o.phase < 0.0 || o.phase >= 1.0)
                    throw InputError(r.file(), field + ".phase", "expected a fraction of the cycle in [0, 1)");
            }
            return o;
        }

        PinholeCamera readCamera(const YamlFields &r, const YAML::Node &node, SensorConfig &sensor)
        {
            const std::string f = "sensor.camera";
            if (!node.IsMap())
                throw InputError(r.file(), f, "expected a map {fx, fy, cx, cy, width, height, ...}");
            rejectUnknown(r, node, f,
                          {"fx", "fy", "cx", "cy", "width", "height", "noise_px", "offset", "pitch_deg",
                           "flight_height", "obstacle_height"});
            PinholeCamera cam;
            for (const char *k : {"fx", "fy", "cx", "cy", "width", "height"})
                if (!node[k])
                    throw InputError(r.file(), f + "." + k, "missing");
            cam.fx = r.positive(node["fx"], f + ".fx");
            cam.fy = r.positive(node["fy"], f + ".fy");
            const double width = r.positive(node["width"], f + ".width");
            const double height = r.positive(node["height"], f + ".height");
            // Whole pixels that an int holds with room to spare (the image is a projection window, never allocated).
            constexpr double kMaxPixels = 1e6;
            for (const auto &[value, key] : {std::pair<double, const char *>{width, ".width"}, {height, ".height"}})
                if (value != std::floor(value) || value > kMaxPixels)
                    throw InputError(r.file(), f + key, "expected a whole number of pixels in [1, 1000000], got " +
                                                          formatCount(value));
            cam.width = int(width);
            cam.height = int(height);
            cam.cx = r.number(node["cx"], f + ".cx");
            cam.cy = r.number(node["cy"], f + ".cy");
            if (node["noise_px"])
                sensor.pixelNoise = r.nonNegative(node["noise_px"], f + ".noise_px");
            if (node["offset"])
            {
                const YAML::Node o = node["offset"];
                if (!o.IsSequence() || o.size() != 3)
                    throw InputError(r.file(), f + ".offset", "expected [x, y, z] in the body frame");
                cam.offset = {r.number(o[0], f + ".offset"), r.number(o[1], f + ".offset"),
                              r.number(o[2], f + ".offset")};
            }
            if (node["pitch_deg"])
            {
                const double pitch = r.number(node["pitch_deg"], f + ".pitch_deg");
                if (std::abs(pitch) >= 90.0)
                    throw InputError(r.file(), f + ".pitch_deg", "expected a tilt in (-90, 90) degrees");
                cam.pitch = pitch * M_PI / 180.0;
            }
            if (node["flight_height"])
                cam.flightHeight = r.number(node["flight_height"], f + ".flight_height");
            if (node["obstacle_height"])
                cam.obstacleHeight = r.number(node["obstacle_height"], f + ".obstacle_height");
            return cam;
        }

        std::vector<LocalSetting> readSettings(const YamlFields &r, const YAML::Node &block, const std::string &name,
                                               std::string *preset)
        {
            std::vector<LocalSetting> out;
            if (!block.IsMap())
                throw InputError(r.file(), name, "expected a map of key: value");
            for (const auto &kv : block)
            {
                const std::string key = YamlFields::text(kv.first);
                if (!kv.second.IsScalar())
                    throw InputError(r.file(), name + "." + key, "expected a scalar value");
                if (preset && key == "preset")
                    *preset = kv.second.Scalar();
                else
                    out.emplace_back(key, kv.second.Scalar());
            }
            return out;
        }

        void applySetting(dwa::Config &config, const LocalSetting &s, const std::string &file,
                          const std::string &block)
        {
            if (s.first == "dt")
                throw InputError(file, block + ".dt", "the control period is the simulation's: set sim.dt");
            try
            {
                std::string value = s.second;
                if (value == "true")
                    value = "1";
                else if (value == "false")
                    value = "0";
                dwa::setParameter(config, s.first, value);
            }
            catch (const InputError &e)
            {
                throw InputError(file, block + "." + s.first, e.reason());
            }
        }
    }  // namespace

    double SimScenario::clearanceResolution() const
    {
        const Eigen::Vector3d extent = scenario.bounds.size();
        return sim.clearanceResolution > 0.0 ? sim.clearanceResolution : std::max(extent.x(), extent.y()) / 400.0;
    }

    double SimScenario::startHeading() const
    {
        if (scenario.startHeading)
            return *scenario.startHeading;
        return std::atan2(scenario.goal.y() - scenario.start.y(), scenario.goal.x() - scenario.start.x());
    }

    namespace
    {
        /** \brief What the `sim:` block asks for, before anything is allocated or looped over: the steps of a run
            (an explicit time limit over dt; the default limit is checked when a run knows its path length) and
            the controller's distance field. */
        void checkSimCost(const YamlFields &r, const SimScenario &s)
        {
            const InputLimits &limits = s.scenario.limits;
            if (s.sim.timeLimit)
                requireWithinLimit(r.file(), "sim.time_limit",
                                   "steps = sim.time_limit / sim.dt = " + formatCount(*s.sim.timeLimit) + " / " +
                                       formatCount(s.sim.dt),
                                   *s.sim.timeLimit / s.sim.dt, limits.maxSteps, "max_steps");
            else  // the default limit is at least 30 s
                requireWithinLimit(r.file(), "sim.dt", "steps >= 30 s / sim.dt = 30 / " + formatCount(s.sim.dt),
                                   30.0 / s.sim.dt, limits.maxSteps, "max_steps");
            std::string samples;
            const double count = DistanceField2D::sampleCount(s.scenario.bounds, s.clearanceResolution(), &samples);
            requireWithinLimit(r.file(), s.sim.clearanceResolution > 0.0 ? "sim.clearance_resolution" : "bounds",
                               "the controller's distance field of " + samples, count, limits.maxCells, "max_cells");
        }
    }  // namespace

    SimScenario loadSimScenario(const std::string &file)
    {
        // Parsed once: the world reads its keys, the sections below come from the same document.
        const YamlFields r(file, loadYamlFile(file));
        SimScenario out;
        out.scenario = loadScenario(r);
        if (out.scenario.dimension != 2 && out.scenario.voxels)
            throw InputError(file, "map",
                             "the simulation flies in the plane, but this scenario's map is 3D ('" +
                                 out.scenario.mapFile + "'; the global planners take 3D scenarios: bgonav plan)");
        if (out.scenario.dimension != 2)
            throw InputError(file, "bounds",
                             "the simulation flies in the plane, but this scenario is 3D (6 numbers); give "
                             "[xmin, ymin, xmax, ymax] (the global planners take 3D scenarios: bgonav plan)");

        if (const YAML::Node uav = r.node("uav"))
        {
            if (!uav.IsMap())
                throw InputError(file, "uav", "expected a map");
            // The limits are checked where the controller declares them (dwa::setParameter), here on a scratch
            // config so that a bad value is an error of the file when it is loaded.
            dwa::Config scratch;
            for (const char *key : {"radius", "max_speed", "max_yaw_rate", "max_accel", "max_yaw_accel", "brake_decel"})
                if (uav[key])
                {
                    r.number(uav[key], std::string("uav.") + key);
                    const LocalSetting setting{key, YamlFields::text(uav[key])};
                    applySetting(scratch, setting, file, "uav");
                    out.uavSettings.push_back(setting);
                }
        }

        if (const YAML::Node sim = r.node("sim"))
        {
            if (!sim.IsMap())
                throw InputError(file, "sim", "expected a map");
            rejectUnknown(r, sim, "sim",
                          {"dt", "time_limit", "goal_tolerance", "stop_on_collision", "randomize_phase",
                           "clearance_resolution"});
            if (sim["dt"])
                out.sim.dt = r.positive(sim["dt"], "sim.dt");
            if (sim["time_limit"])
                out.sim.timeLimit = r.positive(sim["time_limit"], "sim.time_limit");
            if (sim["goal_tolerance"])
                out.sim.goalTolerance = r.positive(sim["goal_tolerance"], "sim.goal_tolerance");
            if (sim["stop_on_collision"])
                out.sim.stopOnCollision = r.boolean(sim["stop_on_collision"], "sim.stop_on_collision");
            if (sim["randomize_phase"])
                out.sim.randomizePhase = r.boolean(sim["randomize_phase"], "sim.randomize_phase");
            if (sim["clearance_resolution"])
                out.sim.clearanceResolution = r.positive(sim["clearance_resolution"], "sim.clearance_resolution");
        }
        checkSimCost(r, out);

        if (const YAML::Node sensor = r.node("sensor"))
        {
            if (!sensor.IsMap())
                throw InputError(file, "sensor", "expected a map {range, camera}");
            rejectUnknown(r, sensor, "sensor", {"range", "camera", "track_timeout"});
            if (sensor["range"])
                out.sensor.range = r.positive(sensor["range"], "sensor.range");
            if (sensor["track_timeout"])
                out.sensor.trackTimeout = r.positive(sensor["track_timeout"], "sensor.track_timeout");
            if (sensor["camera"])
                out.sensor.camera = readCamera(r, sensor["camera"], out.sensor);
        }

        if (const YAML::Node movers = r.node("dynamic_obstacles"))
        {
            if (!movers.IsSequence())
                throw InputError(file, "dynamic_obstacles", "expected a list");
            for (std::size_t i = 0; i < movers.size(); ++i)
            {
                const std::string field = "dynamic_obstacles[" + std::to_string(i) + "]";
                out.movers.push_back(readMover(r, movers[i], field));
                checkMoverCost(r, out.movers.back(), field, out.sim.dt, out.scenario.limits);
            }
        }

        if (const YAML::Node local = r.node("local"))
            out.localSettings = readSettings(r, local, "local", &out.preset);

        // The start must not lie on a mover's track: whatever the phase, the run would begin in contact.
        const Eigen::Vector2d start(out.scenario.start.x(), out.scenario.start.y());
        for (std::size_t i = 0; i < out.movers.size(); ++i)
        {
            const MovingObstacle &o = out.movers[i];
            const Eigen::Vector2d h = o.halfExtents();
            const Eigen::Vector2d end = o.motion == MovingObstacle::Motion::BackAndForth ? o.to : o.from;
            // Box swept along from -> end touches the start disc <=> segment (from - start, end - start)
            // is within the radius of the box centred at the origin (Minkowski sum).
            if (segmentRectangleDistance(o.from - start, end - start, -h, h) <= out.scenario.uavRadius)
                throw InputError(file, "dynamic_obstacles[" + std::to_string(i) + "]",
                                 "the start disc lies on this obstacle's track (the box swept along its segment)");
        }

        // Check the controller configuration once here, so that a bad `local:` key fails at load time.
        makeLocalConfig(out);
        return out;
    }

    dwa::Config makeLocalConfig(const SimScenario &s, const std::string &method,
                                const std::vector<LocalSetting> &overrides)
    {
        const std::string file = s.scenario.file;
        dwa::Config config;
        const std::string preset = method.empty() ? s.preset : method;
        try
        {
            config = dwa::makePreset(preset);
        }
        catch (const InputError &e)
        {
            throw InputError(method.empty() ? file : "", method.empty() ? "local.preset" : "--local", e.reason());
        }
        applySetting(config, {"radius", std::to_string(s.scenario.uavRadius)}, file, "uav");
        for (const auto &kv : s.uavSettings)
            applySetting(config, kv, file, "uav");
        config.dt = s.sim.dt;  // set directly: applySetting reserves `dt` for the sim block
        config.goal_tolerance = s.sim.goalTolerance;
        for (const auto &kv : s.localSettings)
            applySetting(config, kv, file, "local");
        for (const auto &kv : overrides)
            applySetting(config, kv, "", "--set");
        try
        {
            dwa::validate(config, file);
        }
        catch (const InputError &e)
        {
            // The controller's dt is the simulation's (set from sim.dt above): blame the key the user wrote.
            const std::string field = e.field().empty() ? "local" : e.field() == "dt" ? "sim.dt" : "local." + e.field();
            throw InputError(file, field, e.reason());
        }
        return config;
    }

    LocalSetting parseSetting(const std::string &text)
    {
        const auto eq = text.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
            throw InputError("", "--set", "expected key=value, got '" + text + "'");
        return {text.substr(0, eq), text.substr(eq + 1)};
    }
}  // namespace bgonav::harness
