#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bgonav/world/Geometry.h"

namespace bgonav
{
    /** \brief A 2D occupancy grid: cell (col, row) covers
        [origin.x + col*res, origin.x + (col+1)*res] x [origin.y + row*res, origin.y + (row+1)*res]
        (row 0 at the bottom, as in ROS maps). */
    struct OccupancyGrid
    {
        int width{0};
        int height{0};
        double resolution{1.0};
        Eigen::Vector2d origin{Eigen::Vector2d::Zero()};
        std::vector<std::uint8_t> occupied;  // width*height, row-major from row 0; 1 = occupied

        bool isOccupied(int col, int row) const { return occupied[std::size_t(row) * width + col] != 0; }
        Bounds bounds() const;
    };

    /** \brief ROS map_server YAML (image, resolution, origin, occupied_thresh, free_thresh, negate) with
        its PGM image (P2 or P5). Unknown cells (between the thresholds) count as occupied. */
    OccupancyGrid loadRosMap(const std::string &yamlFile);

    /** \brief Moving AI .map file; each cell is cell_size metres. Map row 0 is the top row of the file;
        in the grid it becomes the top row too (y grows upward), so Moving AI cell (x, y) is grid cell
        (x, height-1-y). Passable: '.', 'G', 'S'; everything else is blocked. */
    OccupancyGrid loadMovingAiMap(const std::string &mapFile, double cellSize);

    /** \brief Merges occupied cells into few axis-aligned boxes (greedy maximal rectangles), so the
        broad phase stays small on 512x512 maps. The union of the boxes is exactly the occupied set. */
    std::vector<Box> mergeOccupiedCells(const OccupancyGrid &grid);
}  // namespace bgonav
