#pragma once

// The public 3D problem files (data/3d), read once for every benchmark that uses them: Moving AI's
// .3dscen (start voxel, goal voxel, 26-connected optimum) and ETH forest_gen's start_and_end.csv.

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "bgonav/world/ProblemFiles.h"
#include "bgonav/world/VoxelGrid.h"

namespace bgonav::benchmark
{
    struct VoxelQuery
    {
        Eigen::Vector3d start, goal;  ///< metres
        double reference{0.0};        ///< metres: the published optimum; 0 = none (a benchmark may set its own)
    };

    /** \brief Every problem of a .3dscen file in file order: voxel centres of `grid`, and as the reference the
        26-connected optimum times the voxel size. */
    inline std::vector<VoxelQuery> readWarframeScenarios(const std::string &file, const VoxelGrid &grid)
    {
        const std::vector<VoxelProblem> problems = loadWarframeProblems(file);
        requireProblemsInVoxels(problems, grid, file);
        std::vector<VoxelQuery> out;
        for (const VoxelProblem &p : problems)
            out.push_back({grid.voxelCenter(p.start.x(), p.start.y(), p.start.z()),
                           grid.voxelCenter(p.goal.x(), p.goal.y(), p.goal.z()), p.optimalLength * grid.resolution});
        return out;
    }

    /** \brief The trials of one map of forest_gen's start_and_end.csv (`#trial,map_id,start_x,...`), in file order. */
    inline std::vector<VoxelQuery> readForestTrials(const std::string &file, int mapId)
    {
        std::ifstream in(file);
        std::string line;
        std::getline(in, line);  // header
        std::vector<VoxelQuery> out;
        while (std::getline(in, line))
        {
            std::replace(line.begin(), line.end(), ',', ' ');
            std::istringstream ls(line);
            int trial = 0, map = -1;
            VoxelQuery q;
            if (ls >> trial >> map >> q.start.x() >> q.start.y() >> q.start.z() >> q.goal.x() >> q.goal.y() >>
                    q.goal.z() &&
                map == mapId)
                out.push_back(q);
        }
        return out;
    }

    /** \brief The voxel of `grid` that holds p (p a voxel centre), for labels. */
    inline Eigen::Vector3i voxelOf(const VoxelGrid &grid, const Eigen::Vector3d &p)
    {
        return ((p - grid.origin) / grid.resolution).array().floor().cast<int>();
    }
}  // namespace bgonav::benchmark
