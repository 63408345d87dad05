#include "bgonav/world/ProblemFiles.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "bgonav/world/TextFile.h"

namespace bgonav
{
    namespace
    {
        /** \brief The whitespace-separated fields of one line (tabs in Moving AI's files, CRLF tolerated). */
        std::vector<std::string> fieldsOf(const std::string &line)
        {
            std::istringstream in(line);
            std::vector<std::string> fields;
            for (std::string f; in >> f;)
                fields.push_back(f);
            return fields;
        }

        std::string lineField(int line, const char *name) { return "line " + std::to_string(line) + ", " + name; }

        /** \brief A decimal integer in [lo, hi] written as the whole field. */
        int integerField(const std::string &file, int line, const char *name, const std::string &text, long lo,
                         long hi)
        {
            errno = 0;
            char *end = nullptr;
            const long value = std::strtol(text.c_str(), &end, 10);
            if (end == text.c_str() || *end != '\0' || errno == ERANGE || value < lo || value > hi)
                throw InputError(file, lineField(line, name),
                                 "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                     "], found '" + text + "'");
            return int(value);
        }

        /** \brief A finite number >= 0 written as the whole field. */
        double lengthField(const std::string &file, int line, const char *name, const std::string &text)
        {
            char *end = nullptr;
            const double value = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || !std::isfinite(value) || value < 0.0)
                throw InputError(file, lineField(line, name),
                                 "expected a finite number >= 0, found '" + text + "'");
            return value;
        }

        bool isBlank(const std::string &line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

        /** \brief Checks a "version V" line: only version 1 (written "1" or "1.0") is known. */
        void requireVersionOne(const std::string &file, const std::string &line)
        {
            const std::vector<std::string> f = fieldsOf(line);
            if (f.size() != 2 || f[0] != "version" || (f[1] != "1" && f[1] != "1.0"))
                throw InputError(file, "version", "expected the first line 'version 1', found '" + line + "'");
        }

        /** \brief Lines of text with their 1-based numbers, CR stripped. */
        std::vector<std::pair<int, std::string>> numberedLines(const std::string &text)
        {
            std::vector<std::pair<int, std::string>> lines;
            std::istringstream in(text);
            int number = 0;
            for (std::string line; std::getline(in, line);)
            {
                if (!line.empty() && line.back() == '\r')
                    line.pop_back();
                lines.emplace_back(++number, line);
            }
            return lines;
        }

        constexpr long kMaxMapSide = 100000;  // loadMovingAiMap's largest height or width
    }  // namespace

    std::vector<GridProblem> parseMovingAiProblems(const std::string &text, const std::string &file)
    {
        const auto lines = numberedLines(text);
        std::vector<GridProblem> problems;
        bool first = true;
        for (const auto &[number, line] : lines)
        {
            if (isBlank(line))
                continue;
            if (first && line.rfind("version", 0) == 0)
            {
                requireVersionOne(file, line);
                first = false;
                continue;
            }
            first = false;
            const std::vector<std::string> f = fieldsOf(line);
            if (f.size() != 9)
                throw InputError(file, lineField(number, "fields"),
                                 "expected 9 fields (bucket map map_width map_height start_x start_y goal_x goal_y "
                                 "optimal_length), found " +
                                     std::to_string(f.size()));
            GridProblem p;
            p.line = number;
            p.bucket = integerField(file, number, "bucket", f[0], 0, kMaxMapSide * kMaxMapSide / 1000);
            p.map = f[1];
            p.mapWidth = integerField(file, number, "map_width", f[2], 1, kMaxMapSide);
            p.mapHeight = integerField(file, number, "map_height", f[3], 1, kMaxMapSide);
            p.start = {integerField(file, number, "start_x", f[4], 0, p.mapWidth),
                       integerField(file, number, "start_y", f[5], 0, p.mapHeight)};
            p.goal = {integerField(file, number, "goal_x", f[6], 0, p.mapWidth),
                      integerField(file, number, "goal_y", f[7], 0, p.mapHeight)};
            p.optimalLength = lengthField(file, number, "optimal_length", f[8]);
            problems.push_back(p);
        }
        return problems;
    }

    std::vector<GridProblem> loadMovingAiProblems(const std::string &scenFile, const InputLimits &limits)
    {
        return parseMovingAiProblems(detail::readWholeFile(scenFile, limits.maxFileBytes), scenFile);
    }

    void requireProblemsOnGrid(const std::vector<GridProblem> &problems, const OccupancyGrid &grid,
                               const std::string &scenFile, GridPoints points)
    {
        for (const GridProblem &p : problems)
        {
            if (p.mapWidth != grid.width || p.mapHeight != grid.height)
                throw InputError(scenFile, lineField(p.line, "map_width"),
                                 "the problem is for a " + std::to_string(p.mapWidth) + " x " +
                                     std::to_string(p.mapHeight) + " map, the map is " + std::to_string(grid.width) +
                                     " x " + std::to_string(grid.height));
            if (points == GridPoints::CellCorners)
                continue;  // parseMovingAiProblems bounded the corners by the map size already
            const std::pair<const Eigen::Vector2i *, const char *> ends[] = {{&p.start, "start"}, {&p.goal, "goal"}};
            for (const auto &[cell, name] : ends)
            {
                if (cell->x() >= grid.width || cell->y() >= grid.height)
                    throw InputError(scenFile, lineField(p.line, name),
                                     "cell (" + std::to_string(cell->x()) + ", " + std::to_string(cell->y()) +
                                         ") is outside the map");
                if (grid.isOccupied(cell->x(), grid.height - 1 - cell->y()))
                    throw InputError(scenFile, lineField(p.line, name),
                                     "cell (" + std::to_string(cell->x()) + ", " + std::to_string(cell->y()) +
                                         ") is blocked in the map");
            }
        }
    }

    std::vector<VoxelProblem> parseWarframeProblems(const std::string &text, const std::string &file)
    {
        const auto lines = numberedLines(text);
        std::size_t next = 0;
        auto skipBlank = [&] {
            while (next < lines.size() && isBlank(lines[next].second))
                ++next;
        };
        skipBlank();
        if (next == lines.size())
            throw InputError(file, "version", "empty file: expected 'version 1', the map's name and the problems");
        requireVersionOne(file, lines[next++].second);
        skipBlank();
        if (next == lines.size() || fieldsOf(lines[next].second).size() != 1)
            throw InputError(file, "map", "expected the map's file name on the line after 'version 1'");
        ++next;
        std::vector<VoxelProblem> problems;
        static const char *const kNames[] = {"start_x", "start_y", "start_z", "goal_x", "goal_y", "goal_z"};
        for (; next < lines.size(); ++next)
        {
            const auto &[number, line] = lines[next];
            if (isBlank(line))
                continue;
            const std::vector<std::string> f = fieldsOf(line);
            if (f.size() != 8)
                throw InputError(file, lineField(number, "fields"),
                                 "expected 8 fields (start_x start_y start_z goal_x goal_y goal_z optimal_length "
                                 "heuristic_ratio), found " +
                                     std::to_string(f.size()));
            VoxelProblem p;
            p.line = number;
            for (int i = 0; i < 6; ++i)
                (i < 3 ? p.start : p.goal)[i % 3] = integerField(file, number, kNames[i], f[i], 0, kMaxMapSide);
            p.optimalLength = lengthField(file, number, "optimal_length", f[6]);
            p.heuristicRatio = lengthField(file, number, "heuristic_ratio", f[7]);
            problems.push_back(p);
        }
        return problems;
    }

    std::vector<VoxelProblem> loadWarframeProblems(const std::string &scenFile, const InputLimits &limits)
    {
        return parseWarframeProblems(detail::readWholeFile(scenFile, limits.maxFileBytes), scenFile);
    }

    void requireProblemsInVoxels(const std::vector<VoxelProblem> &problems, const VoxelGrid &grid,
                                 const std::string &scenFile)
    {
        for (const VoxelProblem &p : problems)
        {
            const std::pair<const Eigen::Vector3i *, const char *> ends[] = {{&p.start, "start"}, {&p.goal, "goal"}};
            for (const auto &[v, name] : ends)
            {
                const std::string where = "voxel (" + std::to_string(v->x()) + ", " + std::to_string(v->y()) + ", " +
                                          std::to_string(v->z()) + ")";
                if (v->x() >= grid.nx || v->y() >= grid.ny || v->z() >= grid.nz)
                    throw InputError(scenFile, lineField(p.line, name),
                                     where + " is outside the " + std::to_string(grid.nx) + " x " +
                                         std::to_string(grid.ny) + " x " + std::to_string(grid.nz) + " map");
                if (grid.isOccupied(v->x(), v->y(), v->z()))
                    throw InputError(scenFile, lineField(p.line, name), where + " is blocked in the map");
            }
        }
    }
}  // namespace bgonav
