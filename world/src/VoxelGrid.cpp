#include "bgonav/world/VoxelGrid.h"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace bgonav
{
    Bounds VoxelGrid::bounds() const
    {
        Bounds b;
        b.min = origin;
        b.max = origin + resolution * Eigen::Vector3d(nx, ny, nz);
        return b;
    }

    std::size_t VoxelGrid::occupiedCount() const
    {
        return std::size_t(std::count_if(occupied.begin(), occupied.end(), [](std::uint8_t v) { return v != 0; }));
    }

    namespace
    {
        /** \brief Voxels [lo, hi) on each axis. */
        struct VoxelBox
        {
            std::array<int, 3> lo, hi;
        };

        class BoxGrower
        {
        public:
            explicit BoxGrower(const VoxelGrid &grid) : grid_(grid), size_{{grid.nx, grid.ny, grid.nz}} {}

            /** \brief The maximal box of occupied voxels with lowest voxel v, grown along the axes in `order`,
                each as far as the whole next layer is occupied. */
            VoxelBox grow(const std::array<int, 3> &v, const std::array<int, 3> &order) const
            {
                VoxelBox b{v, {{v[0] + 1, v[1] + 1, v[2] + 1}}};
                for (int axis : order)
                    while (b.hi[axis] < size_[axis] && layerOccupied(b, axis))
                        ++b.hi[axis];
                return b;
            }

        private:
            /** \brief Whether every voxel of the layer just above b along `axis` is occupied. */
            bool layerOccupied(const VoxelBox &b, int axis) const
            {
                std::array<int, 3> lo = b.lo, hi = b.hi;
                lo[axis] = b.hi[axis];
                hi[axis] = b.hi[axis] + 1;
                for (int z = lo[2]; z < hi[2]; ++z)
                    for (int y = lo[1]; y < hi[1]; ++y)
                        for (int x = lo[0]; x < hi[0]; ++x)
                            if (!grid_.isOccupied(x, y, z))
                                return false;
                return true;
            }

            const VoxelGrid &grid_;
            std::array<int, 3> size_;
        };
    }  // namespace

    std::vector<Box> mergeOccupiedVoxels(const VoxelGrid &grid)
    {
        if (grid.nx < 0 || grid.ny < 0 || grid.nz < 0 ||
            grid.occupied.size() != std::size_t(grid.nx) * std::size_t(grid.ny) * std::size_t(grid.nz))
            throw std::invalid_argument("mergeOccupiedVoxels: grid.occupied must hold nx*ny*nz voxels");
        const BoxGrower grower(grid);
        std::vector<std::uint8_t> covered(grid.occupied.size(), 0);
        auto newVoxels = [&](const VoxelBox &b) {
            std::size_t n = 0;
            for (int z = b.lo[2]; z < b.hi[2]; ++z)
                for (int y = b.lo[1]; y < b.hi[1]; ++y)
                    for (int x = b.lo[0]; x < b.hi[0]; ++x)
                        n += covered[grid.index(x, y, z)] == 0;
            return n;
        };
        // x first suits floors and walls along x, y first walls along y, z first pillars and tree trunks.
        static const std::array<std::array<int, 3>, 3> orders{{{{0, 1, 2}}, {{1, 0, 2}}, {{2, 0, 1}}}};

        std::vector<Box> boxes;
        for (int z = 0; z < grid.nz; ++z)
            for (int y = 0; y < grid.ny; ++y)
                for (int x = 0; x < grid.nx; ++x)
                {
                    const std::size_t i = grid.index(x, y, z);
                    if (!grid.occupied[i] || covered[i])
                        continue;
                    VoxelBox best{};
                    std::size_t bestNew = 0;
                    for (const auto &order : orders)
                    {
                        const VoxelBox b = grower.grow({{x, y, z}}, order);
                        const std::size_t n = newVoxels(b);
                        if (n > bestNew)
                        {
                            best = b;
                            bestNew = n;
                        }
                    }
                    for (int k = best.lo[2]; k < best.hi[2]; ++k)
                        for (int j = best.lo[1]; j < best.hi[1]; ++j)
                            for (int l = best.lo[0]; l < best.hi[0]; ++l)
                                covered[grid.index(l, j, k)] = 1;
                    Box box;
                    box.min = grid.origin + grid.resolution * Eigen::Vector3d(best.lo[0], best.lo[1], best.lo[2]);
                    box.max = grid.origin + grid.resolution * Eigen::Vector3d(best.hi[0], best.hi[1], best.hi[2]);
                    boxes.push_back(box);
                }
        return boxes;
    }
}  // namespace bgonav
