#include "bgonav/harness/SimRunner.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <mutex>

#include "bgonav/dwa/KeyPoints.h"
#include "bgonav/dwa/LocalPlanner.h"
#include "bgonav/harness/BenchSetup.h"
#include "bgonav/harness/OmplPathAdapter.h"
#include "bgonav/harness/Simulation.h"
#include "bgonav/world/Errors.h"

namespace bgonav::harness
{
    namespace
    {
        // OMPL seeds every new RNG from one process-wide generator (reseedOmpl resets it): the global planner's
        // construction and each run's planning hold this lock, so that SimRunners on several threads each draw
        // exactly the random numbers of their own seed.
        std::mutex &omplSeedLock()
        {
            static std::mutex lock;
            return lock;
        }
    }  // namespace

    SimRunner::SimRunner(SimScenario scenario, SimRequest request)
      : scenario_(std::move(scenario)), request_(std::move(request))
    {
        config_ = makeLocalConfig(scenario_, request_.local, request_.overrides);
        world_ = std::make_shared<const World>(scenario_.scenario.makeWorld());
        const Eigen::Vector3d extent = scenario_.scenario.bounds.size();
        const double resolution = scenario_.sim.clearanceResolution > 0.0
                                      ? scenario_.sim.clearanceResolution
                                      : std::max(extent.x(), extent.y()) / 400.0;
        field_ = std::make_unique<DistanceField2D>(*world_, resolution);
        // The controller sees the statics through the interpolated field, which can overstate the clearance
        // by up to about one cell: its collision margin must cover that.
        config_.collision_margin = std::max(config_.collision_margin, resolution);
        // The map's edge is a wall for the controller (a UAV that overshoots a corner at speed would otherwise
        // fly off the map), grown so that the UAV's centre can still reach the edge itself.
        const Bounds &b = scenario_.scenario.bounds;
        clearance_ = std::make_unique<BoundedClearance>(*field_, Eigen::Vector2d(b.min.x(), b.min.y()),
                                                        Eigen::Vector2d(b.max.x(), b.max.y()),
                                                        config_.radius + 2.0 * config_.collision_margin);
        if (request_.global != "none")
        {
            const std::lock_guard<std::mutex> seedLock(omplSeedLock());
            planner_ = std::make_unique<PlanRunner>(scenario_.scenario, world_);
            const PlannerSettings settings = readPlannerSettings(scenario_.scenario.file);
            plannerDefaults_ = settings.params;
        }
        requireTimeLimit(request_.globalTimeLimit, "--global-time");
    }

    SimRunner::~SimRunner() = default;

    RunResult SimRunner::run(std::uint64_t seed)
    {
        const Eigen::Vector2d start(scenario_.scenario.start.x(), scenario_.scenario.start.y());
        const Eigen::Vector2d goal(scenario_.scenario.goal.x(), scenario_.scenario.goal.y());
        std::vector<Eigen::Vector2d> path;
        double globalTime = 0.0;
        if (planner_)
        {
            PlanRequest plan;
            plan.planner = request_.global;
            plan.defaults = plannerDefaults_;
            plan.defaultsSource = scenario_.scenario.file;
            plan.timeLimit = request_.globalTimeLimit;
            std::unique_lock<std::mutex> seedLock(omplSeedLock());
            const auto begin = std::chrono::steady_clock::now();
            const PlanResult result = planner_->run(plan, std::uint32_t(std::max<std::uint64_t>(seed, 1)));
            seedLock.unlock();
            globalTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
            if (!result.solved)
            {
                RunResult failed;
                failed.seed = seed;
                failed.outcome = "no_global_path";
                failed.globalComputeTime = globalTime;
                failed.minStaticClearance = failed.minDynamicClearance = std::numeric_limits<double>::infinity();
                return failed;
            }
            path = toPlanar(result.path);
        }
        else
            path = {start, goal};

        std::vector<Eigen::Vector2d> keyPoints;
        if (planner_)
        {
            dwa::KeyPointOptions options;
            options.safetyThreshold = config_.keypoint_safety;
            options.angleTolerance = config_.keypoint_angle_tolerance;
            options.checkStep = config_.keypoint_check_step;
            keyPoints = dwa::extractKeyPoints(path, *clearance_, options);
        }
        else
            keyPoints = {goal};

        std::unique_ptr<dwa::LocalPlanner> controller = dwa::makeLocalPlanner(config_, *clearance_);
        const Simulation simulation(scenario_, *world_);
        RunResult result = simulation.run(*controller, path, keyPoints, seed);
        result.globalComputeTime = globalTime;
        return result;
    }
}  // namespace bgonav::harness
