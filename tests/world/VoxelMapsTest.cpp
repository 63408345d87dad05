// The 3D map formats: Moving AI voxel maps (.3dmap) and OctoMap binary trees (.bt), their merge into boxes,
// and scenarios that name them. The files are the public benchmark maps in data/3d; the checks
// read them independently (the .3dmap lines by hand, the OctoMap through liboctomap's own queries).

#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "TestSupport.h"
#include "bgonav/world/Scenario.h"
#include "bgonav/world/VoxelGrid.h"
#include "bgonav/world/World.h"

using namespace bgonav;
using bgonav::test::dataFile;
using bgonav::test::TempDir;

namespace
{
    const std::string kComplex = "3d/movingai_warframe/Complex.3dmap";
    const std::string kForest = "3d/forest_gen/forest0.bt";

    /** \brief Every voxel is covered by some box exactly when it is occupied, and every box lies on voxel
        boundaries inside the grid (so the union of the boxes is the occupied set). */
    void expectExactCover(const VoxelGrid &grid, const std::vector<Box> &boxes)
    {
        std::vector<std::uint8_t> cover(grid.occupied.size(), 0);
        for (std::size_t i = 0; i < boxes.size(); ++i)
        {
            long lo[3], hi[3];
            const int size[3] = {grid.nx, grid.ny, grid.nz};
            for (int a = 0; a < 3; ++a)
            {
                const double l = (boxes[i].min[a] - grid.origin[a]) / grid.resolution;
                const double h = (boxes[i].max[a] - grid.origin[a]) / grid.resolution;
                ASSERT_NEAR(l, std::round(l), 1e-6) << "box " << i << " is not on voxel boundaries";
                ASSERT_NEAR(h, std::round(h), 1e-6) << "box " << i << " is not on voxel boundaries";
                lo[a] = std::lround(l);
                hi[a] = std::lround(h);
                ASSERT_GE(lo[a], 0);
                ASSERT_LE(hi[a], size[a]);
                ASSERT_LT(lo[a], hi[a]);
            }
            for (long z = lo[2]; z < hi[2]; ++z)
                for (long y = lo[1]; y < hi[1]; ++y)
                    for (long x = lo[0]; x < hi[0]; ++x)
                    {
                        const std::size_t k = grid.index(int(x), int(y), int(z));
                        ASSERT_TRUE(grid.occupied[k]) << "box " << i << " covers the free voxel " << x << " " << y
                                                      << " " << z;
                        cover[k] = 1;
                    }
        }
        for (std::size_t k = 0; k < cover.size(); ++k)
            ASSERT_EQ(cover[k], grid.occupied[k]) << "occupied voxel " << k << " is in no box";
    }
}  // namespace

TEST(WarframeMap, LoadsComplexAndMatchesTheFileVoxelByVoxel)
{
    const VoxelGrid g = loadWarframeMap(dataFile(kComplex), 1.0);
    EXPECT_EQ(g.nx, 246);
    EXPECT_EQ(g.ny, 154);
    EXPECT_EQ(g.nz, 205);
    std::ifstream in(dataFile(kComplex));
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, "voxel 246 154 205");
    std::vector<std::uint8_t> listed(g.occupied.size(), 0);
    int x, y, z;
    while (in >> x >> y >> z)
        listed[(std::size_t(z) * 154 + y) * 246 + x] = 1;
    EXPECT_EQ(listed, g.occupied);
    EXPECT_EQ(g.occupiedCount(), 46298u);
    const Bounds b = g.bounds();
    EXPECT_EQ(b.min, Eigen::Vector3d::Zero());
    EXPECT_EQ(b.max, Eigen::Vector3d(246, 154, 205));
    // cell_size scales the voxels and keeps the origin.
    const VoxelGrid half = loadWarframeMap(dataFile(kComplex), 0.5);
    EXPECT_EQ(half.occupied, g.occupied);
    EXPECT_EQ(half.voxelCenter(10, 20, 30), Eigen::Vector3d(5.25, 10.25, 15.25));
}

TEST(WarframeMap, MergingGivesFewBoxesAndAnExactUnion)
{
    const VoxelGrid g = loadWarframeMap(dataFile(kComplex), 1.0);
    const std::vector<Box> boxes = mergeOccupiedVoxels(g);
    expectExactCover(g, boxes);
    EXPECT_LT(boxes.size(), g.occupiedCount() / 5);
}

TEST(WarframeMap, BadFilesNameFileAndLine)
{
    TempDir dir;
    const std::string missing = dir.path() + "/nope.3dmap";
    EXPECT_INPUT_ERROR(loadWarframeMap(missing, 1.0), missing, "", "cannot open");
    const std::string empty = dir.write("a.3dmap", "");
    EXPECT_INPUT_ERROR(loadWarframeMap(empty, 1.0), empty, "voxel", "header 'voxel X Y Z' is missing");
    const std::string noHeader = dir.write("b.3dmap", "1 2 3\n");
    EXPECT_INPUT_ERROR(loadWarframeMap(noHeader, 1.0), noHeader, "voxel", "expected the header line");
    const std::string twoSizes = dir.write("c.3dmap", "voxel 4 4\n");
    EXPECT_INPUT_ERROR(loadWarframeMap(twoSizes, 1.0), twoSizes, "voxel", "expected the header line");
    const std::string zeroSize = dir.write("d.3dmap", "voxel 4 0 4\n");
    EXPECT_INPUT_ERROR(loadWarframeMap(zeroSize, 1.0), zeroSize, "voxel", "positive sizes");
    const std::string huge = dir.write("e.3dmap", "voxel 100000 100000 100000\n");
    EXPECT_INPUT_ERROR(loadWarframeMap(huge, 1.0), huge, "voxel", "= 1e+15, more than the limit of 1e+08");
    const std::string badLine = dir.write("f.3dmap", "voxel 4 4 4\n1 1 1\n\n2 x 2\n");
    EXPECT_INPUT_ERROR(loadWarframeMap(badLine, 1.0), badLine, "line 4", "(three integers), found '2 x 2'");
    const std::string outside = dir.write("g.3dmap", "voxel 4 4 4\r\n1 1 1\r\n1 4 1\r\n");
    EXPECT_INPUT_ERROR(loadWarframeMap(outside, 1.0), outside, "line 3", "(1, 4, 1) lies outside");
    const std::string negative = dir.write("h.3dmap", "voxel 4 4 4\n-1 0 0\n");
    EXPECT_INPUT_ERROR(loadWarframeMap(negative, 1.0), negative, "line 2", "lies outside");
    const std::string good = dir.write("i.3dmap", "voxel 3 2 2\r\n2 1 1\r\n0 0 0\r\n");
    EXPECT_INPUT_ERROR(loadWarframeMap(good, 0.0), good, "cell_size", "positive");
    const VoxelGrid g = loadWarframeMap(good, 2.0);
    EXPECT_EQ(g.occupiedCount(), 2u);
    EXPECT_TRUE(g.isOccupied(2, 1, 1));
    EXPECT_TRUE(g.isOccupied(0, 0, 0));
    EXPECT_FALSE(g.isOccupied(1, 1, 1));
    EXPECT_EQ(g.bounds().max, Eigen::Vector3d(6, 4, 4));
}

TEST(OctoMapFile, LoadsForestAndAgreesWithOctoMapsOwnQueries)
{
    const VoxelGrid g = loadOctoMap(dataFile(kForest));
    EXPECT_DOUBLE_EQ(g.resolution, 0.1);
    const Bounds b = g.bounds();
    for (int a = 0; a < 3; ++a)
    {
        EXPECT_NEAR(b.min[a], a == 2 ? 0.0 : -5.0, 1e-9) << a;
        EXPECT_NEAR(b.max[a], a == 2 ? 5.0 : 5.0, 1e-9) << a;
    }
    octomap::OcTree tree(0.1);
    ASSERT_TRUE(tree.readBinary(dataFile(kForest)));
    // Every voxel centre: occupied in the grid exactly when the tree's leaf there is occupied.
    std::size_t occupied = 0;
    for (int z = 0; z < g.nz; ++z)
        for (int y = 0; y < g.ny; ++y)
            for (int x = 0; x < g.nx; ++x)
            {
                const Eigen::Vector3d c = g.voxelCenter(x, y, z);
                const octomap::OcTreeNode *node = tree.search(c.x(), c.y(), c.z());
                const bool treeSays = node != nullptr && tree.isNodeOccupied(node);
                ASSERT_EQ(g.isOccupied(x, y, z), treeSays) << x << " " << y << " " << z;
                occupied += treeSays;
            }
    EXPECT_EQ(g.occupiedCount(), occupied);
    EXPECT_GT(occupied, 50000u);
    const std::vector<Box> boxes = mergeOccupiedVoxels(g);
    expectExactCover(g, boxes);
    EXPECT_LT(boxes.size(), occupied / 4);
}

TEST(OctoMapFile, BadFilesNameTheFile)
{
    TempDir dir;
    const std::string missing = dir.path() + "/nope.bt";
    EXPECT_INPUT_ERROR(loadOctoMap(missing), missing, "", "cannot open");
    const std::string text = dir.write("a.bt", "voxel 2 2 2\n");
    EXPECT_INPUT_ERROR(loadOctoMap(text), text, "header", "not an OctoMap binary tree");
    std::ifstream in(dataFile(kForest), std::ios::binary);
    std::ostringstream whole;
    whole << in.rdbuf();
    const std::string truncated = dir.write("b.bt", whole.str().substr(0, 3000));
    // Our own reader of the node stream finds the truncation before liboctomap sees it, and says nothing else.
    testing::internal::CaptureStderr();
    EXPECT_INPUT_ERROR(loadOctoMap(truncated), truncated, "data", "truncated");
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    testing::internal::CaptureStderr();
    EXPECT_GT(loadOctoMap(dataFile(kForest)).occupiedCount(), 0u);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(VoxelScenario, WarframeAndOctoMapScenariosAre3DWithTheMapsBoundsAndBoxes)
{
    TempDir dir;
    const std::string complex = dataFile(kComplex);
    const std::string file = dir.write("w.yaml", "map: {warframe: " + complex +
                                                     ", cell_size: 2}\nstart: [189, 179, 253]\ngoal: [321, 119, "
                                                     "189]\ninflation: 0\nuav: {radius: 0.001}\n");
    const Scenario s = loadScenario(file);
    EXPECT_EQ(s.dimension, 3);
    ASSERT_TRUE(s.voxels.has_value());
    EXPECT_FALSE(s.grid.has_value());
    EXPECT_DOUBLE_EQ(s.cellSize, 2.0);
    EXPECT_EQ(s.bounds.max, Eigen::Vector3d(492, 308, 410));
    EXPECT_EQ(s.boxes.size(), mergeOccupiedVoxels(*s.voxels).size());
    const World w = s.makeWorld();
    EXPECT_EQ(w.dimension(), 3);
    EXPECT_TRUE(w.isFree(s.start, 0.001));
    // A blocked voxel of the file is an obstacle of the world at its centre (file voxel 72 55 58, 2 m each).
    EXPECT_FALSE(w.isFree(Eigen::Vector3d(145, 111, 117), 0.001));

    const std::string forest = dir.write("f.yaml", "map: {octomap: " + dataFile(kForest) +
                                                       "}\nstart: [-1.72334, -4.168233, 1.0]\ngoal: [3.230813, "
                                                       "0.271203, 1.0]\nuav: {radius: 0.4}\n");
    const Scenario f = loadScenario(forest);
    EXPECT_EQ(f.dimension, 3);
    EXPECT_DOUBLE_EQ(f.cellSize, 0.1);
    EXPECT_DOUBLE_EQ(f.inflation, 0.1);  // one voxel, as for the 2D maps
    EXPECT_NEAR(f.bounds.min.x(), -5.0, 1e-9);
}

TEST(VoxelScenario, BadMapBlocksAreRefusedWithTheField)
{
    TempDir dir;
    const std::string complex = dataFile(kComplex);
    const std::string flatBounds = dir.write("a.yaml", "map: {warframe: " + complex +
                                                           "}\nbounds: [0, 0, 10, 10]\nstart: [1, 1, 1]\ngoal: [2, 2, 2]\n");
    EXPECT_INPUT_ERROR(loadScenario(flatBounds), flatBounds, "bounds", "6 numbers");
    const std::string two = dir.write("b.yaml", "map: {warframe: " + complex + ", octomap: " + dataFile(kForest) +
                                                    "}\nstart: [1, 1, 1]\ngoal: [2, 2, 2]\n");
    EXPECT_INPUT_ERROR(loadScenario(two), two, "map", "exactly one of");
    const std::string octoCell = dir.write("c.yaml", "map: {octomap: " + dataFile(kForest) +
                                                         ", cell_size: 1}\nstart: [1, 1, 1]\ngoal: [2, 2, 2]\n");
    EXPECT_INPUT_ERROR(loadScenario(octoCell), octoCell, "map.cell_size", "own resolution");
    const std::string typo = dir.write("d.yaml", "map: {warfame: " + complex + "}\nstart: [1, 1, 1]\ngoal: [2, 2, 2]\n");
    EXPECT_INPUT_ERROR(loadScenario(typo), typo, "map.warfame", "did you mean 'warframe'");
    // A 2D start in a 3D map is a clear error too.
    const std::string flatStart = dir.write("e.yaml", "map: {warframe: " + complex + "}\nstart: [1, 1]\ngoal: [2, 2, 2]\n");
    EXPECT_INPUT_ERROR(loadScenario(flatStart), flatStart, "start", "");
    // Inside a blocked voxel (file voxel 72 55 58).
    const std::string blocked = dir.write("f.yaml", "map: {warframe: " + complex +
                                                        "}\ninflation: 0\nstart: [72.5, 55.5, 58.5]\ngoal: [94.5, 89.5, 126.5]\n");
    EXPECT_INPUT_ERROR(loadScenario(blocked), blocked, "start", "inside the inflated obstacle");
}
