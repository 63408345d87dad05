#include "bgonav/harness/Simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>

#include "bgonav/harness/SensorModel.h"

namespace bgonav::harness
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();

        double polylineLength(const std::vector<Eigen::Vector2d> &points)
        {
            double length = 0.0;
            for (std::size_t i = 1; i < points.size(); ++i)
                length += (points[i] - points[i - 1]).norm();
            return length;
        }

        // Seeds of the run's independent random streams, derived from the run seed.
        std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream)
        {
            std::seed_seq seq{std::uint32_t(seed), std::uint32_t(seed >> 32), std::uint32_t(stream)};
            std::uint64_t out[1];
            std::uint32_t words[2];
            seq.generate(words, words + 2);
            out[0] = (std::uint64_t(words[0]) << 32) | words[1];
            return out[0];
        }

        double clampMagnitude(double value, double limit) { return std::clamp(value, -limit, limit); }
    }  // namespace

    Simulation::Simulation(const SimScenario &scenario, const World &world) : scenario_(scenario), world_(world) {}

    std::vector<MovingObstacle> Simulation::moversForSeed(std::uint64_t seed) const
    {
        std::vector<MovingObstacle> movers = scenario_.movers;
        if (!scenario_.sim.randomizePhase)
            return movers;
        std::mt19937_64 rng(streamSeed(seed, 1));
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        for (MovingObstacle &o : movers)
        {
            const double shift = unit(rng);  // drawn for every obstacle so that indices keep their stream
            if (o.motion == MovingObstacle::Motion::BackAndForth)
                o.phase = std::fmod(o.phase + shift, 1.0);
        }
        return movers;
    }

    double Simulation::timeLimit(double globalPathLength, double maxSpeed) const
    {
        if (scenario_.sim.timeLimit)
            return *scenario_.sim.timeLimit;
        return 3.0 * globalPathLength / maxSpeed + 30.0;
    }

    // The state of one run in progress.
    struct Simulation::Flight
    {
        std::vector<MovingObstacle> movers;
        Pose2 pose;
        double v{0.0}, w{0.0}, t{0.0};
        bool staticContact{false};
        std::vector<char> moverContact;  // per mover: in contact after the last step
        std::vector<double> stepMs;      // compute time of each controller step
    };

    RunResult Simulation::run(dwa::LocalPlanner &planner, const std::vector<Eigen::Vector2d> &globalPath,
                              const std::vector<Eigen::Vector2d> &keyPoints, std::uint64_t seed) const
    {
        const Eigen::Vector2d start(scenario_.scenario.start.x(), scenario_.scenario.start.y());
        const Eigen::Vector2d goal(scenario_.scenario.goal.x(), scenario_.scenario.goal.y());
        Flight flight;
        flight.movers = moversForSeed(seed);
        flight.pose = Pose2{start.x(), start.y(), scenario_.startHeading()};
        flight.moverContact.assign(flight.movers.size(), 0);
        SensorModel sensor(scenario_.sensor, streamSeed(seed, 2));

        RunResult result;
        result.seed = seed;
        result.globalPath = globalPath;
        result.keyPoints = keyPoints;
        result.obstacleTracks.resize(flight.movers.size());
        result.minStaticClearance = kInf;
        result.minDynamicClearance = kInf;

        planner.reset();
        planner.setKeyPoints(keyPoints);

        const double pathLengthForLimit = globalPath.size() >= 2 ? polylineLength(globalPath) : (goal - start).norm();
        const double dt = scenario_.sim.dt;
        const double limit = timeLimit(pathLengthForLimit, planner.config().max_speed);
        // The default limit depends on the path and uav.max_speed: its steps are checked here, before the loop
        // (and before the conversion to long, which a huge quotient would overflow).
        requireWithinLimit(scenario_.scenario.file, scenario_.sim.timeLimit ? "sim.time_limit" : "uav.max_speed",
                           "steps = time limit / sim.dt = " + formatCount(limit) + " s / " + formatCount(dt) +
                               (scenario_.sim.timeLimit ? std::string() : " (time limit = 3 x path / uav.max_speed + 30 s)"),
                           limit / dt, scenario_.scenario.limits.maxSteps, "max_steps");
        // Whole steps only; the epsilon keeps 30.0 / 0.1 from becoming 299.99.. steps.
        const long maxSteps = long(std::ceil(limit / dt - 1e-9));

        record(flight, result);
        countStartContacts(flight, result);

        result.outcome = "timeout";
        const bool initialContact = result.staticCollisions + result.dynamicCollisions > 0;
        if (initialContact && scenario_.sim.stopOnCollision)
            result.outcome = "collision";
        for (long step = 0; step < maxSteps && !(initialContact && scenario_.sim.stopOnCollision); ++step)
        {
            if ((flight.pose.position() - goal).norm() <= scenario_.sim.goalTolerance)
            {
                result.reachedGoal = true;
                result.outcome = "goal";
                break;
            }
            const bool inContact = flyStep(planner, sensor, step, flight, result);
            record(flight, result);
            // The newest sample keeps the controller's view of the step that reached it until the next step.
            const TrajectorySample &before = result.trajectory[result.trajectory.size() - 2];
            TrajectorySample &reached = result.trajectory.back();
            reached.subGoalX = before.subGoalX;
            reached.subGoalY = before.subGoalY;
            reached.zone = before.zone;
            if (inContact && scenario_.sim.stopOnCollision)
            {
                result.outcome = "collision";
                break;
            }
        }
        if (result.outcome == "timeout" && (flight.pose.position() - goal).norm() <= scenario_.sim.goalTolerance)
        {
            result.reachedGoal = true;  // reached exactly on the last step
            result.outcome = "goal";
        }
        summarize(flight, start, keyPoints, result);
        return result;
    }

    void Simulation::record(const Flight &flight, RunResult &result) const
    {
        const Pose2 &pose = flight.pose;
        const double radius = scenario_.scenario.uavRadius;
        TrajectorySample sample{flight.t, pose.x, pose.y, pose.heading, flight.v, flight.w};
        for (std::size_t i = 0; i < flight.movers.size(); ++i)
            result.obstacleTracks[i].push_back(flight.movers[i].centre(flight.t));
        const Eigen::Vector3d p(pose.x, pose.y, 0.0);
        const double staticClearance = world_.distance(p) - radius;
        double dynamicClearance = kInf;
        for (const MovingObstacle &o : flight.movers)
        {
            const Eigen::Vector2d c = o.centre(flight.t), h = o.halfExtents();
            dynamicClearance = std::min(dynamicClearance, pointRectangleDistance(pose.position(), c - h, c + h) - radius);
        }
        result.minStaticClearance = std::min(result.minStaticClearance, staticClearance);
        result.minDynamicClearance = std::min(result.minDynamicClearance, dynamicClearance);
        sample.clearance = std::min(staticClearance, dynamicClearance);
        result.trajectory.push_back(sample);
    }

    void Simulation::countStartContacts(Flight &flight, RunResult &result) const
    {
        // A start touching an obstacle is a contact from the first instant.
        const double radius = scenario_.scenario.uavRadius;
        if (!world_.isFree(Eigen::Vector3d(flight.pose.x, flight.pose.y, 0.0), radius))
        {
            flight.staticContact = true;
            ++result.staticCollisions;
        }
        for (std::size_t i = 0; i < flight.movers.size(); ++i)
        {
            const Eigen::Vector2d c = flight.movers[i].centre(0.0), h = flight.movers[i].halfExtents();
            if (pointRectangleDistance(flight.pose.position(), c - h, c + h) <= radius)
            {
                flight.moverContact[i] = 1;
                ++result.dynamicCollisions;
            }
        }
    }

    bool Simulation::flyStep(dwa::LocalPlanner &planner, SensorModel &sensor, long step, Flight &flight,
                             RunResult &result) const
    {
        const dwa::Config &limits = planner.config();
        const double dt = scenario_.sim.dt;
        const double radius = scenario_.scenario.uavRadius;
        Pose2 &pose = flight.pose;

        std::vector<dwa::PerceivedObstacle> perceived;
        for (const Detection &d : sensor.sense(pose, flight.t, flight.movers))
            perceived.push_back(d.obstacle);
        const dwa::UavState state{pose.x, pose.y, pose.heading, flight.v, flight.w};

        const auto begin = std::chrono::steady_clock::now();
        const dwa::ControlOutput out = planner.step(state, perceived);
        const auto end = std::chrono::steady_clock::now();
        const double ms = std::chrono::duration<double, std::milli>(end - begin).count();
        flight.stepMs.push_back(ms);
        result.localComputeTime += ms / 1000.0;
        // The controller's view of the step taken from the last recorded sample.
        TrajectorySample &last = result.trajectory.back();
        last.subGoalX = out.subGoal.x();
        last.subGoalY = out.subGoal.y();
        last.zone = int(out.zone);

        // The vehicle, not the controller, enforces its limits.
        double vCmd = std::clamp(out.v, 0.0, limits.max_speed);
        double wCmd = clampMagnitude(out.w, limits.max_yaw_rate);
        vCmd = std::clamp(vCmd, flight.v - limits.effectiveBrakeDecel() * dt, flight.v + limits.max_accel * dt);
        wCmd = std::clamp(wCmd, flight.w - limits.max_yaw_accel * dt, flight.w + limits.max_yaw_accel * dt);
        vCmd = std::clamp(vCmd, 0.0, limits.max_speed);
        wCmd = clampMagnitude(wCmd, limits.max_yaw_rate);
        if (std::abs(vCmd - out.v) > 1e-9 || std::abs(wCmd - out.w) > 1e-9)
            ++result.commandClamps;

        if (out.stopped)
            ++result.stops;
        if (out.replanned)
            ++result.replans;
        if (out.zone == dwa::DangerZone::Controllable)
            ++result.stepsInR1;
        else if (out.zone == dwa::DangerZone::Extreme)
            ++result.stepsInR2;

        // Contact over the whole motion of this step; a collision is counted when a contact begins.
        const bool hitStatic = swept_.hitsStatic(world_, pose, vCmd, wCmd, dt, radius);
        if (hitStatic && !flight.staticContact)
            ++result.staticCollisions;
        flight.staticContact = hitStatic;
        for (std::size_t i = 0; i < flight.movers.size(); ++i)
        {
            const bool hit = swept_.hitsMoving(flight.movers[i], flight.t, pose, vCmd, wCmd, dt, radius);
            if (hit && !flight.moverContact[i])
                ++result.dynamicCollisions;
            flight.moverContact[i] = hit;
        }

        pose = integrateUnicycle(pose, vCmd, wCmd, dt);
        flight.v = vCmd;
        flight.w = wCmd;
        flight.t = double(step + 1) * dt;  // no drift from repeated addition
        ++result.steps;
        return hitStatic ||
               std::any_of(flight.moverContact.begin(), flight.moverContact.end(), [](char c) { return c != 0; });
    }

    void Simulation::summarize(const Flight &flight, const Eigen::Vector2d &start,
                               const std::vector<Eigen::Vector2d> &keyPoints, RunResult &result) const
    {
        result.collisions = result.staticCollisions + result.dynamicCollisions;
        if (result.reachedGoal && result.collisions > 0)
            result.outcome = "goal_with_collision";
        result.success = result.reachedGoal && result.collisions == 0;
        result.simTime = flight.t;
        result.pathLength = pathLength(result.trajectory);
        result.totalTurnDeg = totalTurnDegrees(result.trajectory);
        std::vector<Eigen::Vector2d> route{start};
        route.insert(route.end(), keyPoints.begin(), keyPoints.end());
        result.routeTurnDeg = polylineTurnDegrees(route, scenario_.startHeading());
        result.stepMedianMs = median(flight.stepMs);
        result.stepMaxMs = flight.stepMs.empty() ? 0.0 : *std::max_element(flight.stepMs.begin(), flight.stepMs.end());
    }
}  // namespace bgonav::harness
