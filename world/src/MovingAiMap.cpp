#include <cmath>
#include <string>
#include <vector>

#include "bgonav/world/TextFile.h"
#include "bgonav/world/OccupancyGrid.h"

namespace bgonav
{
    namespace
    {
        std::vector<std::string> splitLines(const std::string &text)
        {
            std::vector<std::string> lines;
            std::size_t start = 0;
            while (start <= text.size())
            {
                std::size_t end = text.find('\n', start);
                if (end == std::string::npos)
                    end = text.size();
                std::string line = text.substr(start, end - start);
                // Street maps end their lines with CRLF.
                if (!line.empty() && line.back() == '\r')
                    line.pop_back();
                lines.push_back(std::move(line));
                if (end == text.size())
                    break;
                start = end + 1;
            }
            return lines;
        }

        /** \brief "key value" header line of a .map file. */
        std::string headerValue(const std::string &file, const std::string &line, const std::string &key)
        {
            std::istringstream in(line);
            std::string word, value, extra;
            if (!(in >> word) || word != key || !(in >> value) || (in >> extra))
                throw InputError(file, key, "expected a header line '" + key + " <value>', found '" + line + "'");
            return value;
        }

        int headerSize(const std::string &file, const std::string &line, const std::string &key)
        {
            const std::string value = headerValue(file, line, key);
            std::size_t used = 0;
            long n = 0;
            try
            {
                n = std::stol(value, &used);
            }
            catch (const std::exception &)
            {
                used = 0;
            }
            if (used != value.size() || n <= 0 || n > 100000)
                throw InputError(file, key, "expected a positive integer, found '" + value + "'");
            return int(n);
        }

        /** \brief Moving AI's terrain: . G S passable; @ O out of bounds; T trees; W water (not passable from
            land). Anything else is no Moving AI map and must not silently become an obstacle. */
        bool isPassable(char c) { return c == '.' || c == 'G' || c == 'S'; }
        bool isTerrain(char c) { return isPassable(c) || c == '@' || c == 'O' || c == 'T' || c == 'W'; }
    }  // namespace

    OccupancyGrid loadMovingAiMap(const std::string &mapFile, double cellSize, const InputLimits &limits)
    {
        detail::requireCellSize(mapFile, "cell_size", cellSize);
        const std::vector<std::string> lines = splitLines(detail::readWholeFile(mapFile, limits.maxFileBytes));
        if (lines.size() < 4)
            throw InputError(mapFile, "type", "not a Moving AI map: the header (type, height, width, map) is missing");
        headerValue(mapFile, lines[0], "type");
        const int height = headerSize(mapFile, lines[1], "height");
        const int width = headerSize(mapFile, lines[2], "width");
        if (lines[3] != "map")
            throw InputError(mapFile, "map", "expected the line 'map' after the header, found '" + lines[3] + "'");
        // Sizes first, rows second, memory last: a header may promise what the file does not hold.
        requireWithinLimit(mapFile, "height", "height x width = " + std::to_string(height) + " x " +
                                                  std::to_string(width) + " cells",
                           double(height) * double(width), limits.maxCells, "max_cells");
        detail::requireExtent(mapFile, "cell_size", "width x cell_size", double(width) * cellSize);
        detail::requireExtent(mapFile, "cell_size", "height x cell_size", double(height) * cellSize);
        const std::size_t rowsPresent = lines.size() - 4 - (lines.back().empty() ? 1 : 0);
        if (rowsPresent < std::size_t(height))
            throw InputError(mapFile, "map", "expected " + std::to_string(height) + " rows, found " +
                                                 std::to_string(rowsPresent));

        OccupancyGrid grid;
        grid.width = width;
        grid.height = height;
        grid.resolution = cellSize;
        grid.origin = Eigen::Vector2d::Zero();
        grid.occupied.assign(std::size_t(width) * height, 0);
        for (int y = 0; y < height; ++y)
        {
            const std::size_t lineIndex = 4 + std::size_t(y);
            if (lineIndex >= lines.size() || (lines[lineIndex].empty() && lineIndex + 1 >= lines.size()))
                throw InputError(mapFile, "map", "expected " + std::to_string(height) + " rows, found " +
                                                     std::to_string(y));
            const std::string &row = lines[lineIndex];
            if (int(row.size()) != width)
                throw InputError(mapFile, "map", "row " + std::to_string(y) + " has " + std::to_string(row.size()) +
                                                     " cells, expected width " + std::to_string(width));
            const int gridRow = height - 1 - y;
            for (int x = 0; x < width; ++x)
            {
                if (!isTerrain(row[x]))
                    throw InputError(mapFile, "map", "row " + std::to_string(y) + " column " + std::to_string(x) +
                                                         ": unknown terrain '" + std::string(1, row[x]) +
                                                         "' (expected . G S passable, @ O T W blocked)");
                grid.occupied[std::size_t(gridRow) * width + x] = isPassable(row[x]) ? 0 : 1;
            }
        }
        for (std::size_t i = 4 + std::size_t(height); i < lines.size(); ++i)
        {
            if (!lines[i].empty())
                throw InputError(mapFile, "map", "more rows than the header's height " + std::to_string(height));
        }
        return grid;
    }
}  // namespace bgonav
