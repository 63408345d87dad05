#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/PlannerStatus.h>

#include "bgonav/world/Scenario.h"
#include "bgonav/world/World.h"

namespace bgonav
{
    /** \brief Planner parameters by name, as strings, the way OMPL's ParamSet takes them. */
    using ParamMap = std::map<std::string, std::string>;

    /** \brief Command-line assignments `key=value` (as `--param range=2` gives them) into a ParamMap; a later
        assignment of a key wins. Throws InputError naming `option` when an item has no '=' or an empty key. */
    ParamMap parseParamAssignments(const std::vector<std::string> &items, const std::string &option);

    /** \brief The scenario file's optional `planner:` block, e.g. `planner: {name: bgo-rrt, range: 2,
        attraction: 2}`: `name` is the default planner, every other key a default parameter. */
    struct PlannerSettings
    {
        std::optional<std::string> name;
        ParamMap params;
    };

    /** \brief Reads the `planner:` block of a scenario file (empty settings when there is none). Throws
        InputError naming the file and field when the block is not a map of scalars. */
    PlannerSettings readPlannerSettings(const std::string &scenarioFile);

    /** \brief What to plan: which planner, with which settings, for how long. */
    struct PlanRequest
    {
        std::string planner{"bgo-rrt-connect"};
        /** \brief Applied first, and only where the planner declares the key (the scenario's `planner:` block
            gives defaults for a family of planners; PRM has no `range`). A refused value is an InputError. */
        ParamMap defaults;
        /** \brief Applied after the defaults; an unknown key or a refused value is an InputError. */
        ParamMap params;
        /** \brief Where `defaults` came from, for error messages (usually the scenario file). */
        std::string defaultsSource;
        double timeLimit{5.0};  ///< seconds of solve() per run
        /** \brief Keep the planner's graph edges in PlanResult::tree (for drawing). */
        bool keepTree{false};
        /** \brief Overrides of the scenario's start and goal, e.g. to replan from where a UAV is now. */
        std::optional<Eigen::Vector3d> start;
        std::optional<Eigen::Vector3d> goal;
    };

    /** \brief One edge of the planner's graph; tag is the PlannerData vertex tag of its source (RRT-Connect
        style planners tag the start tree 1 and the goal tree 2). */
    struct TreeEdge
    {
        Eigen::Vector3d from;
        Eigen::Vector3d to;
        int tag{0};
    };

    /** \brief The outcome of one planning run. */
    struct PlanResult
    {
        std::uint32_t seed{0};
        ompl::base::PlannerStatus::StatusType status{ompl::base::PlannerStatus::UNKNOWN};
        std::string statusText;  ///< PlannerStatus::asString()
        bool solved{false};      ///< an exact solution (approximate ones do not count)
        double solveTime{0.0};   ///< seconds spent in solve()
        std::vector<Eigen::Vector3d> path;  ///< every state of the returned path (z = 0 in 2D); empty unless solved
        double length{0.0};                 ///< metres, of path
        double turnDegrees{0.0};            ///< sum of |change of direction| between consecutive segments
        bool pathValid{false};  ///< every segment of path passes World::isSegmentFree at the planning radius
        std::size_t vertices{0};  ///< PlannerData vertex count
        std::size_t edges{0};     ///< PlannerData edge count
        ParamMap params;          ///< the planner's parameters after setup() (auto-configured values resolved)
        std::vector<TreeEdge> tree;  ///< only when PlanRequest::keepTree
    };

    /** \brief Runs a global planner on a scenario: a RealVectorStateSpace of the scenario's dimension and bounds,
        the world's exact validity checker and motion validator at the planning radius (useWorld), the planner
        from allocatePlanner(), and OMPL's SimpleSetup.

        Reproducibility: run(request, seed) reseeds OMPL's seed generator with `seed` and then builds every
        OMPL object afresh (space, SpaceInformation, planner, samplers), so the same (request, seed) gives the
        same path in any process and regardless of earlier runs. OMPL's seeding is process-global: do not call
        run() from several threads at once. */
    class PlanRunner
    {
    public:
        explicit PlanRunner(Scenario scenario);
        PlanRunner(Scenario scenario, std::shared_ptr<const World> world);

        const Scenario &scenario() const { return scenario_; }
        const std::shared_ptr<const World> &world() const { return world_; }

        /** \brief One planning run. seed must be at least 1 (OMPL rejects 0). Throws InputError for an unknown
            planner, an unknown parameter or a refused value (naming it), a time limit that is not positive. An
            invalid start or goal override is no error: the run fails as the planner reports it (INVALID_START;
            RRTConnect keeps sampling for a valid goal until TIMEOUT), as a caller replanning from wherever the UAV
            is expects. */
        PlanResult run(const PlanRequest &request, std::uint32_t seed) const;

    private:
        Scenario scenario_;
        std::shared_ptr<const World> world_;
    };

    /** \brief Medians and means over the solved runs (NaN when none solved). */
    struct PlanSummary
    {
        std::size_t runs{0};
        std::size_t solved{0};
        double medianTime{0.0}, meanTime{0.0};
        double medianLength{0.0}, meanLength{0.0};
        double medianVertices{0.0}, meanVertices{0.0};
        double medianTurnDegrees{0.0}, meanTurnDegrees{0.0};
    };

    PlanSummary summarize(const std::vector<PlanResult> &results);

    /** \brief Length of a polyline in metres. */
    double polylineLength(const std::vector<Eigen::Vector3d> &points);

    /** \brief Sum over consecutive segment pairs of the angle between their directions, in degrees (in 2D the
        sum of |change of heading|). Zero-length segments are skipped. */
    double polylineTurnDegrees(const std::vector<Eigen::Vector3d> &points);
}  // namespace bgonav
