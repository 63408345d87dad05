#include "bgonav/world/OccupancyGrid.h"

#include <cmath>
#include <stdexcept>

namespace bgonav
{
    Bounds OccupancyGrid::bounds() const
    {
        Bounds b;
        b.min = Eigen::Vector3d(origin.x(), origin.y(), 0.0);
        b.max = Eigen::Vector3d(origin.x() + width * resolution, origin.y() + height * resolution, 0.0);
        return b;
    }

    Eigen::Vector2d movingAiCellCenter(const OccupancyGrid &grid, int x, int y)
    {
        return grid.cellCenter(x, grid.height - 1 - y);
    }

    Eigen::Vector2i movingAiCellAt(const OccupancyGrid &grid, const Eigen::Vector2d &p)
    {
        const Eigen::Vector2d local = (p - grid.origin) / grid.resolution;
        const double col = std::floor(local.x()), row = std::floor(local.y());
        if (!(col >= 0 && row >= 0 && col < grid.width && row < grid.height))
            return {-1, -1};
        return {int(col), grid.height - 1 - int(row)};
    }

    namespace
    {
        struct CellRect
        {
            int col0, row0, col1, row1;  // [col0, col1) x [row0, row1)
        };

        /** \brief The maximal rectangle of occupied cells with lower-left cell (col, row), grown first
            along rows (wide) or first along columns (tall). */
        CellRect growRectangle(const OccupancyGrid &grid, int col, int row, bool wideFirst)
        {
            CellRect r{col, row, col + 1, row + 1};
            if (wideFirst)
            {
                while (r.col1 < grid.width && grid.isOccupied(r.col1, row))
                    ++r.col1;
                for (bool full = true; full && r.row1 < grid.height;)
                {
                    for (int c = r.col0; c < r.col1 && full; ++c)
                        full = grid.isOccupied(c, r.row1);
                    if (full)
                        ++r.row1;
                }
            }
            else
            {
                while (r.row1 < grid.height && grid.isOccupied(col, r.row1))
                    ++r.row1;
                for (bool full = true; full && r.col1 < grid.width;)
                {
                    for (int k = r.row0; k < r.row1 && full; ++k)
                        full = grid.isOccupied(r.col1, k);
                    if (full)
                        ++r.col1;
                }
            }
            return r;
        }
    }  // namespace

    std::vector<Box> mergeOccupiedCells(const OccupancyGrid &grid)
    {
        // Greedy cover by maximal rectangles: from each occupied cell not yet covered (row-major from the
        // bottom-left), take the wide-first or the tall-first maximal rectangle, whichever covers more
        // new cells. Rectangles may overlap (that is what lets a wall crossing another one stay a single
        // box), and they never reach outside the occupied set, so their union is exactly that set.
        const int w = grid.width, h = grid.height;
        if (grid.occupied.size() != std::size_t(w) * std::size_t(h))
            throw std::invalid_argument("mergeOccupiedCells: grid.occupied must hold width*height cells");
        std::vector<std::uint8_t> covered(std::size_t(w) * h, 0);
        auto index = [w](int col, int row) { return std::size_t(row) * w + col; };
        auto newCells = [&](const CellRect &r) {
            std::size_t n = 0;
            for (int row = r.row0; row < r.row1; ++row)
                for (int col = r.col0; col < r.col1; ++col)
                    n += covered[index(col, row)] == 0;
            return n;
        };

        std::vector<Box> boxes;
        for (int row = 0; row < h; ++row)
        {
            for (int col = 0; col < w; ++col)
            {
                if (!grid.isOccupied(col, row) || covered[index(col, row)])
                    continue;
                const CellRect wide = growRectangle(grid, col, row, true);
                const CellRect tall = growRectangle(grid, col, row, false);
                const CellRect &r = newCells(wide) >= newCells(tall) ? wide : tall;
                for (int k = r.row0; k < r.row1; ++k)
                    for (int c = r.col0; c < r.col1; ++c)
                        covered[index(c, k)] = 1;

                Box b;
                b.min = Eigen::Vector3d(grid.origin.x() + r.col0 * grid.resolution,
                                        grid.origin.y() + r.row0 * grid.resolution, 0.0);
                b.max = Eigen::Vector3d(grid.origin.x() + r.col1 * grid.resolution,
                                        grid.origin.y() + r.row1 * grid.resolution, 0.0);
                boxes.push_back(b);
            }
        }
        return boxes;
    }
}  // namespace bgonav
