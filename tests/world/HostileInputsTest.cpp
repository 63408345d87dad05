// Hostile and huge inputs to the world's loaders (issue 22): every size is checked against its cost before
// anything is allocated, files that are not regular are refused, binary maps are checked before liboctomap sees
// them, and each error names the user's file and field. Every test runs in milliseconds and little memory: a
// check that came after the allocation would make it take gigabytes instead.

#include <sys/stat.h>

#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "TestSupport.h"
#include "bgonav/world/DistanceField2D.h"
#include "bgonav/world/OccupancyGrid.h"
#include "bgonav/world/Scenario.h"
#include "bgonav/world/VoxelGrid.h"

using bgonav::test::TempDir;

namespace
{
    /** A small valid OctoMap: a 4 x 4 x 1 slab of occupied voxels at 0.5 m, written by liboctomap itself. */
    std::string smallOctoMap()
    {
        octomap::OcTree tree(0.5);
        for (int x = 0; x < 4; ++x)
            for (int y = 0; y < 4; ++y)
                tree.updateNode(octomap::point3d(0.25f + 0.5f * x, 0.25f + 0.5f * y, 0.25f), true);
        std::ostringstream out;
        tree.writeBinary(out);
        return out.str();
    }

    std::string octoMapHeader(const std::string &size, const std::string &res)
    {
        return "# Octomap OcTree binary file\nid OcTree\nsize " + size + "\nres " + res + "\ndata\n";
    }
}  // namespace

TEST(HostileMaps, AMovingAiHeaderOfTenBillionCellsIsRefusedBeforeAllocating)
{
    TempDir dir;
    const std::string map = dir.write("huge.map", "type octile\nheight 100000\nwidth 100000\nmap\n");
    EXPECT_INPUT_ERROR(bgonav::loadMovingAiMap(map, 1.0), map, "height",
                       "100000 x 100000 cells = 1e+10, more than the limit of 1e+08 (raise it with 'limits: {max_cells");
    // Within the limit, a header promising rows the file does not hold fails on the count, not on memory.
    const std::string rowless = dir.write("rowless.map", "type octile\nheight 9000\nwidth 9000\nmap\n....\n");
    EXPECT_INPUT_ERROR(bgonav::loadMovingAiMap(rowless, 1.0), rowless, "map", "expected 9000 rows, found 1");
}

TEST(HostileMaps, DevicesFifosAndFoldersAreRefused)
{
    TempDir dir;
    EXPECT_INPUT_ERROR(bgonav::loadMovingAiMap("/dev/zero", 1.0), "/dev/zero", "", "is not a regular file");
    EXPECT_INPUT_ERROR(bgonav::loadScenario("/dev/zero"), "/dev/zero", "", "is not a regular file");
    EXPECT_INPUT_ERROR(bgonav::loadWarframeMap(dir.path(), 1.0), dir.path(), "", "is a directory");
    const std::string fifo = dir.path() + "/pipe.map";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_INPUT_ERROR(bgonav::loadOctoMap(fifo), fifo, "", "is not a regular file");
    const std::string scenario = dir.write("s.yaml", "map: {movingai: /dev/zero}\nstart: [1, 1]\ngoal: [2, 2]\n");
    EXPECT_INPUT_ERROR(bgonav::loadScenario(scenario), scenario, "map.movingai", "is not a regular file");
    const std::string piped = dir.write("p.yaml", "map: {movingai: pipe.map}\nstart: [1, 1]\ngoal: [2, 2]\n");
    EXPECT_INPUT_ERROR(bgonav::loadScenario(piped), piped, "map.movingai", "is not a regular file");
    std::remove(fifo.c_str());
}

TEST(HostileMaps, FilesLongerThanTheLimitAreRefused)
{
    TempDir dir;
    bgonav::InputLimits limits;
    limits.maxFileBytes = 100;
    const std::string map = dir.write("long.map", "type octile\nheight 1\nwidth 200\nmap\n" + std::string(200, '.') + "\n");
    EXPECT_INPUT_ERROR(bgonav::loadMovingAiMap(map, 1.0, limits), map, "", "max_file_bytes");
    EXPECT_EQ(bgonav::loadMovingAiMap(map, 1.0).width, 200);
}

TEST(HostileMaps, APgmHeaderLargerThanItsPixelsIsTruncatedBeforeAllocating)
{
    TempDir dir;
    dir.write("big.pgm", "P5\n8192 8192\n255\n" + std::string(16, '\0'));
    const std::string ros = dir.write("big.yaml", "image: big.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
    EXPECT_INPUT_ERROR(bgonav::loadRosMap(ros), dir.path() + "/big.pgm", "pixels",
                       "truncated: the header promises 67108864 pixels, the file holds 17 bytes");
    dir.write("huge.pgm", "P2\n100000 100000\n255\n0 0 0\n");
    const std::string huge = dir.write("huge.yaml", "image: huge.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
    EXPECT_INPUT_ERROR(bgonav::loadRosMap(huge), dir.path() + "/huge.pgm", "width", "= 1e+10, more than the limit");
}

TEST(HostileMaps, ResolutionsThatUnderflowOrOverflowNameTheField)
{
    TempDir dir;
    dir.write("m.pgm", "P2\n2 2\n255\n255 255 255 255\n");
    const std::string tiny = dir.write("tiny.yaml", "image: m.pgm\nresolution: 1e-320\norigin: [0, 0, 0]\n");
    EXPECT_INPUT_ERROR(bgonav::loadRosMap(tiny), tiny, "resolution", "must be a positive number of metres in [1e-06, 1e+07]");
    dir.write("m.map", "type octile\nheight 2\nwidth 2\nmap\n..\n..\n");
    const std::string scenario =
        dir.write("s.yaml", "map: {movingai: m.map, cell_size: 1e307}\nstart: [0.5, 0.5]\ngoal: [1.5, 1.5]\n");
    EXPECT_INPUT_ERROR(bgonav::loadScenario(scenario), scenario, "map.cell_size", "in [1e-06, 1e+07]");
    const std::string bt = dir.write("res.bt", octoMapHeader("1", "1e308") + std::string(2, '\0'));
    EXPECT_INPUT_ERROR(bgonav::loadOctoMap(bt), bt, "res", "in [1e-06, 1e+07]");
}

TEST(HostileMaps, AVoxelHeaderOfABillionVoxelsIsRefusedBeforeAllocating)
{
    TempDir dir;
    const std::string map = dir.write("cube.3dmap", "voxel 1024 1024 1024\n1 1 1\n");
    EXPECT_INPUT_ERROR(bgonav::loadWarframeMap(map, 1.0), map, "voxel",
                       "X x Y x Z = 1024 x 1024 x 1024 voxels = 1.07e+09, more than the limit of 1e+08");
}

TEST(HostileMaps, AnOctoMapStreamOfInnerNodesIsRefusedWithoutRecursing)
{
    TempDir dir;
    // Every child an inner node: liboctomap's reader recursed until the stack overflowed (exit 139).
    const std::string deep = dir.write("deep.bt", octoMapHeader("1000000", "0.1") + std::string(400000, '\xff'));
    EXPECT_INPUT_ERROR(bgonav::loadOctoMap(deep), deep, "data", "an inner node at depth 16");
    // A header whose node count differs from the stream, and a stream that ends inside the tree.
    const std::string valid = smallOctoMap();
    const std::size_t at = valid.find("size ");
    const std::size_t end = valid.find('\n', at);
    const std::string wrongSize = dir.write("size.bt", valid.substr(0, at) + "size 7" + valid.substr(end));
    EXPECT_INPUT_ERROR(bgonav::loadOctoMap(wrongSize), wrongSize, "size", "nodes");
    const std::string truncated = dir.write("cut.bt", valid.substr(0, valid.size() - 3));
    EXPECT_INPUT_ERROR(bgonav::loadOctoMap(truncated), truncated, "data", "truncated");
    const std::string noData = dir.write("nodata.bt", "# Octomap OcTree binary file\nid OcTree\nsize 3\n");
    EXPECT_INPUT_ERROR(bgonav::loadOctoMap(noData), noData, "data", "no 'data' line");
    const std::string badSize = dir.write("neg.bt", octoMapHeader("-1", "0.1"));
    EXPECT_INPUT_ERROR(bgonav::loadOctoMap(badSize), badSize, "size", "expected a node count");
    // The well-formed tree still loads, quietly: 16 occupied voxels.
    testing::internal::CaptureStderr();
    EXPECT_EQ(bgonav::loadOctoMap(dir.write("ok.bt", valid)).occupiedCount(), 16u);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(HostileScenarios, DuplicateKeysAreErrorsAtAnyDepth)
{
    TempDir dir;
    const std::string top = dir.write("dup.yaml", "bounds: [0, 0, 10, 10]\nstart: [1, 1]\nstart: [2, 2]\ngoal: [8, 8]\n");
    EXPECT_INPUT_ERROR(bgonav::loadScenario(top), top, "start", "duplicate key (line 3)");
    const std::string nested =
        dir.write("dup2.yaml", "bounds: [0, 0, 10, 10]\nstart: [1, 1]\ngoal: [8, 8]\nuav: {radius: 0.2, radius: 0.3}\n");
    EXPECT_INPUT_ERROR(bgonav::loadScenario(nested), nested, "uav.radius", "duplicate key");
}

TEST(HostileScenarios, DeepNestingAndNestedAliasesEndQuickly)
{
    TempDir dir;
    const std::string deep = dir.write("deep.yaml", "a: " + std::string(100000, '['));
    EXPECT_INPUT_ERROR(bgonav::loadScenario(deep), deep, "line 1", "nested too deeply");
    // "Billion laughs": nine levels of nine aliases each would be 9^9 nodes if every alias were walked.
    std::string laughs = "l0: &l0 [1, 2, 3, 4, 5, 6, 7, 8, 9]\n";
    for (int i = 1; i < 10; ++i)
    {
        const std::string p = "*l" + std::to_string(i - 1);
        laughs += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [" + p + ", " + p + ", " + p + ", " + p +
                  ", " + p + ", " + p + ", " + p + ", " + p + ", " + p + "]\n";
    }
    const std::string bomb = dir.write("laughs.yaml", laughs);
    EXPECT_INPUT_ERROR(bgonav::loadScenario(bomb), bomb, "l0", "unknown key");
}

TEST(HostileScenarios, BoundsThatOverflowOrUnderflowNameBounds)
{
    TempDir dir;
    const std::string huge = dir.write("huge.yaml", "bounds: [0, 0, 1e308, 1e308]\nstart: [1, 1]\ngoal: [2, 2]\n");
    EXPECT_INPUT_ERROR(bgonav::loadScenario(huge), huge, "bounds", "coordinates must lie within +-1e+07 m");
    const std::string tiny = dir.write("tiny.yaml", "bounds: [0, 0, 1e-9, 1e-9]\nstart: [0, 0]\ngoal: [1e-10, 1e-10]\n");
    EXPECT_INPUT_ERROR(bgonav::loadScenario(tiny), tiny, "bounds", "every extent must be at least 1e-06 m");
    const std::string box = dir.write(
        "box.yaml", "bounds: [0, 0, 10, 10]\nboxes: [[1, 1, 2, 1e300]]\nstart: [5, 5]\ngoal: [8, 8]\n");
    EXPECT_INPUT_ERROR(bgonav::loadScenario(box), box, "boxes[0]", "coordinates must lie within");
}

TEST(HostileScenarios, TheLimitsSectionRaisesAndLowersTheBounds)
{
    TempDir dir;
    dir.write("m.map", "type octile\nheight 4\nwidth 4\nmap\n....\n....\n....\n....\n");
    const std::string base = "map: {movingai: m.map}\nstart: [0.5, 0.5]\ngoal: [3.5, 3.5]\n";
    const std::string low = dir.write("low.yaml", base + "limits: {max_cells: 15}\n");
    EXPECT_INPUT_ERROR(bgonav::loadScenario(low), dir.path() + "/m.map", "height",
                       "4 x 4 cells = 16, more than the limit of 15 (raise it with 'limits: {max_cells: N}'");
    EXPECT_EQ(bgonav::loadScenario(dir.write("ok.yaml", base + "limits: {max_cells: 16}\n")).grid->width, 4);

    std::string boxes = "bounds: [0, 0, 10, 10]\nstart: [0.5, 0.5]\ngoal: [9.5, 9.5]\nboxes:\n";
    for (int i = 0; i < 4; ++i)
        boxes += "  - [" + std::to_string(2 * i + 1) + ", 4, " + std::to_string(2 * i + 2) + ", 5]\n";
    const std::string few = dir.write("few.yaml", boxes + "limits: {max_boxes: 3}\n");
    EXPECT_INPUT_ERROR(bgonav::loadScenario(few), few, "boxes", "boxes listed = 4, more than the limit of 3");
    EXPECT_EQ(bgonav::loadScenario(dir.write("four.yaml", boxes)).boxes.size(), 4u);
    const std::string typo = dir.write("typo.yaml", boxes + "limits: {max_box: 3}\n");
    EXPECT_INPUT_ERROR(bgonav::loadScenario(typo), typo, "limits.max_box", "did you mean 'max_boxes'");
}

TEST(HostileScenarios, ADistanceFieldFinerThanTheLimitIsRefusedBeforeAllocating)
{
    bgonav::Bounds bounds;
    bounds.min = Eigen::Vector3d(0, 0, 0);
    bounds.max = Eigen::Vector3d(20, 20, 0);
    const bgonav::World world(2, bounds, {});
    std::string samples;
    EXPECT_DOUBLE_EQ(bgonav::DistanceField2D::sampleCount(bounds, 1e-9, &samples), 2e10 * 2e10);
    EXPECT_INPUT_ERROR(bgonav::DistanceField2D(world, 1e-9), "", "resolution", "2e+10 x 2e+10 samples = 4e+20");
    EXPECT_EQ(bgonav::DistanceField2D(world, 0.5).width(), 40);
}

TEST(HostileScenarios, InputFilesListTheScenarioItsMapAndTheImage)
{
    TempDir dir;
    dir.write("m.pgm", "P2\n2 2\n255\n255 255 255 255\n");
    const std::string ros = dir.write("m.yaml", "image: m.pgm\nresolution: 1\norigin: [0, 0, 0]\n");
    const std::string scenario = dir.write("s.yaml", "map: {ros: m.yaml}\nuav: {radius: 0.1}\ninflation: 0.1\nstart: [0.5, 0.5]\ngoal: [1.5, 1.5]\n");
    const std::vector<std::string> expected{scenario, ros, dir.path() + "/m.pgm"};
    EXPECT_EQ(bgonav::loadScenario(scenario).inputFiles(), expected);
}
