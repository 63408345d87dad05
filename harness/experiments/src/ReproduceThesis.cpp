// The thesis's tables T1-T6 (docs/thesis.md): rows, columns and the published numbers. These numbers are
// citations of the thesis (sections 3.4, 4.2, 4.5, 4.6), printed beside ours as the reference; they are
// never used as results.
#include <optional>

#include "bgonav/harness/Reproduce.h"

namespace bgonav::reproduce
{
    namespace
    {
        using Opt = std::optional<double>;
        const Opt none = std::nullopt;

        Row row(std::string algorithm, std::string planner, std::string local, std::vector<Opt> thesis)
        {
            Row r;
            r.algorithm = std::move(algorithm);
            r.planner = std::move(planner);
            r.local = std::move(local);
            r.thesis = std::move(thesis);
            return r;
        }

        // Column(key, title, thesis unit, our unit, count, hasThesis, decimals)
        Column col(std::string key, std::string title, std::string thesisUnit, std::string oursUnit, bool count,
                   bool hasThesis, int decimals)
        {
            Column c;
            c.key = std::move(key);
            c.title = std::move(title);
            c.thesisUnit = std::move(thesisUnit);
            c.oursUnit = std::move(oursUnit);
            c.count = count;
            c.hasThesis = hasThesis;
            c.decimals = decimals;
            return c;
        }

        std::vector<Column> staticColumns()
        {
            return {col("nodes", "nodes", "", "", false, true, 0), col("time_ms", "planning time", "s", "ms", false, true, 3),
                    col("failures", "failures", "", "", true, true, 0), col("length", "path length", "m", "m", false, false, 1)};
        }

        const char *reconstructed =
            "The map is a reconstruction (the thesis prints sizes, start, goal and step, not the obstacle layout, "
            "[thesis.md](thesis.md) §13): compare rankings and ratios, not absolute figures.";
        const char *fasterTimes =
            "Our times are a C++/OMPL implementation's compute times in milliseconds; the thesis's are seconds from "
            "a much slower implementation ([thesis.md](thesis.md) §14), so only the ratios between algorithms are "
            "comparable.";
        const char *routeTurn =
            "The key-point route's own turning (successful runs) is the turn from the start heading into the route "
            "the controller is given (the global path's key points, thesis 4.4) plus the turn at each of its "
            "corners: what flying that route exactly, turning on the spot at every key point, would take. The map "
            "and the global planner set it; the flown turning above it is the controller's (overshoot at corners, "
            "and in T6 the dodges), below it the corners the controller rounds off.";
        const char *simTime =
            "The thesis's \"planning time\" of the closed-loop runs (e.g. 172.7 s) can only be the simulated time to "
            "reach the goal ([thesis.md](thesis.md) §12); we report it as *flight time* and, separately, the real "
            "compute time (global planning + every control step).";
    }  // namespace

    std::vector<Table> thesisTables()
    {
        std::vector<Table> tables;

        Table t1;
        t1.id = "T1";
        t1.section = "3.4";
        t1.title = "Narrow corridor, 100 x 100, (10,15) -> (90,85), mu = 2, alpha = 2";
        t1.mapFile = "t1_narrow_corridor.yaml";
        t1.columns = staticColumns();
        t1.rows = {row("A*", "astar", "", {3776, 34.51, 0, none}), row("RRT", "rrt", "", {1014, 13.49, 9, none}),
                   row("ACO", "aco", "", {none, 9.45, 12, none}), row("BGO-RRT", "bgo-rrt", "", {709, 6.82, 0, none})};
        t1.proposed = 3;
        t1.figure = "t1_narrow_corridor.svg";
        t1.notes = {reconstructed, fasterTimes};
        tables.push_back(t1);

        Table t2 = t1;
        t2.id = "T2";
        t2.title = "Complex obstacles, 50 x 50, (0,0) -> (45,20), mu = 1, alpha = 1";
        t2.mapFile = "t2_complex_obstacles.yaml";
        t2.rows = {row("A*", "astar", "", {702, 16.19, 0, none}), row("RRT", "rrt", "", {866, 9.29, 2, none}),
                   row("ACO", "aco", "", {none, 8.32, 0, none}), row("BGO-RRT", "bgo-rrt", "", {654, 7.62, 0, none})};
        t2.figure = "t2_complex_obstacles.svg";
        tables.push_back(t2);

        Table t3;
        t3.id = "T3";
        t3.section = "4.2";
        t3.title = "BGO-RRT-Connect, 100 x 100, (0,0) -> (85,30), u = 2, alpha = 2";
        t3.mapFile = "t3_bidirectional.yaml";
        t3.columns = {col("nodes", "nodes", "", "", false, true, 0), col("length", "path length", "m", "m", false, true, 1),
                      col("time_ms", "planning time", "s", "ms", false, true, 3),
                      col("failures", "failures", "", "", true, true, 0)};
        t3.rows = {row("RRT", "rrt", "", {796, 143.8, 6.65, 3}), row("RRT-Connect", "rrt-connect", "", {316, 125.3, 1.64, 0}),
                   row("BGO-RRT", "bgo-rrt", "", {242, 127.9, 1.35, 0}),
                   row("BGO-RRT-Connect", "bgo-rrt-connect", "", {125, 118.7, 0.98, 0})};
        t3.proposed = 3;
        t3.figure = "t3_bidirectional.svg";
        t3.notes = {reconstructed, fasterTimes};
        tables.push_back(t3);

        Table t4;
        t4.id = "T4";
        t4.section = "4.5";
        t4.title = "EA-DWA vs DWA, 10 x 10 m, four moving obstacles, (0,0) -> (10,8), no global planner";
        t4.mapFile = "t4_dynamic_small.yaml";
        t4.simulated = true;
        t4.thesisRuns = 10;
        t4.columns = {col("length", "path length", "m", "m", false, true, 2),
                      col("sim_time", "flight time", "s", "s", false, true, 1),
                      col("compute_ms", "compute time (all runs)", "", "ms", false, false, 1),
                      col("turn", "total turning angle", "deg", "deg", false, true, 1),
                      col("collision_runs", "collisions (runs)", "", "", true, true, 0),
                      col("failures", "failures (all causes)", "", "", true, false, 0)};
        t4.rows = {row("DWA", "none", "dwa", {14.55, 54.7, none, 95, 4, none}),
                   row("EA-DWA", "none", "ea-dwa", {13.64, 43.2, none, 68, 0, none})};
        t4.proposed = 1;
        t4.figure = "t4_dynamic_small.svg";
        t4.notes = {reconstructed, simTime,
                    "The thesis ran 10 runs; we run more (the seed shifts the obstacles' phases). Its collisions "
                    "column counts failed runs; ours counts runs with at least one contact (a run ends at the first), "
                    "and failures add the runs that timed out."};
        tables.push_back(t4);

        Table t5;
        t5.id = "T5";
        t5.section = "4.6";
        t5.title = "Fusion, 100 x 100 m, static obstacles only, (0,0) -> (50,90)";
        t5.mapFile = "t5_fusion_static.yaml";
        t5.simulated = true;
        t5.thesisRuns = 10;
        t5.columns = {col("sim_time", "flight time", "s", "s", false, true, 1),
                      col("compute_ms", "compute time (all runs)", "", "ms", false, false, 1),
                      col("length", "path length", "m", "m", false, true, 1),
                      col("turn", "total turning angle", "deg", "deg", false, true, 1),
                      col("route_turn", "key-point route's own turning", "", "deg", false, false, 1),
                      col("failures", "failures", "", "", true, false, 0)};
        t5.rows = {row("BGO-RRT-Connect + DWA", "bgo-rrt-connect", "dwa", {187.2, none, 142.5, 426.5, none, none}),
                   row("APF-RRT + APF (ref. [57])", "apf-rrt", "apf", {174.3, none, 132.9, 497.2, none, none}),
                   row("A* + DWA (ref. [58])", "astar", "dwa", {186.1, none, 124.7, 161.5, none, none}),
                   row("BGO-RRT-Connect + EA-DWA", "bgo-rrt-connect", "ea-dwa", {172.7, none, 128.4, 103.6, none, none})};
        t5.proposed = 3;
        t5.figure = "t5_fusion_static.svg";
        t5.notes = {reconstructed, simTime,
                    "References [57] and [58] are not available to us: [57] is rebuilt as APF-RRT (RRT steered by "
                    "the thesis's potential field) flown by the APF controller, [58] as lattice A* flown by DWA. "
                    "The thesis prints no failures for this table; ours are an extra column.",
                    routeTurn};
        tables.push_back(t5);

        Table t6 = t5;
        t6.id = "T6";
        t6.title = "Fusion, T5 + two 5 x 5 m obstacles at 2 m/s, (0,0) -> (50,90)";
        t6.mapFile = "t6_fusion_dynamic.yaml";
        t6.columns.back().hasThesis = true;
        t6.rows = {row("BGO-RRT-Connect + DWA", "bgo-rrt-connect", "dwa", {196.5, none, 168.3, 483.4, none, 3}),
                   row("APF-RRT + APF (ref. [57])", "apf-rrt", "apf", {185.7, none, 147.7, 455.2, none, 0}),
                   row("A* + DWA (ref. [58])", "astar", "dwa", {194.5, none, 143.5, 257.0, none, 1}),
                   row("BGO-RRT-Connect + EA-DWA", "bgo-rrt-connect", "ea-dwa", {178.1, none, 140.7, 253.0, none, 0})};
        t6.figure = "t6_fusion_dynamic.svg";
        t6.notes = {reconstructed, simTime,
                    "The thesis ran 10 runs; we run more, each with the movers' phases drawn from the run's seed. "
                    "[57] and [58] are rebuilt as in T5.",
                    routeTurn};
        tables.push_back(t6);
        return tables;
    }
}  // namespace bgonav::reproduce
