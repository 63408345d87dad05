// OctoMap binary trees (.bt) read with liboctomap, voxelised at the tree's finest resolution.

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

#include <unistd.h>

#include <octomap/OcTree.h>

#include "OctoMapStream.h"
#include "bgonav/world/TextFile.h"
#include "bgonav/world/VoxelGrid.h"

namespace bgonav
{
    namespace
    {
        const char *const kBinaryHeader = "# Octomap OcTree binary file";

        /** \brief Sends the process's standard error (file descriptor 2) into a temporary file for its lifetime,
            also when the reader throws; text() returns what was written. liboctomap reports both through std::cerr
            and through fprintf(stderr, ...) ("Tree size mismatch" on a truncated file), so redirecting the C++
            stream alone would let the C one through. If the redirection cannot be set up, nothing is captured and
            standard error is left as it is. Only used once our own reader has accepted the node stream, so that a
            sanitizer's or a crash's report, which also goes to standard error, is never swallowed. */
        class StderrCapture
        {
        public:
            StderrCapture()
            {
                std::cerr.flush();
                std::fflush(stderr);
                file_ = std::tmpfile();
                saved_ = file_ ? ::dup(STDERR_FILENO) : -1;
                if (saved_ < 0 || ::dup2(::fileno(file_), STDERR_FILENO) < 0)
                    restore();
            }
            ~StderrCapture() { restore(); }
            StderrCapture(const StderrCapture &) = delete;
            StderrCapture &operator=(const StderrCapture &) = delete;

            /** \brief Ends the capture and returns the text written to standard error during it. */
            std::string text()
            {
                restore();
                return captured_;
            }

        private:
            void restore()
            {
                if (saved_ >= 0)
                {
                    std::cerr.flush();
                    std::fflush(stderr);
                    ::dup2(saved_, STDERR_FILENO);
                    ::close(saved_);
                    saved_ = -1;
                    std::rewind(file_);
                    char buffer[4096];
                    std::size_t n = 0;
                    while ((n = std::fread(buffer, 1, sizeof buffer, file_)) > 0)
                        captured_.append(buffer, n);
                }
                if (file_)
                    std::fclose(file_);
                file_ = nullptr;
            }

            std::FILE *file_{nullptr};
            int saved_{-1};
            std::string captured_;
        };
    }  // namespace

    VoxelGrid loadOctoMap(const std::string &mapFile, const InputLimits &limits)
    {
        const std::string bytes = detail::readWholeFile(mapFile, limits.maxFileBytes);
        // liboctomap only logs a wrong header and keeps going; check it first so the error names the file.
        std::string first = bytes.substr(0, bytes.find('\n'));
        if (!first.empty() && first.back() == '\r')
            first.pop_back();
        if (first.rfind(kBinaryHeader, 0) != 0)
            throw InputError(mapFile, "header",
                             "not an OctoMap binary tree (.bt): expected the first line '" + std::string(kBinaryHeader) +
                                 "', found '" + first.substr(0, 60) + "'");
        const detail::OctoMapHeader header = detail::readOctoMapHeader(mapFile, bytes, limits);
        detail::checkOctoMapNodes(mapFile, bytes, header);
        std::istringstream in(bytes);
        octomap::OcTree tree(0.1);
        // liboctomap reports on standard error (even "Reading binary octree type OcTree" on success): keep it
        // for the error message instead of printing it between the tool's own lines.
        StderrCapture capture;
        const bool read = tree.readBinary(in);
        const std::string said = capture.text();
        if (!read)
        {
            // Keep liboctomap's own complaints (its progress lines say nothing about the failure).
            std::istringstream lines(said);
            std::string line, detail;
            while (std::getline(lines, line))
                if (line.rfind("ERROR", 0) == 0 || line.rfind("WARNING", 0) == 0)
                    detail += (detail.empty() ? ": " : "; ") + line;
            throw InputError(mapFile, "data",
                             "the OctoMap binary tree could not be read (truncated or corrupt)" + detail.substr(0, 300));
        }
        if (tree.getNumLeafNodes() == 0)
            throw InputError(mapFile, "data", "the OctoMap tree holds no leaf (no known space)");

        // Every leaf, free or occupied, is known space: the grid spans all of them, in keys of the finest level.
        const unsigned depth = tree.getTreeDepth();
        std::array<long, 3> lo{std::numeric_limits<long>::max(), std::numeric_limits<long>::max(),
                               std::numeric_limits<long>::max()};
        std::array<long, 3> hi{std::numeric_limits<long>::min(), std::numeric_limits<long>::min(),
                               std::numeric_limits<long>::min()};
        for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
        {
            const octomap::OcTreeKey corner = it.getIndexKey();
            const long span = 1L << (depth - it.getDepth());
            for (int a = 0; a < 3; ++a)
            {
                lo[a] = std::min(lo[a], long(corner[a]));
                hi[a] = std::max(hi[a], long(corner[a]) + span);
            }
        }
        VoxelGrid grid;
        grid.nx = int(hi[0] - lo[0]);
        grid.ny = int(hi[1] - lo[1]);
        grid.nz = int(hi[2] - lo[2]);
        requireWithinLimit(mapFile, "data", "the known space's " + std::to_string(grid.nx) + " x " +
                                                std::to_string(grid.ny) + " x " + std::to_string(grid.nz) + " voxels",
                           double(grid.nx) * double(grid.ny) * double(grid.nz), limits.maxCells, "max_cells");
        grid.resolution = tree.getResolution();
        grid.origin = Eigen::Vector3d(tree.keyToCoord(octomap::key_type(lo[0])),
                                      tree.keyToCoord(octomap::key_type(lo[1])),
                                      tree.keyToCoord(octomap::key_type(lo[2]))) -
                      Eigen::Vector3d::Constant(0.5 * grid.resolution);
        grid.occupied.assign(std::size_t(grid.nx) * std::size_t(grid.ny) * std::size_t(grid.nz), 0);
        for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
        {
            if (!tree.isNodeOccupied(*it))
                continue;
            const octomap::OcTreeKey corner = it.getIndexKey();
            const int span = 1 << (depth - it.getDepth());
            const int x0 = int(corner[0] - lo[0]), y0 = int(corner[1] - lo[1]), z0 = int(corner[2] - lo[2]);
            for (int z = z0; z < z0 + span; ++z)
                for (int y = y0; y < y0 + span; ++y)
                    for (int x = x0; x < x0 + span; ++x)
                        grid.occupied[grid.index(x, y, z)] = 1;
        }
        return grid;
    }
}  // namespace bgonav
