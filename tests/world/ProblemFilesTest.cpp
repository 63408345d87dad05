// Moving AI benchmark problem files (.scen and .3dscen): every problem of the public files is read with the right
// cells, a bad line is an error naming the file, the line and the field, and problems are checked against their map.

#include <filesystem>

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "bgonav/world/ProblemFiles.h"

using namespace bgonav;
using bgonav::test::dataFile;
using bgonav::test::TempDir;

namespace
{
    const char *kSmallMap = "type octile\nheight 4\nwidth 4\nmap\n....\n.@@.\n....\n....\n";
}  // namespace

TEST(ProblemFiles, ReadsEveryProblemOfAPublicScenFileWithItsFields)
{
    const std::string file = dataFile("movingai/dao/den312d.map.scen");
    const std::vector<GridProblem> problems = loadMovingAiProblems(file);
    ASSERT_FALSE(problems.empty());
    // The file's second line: 0 maps/dao/den312d.map 65 81 10 11 13 12 3.41421.
    const GridProblem &first = problems.front();
    EXPECT_EQ(first.line, 2);
    EXPECT_EQ(first.bucket, 0);
    EXPECT_EQ(first.map, "maps/dao/den312d.map");
    EXPECT_EQ(first.mapWidth, 65);
    EXPECT_EQ(first.mapHeight, 81);
    EXPECT_EQ(first.start, Eigen::Vector2i(10, 11));
    EXPECT_EQ(first.goal, Eigen::Vector2i(13, 12));
    EXPECT_DOUBLE_EQ(first.optimalLength, 3.41421);
    // One problem per non-header line, and every one lies on free cells of its map.
    std::ifstream in(file);
    std::size_t lines = 0;
    for (std::string line; std::getline(in, line);)
        lines += line.empty() ? 0 : 1;
    EXPECT_EQ(problems.size(), lines - 1);
    EXPECT_NO_THROW(requireProblemsOnGrid(problems, loadMovingAiMap(dataFile("movingai/dao/den312d.map"), 1.0), file));
}

TEST(ProblemFiles, AnyAngleProblemsAreCornersOfTheirMap)
{
    const std::string file = dataFile("movingai/anyangle/AcrosstheCape.map.scen");
    const std::vector<GridProblem> problems = loadMovingAiProblems(file);
    ASSERT_FALSE(problems.empty());
    const OccupancyGrid grid = loadMovingAiMap(dataFile("movingai/sc1/AcrosstheCape.map"), 1.0);
    EXPECT_NO_THROW(requireProblemsOnGrid(problems, grid, file, GridPoints::CellCorners));
}

TEST(ProblemFiles, EveryPublicProblemFileLiesOnItsMap)
{
    namespace fs = std::filesystem;
    const fs::path root = dataFile("movingai");
    std::size_t files = 0;
    for (const auto &entry : fs::recursive_directory_iterator(root))
    {
        if (entry.path().extension() != ".scen")
            continue;
        SCOPED_TRACE(entry.path().string());
        const std::vector<GridProblem> problems = loadMovingAiProblems(entry.path().string());
        ASSERT_FALSE(problems.empty());
        // The problems name their map by a path of Moving AI's site; the map sits in one of data/movingai's folders.
        const std::string mapName = fs::path(problems.front().map).filename().string();
        std::string mapFile;
        for (const auto &candidate : fs::recursive_directory_iterator(root))
            if (candidate.path().filename() == mapName)
                mapFile = candidate.path().string();
        ASSERT_FALSE(mapFile.empty()) << "no map " << mapName;
        const bool anyAngle = entry.path().parent_path().filename() == "anyangle";
        EXPECT_NO_THROW(requireProblemsOnGrid(problems, loadMovingAiMap(mapFile, 1.0), entry.path().string(),
                                              anyAngle ? GridPoints::CellCorners : GridPoints::CellCentres));
        ++files;
    }
    EXPECT_GE(files, 12u);
}

TEST(ProblemFiles, ABadLineNamesTheFileTheLineAndTheField)
{
    TempDir dir;
    const std::string shortLine = dir.write("a.scen", "version 1\n0\tm.map\t4\t4\t0\t0\t3\n");
    EXPECT_INPUT_ERROR(loadMovingAiProblems(shortLine), shortLine, "line 2, fields", "expected 9 fields");
    const std::string word = dir.write("b.scen", "version 1\n0\tm.map\t4\t4\tzero\t0\t3\t3\t4.2\n");
    EXPECT_INPUT_ERROR(loadMovingAiProblems(word), word, "line 2, start_x", "found 'zero'");
    const std::string outside = dir.write("c.scen", "0\tm.map\t4\t4\t0\t0\t3\t9\t4.2\n");
    EXPECT_INPUT_ERROR(loadMovingAiProblems(outside), outside, "line 1, goal_y", "expected an integer in [0, 4]");
    const std::string huge = dir.write("d.scen", "0\tm.map\t4\t99999999999999999999\t0\t0\t3\t3\t4.2\n");
    EXPECT_INPUT_ERROR(loadMovingAiProblems(huge), huge, "line 1, map_height", "expected an integer");
    const std::string nan = dir.write("e.scen", "0\tm.map\t4\t4\t0\t0\t3\t3\tnan\n");
    EXPECT_INPUT_ERROR(loadMovingAiProblems(nan), nan, "line 1, optimal_length", "finite number >= 0");
    const std::string version = dir.write("f.scen", "version 2\n");
    EXPECT_INPUT_ERROR(loadMovingAiProblems(version), version, "version", "expected the first line 'version 1'");
    const std::string missing = dir.path() + "/none.scen";
    EXPECT_INPUT_ERROR(loadMovingAiProblems(missing), missing, "", "cannot open");
    EXPECT_INPUT_ERROR(loadMovingAiProblems(dir.path()), dir.path(), "", "is a directory");
}

TEST(ProblemFiles, ProblemsAreCheckedAgainstTheirMap)
{
    TempDir dir;
    const OccupancyGrid grid = loadMovingAiMap(dir.write("m.map", kSmallMap), 1.0);
    // Row 1 (from the top) is ".@@.": cell (1, 1) is blocked, (0, 1) is free.
    const std::string ok = dir.write("ok.scen", "0\tm.map\t4\t4\t0\t1\t3\t1\t3\n");
    EXPECT_NO_THROW(requireProblemsOnGrid(loadMovingAiProblems(ok), grid, ok));
    const std::string blocked = dir.write("blocked.scen", "0\tm.map\t4\t4\t0\t0\t2\t1\t3\n");
    EXPECT_INPUT_ERROR(requireProblemsOnGrid(loadMovingAiProblems(blocked), grid, blocked), blocked, "line 1, goal",
                       "cell (2, 1) is blocked");
    const std::string corner = dir.write("corner.scen", "0\tm.map\t4\t4\t4\t4\t0\t0\t5.6\n");
    EXPECT_NO_THROW(requireProblemsOnGrid(loadMovingAiProblems(corner), grid, corner, GridPoints::CellCorners));
    EXPECT_INPUT_ERROR(requireProblemsOnGrid(loadMovingAiProblems(corner), grid, corner), corner, "line 1, start",
                       "cell (4, 4) is outside the map");
    const std::string otherMap = dir.write("other.scen", "0\tm.map\t8\t4\t0\t0\t3\t3\t4.2\n");
    EXPECT_INPUT_ERROR(requireProblemsOnGrid(loadMovingAiProblems(otherMap), grid, otherMap), otherMap,
                       "line 1, map_width", "the problem is for a 8 x 4 map, the map is 4 x 4");
}

TEST(ProblemFiles, ReadsTheWarframeVoxelProblemsAndChecksThemAgainstTheMap)
{
    const std::string file = dataFile("3d/movingai_warframe/Complex.3dmap.3dscen");
    const std::vector<VoxelProblem> problems = loadWarframeProblems(file);
    ASSERT_FALSE(problems.empty());
    // The file's third line: 94 89 126 160 59 94 94.58554144 1.065.
    EXPECT_EQ(problems.front().line, 3);
    EXPECT_EQ(problems.front().start, Eigen::Vector3i(94, 89, 126));
    EXPECT_EQ(problems.front().goal, Eigen::Vector3i(160, 59, 94));
    EXPECT_DOUBLE_EQ(problems.front().optimalLength, 94.58554144);
    EXPECT_DOUBLE_EQ(problems.front().heuristicRatio, 1.065);

    TempDir dir;
    const VoxelGrid grid = loadWarframeMap(dir.write("m.3dmap", "voxel 4 4 4\n1 1 1\n"), 1.0);
    const std::string ok = dir.write("ok.3dscen", "version 1\nm.3dmap\n0 0 0 3 3 3 3 1\n");
    EXPECT_NO_THROW(requireProblemsInVoxels(loadWarframeProblems(ok), grid, ok));
    const std::string blocked = dir.write("blocked.3dscen", "version 1\nm.3dmap\n1 1 1 3 3 3 3 1\n");
    EXPECT_INPUT_ERROR(requireProblemsInVoxels(loadWarframeProblems(blocked), grid, blocked), blocked,
                       "line 3, start", "voxel (1, 1, 1) is blocked");
    const std::string outside = dir.write("outside.3dscen", "version 1\nm.3dmap\n0 0 0 3 3 4 3 1\n");
    EXPECT_INPUT_ERROR(requireProblemsInVoxels(loadWarframeProblems(outside), grid, outside), outside,
                       "line 3, goal", "outside the 4 x 4 x 4 map");
    const std::string noName = dir.write("noname.3dscen", "version 1\n0 0 0 3 3 3 3 1\n");
    EXPECT_INPUT_ERROR(loadWarframeProblems(noName), noName, "map", "expected the map's file name");
    const std::string bad = dir.write("bad.3dscen", "version 1\nm.3dmap\n0 0 -1 3 3 3 3 1\n");
    EXPECT_INPUT_ERROR(loadWarframeProblems(bad), bad, "line 3, start_z", "expected an integer in [0, 100000]");
}
