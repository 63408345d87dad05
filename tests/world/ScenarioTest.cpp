// Scenario files: every format, defaults, and one test per kind of bad input.

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "bgonav/world/Scenario.h"

using namespace bgonav;
using bgonav::test::TempDir;

namespace
{
    const char *kBoxScenario = R"(# a thesis-like map
bounds: [0, 0, 100, 100]
boxes:
  - [20, 0, 30, 70]
  - [50, 30, 60, 100]
start: [0, 0, 0.5]
goal: [85, 30]
uav: {radius: 0.5, max_speed: 6.0}
local: {preset: ea-dwa}
sim: {dt: 0.1}
)";
}  // namespace

TEST(Scenario, LoadsBoxScenarioWithDefaultsAndTheSectionsOtherModulesRead)
{
    TempDir dir;
    const std::string file = dir.write("s.yaml", kBoxScenario);
    const Scenario s = loadScenario(file);
    EXPECT_EQ(s.file, file);
    EXPECT_EQ(s.dimension, 2);
    EXPECT_EQ(s.bounds.max.head<2>(), Eigen::Vector2d(100, 100));
    ASSERT_EQ(s.boxes.size(), 2u);
    EXPECT_EQ(s.boxes[1].min.head<2>(), Eigen::Vector2d(50, 30));
    EXPECT_EQ(s.boxes[1].max.head<2>(), Eigen::Vector2d(60, 100));
    EXPECT_EQ(s.start, Eigen::Vector3d(0, 0, 0));
    ASSERT_TRUE(s.startHeading.has_value());
    EXPECT_DOUBLE_EQ(*s.startHeading, 0.5);
    EXPECT_FALSE(s.goalHeading.has_value());
    EXPECT_EQ(s.goal, Eigen::Vector3d(85, 30, 0));
    EXPECT_DOUBLE_EQ(s.uavRadius, 0.5);
    EXPECT_DOUBLE_EQ(s.cellSize, 1.0);
    EXPECT_DOUBLE_EQ(s.inflation, 1.0);  // one cell
    EXPECT_DOUBLE_EQ(s.planningRadius(), 1.5);
    EXPECT_FALSE(s.grid.has_value());
    const World w = s.makeWorld();
    EXPECT_FALSE(w.isFree({25, 35, 0}, 0.0));
    EXPECT_TRUE(w.isFree({40, 50, 0}, 1.5));
}

TEST(Scenario, ExplicitInflationCellSizeAnd3D)
{
    TempDir dir;
    const std::string a = dir.write("a.yaml", "bounds: [0, 0, 10, 10]\ncell_size: 0.25\nstart: [1, 1]\ngoal: [9, 9]\n");
    const Scenario sa = loadScenario(a);
    EXPECT_DOUBLE_EQ(sa.inflation, 0.25);
    EXPECT_TRUE(sa.boxes.empty());
    const std::string b = dir.write("b.yaml", "bounds: [0, 0, 10, 10]\ninflation: 0\nuav: {radius: 0.2}\n"
                                              "start: [1, 1]\ngoal: [9, 9]\n");
    EXPECT_DOUBLE_EQ(loadScenario(b).planningRadius(), 0.2);
    const std::string c = dir.write("c.yaml", "bounds: [0, 0, 0, 10, 10, 5]\nboxes: [[2, 2, 0, 4, 4, 3]]\n"
                                              "start: [1, 1, 1]\ngoal: [3, 3, 4.6]\ninflation: 0.1\n");
    const Scenario sc = loadScenario(c);
    EXPECT_EQ(sc.dimension, 3);
    EXPECT_EQ(sc.goal, Eigen::Vector3d(3, 3, 4.6));
    EXPECT_EQ(sc.boxes[0].max, Eigen::Vector3d(4, 4, 3));
    EXPECT_FALSE(sc.makeWorld().isFree({3, 3, 2}, 0.0));
}

TEST(Scenario, MovingAiMapRelativeToTheScenario)
{
    TempDir dir;
    const std::string mapText = "type octile\nheight 3\nwidth 4\nmap\n....\n.@@.\n....\n";
    dir.write("tiny.map", mapText);
    const std::string file = dir.write("m.yaml", "map: {movingai: tiny.map, cell_size: 2.0}\n"
                                                 "start: [1, 1]\ngoal: [7, 5]\nuav: {radius: 0.1}\ninflation: 0.5\n");
    const Scenario s = loadScenario(file);
    ASSERT_TRUE(s.grid.has_value());
    EXPECT_EQ(s.mapFile, dir.path() + "/tiny.map");
    EXPECT_DOUBLE_EQ(s.cellSize, 2.0);
    EXPECT_EQ(s.bounds.max.head<2>(), Eigen::Vector2d(8, 6));
    ASSERT_EQ(s.boxes.size(), 1u);  // the two '@' cells merge
    EXPECT_EQ(s.boxes[0].min.head<2>(), Eigen::Vector2d(2, 2));
    EXPECT_EQ(s.boxes[0].max.head<2>(), Eigen::Vector2d(6, 4));
    // Default inflation = one cell.
    // Blocked cells now [0.5, 1.5] x [0.5, 1]; both points are 0.707 m from them.
    const std::string d = dir.write("d.yaml", "map: {movingai: tiny.map, cell_size: 0.5}\nstart: [0, 0]\n"
                                              "goal: [2, 0]\nuav: {radius: 0.0}\n");
    EXPECT_DOUBLE_EQ(loadScenario(d).inflation, 0.5);
}

TEST(Scenario, RealMovingAiMapAndRosMap)
{
    TempDir dir;
    const std::string real = test::dataFile("movingai/dao/den312d.map");
    // The first problem of den312d.map.scen: Moving AI cells (10, 11) -> (13, 12), both free; their
    // centres are (10.5, 81 - 11 - 0.5) and (13.5, 81 - 12 - 0.5) here. A planning radius of 0.4 < 0.5
    // fits in any free cell.
    const std::string file = dir.write("r.yaml", "map: {movingai: " + real + "}\n"
                                                 "start: [10.5, 69.5]\ngoal: [13.5, 68.5]\nuav: {radius: 0.2}\n"
                                                 "inflation: 0.2\n");
    const Scenario real312 = loadScenario(file);
    EXPECT_EQ(real312.grid->width, 65);
    EXPECT_EQ(real312.grid->height, 81);
    EXPECT_EQ(real312.boxes.size(), mergeOccupiedCells(*real312.grid).size());
    EXPECT_GT(real312.boxes.size(), 50u);
    EXPECT_EQ(real312.bounds.max.head<2>(), Eigen::Vector2d(65, 81));
    // A blocked cell's centre as the goal is rejected, naming the goal.
    const Eigen::Vector2d blocked = movingAiCellCenter(*real312.grid, 0, 0);
    ASSERT_TRUE(real312.grid->isOccupied(0, 80));
    const std::string bad = dir.write("rb.yaml", "map: {movingai: " + real + "}\nstart: [10.5, 69.5]\ngoal: [" +
                                                     std::to_string(blocked.x()) + ", " + std::to_string(blocked.y()) +
                                                     "]\nuav: {radius: 0.2}\ninflation: 0.2\n");
    EXPECT_INPUT_ERROR(loadScenario(bad), bad, "goal", "inside the inflated obstacle");

    dir.write("map.pgm", std::string("P2\n3 2\n255\n254 0 254\n254 254 254\n"));
    dir.write("map.yaml", "image: map.pgm\nresolution: 1.0\norigin: [10.0, 20.0, 0.0]\nnegate: 0\n"
                          "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    const std::string ros = dir.write("ros.yaml", "map: {ros: map.yaml}\nstart: [10.5, 20.5]\ngoal: [12.5, 20.5]\n"
                                                  "uav: {radius: 0.1}\ninflation: 0.1\n");
    const Scenario s = loadScenario(ros);
    EXPECT_DOUBLE_EQ(s.cellSize, 1.0);
    ASSERT_EQ(s.boxes.size(), 1u);
    EXPECT_EQ(s.boxes[0].min.head<2>(), Eigen::Vector2d(11, 21));
    EXPECT_EQ(s.bounds.min.head<2>(), Eigen::Vector2d(10, 20));
}

TEST(Scenario, EveryBadInputNamesFileAndField)
{
    TempDir dir;
    const std::string ok = "bounds: [0, 0, 10, 10]\nstart: [1, 1]\ngoal: [9, 9]\n";
    auto scenario = [&](const std::string &name, const std::string &text) { return dir.write(name, text); };

    const std::string missing = dir.path() + "/absent.yaml";
    EXPECT_INPUT_ERROR(loadScenario(missing), missing, "", "cannot open");
    std::string f = scenario("yaml.yaml", "bounds: [0, 0, 10, 10\nstart: [1, 1]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "line 2", "malformed YAML");
    f = scenario("list.yaml", "- 1\n- 2\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "", "mapping");
    f = scenario("nobounds.yaml", "start: [1, 1]\ngoal: [9, 9]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "bounds", "missing");
    f = scenario("bounds3.yaml", "bounds: [0, 0, 10]\nstart: [1, 1]\ngoal: [9, 9]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "bounds", "4 or 6 numbers");
    f = scenario("boundsText.yaml", "bounds: [0, 0, ten, 10]\nstart: [1, 1]\ngoal: [9, 9]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "bounds[2]", "number");
    f = scenario("boundsZero.yaml", "bounds: [0, 0, 0, 10]\nstart: [0, 1]\ngoal: [0, 9]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "bounds", "positive");
    f = scenario("boundsNan.yaml", "bounds: [0, 0, .nan, 10]\nstart: [1, 1]\ngoal: [9, 9]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "bounds[2]", "finite");
    f = scenario("boundsInverted.yaml", "bounds: [10, 0, 0, 10]\nstart: [1, 1]\ngoal: [9, 9]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "bounds", "size along x must be positive (xmax > xmin), got [10, 0, 0, 10]");
    f = scenario("boxNeg.yaml", ok + "boxes: [[2, 2, 3, 3], [5, 5, 4, 6]]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "boxes[1]", "positive");
    // A misspelt key must not fall back to a default without a word.
    f = scenario("typo.yaml", ok + "inflaton: 0\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "inflaton", "unknown key (did you mean 'inflation'?)");
    f = scenario("foreign.yaml", ok + "controller: {name: ea-dwa}\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "controller", "expected one of: bounds, boxes, map");
    f = scenario("uavTypo.yaml", ok + "uav: {radius: 0.5, max_sped: 6}\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "uav.max_sped", "did you mean 'max_speed'?");
    f = scenario("mapTypo.yaml", "map: {movingai: t.map, cellsize: 2}\nstart: [1, 1]\ngoal: [1.5, 1.5]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "map.cellsize", "did you mean 'cell_size'?");
    f = scenario("boxZero.yaml", ok + "boxes: [[2, 2, 2, 3]]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "boxes[0]", "positive");
    f = scenario("boxCount.yaml", ok + "boxes: [[2, 2, 3]]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "boxes[0]", "4 numbers");
    f = scenario("boxesMap.yaml", ok + "boxes: {a: 1}\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "boxes", "list");
    f = scenario("radius.yaml", ok + "uav: {radius: -0.5}\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "uav.radius", "negative");
    f = scenario("uavList.yaml", ok + "uav: [1, 2]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "uav", "mapping");
    f = scenario("inflation.yaml", ok + "inflation: -1\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "inflation", "negative");
    f = scenario("cell.yaml", ok + "cell_size: -0.1\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "cell_size", "positive");
    f = scenario("cell0.yaml", ok + "cell_size: 0\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "cell_size", "positive");
    f = scenario("nostart.yaml", "bounds: [0, 0, 10, 10]\ngoal: [9, 9]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "start", "missing");
    f = scenario("startNan.yaml", "bounds: [0, 0, 10, 10]\nstart: [.nan, 1]\ngoal: [9, 9]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "start[0]", "finite");
    f = scenario("goal4.yaml", "bounds: [0, 0, 10, 10]\nstart: [1, 1]\ngoal: [9, 9, 0, 0]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "goal", "2 or 3 numbers");
    f = scenario("startOut.yaml", "bounds: [0, 0, 10, 10]\nstart: [11, 1]\ngoal: [9, 9]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "start", "outside the bounds");
    f = scenario("goalOut.yaml", "bounds: [0, 0, 10, 10]\nstart: [1, 1]\ngoal: [9, -0.5]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "goal", "outside the bounds");
    // The goal is 1.2 m from the box: free for the UAV (0.5) but not with the default inflation (+1).
    f = scenario("goalIn.yaml", ok + "boxes: [[4, 7.8, 10, 10]]\nuav: {radius: 0.5}\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "goal", "inside the inflated obstacle [4, 7.8, 10, 10]");
    f = scenario("startIn.yaml", ok + "boxes: [[0, 0, 2, 2]]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "start", "inside the inflated obstacle");
    f = scenario("mapMissing.yaml", "map: {movingai: nowhere.map}\nstart: [1, 1]\ngoal: [2, 2]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "map.movingai", "nowhere.map");
    f = scenario("rosMissing.yaml", "map: {ros: nowhere.yaml}\nstart: [1, 1]\ngoal: [2, 2]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "map.ros", "nowhere.yaml");
    f = scenario("mapBoth.yaml", "map: {ros: a.yaml, movingai: b.map}\nstart: [1, 1]\ngoal: [2, 2]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "map", "exactly one");
    f = scenario("mapNone.yaml", "map: {}\nstart: [1, 1]\ngoal: [2, 2]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "map", "exactly one");
    f = scenario("mapText.yaml", "map: grid.map\nstart: [1, 1]\ngoal: [2, 2]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "map", "mapping");
    dir.write("t.map", "type octile\nheight 2\nwidth 2\nmap\n..\n..\n");
    f = scenario("mapCell.yaml", "map: {movingai: t.map, cell_size: -2}\nstart: [1, 1]\ngoal: [1.5, 1.5]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "map.cell_size", "positive");
    f = scenario("map3d.yaml", "map: {movingai: t.map}\nbounds: [0, 0, 0, 2, 2, 2]\nstart: [1, 1]\ngoal: [1.5, 1.5]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), f, "bounds", "4 numbers");
    // Errors inside a referenced map name that map's file.
    const std::string broken = dir.write("broken.map", "type octile\nheight 2\nwidth 2\nmap\n..\n");
    f = scenario("mapBroken.yaml", "map: {movingai: broken.map}\nstart: [1, 1]\ngoal: [1.5, 1.5]\n");
    EXPECT_INPUT_ERROR(loadScenario(f), broken, "map", "expected 2 rows");
}
