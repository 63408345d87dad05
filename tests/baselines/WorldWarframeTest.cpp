// GridAStar / GridDijkstra in 3D on Moving AI's voxel benchmark (Complex.3dmap, loaded by loadWarframeMap and
// merged by mergeOccupiedVoxels into an FCL World), validated by the project's own exact validity checker and
// motion validator (useWorld). The .3dscen optima are 26-connected lengths (moves of 1, sqrt 2, sqrt 3 voxels)
// without corner cutting; the lattice at one voxel, with a 1 mm radius for which touching a blocked voxel is a
// collision, must reproduce them to the printed precision.

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include "bgonav/ompl_plugins/GridAStar.h"
#include "bgonav/ompl_plugins/GridDijkstra.h"
#include "bgonav/ompl_plugins/WorldValidity.h"
#include "bgonav/world/VoxelGrid.h"
#include "bgonav/world/World.h"
#include "TestWorlds.h"

namespace ob = ompl::base;

namespace
{
    struct VoxelProblem
    {
        int start[3], goal[3];
        double optimal;
    };

    /** The first `count` problems of a .3dscen file, in file order. */
    std::vector<VoxelProblem> firstProblems(const std::string &file, std::size_t count)
    {
        std::ifstream in(file);
        std::string line;
        std::getline(in, line);  // version 1
        std::getline(in, line);  // map name
        std::vector<VoxelProblem> out;
        while (out.size() < count && std::getline(in, line))
        {
            std::istringstream ls(line);
            VoxelProblem p{};
            double ratio = 0;
            if (ls >> p.start[0] >> p.start[1] >> p.start[2] >> p.goal[0] >> p.goal[1] >> p.goal[2] >> p.optimal >> ratio)
                out.push_back(p);
        }
        return out;
    }
}  // namespace

TEST(GridSearchOnVoxelWorld, AStarReproducesTheWarframeOptima)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::string dir = std::string(BGONAV_DATA_DIR) + "/3d/movingai_warframe/";
    const bgonav::VoxelGrid grid = bgonav::loadWarframeMap(dir + "Complex.3dmap", 1.0);
    auto world = std::make_shared<const bgonav::World>(3, grid.bounds(), bgonav::mergeOccupiedVoxels(grid));
    auto si = testworlds::makeSpace(3, {0, 0, 0}, {double(grid.nx), double(grid.ny), double(grid.nz)});
    bgonav::useWorld(si, world, 1e-3);
    si->setup();

    const std::vector<VoxelProblem> problems = firstProblems(dir + "Complex.3dmap.3dscen", 10);
    ASSERT_EQ(problems.size(), 10u);
    int dijkstraRuns = 0;
    for (const VoxelProblem &p : problems)
    {
        SCOPED_TRACE("optimum " + std::to_string(p.optimal));
        const Eigen::Vector3d a = grid.voxelCenter(p.start[0], p.start[1], p.start[2]);
        const Eigen::Vector3d b = grid.voxelCenter(p.goal[0], p.goal[1], p.goal[2]);
        // The file prints 8 decimals.
        const double tol = std::max(1e-9 * p.optimal, 5e-9);
        const bool alsoDijkstra = p.optimal < 60.0;  // Dijkstra's ball grows as the cube of the length
        std::uint64_t expanded[2] = {0, 0};
        for (int k = 0; k < (alsoDijkstra ? 2 : 1); ++k)
        {
            const testworlds::Vec from{a.x(), a.y(), a.z()}, to{b.x(), b.y(), b.z()};
            const testworlds::LatticeResult r = k == 0
                                                    ? testworlds::runLattice<bgonav::GridAStar>(si, from, to, 1.0, 60.0)
                                                    : testworlds::runLattice<bgonav::GridDijkstra>(si, from, to, 1.0, 60.0);
            ASSERT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION);
            EXPECT_NEAR(r.length, p.optimal, tol);
            EXPECT_TRUE(r.path->check());
            expanded[k] = r.expanded;
        }
        if (alsoDijkstra)
        {
            ++dijkstraRuns;
            EXPECT_GE(expanded[1], expanded[0]);
        }
    }
    EXPECT_GE(dijkstraRuns, 2);
}
