// Closed-loop figures of the thesis's dynamic experiments, measured with the simulator:
//   T4  (maps/t4_dynamic_small.yaml)   pure local planning (--global none), DWA vs EA-DWA
//   T6  (maps/t6_fusion_dynamic.yaml)  BGO-RRT-Connect + DWA vs + EA-DWA (and T5, static, for reference)
//   PythonRobotics DWA demo replica (maps/pythonrobotics_dwa.yaml), classic DWA, --global none
// Usage: sim_benchmark [runs (default 100)] [first seed (default 1)]
// Means are over successful runs where marked (S), over all runs otherwise. Compute times are wall clock
// (steady_clock) on this machine; sim time is simulated seconds.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <ompl/util/Console.h>

#include "bgonav/harness/Progress.h"
#include "bgonav/harness/Metrics.h"
#include "bgonav/harness/SimRunner.h"
#include "bgonav/world/Errors.h"

using namespace bgonav::harness;

namespace
{
    struct Row
    {
        std::string label;
        Summary summary;
        double meanSteps{0.0};
        double meanMinClearance{0.0};
    };

    Row measure(const std::string &file, const std::string &global, const std::string &local, int runs,
                std::uint64_t seed)
    {
        SimRequest request;
        request.global = global;
        request.local = local;
        SimRunner runner(loadSimScenario(std::string(BGONAV_SOURCE_DIR) + "/" + file), request);
        std::vector<RunResult> results;
        Row row;
        row.label = global + " + " + local;
        bgonav::Progress progress(row.label, std::size_t(runs));
        for (int i = 0; i < runs; ++i)
        {
            results.push_back(runner.run(seed + std::uint64_t(i)));
            row.meanSteps += results.back().steps;
            row.meanMinClearance += results.back().minClearance();
            progress.advance();
        }
        progress.finish();
        row.summary = summarize(results);
        row.meanSteps /= runs;
        row.meanMinClearance /= runs;
        return row;
    }

    void header(const std::string &title, int runs)
    {
        std::printf("\n%s, %d runs\n", title.c_str(), runs);
        std::printf("%-26s %7s %9s %10s %10s %11s %10s %9s %9s %11s %10s\n", "algorithm", "success", "collided",
                    "timeouts", "length(S)", "sim time(S)", "turn(S)", "steps", "min clr", "step med ms",
                    "step max");
    }

    void print(const Row &r)
    {
        const Summary &s = r.summary;
        std::printf("%-26s %7d %9d %10d %10.2f %11.1f %10.1f %9.0f %9.2f %11.3f %10.3f\n", r.label.c_str(),
                    s.successes, s.collisionRuns, s.timeouts, s.meanPathLength, s.meanSimTime, s.meanTotalTurnDeg,
                    r.meanSteps, r.meanMinClearance, s.stepMedianMs, s.stepMaxMs);
    }
}  // namespace

int main(int argc, char **argv)
{
    const int runs = argc > 1 ? std::atoi(argv[1]) : 100;
    const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
    if (runs < 1 || seed < 1)
    {
        std::fprintf(stderr, "usage: sim_benchmark [runs >= 1] [seed >= 1]\n");
        return 2;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // OMPL's per-solve chatter would drown the tables
    try
    {
        header("T4: 10 x 10 m, four moving obstacles, no global planner (thesis 4.5)", runs);
        print(measure("maps/t4_dynamic_small.yaml", "none", "dwa", runs, seed));
        print(measure("maps/t4_dynamic_small.yaml", "none", "ea-dwa", runs, seed));

        header("T5: 100 x 100 m, static only (thesis 4.6)", runs);
        print(measure("maps/t5_fusion_static.yaml", "bgo-rrt-connect", "dwa", runs, seed));
        print(measure("maps/t5_fusion_static.yaml", "bgo-rrt-connect", "ea-dwa", runs, seed));

        header("T6: T5 + two 5 x 5 m movers at 2 m/s (thesis 4.6)", runs);
        print(measure("maps/t6_fusion_dynamic.yaml", "bgo-rrt-connect", "dwa", runs, seed));
        print(measure("maps/t6_fusion_dynamic.yaml", "bgo-rrt-connect", "ea-dwa", runs, seed));

        header("PythonRobotics DWA demo replica (deterministic: one run)", 1);
        print(measure("maps/pythonrobotics_dwa.yaml", "none", "dwa", 1, seed));
    }
    catch (const bgonav::InputError &e)
    {
        std::fprintf(stderr, "sim_benchmark: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
