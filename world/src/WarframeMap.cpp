// Moving AI's 3D voxel maps (.3dmap; Brewer & Sturtevant, "Benchmarks for Pathfinding in 3D Voxel Space").

#include <cmath>
#include <sstream>
#include <string>

#include "bgonav/world/TextFile.h"
#include "bgonav/world/VoxelGrid.h"

namespace bgonav
{
    namespace
    {
        /** \brief Reads exactly `count` integers from the line, nothing after them. */
        bool readIntegers(const std::string &line, int count, long *out)
        {
            std::istringstream in(line);
            for (int i = 0; i < count; ++i)
                if (!(in >> out[i]))
                    return false;
            std::string extra;
            return !(in >> extra);
        }
    }  // namespace

    VoxelGrid loadWarframeMap(const std::string &mapFile, double cellSize, const InputLimits &limits)
    {
        detail::requireCellSize(mapFile, "cell_size", cellSize);
        std::istringstream text(detail::readWholeFile(mapFile, limits.maxFileBytes));
        std::string line;
        std::size_t lineNumber = 0;
        auto nextLine = [&]() {
            if (!std::getline(text, line))
                return false;
            ++lineNumber;
            if (!line.empty() && line.back() == '\r')
                line.pop_back();
            return true;
        };

        if (!nextLine())
            throw InputError(mapFile, "voxel", "not a Moving AI 3D map: the header 'voxel X Y Z' is missing");
        std::istringstream header(line);
        std::string word;
        long size[3] = {0, 0, 0};
        if (!(header >> word) || word != "voxel" || !readIntegers(line.substr(line.find("voxel") + 5), 3, size))
            throw InputError(mapFile, "voxel", "expected the header line 'voxel X Y Z', found '" + line + "'");
        if (size[0] <= 0 || size[1] <= 0 || size[2] <= 0 || size[0] > 100000 || size[1] > 100000 ||
            size[2] > 100000)
            throw InputError(mapFile, "voxel", "expected three positive sizes of at most 100000 each, found '" +
                                                   line + "'");
        // One byte per voxel: the product is checked before the grid is allocated.
        requireWithinLimit(mapFile, "voxel", "X x Y x Z = " + std::to_string(size[0]) + " x " +
                                                 std::to_string(size[1]) + " x " + std::to_string(size[2]) + " voxels",
                           double(size[0]) * double(size[1]) * double(size[2]), limits.maxCells, "max_cells");
        for (int a = 0; a < 3; ++a)
            detail::requireExtent(mapFile, "cell_size", "voxels x cell_size", double(size[a]) * cellSize);

        VoxelGrid grid;
        grid.nx = int(size[0]);
        grid.ny = int(size[1]);
        grid.nz = int(size[2]);
        grid.resolution = cellSize;
        grid.occupied.assign(std::size_t(grid.nx) * std::size_t(grid.ny) * std::size_t(grid.nz), 0);
        while (nextLine())
        {
            if (line.find_first_not_of(" \t") == std::string::npos)
                continue;
            long v[3];
            const std::string field = "line " + std::to_string(lineNumber);
            if (!readIntegers(line, 3, v))
                throw InputError(mapFile, field, "expected a blocked voxel 'x y z' (three integers), found '" + line +
                                                     "'");
            if (v[0] < 0 || v[1] < 0 || v[2] < 0 || v[0] >= grid.nx || v[1] >= grid.ny || v[2] >= grid.nz)
                throw InputError(mapFile, field, "voxel (" + std::to_string(v[0]) + ", " + std::to_string(v[1]) +
                                                     ", " + std::to_string(v[2]) + ") lies outside the header's " +
                                                     std::to_string(grid.nx) + " x " + std::to_string(grid.ny) +
                                                     " x " + std::to_string(grid.nz) + " voxels");
            grid.occupied[grid.index(int(v[0]), int(v[1]), int(v[2]))] = 1;
        }
        return grid;
    }
}  // namespace bgonav
