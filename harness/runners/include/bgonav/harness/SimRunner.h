#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "bgonav/world/BoundedClearance.h"
#include "bgonav/dwa/Config.h"
#include "bgonav/harness/Metrics.h"
#include "bgonav/harness/PlanRunner.h"
#include "bgonav/harness/SimConfig.h"
#include "bgonav/world/DistanceField2D.h"
#include "bgonav/world/World.h"

namespace bgonav::harness
{
    /** \brief What `bgonav sim` runs: a global planner (or none), a local controller and its overrides. */
    struct SimRequest
    {
        /** \brief A PlanRunner planner name, or "none": the straight line start -> goal, whose only key
            point is the goal (pure local planning). */
        std::string global{"bgo-rrt-connect"};
        std::string local;                   ///< dwa, ea-dwa, apf; empty: the scenario's `local.preset`
        std::vector<LocalSetting> overrides; ///< `--set key=value`, on top of the `local:` block
        double globalTimeLimit{5.0};         ///< s of solve() per global planning run
    };

    /** \brief The fusion of thesis 4.4: global path from PlanRunner -> key points (dwa::extractKeyPoints on
        the controller's distance field) -> controller (dwa::makeLocalPlanner) -> Simulation.

        Built once per scenario and request: the world, the controller's DistanceField2D (resolution
        sim.clearance_resolution, default largest extent / 400), the controller configuration (errors in it
        are reported here, before any run). */
    class SimRunner
    {
    public:
        SimRunner(SimScenario scenario, SimRequest request);
        ~SimRunner();

        /** \brief One run: global planning with this seed (it must be >= 1 for OMPL), the moving obstacles'
            phases and the sensor noise from the same seed. A global planning failure is a failed run with
            outcome "no_global_path". */
        RunResult run(std::uint64_t seed);

        const SimScenario &scenario() const { return scenario_; }
        const SimRequest &request() const { return request_; }
        const dwa::Config &localConfig() const { return config_; }
        const World &world() const { return *world_; }

    private:
        SimScenario scenario_;
        SimRequest request_;
        dwa::Config config_;
        std::shared_ptr<const World> world_;
        std::unique_ptr<DistanceField2D> field_;
        std::unique_ptr<BoundedClearance> clearance_;  ///< field_ with the map's edge as a wall: what the controller sees
        std::unique_ptr<PlanRunner> planner_;
        ParamMap plannerDefaults_;
    };
}  // namespace bgonav::harness
