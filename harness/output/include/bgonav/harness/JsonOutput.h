#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "bgonav/harness/PlanRunner.h"

namespace bgonav
{
    /** \brief [[x, y], ...] in 2D, [[x, y, z], ...] in 3D. */
    nlohmann::json pointsToJson(const std::vector<Eigen::Vector3d> &points, int dimension);

    /** \brief Parameters as a JSON object; values that read as numbers become numbers. */
    nlohmann::json paramsToJson(const ParamMap &params);

    /** \brief {"seed", "solved", "status", "time_s", "length", "vertices", "edges", "turn_deg", "path_valid",
        "path"}. */
    nlohmann::json toJson(const PlanResult &result, int dimension);

    /** \brief {"runs", "solved", "failures", "median": {...}, "mean": {...}} with time_s, length, vertices and
        turn_deg over the solved runs (null when none solved). */
    nlohmann::json toJson(const PlanSummary &summary);

    /** \brief The document `bgonav plan --json` writes: {"scenario", "dimension", "start", "goal",
        "planning_radius", "planner", "time_limit_s", "params" (of the first run, after setup), "runs": [...],
        "summary": {...}}. */
    nlohmann::json planReportJson(const Scenario &scenario, const PlanRequest &request,
                                  const std::vector<PlanResult> &results);

    /** \brief Writes the document, indented, through writeOutputFile (temporary file, then rename); throws
        InputError naming the file and `field` when it cannot be written. */
    void writeJsonFile(const std::string &file, const nlohmann::json &document, const std::string &field = "--json");
}  // namespace bgonav
