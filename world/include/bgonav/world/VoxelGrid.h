#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bgonav/world/Geometry.h"
#include "bgonav/world/InputLimits.h"

namespace bgonav
{
    /** \brief A 3D occupancy grid of cubes: voxel (x, y, z) covers origin + resolution * ([x, x+1] x [y, y+1] x
        [z, z+1]). The 3D counterpart of OccupancyGrid, for the 3D map formats. */
    struct VoxelGrid
    {
        int nx{0};
        int ny{0};
        int nz{0};
        double resolution{1.0};
        Eigen::Vector3d origin{Eigen::Vector3d::Zero()};
        std::vector<std::uint8_t> occupied;  ///< nx*ny*nz, x fastest, then y, then z; 1 = occupied

        std::size_t index(int x, int y, int z) const
        {
            return (std::size_t(z) * std::size_t(ny) + std::size_t(y)) * std::size_t(nx) + std::size_t(x);
        }
        bool isOccupied(int x, int y, int z) const { return occupied[index(x, y, z)] != 0; }
        /** \brief Centre of voxel (x, y, z) in metres. */
        Eigen::Vector3d voxelCenter(int x, int y, int z) const
        {
            return origin + resolution * Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5);
        }
        /** \brief The box the grid covers. */
        Bounds bounds() const;
        std::size_t occupiedCount() const;
    };

    /** \brief Moving AI 3D voxel map (`.3dmap`, Brewer & Sturtevant's Warframe benchmark): a header line
        `voxel X Y Z`, then one blocked voxel `x y z` per line; every voxel not listed is free. Voxel (x, y, z)
        of the file is voxel (x, y, z) of the grid (origin 0, cell_size metres each), so its centre is
        ((x, y, z) + 0.5) * cell_size and a `.3dscen` optimum times cell_size is a length in metres.
        X x Y x Z must stay within limits.maxCells. Throws InputError naming the file and the line. */
    VoxelGrid loadWarframeMap(const std::string &mapFile, double cellSize, const InputLimits &limits = InputLimits());

    /** \brief OctoMap binary file (`.bt`): every occupied leaf becomes occupied voxels at the tree's finest
        resolution; free and unknown space are both free (the map is taken as the ground truth of a known
        environment). The grid covers the tree's known leaves, snapped to its voxel keys. Throws InputError
        naming the file when it is not a readable OctoMap binary tree or holds no leaf. The node stream is walked by
        our own reader first (depth, node count against the header's `size`, truncation), so that liboctomap only
        ever sees a well-formed tree; the voxels it spans must stay within limits.maxCells. */
    VoxelGrid loadOctoMap(const std::string &mapFile, const InputLimits &limits = InputLimits());

    /** \brief Merges occupied voxels into few axis-aligned boxes (greedy maximal boxes, the 3D counterpart of
        mergeOccupiedCells): from each occupied voxel not yet covered, the box grown first along x, y or z
        (then the other two axes in order) that covers the most new voxels. Boxes may overlap and never reach
        outside the occupied set, so their union is exactly that set. */
    std::vector<Box> mergeOccupiedVoxels(const VoxelGrid &grid);
}  // namespace bgonav
