#include "bgonav/harness/PlanRunner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <stdexcept>

#include <Eigen/Geometry>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <yaml-cpp/yaml.h>

#include "bgonav/harness/BenchSetup.h"
#include "bgonav/harness/OmplPathAdapter.h"
#include "bgonav/ompl_plugins/PlannerRegistry.h"
#include "bgonav/ompl_plugins/WorldValidity.h"
#include "bgonav/world/Errors.h"
#include "RunStatistics.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** \brief Every parameter name some registered planner declares. A scenario's `planner:` block may carry
        defaults meant for other planners than the one run, but a key that none of them knows is a typo. */
    const std::set<std::string> &parametersOfAnyPlanner()
    {
        // Planners declare their parameters in their constructors, whatever the space, so a throwaway plane
        // serves. Built while the scenario file is read, never between a run's reseed and its solve, so that the
        // seeds OMPL hands to the throwaway planners cannot shift any run's random numbers.
        static const std::set<std::string> names = [] {
            auto space = std::make_shared<ob::RealVectorStateSpace>(2);
            space->setBounds(0.0, 1.0);
            auto si = std::make_shared<ob::SpaceInformation>(space);
            std::set<std::string> all;
            for (const std::string &planner : bgonav::plannerNames())
            {
                std::vector<std::string> own;
                bgonav::allocatePlanner(planner, si)->params().getParamNames(own);
                all.insert(own.begin(), own.end());
            }
            return all;
        }();
        return names;
    }

    double mean(const std::vector<double> &values)
    {
        if (values.empty())
            return std::numeric_limits<double>::quiet_NaN();
        return std::accumulate(values.begin(), values.end(), 0.0) / double(values.size());
    }
}  // namespace

bgonav::ParamMap bgonav::parseParamAssignments(const std::vector<std::string> &items, const std::string &option)
{
    ParamMap params;
    for (const auto &item : items)
    {
        const auto equals = item.find('=');
        if (equals == std::string::npos || equals == 0)
            throw InputError("", option + " " + item, "expected key=value, e.g. " + option + " range=2");
        params[item.substr(0, equals)] = item.substr(equals + 1);
    }
    return params;
}

bgonav::PlannerSettings bgonav::readPlannerSettings(const std::string &scenarioFile)
{
    YAML::Node root;
    try
    {
        root = YAML::LoadFile(scenarioFile);
    }
    catch (const YAML::BadFile &)
    {
        throw InputError(scenarioFile, "", "cannot open the file");
    }
    catch (const YAML::Exception &e)
    {
        throw InputError(scenarioFile, "", std::string("malformed YAML: ") + e.what());
    }
    PlannerSettings settings;
    const YAML::Node block = root.IsMap() ? root["planner"] : YAML::Node();
    if (!block || block.IsNull())
        return settings;
    if (!block.IsMap())
        throw InputError(scenarioFile, "planner", "expected a map such as {name: bgo-rrt, range: 2}");
    for (const auto &entry : block)
    {
        const std::string key = entry.first.as<std::string>();
        if (!entry.second.IsScalar())
            throw InputError(scenarioFile, "planner." + key, "expected a single value");
        const std::string value = entry.second.as<std::string>();
        if (key == "name")
        {
            settings.name = value;
            continue;
        }
        const std::set<std::string> &known = parametersOfAnyPlanner();
        if (!known.count(key))
        {
            const std::vector<std::string> names(known.begin(), known.end());
            throw InputError(scenarioFile, "planner." + key,
                             "no planner has a parameter '" + key + "'" + didYouMean(key, names) +
                                 "; the planners' parameters are: " + joinNames(names));
        }
        settings.params[key] = value;
    }
    return settings;
}

bgonav::PlanRunner::PlanRunner(Scenario scenario)
  : scenario_(std::move(scenario)), world_(std::make_shared<const World>(scenario_.makeWorld()))
{
}

bgonav::PlanRunner::PlanRunner(Scenario scenario, std::shared_ptr<const World> world)
  : scenario_(std::move(scenario)), world_(std::move(world))
{
    if (!world_)
        throw std::invalid_argument("PlanRunner: world is null");
}

bgonav::PlanResult bgonav::PlanRunner::run(const PlanRequest &request, std::uint32_t seed) const
{
    if (seed == 0)
        throw InputError("", "seed", "must be at least 1 (OMPL cannot use seed 0)");
    requireTimeLimit(request.timeLimit, "time limit");

    reseedOmpl(seed);

    const Eigen::Vector3d start = request.start.value_or(scenario_.start);
    const Eigen::Vector3d goal = request.goal.value_or(scenario_.goal);
    const auto setup = buildScenarioSetup(scenario_, world_, scenario_.planningRadius(), start, goal);
    const ob::SpaceInformationPtr &si = setup->getSpaceInformation();

    ob::PlannerPtr planner = allocatePlanner(request.planner, si);
    if (!planner)
        throw InputError("", "planner",
                         "unknown planner '" + request.planner + "'; known planners: " + joinNames(plannerNames()));
    for (const auto &[key, value] : request.defaults)
        applyPlannerParam(*planner, request.planner, key, value, false, request.defaultsSource, "planner." + key);
    for (const auto &[key, value] : request.params)
        applyPlannerParam(*planner, request.planner, key, value, true, "", "--param " + key);
    setup->setPlanner(planner);
    setup->setup();

    PlanResult result;
    result.seed = seed;
    planner->params().getParams(result.params);

    const ob::PlannerStatus status = setup->solve(ob::timedPlannerTerminationCondition(request.timeLimit));
    result.status = ob::PlannerStatus::StatusType(status);
    result.statusText = status.asString();
    result.solveTime = setup->getLastPlanComputationTime();
    result.solved = result.status == ob::PlannerStatus::EXACT_SOLUTION && setup->haveExactSolutionPath();
    if (result.solved)
    {
        result.path = pathPoints3(setup->getSolutionPath());
        result.length = polylineLength(result.path);
        result.turnDegrees = polylineTurnDegrees(result.path);
        result.pathValid = !result.path.empty() && world_->isPolylineFree(result.path, scenario_.planningRadius());
    }

    ob::PlannerData data(si);
    setup->getPlannerData(data);
    result.vertices = data.numVertices();
    result.edges = data.numEdges();
    if (request.keepTree)
    {
        result.tree.reserve(result.edges);
        const ob::StateSpace &space = *si->getStateSpace();
        std::vector<unsigned int> targets;
        for (unsigned int i = 0; i < data.numVertices(); ++i)
        {
            const ob::PlannerDataVertex &from = data.getVertex(i);
            targets.clear();
            data.getEdges(i, targets);
            for (unsigned int j : targets)
                result.tree.push_back({statePosition(space, from.getState()),
                                       statePosition(space, data.getVertex(j).getState()), from.getTag()});
        }
    }
    return result;
}

bgonav::PlanSummary bgonav::summarize(const std::vector<PlanResult> &results)
{
    PlanSummary summary;
    summary.runs = results.size();
    std::vector<double> times, lengths, vertices, turns;
    for (const auto &r : results)
    {
        if (!r.solved)
            continue;
        ++summary.solved;
        times.push_back(r.solveTime);
        lengths.push_back(r.length);
        vertices.push_back(double(r.vertices));
        turns.push_back(r.turnDegrees);
    }
    summary.medianTime = detail::medianOrNaN(times);
    summary.meanTime = mean(times);
    summary.medianLength = detail::medianOrNaN(lengths);
    summary.meanLength = mean(lengths);
    summary.medianVertices = detail::medianOrNaN(vertices);
    summary.meanVertices = mean(vertices);
    summary.medianTurnDegrees = detail::medianOrNaN(turns);
    summary.meanTurnDegrees = mean(turns);
    return summary;
}

double bgonav::polylineLength(const std::vector<Eigen::Vector3d> &points)
{
    double length = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i)
        length += (points[i] - points[i - 1]).norm();
    return length;
}

double bgonav::polylineTurnDegrees(const std::vector<Eigen::Vector3d> &points)
{
    double total = 0.0;
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    bool havePrevious = false;
    for (std::size_t i = 1; i < points.size(); ++i)
    {
        const Eigen::Vector3d direction = points[i] - points[i - 1];
        if (direction.norm() < 1e-12)
            continue;
        if (havePrevious)
            total += std::atan2(previous.cross(direction).norm(), previous.dot(direction));
        previous = direction;
        havePrevious = true;
    }
    return total * 180.0 / M_PI;
}
