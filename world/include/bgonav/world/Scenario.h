#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bgonav/world/Geometry.h"
#include "bgonav/world/World.h"

namespace bgonav
{
    /** \brief The static part of a scenario file: workspace, obstacles, start, goal, UAV size.
        Other modules (controllers, harness) read their own keys from the same file. */
    struct Scenario
    {
        std::string file;   ///< where it was read from ("" when built in code)
        int dimension{2};
        Bounds bounds;
        std::vector<Box> boxes;  ///< raw obstacles, not inflated
        Eigen::Vector3d start{Eigen::Vector3d::Zero()};
        std::optional<double> startHeading;  ///< radians, from `start: [x, y, heading]`
        Eigen::Vector3d goal{Eigen::Vector3d::Zero()};
        double uavRadius{0.5};
        double inflation{1.0};   ///< metres added to the radius for planning; default one cell
        double cellSize{1.0};    ///< grid cell (from the map) or `cell_size`, default 1 m

        /** \brief Radius the global planner keeps from obstacles: UAV radius plus inflation. */
        double planningRadius() const { return uavRadius + inflation; }

        World makeWorld() const;
    };

    /** \brief Reads a scenario YAML:
        `bounds: [xmin, ymin, xmax, ymax]` (or 6 numbers for 3D), `boxes: [[xmin, ymin, xmax, ymax], ...]`
        (or 6 numbers each), `start`, `goal`, `uav: {radius}`, `inflation`, `cell_size`, or instead of
        boxes `map: {ros: FILE.yaml}` / `map: {movingai: FILE.map, cell_size: m}` relative to the file.
        Unknown keys are allowed. Throws InputError naming the file and field; also when start or goal
        is out of bounds or inside an obstacle inflated by planningRadius(). */
    Scenario loadScenario(const std::string &file);
}  // namespace bgonav
