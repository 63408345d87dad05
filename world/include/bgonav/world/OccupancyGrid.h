#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bgonav/world/Geometry.h"
#include "bgonav/world/InputLimits.h"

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
        std::string imageFile;               ///< the PGM image a ROS map was read from ("" otherwise)

        bool isOccupied(int col, int row) const { return occupied[std::size_t(row) * width + col] != 0; }
        /** \brief Centre of cell (col, row) in metres. */
        Eigen::Vector2d cellCenter(int col, int row) const
        {
            return origin + resolution * Eigen::Vector2d(col + 0.5, row + 0.5);
        }
        /** \brief The rectangle the grid covers (z = 0). */
        Bounds bounds() const;
    };

    /** \brief ROS map_server YAML (image, resolution, origin, occupied_thresh, free_thresh, negate) with
        its PGM image (P2 or P5). Unknown cells (between the thresholds) count as occupied. The image's width x height
        must stay within limits.maxCells, both files within limits.maxFileBytes. */
    OccupancyGrid loadRosMap(const std::string &yamlFile, const InputLimits &limits = InputLimits());

    /** \brief Moving AI .map file; each cell is cell_size metres. Map row 0 is the top row of the file;
        in the grid it becomes the top row too (y grows upward), so Moving AI cell (x, y) is grid cell
        (x, height-1-y). Passable: '.', 'G', 'S'; everything else is blocked. height x width must stay within
        limits.maxCells, and the header is checked against the rows present before anything is allocated. */
    OccupancyGrid loadMovingAiMap(const std::string &mapFile, double cellSize,
                                  const InputLimits &limits = InputLimits());

    /** \brief Centre in metres of Moving AI cell (x, y) of a grid made by loadMovingAiMap.

        Moving AI counts x = column from the left and y = row from the TOP of the file (y down); we put
        the origin at the bottom-left corner of the map with y up. Moving AI cell (x, y) is therefore the
        square [x*c, (x+1)*c] x [(H-1-y)*c, (H-y)*c] (c = cell size, H = map height), and its centre is
        ((x + 0.5)*c, (H - y - 0.5)*c) (plus the grid origin, which loadMovingAiMap sets to 0). The map is
        mirrored in y, which keeps every distance: an octile or Euclidean path length on the Moving AI
        grid, times c, is the same length in metres here. */
    Eigen::Vector2d movingAiCellCenter(const OccupancyGrid &grid, int x, int y);

    /** \brief Inverse of movingAiCellCenter: the Moving AI cell (x, y) containing point p (metres), or
        (-1, -1) when p lies outside the grid. */
    Eigen::Vector2i movingAiCellAt(const OccupancyGrid &grid, const Eigen::Vector2d &p);

    /** \brief Merges occupied cells into few axis-aligned boxes (greedy maximal rectangles), so the
        broad phase stays small on 512x512 maps. The union of the boxes is exactly the occupied set
        (every box lies inside it and every occupied cell lies in some box); boxes may overlap, which lets
        crossing walls stay one box each. Boxes have z = 0. */
    std::vector<Box> mergeOccupiedCells(const OccupancyGrid &grid);
}  // namespace bgonav
