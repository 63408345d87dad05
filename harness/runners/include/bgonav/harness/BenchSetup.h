#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>
#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>

#include "bgonav/harness/PlanRunner.h"
#include "bgonav/world/Scenario.h"
#include "bgonav/world/World.h"

namespace bgonav
{
    /** \brief The planning problem of a scenario as OMPL sees it: a RealVectorStateSpace of the scenario's dimension
        and bounds, the world's exact validity checker and motion validator at `radius` (useWorld), and start and
        goal as GoalState with OMPL's default threshold. PlanRunner and `bgonav bench` both build their problem
        here, so seeds mean the same in `bgonav plan` and `bgonav bench`. An invalid start or goal is left to the
        planner, whose run then fails (INVALID_START, or e.g. TIMEOUT while it samples for a valid goal): PlanRunner's
        callers may replan from wherever the UAV is, and a scenario file's own start and goal are already checked by
        loadScenario. */
    std::shared_ptr<ompl::geometric::SimpleSetup> buildScenarioSetup(const Scenario &scenario,
                                                                    std::shared_ptr<const World> world, double radius,
                                                                    const Eigen::Vector3d &start,
                                                                    const Eigen::Vector3d &goal);

    /** \brief buildScenarioSetup, and throws InputError up front when start or goal is not valid at that radius
        (field "start" / "goal"): a benchmark should refuse such a problem instead of timing failures. */
    std::shared_ptr<ompl::geometric::SimpleSetup> makeScenarioSetup(const Scenario &scenario,
                                                                   std::shared_ptr<const World> world, double radius,
                                                                   const Eigen::Vector3d &start,
                                                                   const Eigen::Vector3d &goal);

    /** \brief Sets planner parameter key to value with an explanation on failure. When the planner has no such
        parameter: InputError(file, field, "... its parameters are: ...") if mustExist, else nothing happens (a
        scenario's `planner:` block gives defaults for several planners). A value that does not read as a number
        where the parameter holds one, or a value the planner refuses, is an InputError naming it. */
    void applyPlannerParam(ompl::base::Planner &planner, const std::string &plannerName, const std::string &key,
                           const std::string &value, bool mustExist, const std::string &file,
                           const std::string &field);

    /** \brief Reseeds OMPL's process-wide seed generator (seed >= 1) without OMPL's "already started" error
        message: every RNG created afterwards (planners, samplers, simplifiers) depends only on this seed and on the
        order in which they are created. */
    void reseedOmpl(std::uint32_t seed);

    /** \brief Longest time limit a run may have: OMPL's deadline is now() plus the limit in nanoseconds of a 64-bit
        clock, which wraps beyond about 7e9 s, and a wrapped deadline stops the planner at once. */
    constexpr double kMaxTimeLimit = 1e7;

    /** \brief Throws InputError("", field, "must be a positive number of seconds ...") unless seconds is finite,
        > 0 and at most kMaxTimeLimit: the one check of every per-run time limit (plan, sim, bench, reproduce). */
    void requireTimeLimit(double seconds, const std::string &field);

    /** \brief Throws InputError("", field, ...) unless every seed seed, seed + 1, ..., seed + runs - 1 lies in
        [1, 4294967295] (OMPL's seeds are 32 bits, 0 is refused); checked without overflowing for any seed. */
    void requireSeedRange(long long seed, long long runs, const std::string &field);
}  // namespace bgonav
