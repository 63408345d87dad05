#include "bgonav/harness/JsonOutput.h"

#include <cmath>
#include <fstream>

#include "bgonav/harness/OutputFile.h"
#include "bgonav/world/Errors.h"

namespace
{
    /** JSON has no NaN or infinity; nlohmann would write null anyway, this makes it explicit. */
    nlohmann::json numberOrNull(double value)
    {
        return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
    }
}  // namespace

nlohmann::json bgonav::pointsToJson(const std::vector<Eigen::Vector3d> &points, int dimension)
{
    nlohmann::json array = nlohmann::json::array();
    for (const auto &p : points)
    {
        if (dimension == 3)
            array.push_back({p.x(), p.y(), p.z()});
        else
            array.push_back({p.x(), p.y()});
    }
    return array;
}

nlohmann::json bgonav::paramsToJson(const ParamMap &params)
{
    nlohmann::json object = nlohmann::json::object();
    for (const auto &[key, value] : params)
    {
        try
        {
            std::size_t used = 0;
            const double number = std::stod(value, &used);
            if (used == value.size() && std::isfinite(number))
            {
                // OMPL prints bools as 1/0 and ints without a fraction; keep those integers in the JSON.
                if (number == std::floor(number) && std::fabs(number) < 1e15)
                    object[key] = static_cast<long long>(number);
                else
                    object[key] = number;
                continue;
            }
        }
        catch (const std::exception &)
        {
        }
        object[key] = value;
    }
    return object;
}

nlohmann::json bgonav::toJson(const PlanResult &result, int dimension)
{
    return {{"seed", result.seed},
            {"solved", result.solved},
            {"status", result.statusText},
            {"time_s", result.solveTime},
            {"length", result.solved ? nlohmann::json(result.length) : nlohmann::json(nullptr)},
            {"turn_deg", result.solved ? nlohmann::json(result.turnDegrees) : nlohmann::json(nullptr)},
            {"path_valid", result.pathValid},
            {"vertices", result.vertices},
            {"edges", result.edges},
            {"path", pointsToJson(result.path, dimension)}};
}

nlohmann::json bgonav::toJson(const PlanSummary &summary)
{
    return {{"runs", summary.runs},
            {"solved", summary.solved},
            {"failures", summary.runs - summary.solved},
            {"median",
             {{"time_s", numberOrNull(summary.medianTime)},
              {"length", numberOrNull(summary.medianLength)},
              {"vertices", numberOrNull(summary.medianVertices)},
              {"turn_deg", numberOrNull(summary.medianTurnDegrees)}}},
            {"mean",
             {{"time_s", numberOrNull(summary.meanTime)},
              {"length", numberOrNull(summary.meanLength)},
              {"vertices", numberOrNull(summary.meanVertices)},
              {"turn_deg", numberOrNull(summary.meanTurnDegrees)}}}};
}

nlohmann::json bgonav::planReportJson(const Scenario &scenario, const PlanRequest &request,
                                      const std::vector<PlanResult> &results)
{
    const int dimension = scenario.dimension;
    nlohmann::json runs = nlohmann::json::array();
    for (const auto &result : results)
        runs.push_back(toJson(result, dimension));
    const Eigen::Vector3d start = request.start.value_or(scenario.start);
    const Eigen::Vector3d goal = request.goal.value_or(scenario.goal);
    return {{"scenario", scenario.file},
            {"dimension", dimension},
            {"start", pointsToJson({start}, dimension)[0]},
            {"goal", pointsToJson({goal}, dimension)[0]},
            {"planning_radius", scenario.planningRadius()},
            {"planner", request.planner},
            {"time_limit_s", request.timeLimit},
            {"params", paramsToJson(results.empty() ? ParamMap() : results.front().params)},
            {"runs", runs},
            {"summary", toJson(summarize(results))}};
}

void bgonav::writeJsonFile(const std::string &file, const nlohmann::json &document, const std::string &field)
{
    writeOutputFile(file, document.dump(2) + "\n", field);
}
