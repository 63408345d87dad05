#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bgonav/world/Geometry.h"
#include "bgonav/world/InputLimits.h"
#include "bgonav/world/OccupancyGrid.h"
#include "bgonav/world/VoxelGrid.h"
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
        std::vector<Box> boxes;  ///< raw obstacles, not inflated (for a map: its merged occupied cells)
        std::optional<OccupancyGrid> grid;  ///< the occupancy grid when the obstacles came from a 2D `map:`
        std::optional<VoxelGrid> voxels;    ///< the voxel grid when they came from a 3D `map:`
        std::string mapFile;                ///< that map's file, resolved against the scenario's folder
        Eigen::Vector3d start{Eigen::Vector3d::Zero()};
        std::optional<double> startHeading;  ///< radians, from `start: [x, y, heading]` (3D: 4th number)
        Eigen::Vector3d goal{Eigen::Vector3d::Zero()};
        std::optional<double> goalHeading;   ///< radians, from `goal: [x, y, heading]` (3D: 4th number)
        double uavRadius{0.5};   ///< `uav: {radius}`, default 0.5 m
        double inflation{1.0};   ///< metres added to the radius for planning; default one cell
        double cellSize{1.0};    ///< grid cell (from the map) or `cell_size`, default 1 m
        InputLimits limits;      ///< `limits:` (defaults otherwise): what the file may cost to load and to run

        /** \brief Every file the scenario was read from: itself, its map and the map's image, if any (a command
            refuses to write an output onto one of them). */
        std::vector<std::string> inputFiles() const;

        /** \brief Radius the global planner keeps from obstacles: UAV radius plus inflation. */
        double planningRadius() const { return uavRadius + inflation; }

        World makeWorld() const;
    };

    /** \brief Reads a scenario YAML:
        `bounds: [xmin, ymin, xmax, ymax]` (or 6 numbers for 3D: xmin ymin zmin xmax ymax zmax),
        `boxes: [[xmin, ymin, xmax, ymax], ...]` (or 6 numbers each), `start: [x, y]` or `[x, y, heading]`
        (3D: [x, y, z] or [x, y, z, heading]), `goal` (same form), `uav: {radius}` (default 0.5),
        `inflation` (default: one cell), `cell_size` (default 1 m), or instead of / besides boxes
        `map: {ros: FILE.yaml}` / `map: {movingai: FILE.map, cell_size: m}` (2D) or
        `map: {warframe: FILE.3dmap, cell_size: m}` / `map: {octomap: FILE.bt}` (3D) with paths relative to the
        scenario file. With a map, `bounds` defaults to the grid's rectangle (box), `cell_size` is the map's
        resolution (for Moving AI's 2D and 3D maps: `map.cell_size`, else the top-level `cell_size`, else 1 m)
        and the scenario's dimension is the map's. The top level may hold besides these only the sections other modules read (`planner`,
        `local`, `sensor`, `sim`, `dynamic_obstacles`) and `limits` (InputLimits: `max_cells`, `max_steps`, `max_boxes`,
        `max_file_bytes`, `max_turns_per_step`), and `uav` only the vehicle's radius and limits: any other
        key is an InputError naming it and the closest known key (a typo must not fall back to a default). Throws InputError naming the file and
        field; also when start or goal is out of bounds or inside an obstacle inflated by
        planningRadius() (touching counts as inside), naming the obstacle. */
    Scenario loadScenario(const std::string &file);
}  // namespace bgonav
