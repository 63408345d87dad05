// Moving AI and ROS map loaders, cell merging, and the Moving AI coordinate convention.

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "bgonav/world/OccupancyGrid.h"
#include "bgonav/world/World.h"

using namespace bgonav;
using bgonav::test::dataFile;
using bgonav::test::TempDir;

namespace
{
    /** \brief The rows of a Moving AI map as written in the file (row 0 = top). */
    std::vector<std::string> rawRows(const std::string &file)
    {
        std::ifstream in(file, std::ios::binary);
        std::string line;
        std::vector<std::string> rows;
        bool inMap = false;
        while (std::getline(in, line))
        {
            if (!line.empty() && line.back() == '\r')
                line.pop_back();
            if (inMap && !line.empty())
                rows.push_back(line);
            if (line == "map")
                inMap = true;
        }
        return rows;
    }

    /** \brief Every box lies on grid lines and inside the occupied set, and every occupied cell lies in
        some box: checked cell by cell. */
    void expectExactCover(const OccupancyGrid &grid, const std::vector<Box> &boxes)
    {
        std::vector<int> cover(grid.occupied.size(), 0);
        for (std::size_t i = 0; i < boxes.size(); ++i)
        {
            const Box &b = boxes[i];
            const double c0 = (b.min.x() - grid.origin.x()) / grid.resolution;
            const double r0 = (b.min.y() - grid.origin.y()) / grid.resolution;
            const double c1 = (b.max.x() - grid.origin.x()) / grid.resolution;
            const double r1 = (b.max.y() - grid.origin.y()) / grid.resolution;
            for (double v : {c0, r0, c1, r1})
                ASSERT_NEAR(v, std::round(v), 1e-9) << "box " << i << " is not on grid lines";
            ASSERT_GE(std::lround(c0), 0);
            ASSERT_GE(std::lround(r0), 0);
            ASSERT_LE(std::lround(c1), grid.width);
            ASSERT_LE(std::lround(r1), grid.height);
            ASSERT_LT(c0, c1);
            ASSERT_LT(r0, r1);
            for (long r = std::lround(r0); r < std::lround(r1); ++r)
                for (long c = std::lround(c0); c < std::lround(c1); ++c)
                {
                    ASSERT_TRUE(grid.isOccupied(int(c), int(r))) << "box " << i << " covers free cell " << c << "," << r;
                    ++cover[std::size_t(r) * grid.width + c];
                }
        }
        for (int r = 0; r < grid.height; ++r)
            for (int c = 0; c < grid.width; ++c)
            {
                if (grid.isOccupied(c, r))
                {
                    ASSERT_GT(cover[std::size_t(r) * grid.width + c], 0) << "occupied cell " << c << "," << r;
                }
            }
    }

    std::size_t occupiedCount(const OccupancyGrid &g)
    {
        std::size_t n = 0;
        for (auto v : g.occupied)
            n += v;
        return n;
    }

    std::string rosYaml(const std::string &image, bool negate)
    {
        return "image: " + image + "\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\n" +
               "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: " + (negate ? "1" : "0") + "\n";
    }

    // A 4x3 image, rows top to bottom. With negate 0, 0 = black = occupied, 254 = free, 128 = unknown.
    const int kPixels[3][4] = {{0, 254, 254, 128}, {254, 254, 0, 254}, {254, 254, 254, 10}};

    std::string p5Image()
    {
        std::string s = "P5\n# written by the test\n4 3\n255\n";
        for (auto &row : kPixels)
            for (int v : row)
                s.push_back(char(v));
        return s;
    }

    std::string p2Image()
    {
        std::ostringstream s;
        s << "P2\n4 # width\n3\n255\n";
        for (auto &row : kPixels)
        {
            for (int v : row)
                s << v << "  ";
            s << "\n";
        }
        return s.str();
    }
}  // namespace

TEST(MovingAiMap, LoadsRandom32AndMatchesTheFileCellByCell)
{
    const std::string file = dataFile("movingai/mapf/random-32-32-20.map");
    const OccupancyGrid g = loadMovingAiMap(file, 1.0);
    ASSERT_EQ(g.width, 32);
    ASSERT_EQ(g.height, 32);
    const auto rows = rawRows(file);
    ASSERT_EQ(rows.size(), 32u);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
        {
            const bool blocked = rows[y][x] != '.';
            // Moving AI (x, y) with y down is grid cell (x, H-1-y).
            ASSERT_EQ(g.isOccupied(x, 31 - y), blocked) << x << "," << y;
        }
    EXPECT_EQ(occupiedCount(g), 205u);  // 20% of 1024, as the map's name says
    expectExactCover(g, mergeOccupiedCells(g));
}

TEST(MovingAiMap, CellCentreConventionIsExactAndInvertible)
{
    const std::string file = dataFile("movingai/mapf/random-32-32-20.map");
    const double cell = 0.5;
    const OccupancyGrid g = loadMovingAiMap(file, cell);
    EXPECT_EQ(movingAiCellCenter(g, 0, 0), Eigen::Vector2d(0.25, 15.75));
    EXPECT_EQ(movingAiCellCenter(g, 31, 31), Eigen::Vector2d(15.75, 0.25));
    EXPECT_EQ(movingAiCellCenter(g, 10, 3), Eigen::Vector2d(5.25, 14.25));
    const auto rows = rawRows(file);
    const World w(2, g.bounds(), mergeOccupiedCells(g));
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
        {
            const Eigen::Vector2d c = movingAiCellCenter(g, x, y);
            EXPECT_EQ(movingAiCellAt(g, c), Eigen::Vector2i(x, y));
            // The centre of a free cell is 0.25 m from any blocked neighbour; of a blocked one, inside.
            const bool blocked = rows[y][x] != '.';
            EXPECT_EQ(w.isFree({c.x(), c.y(), 0.0}, 0.24), !blocked) << x << "," << y;
        }
    EXPECT_EQ(movingAiCellAt(g, Eigen::Vector2d(-0.1, 3.0)), Eigen::Vector2i(-1, -1));
    EXPECT_EQ(movingAiCellAt(g, Eigen::Vector2d(3.0, 16.0)), Eigen::Vector2i(-1, -1));
}

TEST(MovingAiMap, MirroringKeepsDistancesScaledByTheCellSize)
{
    // The y flip is a mirror, so a length between Moving AI cells (as in the .scen files), times the
    // cell size, is the length between their centres here.
    const std::string dir = dataFile("movingai/dao/");
    const OccupancyGrid g = loadMovingAiMap(dir + "den312d.map", 2.0);
    EXPECT_EQ(g.width, 65);
    EXPECT_EQ(g.height, 81);
    const Eigen::Vector2d a = movingAiCellCenter(g, 3, 5), b = movingAiCellCenter(g, 10, 1);
    EXPECT_DOUBLE_EQ((b - a).norm(), 2.0 * std::hypot(7.0, 4.0));
    expectExactCover(g, mergeOccupiedCells(g));
}

TEST(MovingAiMap, StreetMapWithCrlfLoads)
{
    const std::string file = dataFile("movingai/street/Berlin_0_256.map");
    const OccupancyGrid g = loadMovingAiMap(file, 1.0);
    EXPECT_EQ(g.width, 256);
    EXPECT_EQ(g.height, 256);
    const auto rows = rawRows(file);
    for (int y = 0; y < 256; y += 17)
        for (int x = 0; x < 256; ++x)
            ASSERT_EQ(g.isOccupied(x, 255 - y), rows[y][x] != '.');
    expectExactCover(g, mergeOccupiedCells(g));
}

TEST(MovingAiMap, Merging512MapsGivesFewBoxesAndAnExactUnion)
{
    for (const char *name : {"movingai/random/random512-10-0.map", "movingai/room/8room_000.map"})
    {
        const OccupancyGrid g = loadMovingAiMap(dataFile(name), 1.0);
        const auto boxes = mergeOccupiedCells(g);
        expectExactCover(g, boxes);
        EXPECT_LT(boxes.size(), occupiedCount(g)) << name;
    }
    const OccupancyGrid room = loadMovingAiMap(dataFile("movingai/room/8room_000.map"), 1.0);
    EXPECT_LT(mergeOccupiedCells(room).size(), occupiedCount(room) / 5);
}

TEST(MovingAiMap, BadFilesNameFileAndField)
{
    TempDir dir;
    const std::string missing = dir.path() + "/nope.map";
    EXPECT_INPUT_ERROR(loadMovingAiMap(missing, 1.0), missing, "", "cannot open");
    const std::string noHeight = dir.write("a.map", "type octile\nwidth 2\nheight 2\nmap\n..\n..\n");
    EXPECT_INPUT_ERROR(loadMovingAiMap(noHeight, 1.0), noHeight, "height", "height");
    const std::string badWidth = dir.write("b.map", "type octile\nheight 2\nwidth x2\nmap\n..\n..\n");
    EXPECT_INPUT_ERROR(loadMovingAiMap(badWidth, 1.0), badWidth, "width", "positive integer");
    const std::string noMapLine = dir.write("c.map", "type octile\nheight 2\nwidth 2\n..\n..\n");
    EXPECT_INPUT_ERROR(loadMovingAiMap(noMapLine, 1.0), noMapLine, "map", "'map'");
    const std::string shortRow = dir.write("d.map", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n");
    EXPECT_INPUT_ERROR(loadMovingAiMap(shortRow, 1.0), shortRow, "map", "row 1");
    const std::string fewRows = dir.write("e.map", "type octile\nheight 3\nwidth 2\nmap\n..\n..\n");
    EXPECT_INPUT_ERROR(loadMovingAiMap(fewRows, 1.0), fewRows, "map", "expected 3 rows");
    const std::string badTerrain = dir.write("h.map", "type octile\nheight 2\nwidth 3\nmap\n...\n.X.\n");
    EXPECT_INPUT_ERROR(loadMovingAiMap(badTerrain, 1.0), badTerrain, "map", "row 1 column 1: unknown terrain 'X'");
    // Every Moving AI terrain letter loads: . G S passable, @ O T W blocked.
    const std::string letters = dir.write("i.map", "type octile\nheight 1\nwidth 7\nmap\n.GS@OTW\n");
    const OccupancyGrid terrain = loadMovingAiMap(letters, 1.0);
    for (int x = 0; x < 7; ++x)
        EXPECT_EQ(terrain.isOccupied(x, 0), x >= 3) << x;
    const std::string empty = dir.write("f.map", "");
    EXPECT_INPUT_ERROR(loadMovingAiMap(empty, 1.0), empty, "type", "header");
    const std::string good = dir.write("g.map", "type octile\r\nheight 1\r\nwidth 2\r\nmap\r\n.@\r\n");
    EXPECT_INPUT_ERROR(loadMovingAiMap(good, -1.0), good, "cell_size", "positive");
    const OccupancyGrid g = loadMovingAiMap(good, 1.0);
    EXPECT_FALSE(g.isOccupied(0, 0));
    EXPECT_TRUE(g.isOccupied(1, 0));
}

TEST(RosMap, LoadsP5AndP2WithThresholdsAndOrigin)
{
    TempDir dir;
    dir.write("map5.pgm", p5Image());
    dir.write("map2.pgm", p2Image());
    for (const char *image : {"map5.pgm", "map2.pgm"})
    {
        const std::string yaml = dir.write(std::string(image) + ".yaml", rosYaml(image, false));
        const OccupancyGrid g = loadRosMap(yaml);
        ASSERT_EQ(g.width, 4);
        ASSERT_EQ(g.height, 3);
        EXPECT_EQ(g.resolution, 0.5);
        EXPECT_EQ(g.origin, Eigen::Vector2d(-1.0, 2.0));
        for (int imageRow = 0; imageRow < 3; ++imageRow)
            for (int col = 0; col < 4; ++col)
            {
                const int v = kPixels[imageRow][col];
                // occupancy = (255 - v) / 255: 0 -> 1 (occupied), 254 -> 0.004 (free), 128 -> 0.498
                // (unknown: blocked), 10 -> 0.96 (occupied).
                const bool blocked = v != 254;
                EXPECT_EQ(g.isOccupied(col, 2 - imageRow), blocked) << image << " " << col << "," << imageRow;
            }
        const Bounds b = g.bounds();
        EXPECT_EQ(b.min.head<2>(), Eigen::Vector2d(-1.0, 2.0));
        EXPECT_EQ(b.max.head<2>(), Eigen::Vector2d(1.0, 3.5));
        // Top-left pixel (black) is the cell [-1, -0.5] x [3, 3.5].
        const auto boxes = mergeOccupiedCells(g);
        expectExactCover(g, boxes);
        const World w(2, b, boxes);
        EXPECT_FALSE(w.isFree({-0.75, 3.25, 0}, 0.0));
        EXPECT_TRUE(w.isFree({-0.75, 2.75, 0}, 0.2));
    }
}

TEST(RosMap, NegateInvertsTheImage)
{
    TempDir dir;
    dir.write("m.pgm", p5Image());
    const std::string yaml = dir.write("m.yaml", rosYaml("m.pgm", true));
    const OccupancyGrid g = loadRosMap(yaml);
    for (int imageRow = 0; imageRow < 3; ++imageRow)
        for (int col = 0; col < 4; ++col)
        {
            const int v = kPixels[imageRow][col];
            // occupancy = v / 255: 0 and 10 free, 254 occupied, 128 unknown (blocked).
            const bool blocked = !(v == 0 || v == 10);
            EXPECT_EQ(g.isOccupied(col, 2 - imageRow), blocked) << col << "," << imageRow;
        }
}

TEST(RosMap, BadFilesNameFileAndField)
{
    TempDir dir;
    const std::string pgm = dir.write("ok.pgm", p5Image());
    const std::string noResolution = dir.write("a.yaml", "image: ok.pgm\norigin: [0, 0, 0]\n");
    EXPECT_INPUT_ERROR(loadRosMap(noResolution), noResolution, "resolution", "missing");
    const std::string badOrigin = dir.write("b.yaml", "image: ok.pgm\nresolution: 1\norigin: [0, 0]\n");
    EXPECT_INPUT_ERROR(loadRosMap(badOrigin), badOrigin, "origin", "3 numbers");
    const std::string negRes = dir.write("c.yaml", "image: ok.pgm\nresolution: -0.1\norigin: [0, 0, 0]\n");
    EXPECT_INPUT_ERROR(loadRosMap(negRes), negRes, "resolution", "positive");
    const std::string noImage = dir.write("d.yaml", "image: missing.pgm\nresolution: 1\norigin: [0, 0, 0]\n");
    EXPECT_INPUT_ERROR(loadRosMap(noImage), noImage, "image", "missing.pgm");
    const std::string thresh =
        dir.write("e.yaml", "image: ok.pgm\nresolution: 1\norigin: [0, 0, 0]\noccupied_thresh: 1.5\n");
    EXPECT_INPUT_ERROR(loadRosMap(thresh), thresh, "occupied_thresh", "[0, 1]");
    const std::string negate = dir.write("f.yaml", "image: ok.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: maybe\n");
    EXPECT_INPUT_ERROR(loadRosMap(negate), negate, "negate", "0/1");
    const std::string broken = dir.write("g.yaml", "image: [ok.pgm\nresolution: 1\n");
    EXPECT_INPUT_ERROR(loadRosMap(broken), broken, "line 2", "malformed YAML");

    const std::string truncated = dir.write("t.pgm", p5Image().substr(0, p5Image().size() - 3));
    const std::string tYaml = dir.write("t.yaml", rosYaml("t.pgm", false));
    EXPECT_INPUT_ERROR(loadRosMap(tYaml), truncated, "pixels", "truncated");
    const std::string truncatedAscii = dir.write("u.pgm", "P2\n4 3\n255\n0 0 0 0\n0 0\n");
    const std::string uYaml = dir.write("u.yaml", rosYaml("u.pgm", false));
    EXPECT_INPUT_ERROR(loadRosMap(uYaml), truncatedAscii, "pixels", "truncated");
    const std::string badMagic = dir.write("v.pgm", "P6\n4 3\n255\n");
    const std::string vYaml = dir.write("v.yaml", rosYaml("v.pgm", false));
    EXPECT_INPUT_ERROR(loadRosMap(vYaml), badMagic, "magic", "P5");
    const std::string badHeader = dir.write("w.pgm", "P5\n4 x\n255\n");
    const std::string wYaml = dir.write("w.yaml", rosYaml("w.pgm", false));
    EXPECT_INPUT_ERROR(loadRosMap(wYaml), badHeader, "height", "header");
    const std::string tooBig = dir.write("x.pgm", "P2\n2 1\n100\n5 101\n");
    const std::string xYaml = dir.write("x.yaml", rosYaml("x.pgm", false));
    EXPECT_INPUT_ERROR(loadRosMap(xYaml), tooBig, "pixels", "maxval");
}
