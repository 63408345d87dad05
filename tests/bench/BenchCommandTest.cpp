// `bgonav bench` end to end: the built tool writes OMPL's log, OMPL's own ompl_benchmark_statistics turns it into
// the Planner Arena database, and the database is read back with SQL.

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "BenchTestSupport.h"

using bench_test::makeDatabase;
using bench_test::query;
using bench_test::runTool;
using bench_test::ScratchDir;

namespace
{
    const std::string kT3 = bench_test::sourceFile("maps/t3_bidirectional.yaml");

    std::string bench(const std::string &planners, int runs, const std::string &log, const std::string &extra = "")
    {
        return "bench '" + kT3 + "' --planners " + planners + " --runs " + std::to_string(runs) +
               " --time-limit 1 --log '" + log + "' " + extra;
    }

    /** seed -> solution length (rounded text as stored) of one planner's solved runs. */
    std::map<std::string, std::string> lengthsBySeed(const ScratchDir &dir, const std::string &db,
                                                      const std::string &planner)
    {
        std::map<std::string, std::string> lengths;
        for (const auto &row : query(dir, db,
                                     "SELECT runs.seed, runs.solution_length, runs.simplified_solution_length FROM runs "
                                     "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id WHERE "
                                     "plannerConfigs.name = 'geometric_" + planner + "' AND runs.solved = 1"))
        {
            const auto bar = row.find('|');
            lengths[row.substr(0, bar)] = row.substr(bar + 1);
        }
        return lengths;
    }
}  // namespace

TEST(BenchCommand, LogBecomesAPlannerArenaDatabase)
{
    ScratchDir dir;
    const auto run = runTool(dir, bench("bgo-rrt-connect,rrt-connect", 3, "t3.log",
                                        "--param rrt-connect.range=5 --seed 7"));
    ASSERT_EQ(run.exitCode, 0) << run.err;
    EXPECT_NE(run.out.find("bgo-rrt-connect: "), std::string::npos) << run.out;
    // stderr is not a terminal: one line per planner, no redrawn bar
    EXPECT_NE(run.err.find("bench: bgo-rrt-connect (1/2): 3 runs"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("bench: rrt-connect (2/2): 3 runs"), std::string::npos) << run.err;
    EXPECT_EQ(run.err.find('\r'), std::string::npos);
    // no stray OMPL console files
    for (const auto &entry : std::filesystem::directory_iterator(dir.path()))
        EXPECT_NE(entry.path().extension(), ".console") << entry.path();

    const auto stats = makeDatabase(dir, {"t3.log"}, "t3.db");
    ASSERT_EQ(stats.exitCode, 0) << stats.out << stats.err;

    const auto counts = query(dir, "t3.db",
                              "SELECT plannerConfigs.name, COUNT(*), SUM(runs.solved), MIN(runs.seed), MAX(runs.seed) "
                              "FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
                              "GROUP BY plannerConfigs.name ORDER BY plannerConfigs.name");
    ASSERT_EQ(counts.size(), 2u);
    EXPECT_EQ(counts[0], "geometric_bgo-rrt-connect|3|3|7|9");
    EXPECT_EQ(counts[1], "geometric_rrt-connect|3|3|7|9");

    // Parameters are the configurations' settings: the scenario's planner: block (range 2) for BGO-RRT-Connect,
    // the --param override for RRTConnect.
    const auto settings = query(dir, "t3.db", "SELECT name, settings FROM plannerConfigs ORDER BY name");
    ASSERT_EQ(settings.size(), 2u);
    EXPECT_NE(settings[0].find("range = 2;"), std::string::npos) << settings[0];
    EXPECT_NE(settings[0].find("attraction = 2;"), std::string::npos) << settings[0];
    EXPECT_NE(settings[1].find("range = 5;"), std::string::npos) << settings[1];

    // Every solved path passed OMPL's check(), which goes through our exact motion validator.
    EXPECT_EQ(query(dir, "t3.db", "SELECT COUNT(*) FROM runs WHERE solved = 1 AND correct_solution = 1"),
              std::vector<std::string>{"6"});
    EXPECT_EQ(query(dir, "t3.db", "SELECT base_seed, total_runs, shard, progress_properties FROM experiments"),
              std::vector<std::string>{"7|3|0/1|0"});
    // progress properties off: Benchmark started no collector, so no progress rows
    EXPECT_EQ(query(dir, "t3.db", "SELECT COUNT(*) FROM progress"), std::vector<std::string>{"0"});
}

TEST(BenchCommand, ShardsMergeIntoTheFullExperimentWithTheSameRuns)
{
    ScratchDir dir;
    ASSERT_EQ(runTool(dir, bench("bgo-rrt-connect,rrt", 5, "all.log", "-q")).exitCode, 0);
    const auto a = runTool(dir, bench("bgo-rrt-connect,rrt", 5, "a.log", "-q --shard 0/2"));
    ASSERT_EQ(a.exitCode, 0) << a.err;
    const auto b = runTool(dir, bench("bgo-rrt-connect,rrt", 5, "b.log", "-q --shard 1/2"));
    ASSERT_EQ(b.exitCode, 0) << b.err;

    ASSERT_EQ(makeDatabase(dir, {"all.log"}, "all.db").exitCode, 0);
    const auto merge = makeDatabase(dir, {"a.log", "b.log"}, "merged.db");
    ASSERT_EQ(merge.exitCode, 0) << merge.err;

    // one configuration per planner (identical settings in both shards), all five runs, each seed once
    EXPECT_EQ(query(dir, "merged.db",
                    "SELECT plannerConfigs.name, COUNT(*), COUNT(DISTINCT runs.seed), GROUP_CONCAT(runs.run) FROM "
                    "(SELECT * FROM runs ORDER BY run) AS runs JOIN plannerConfigs ON runs.plannerid = "
                    "plannerConfigs.id GROUP BY plannerConfigs.id ORDER BY plannerConfigs.name"),
              (std::vector<std::string>{"geometric_bgo-rrt-connect|5|5|0,1,2,3,4", "geometric_rrt|5|5|0,1,2,3,4"}));
    EXPECT_EQ(query(dir, "merged.db", "SELECT shard FROM experiments ORDER BY shard"),
              (std::vector<std::string>{"0/2", "1/2"}));

    // The same seed gives the same path whichever shard ran it (lengths as logged, raw and simplified).
    for (const std::string planner : {"bgo-rrt-connect", "rrt"})
    {
        const auto whole = lengthsBySeed(dir, "all.db", planner);
        EXPECT_EQ(whole.size(), 5u) << planner;
        EXPECT_EQ(lengthsBySeed(dir, "merged.db", planner), whole) << planner;
    }
}

TEST(BenchCommand, RunRIsBgonavPlanWithSeedPlusR)
{
    ScratchDir dir;
    ASSERT_EQ(runTool(dir, bench("rrt-connect,bgo-rrt-connect", 3, "t3.log", "-q --seed 100 --no-simplify")).exitCode,
              0);
    ASSERT_EQ(makeDatabase(dir, {"t3.log"}, "t3.db").exitCode, 0);
    for (const std::string planner : {"rrt-connect", "bgo-rrt-connect"})
    {
        const auto logged = query(dir, "t3.db",
                                  "SELECT runs.solution_length FROM runs JOIN plannerConfigs ON runs.plannerid = "
                                  "plannerConfigs.id WHERE plannerConfigs.name = 'geometric_" + planner +
                                      "' AND runs.seed = 102");
        ASSERT_EQ(logged.size(), 1u);
        const auto plan = runTool(dir, "plan '" + kT3 + "' --planner " + planner + " --seed 102 -q --json p.json");
        ASSERT_EQ(plan.exitCode, 0) << plan.err;
        const auto json = nlohmann::json::parse(bench_test::readText(dir.file("p.json")));
        // the log keeps 6 significant digits (ompl::toString)
        const double planned = json.at("runs").at(0).at("length").get<double>();
        EXPECT_NEAR(std::stod(logged[0]), planned, 1e-5 * planned) << planner;
    }
}

TEST(BenchCommand, ProgressPropertiesOnRecordsThemForEveryPlanner)
{
    ScratchDir dir;
    const auto run = runTool(dir, "bench '" + kT3 + "' --planners rrt-star,rrt-connect --runs 2 --time-limit 0.3 "
                                  "--log p.log -q --progress-properties on");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    ASSERT_EQ(makeDatabase(dir, {"p.log"}, "p.db").exitCode, 0);
    // RRT* reports its own properties, sampled every 50 ms of its 0.3 s runs.
    EXPECT_EQ(query(dir, "p.db",
                    "SELECT plannerConfigs.name, COUNT(progress.time) >= 2, COUNT(progress.best_cost) >= 2 FROM progress "
                    "JOIN runs ON progress.runid = runs.id JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
                    "GROUP BY plannerConfigs.name ORDER BY plannerConfigs.name"),
              (std::vector<std::string>{"geometric_rrt-star|1|1"}));
    // RRTConnect has none and gets the placeholder, so Benchmark runs the collector for it too (its runs end before
    // the first 50 ms sample, so it adds the column but no rows).
    const std::string log = bench_test::readText(dir.file("p.log"));
    const auto block = log.find("geometric_rrt-connect\n");
    ASSERT_NE(block, std::string::npos);
    EXPECT_NE(log.find("progress properties for each run\nbench run INTEGER\ntime REAL\n", block), std::string::npos);
    const auto columns = query(dir, "p.db", "SELECT name FROM pragma_table_info('progress') ORDER BY name");
    EXPECT_NE(std::find(columns.begin(), columns.end(), "bench_run"), columns.end());
    EXPECT_NE(std::find(columns.begin(), columns.end(), "best_cost"), columns.end());
}

TEST(BenchCommand, BadInputIsAClearErrorBeforeAnyRun)
{
    ScratchDir dir;
    struct Case
    {
        std::string args;
        std::string expected;
    };
    const std::string scenario = "'" + kT3 + "' ";
    // 100000 runs: an error found only after the experiment would hit the 120 s guard and fail the test
    const std::string many = " --runs 100000 --time-limit 1 ";
    const std::vector<Case> cases{
        {"bench " + scenario + "--planners rrt-connect,warp-drive" + many + "--log x.log",
         "--planners: unknown planner 'warp-drive'; expected one of: bgo-rrt"},
        {"bench " + scenario + "--planners rrt-connect,rrt-connect" + many + "--log x.log", "listed twice"},
        {"bench " + scenario + "--planners rrt-connect --runs 0 --log x.log", "--runs: must be at least 1"},
        {"bench " + scenario + "--planners rrt-connect" + many + "--log /nonexistent-folder/x.log",
         "/nonexistent-folder/x.log: --log: cannot be written"},
        {"bench " + scenario + "--planners rrt-connect" + many + "--log .", "--log: is a directory"},
        {"bench " + scenario + "--planners rrt-connect" + many + "--log x.log --shard 0/0", "--shard: expected I/N"},
        {"bench " + scenario + "--planners rrt-connect" + many + "--log x.log --shard 3/2", "--shard: expected I/N"},
        {"bench " + scenario + "--planners rrt-connect" + many + "--log x.log --shard one/two", "--shard: expected I/N"},
        {"bench " + scenario + "--planners rrt-connect --runs 2 --log x.log --shard 3/4", "gets none of the 2 runs"},
        {"bench " + scenario + "--planners rrt-connect --runs 5 --time-limit -1 --log x.log",
         "--time-limit: must be a positive number"},
        {"bench " + scenario + "--planners rrt-connect" + many + "--log x.log --memory-limit 0", "--memory-limit"},
        {"bench " + scenario + "--planners rrt-connect" + many + "--log x.log --param rrt.range=2",
         "planner 'rrt' is not in --planners"},
        {"bench " + scenario + "--planners rrt-connect" + many + "--log x.log --param rrt-connect.warp=9",
         "--param rrt-connect.warp: planner 'rrt-connect' has no parameter 'warp'"},
        {"bench " + scenario + "--planners rrt-connect" + many + "--log x.log --param rrt-connect.rnage=9",
         "has no parameter 'rnage' (did you mean 'range'?)"},
        {"bench " + scenario + "--planners rrt-conect" + many + "--log x.log",
         "unknown planner 'rrt-conect' (did you mean 'rrt-connect'?)"},
        {"bench " + scenario + "--planners rrt-connect" + many + "--log x.log --param rrt-connect.range=far",
         "expected a number, got 'far'"},
        {"bench " + scenario + "--planners rrt-connect" + many + "--log x.log --param range=2",
         "expected planner.key=value"},
        {"bench " + scenario + "--planners rrt-connect" + many + "--log x.log --seed 0", "--seed"},
        {"bench " + bench_test::sourceFile("maps/no-such-scenario.yaml") + " --planners rrt-connect" + many +
             "--log x.log",
         "no-such-scenario.yaml"},
    };
    for (const auto &c : cases)
    {
        const auto run = runTool(dir, c.args);
        EXPECT_EQ(run.exitCode, 1) << c.args << "\n" << run.err;
        EXPECT_NE(run.err.find(c.expected), std::string::npos) << c.args << "\n" << run.err;
        EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
        EXPECT_FALSE(std::filesystem::exists(dir.file("x.log"))) << c.args;
    }
}
