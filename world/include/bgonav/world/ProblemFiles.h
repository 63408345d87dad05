#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "bgonav/world/InputLimits.h"
#include "bgonav/world/OccupancyGrid.h"
#include "bgonav/world/VoxelGrid.h"

namespace bgonav
{
    /** \brief One query of a Moving AI grid benchmark problem file (`.scen`, "version 1"): a line
        `bucket map map_width map_height start_x start_y goal_x goal_y optimal_length`. Coordinates are Moving AI's:
        x to the right, y down from the map's first row; movingAiCellCenter turns a cell into metres. */
    struct GridProblem
    {
        int line{0};                 ///< 1-based line of the file, for messages
        int bucket{0};
        std::string map;             ///< the map file as the problem file names it
        int mapWidth{0}, mapHeight{0};
        Eigen::Vector2i start{0, 0}, goal{0, 0};
        double optimalLength{0.0};   ///< in cells: 8-connected (octile) or, in any-angle sets, Euclidean
    };

    /** \brief How a problem file's coordinates are read against its map. */
    enum class GridPoints
    {
        CellCentres,  ///< cells (x, y) in [0, width) x [0, height), which must be passable (Moving AI's sets)
        CellCorners   ///< cell corners in [0, width] x [0, height] (GPPC's any-angle sets)
    };

    /** \brief The problems of a `.scen` text in file order. Throws InputError(file, "line N, FIELD", ...) for a
        line that is not nine fields of the right kinds, a coordinate outside the size the line gives, or a
        negative or non-finite optimum; InputError(file, "version", ...) for a version other than 1. An optional
        "version 1" first line and blank lines are skipped. */
    std::vector<GridProblem> parseMovingAiProblems(const std::string &text, const std::string &file);

    /** \brief parseMovingAiProblems of a file read whole (a regular file of at most limits.maxFileBytes). */
    std::vector<GridProblem> loadMovingAiProblems(const std::string &scenFile, const InputLimits &limits = {});

    /** \brief Throws InputError(scenFile, "line N, FIELD", ...) unless every problem's map size is the grid's
        (loadMovingAiMap's) and its points lie on the grid as `points` reads them. */
    void requireProblemsOnGrid(const std::vector<GridProblem> &problems, const OccupancyGrid &grid,
                               const std::string &scenFile, GridPoints points = GridPoints::CellCentres);

    /** \brief One query of a Moving AI Warframe voxel benchmark (`.3dscen`): a line
        `start_x start_y start_z goal_x goal_y goal_z optimal_length heuristic_ratio` in voxels; VoxelGrid::voxelCenter
        turns a voxel into metres. */
    struct VoxelProblem
    {
        int line{0};
        Eigen::Vector3i start{0, 0, 0}, goal{0, 0, 0};
        double optimalLength{0.0};   ///< in voxels, 26-connected without corner cutting
        double heuristicRatio{0.0};  ///< optimum over the straight-line distance, as the file gives it
    };

    /** \brief The problems of a `.3dscen` text: "version 1", the map's name, then one problem per line. Errors
        as parseMovingAiProblems's, with the fields named as above. */
    std::vector<VoxelProblem> parseWarframeProblems(const std::string &text, const std::string &file);

    /** \brief parseWarframeProblems of a file read whole (a regular file of at most limits.maxFileBytes). */
    std::vector<VoxelProblem> loadWarframeProblems(const std::string &scenFile, const InputLimits &limits = {});

    /** \brief Throws InputError(scenFile, "line N, FIELD", ...) unless every start and goal is a free voxel of
        `grid` (loadWarframeMap's). */
    void requireProblemsInVoxels(const std::vector<VoxelProblem> &problems, const VoxelGrid &grid,
                                 const std::string &scenFile);
}  // namespace bgonav
