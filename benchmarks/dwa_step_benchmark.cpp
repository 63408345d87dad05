// Times one DWA / EA-DWA control step (median, p95, mean over many states) on a 100 m x 100 m map
// with a DistanceField2D as the clearance source, and for comparison the exact World (FCL) source.
// Wall-clock p95/mean include preemption on a shared machine; "cpu median" is thread CPU time.
// Usage: dwa_step_benchmark [steps]   (default 2000 timed steps per row)
#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "bgonav/dwa/DwaController.h"
#include "bgonav/dwa/SpaceTimePlanner.h"
#include "bgonav/world/DistanceField2D.h"
#include "bgonav/world/World.h"

using namespace bgonav;
using namespace bgonav::dwa;

namespace
{
    Box box(double x0, double y0, double x1, double y1)
    {
        Box b;
        b.min = Eigen::Vector3d(x0, y0, -1.0);
        b.max = Eigen::Vector3d(x1, y1, 1.0);
        return b;
    }

    struct Row
    {
        std::string label;
        double median, p95, mean, cpuMedian;
        double candidates, admissible;
    };

    Row run(const std::string &label, const Config &config, const ClearanceSource &source, const World &world,
            int steps)
    {
        DwaController controller(config, source);
        controller.setKeyPoints({{0, 0}, {50, 90}});
        std::mt19937_64 rng(42);
        std::uniform_real_distribution<double> ux(1.0, 99.0), uh(-M_PI, M_PI), uv(0.0, config.max_speed),
            uw(-config.max_yaw_rate, config.max_yaw_rate);
        const std::vector<PerceivedObstacle> movers{{{27.5, 17.5}, {2.5, 2.5}, {0.0, 2.0}},
                                                    {{62.5, 72.5}, {2.5, 2.5}, {2.0, 0.0}}};
        std::vector<double> times, cpu;
        times.reserve(steps);
        cpu.reserve(steps);
        auto threadMs = [] {
            timespec ts;
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
            return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
        };
        double candidates = 0, admissible = 0;
        volatile double sink = 0;
        for (int i = 0; i < steps + 100; ++i)
        {
            UavState s;
            do
            {
                s.x = ux(rng);
                s.y = ux(rng);
            } while (!world.isFree(Eigen::Vector3d(s.x, s.y, 0.0), config.radius + 0.5));
            s.heading = uh(rng);
            s.v = uv(rng);
            s.w = uw(rng);
            const double c0 = threadMs();
            const auto t0 = std::chrono::steady_clock::now();
            const ControlOutput out = controller.step(s, movers);
            const auto t1 = std::chrono::steady_clock::now();
            const double c1 = threadMs();
            sink = sink + out.v;
            if (i < 100)
                continue;  // warm-up
            times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
            cpu.push_back(c1 - c0);
            candidates += out.candidates;
            admissible += out.admissible;
        }
        std::sort(times.begin(), times.end());
        std::sort(cpu.begin(), cpu.end());
        double sum = 0;
        for (double t : times)
            sum += t;
        return Row{label, times[times.size() / 2], times[static_cast<std::size_t>(0.95 * (times.size() - 1))],
                   sum / times.size(), cpu[cpu.size() / 2], candidates / steps, admissible / steps};
    }
    /** One search of the space-time layer (SpaceTimePlanner::plan, forecast included) from random free states
        to a target `reach` metres away, among the two movers as a tracker that has seen nothing yet forecasts them
        (fanning out); median and max ms, and the same over the searches that found nothing. */
    void replanRow(const std::string &label, const Config &config, const ClearanceSource &source, const World &world,
                   double reach, int plans)
    {
        SpaceTimePlanner planner(config, source);
        MoverTracker tracker(config);
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> ux(1.0, 99.0), ua(-M_PI, M_PI), uv(0.0, config.max_speed);
        const std::vector<PerceivedObstacle> movers{{{27.5, 17.5}, {2.5, 2.5}, {0.0, 2.0}, 0},
                                                    {{62.5, 72.5}, {2.5, 2.5}, {2.0, 0.0}, 1}};
        const auto instants = static_cast<std::size_t>(std::ceil(config.spacetime_horizon / config.spacetime_step)) + 1;
        std::vector<double> times;
        std::size_t found = 0, expansions = 0, mostExpansions = 0;
        std::vector<double> failed;
        std::vector<MoverForecast> forecasts;
        for (int i = 0; i < plans; ++i)
        {
            Eigen::Vector2d start, target;
            do
            {
                start = {ux(rng), ux(rng)};
                const double a = ua(rng);
                target = start + reach * Eigen::Vector2d(std::cos(a), std::sin(a));
            } while (!world.isFree(Eigen::Vector3d(start.x(), start.y(), 0.0), config.radius + 0.5) ||
                     !world.isFree(Eigen::Vector3d(target.x(), target.y(), 0.0), config.radius + 0.5));
            const auto t0 = std::chrono::steady_clock::now();
            tracker.forecast(movers, config.spacetime_step, instants, forecasts);
            const SpaceTimePlan plan = planner.plan(start, uv(rng), target, forecasts);
            const auto t1 = std::chrono::steady_clock::now();
            times.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
            found += plan.found ? 1 : 0;
            expansions += plan.expansions;
            mostExpansions = std::max(mostExpansions, plan.expansions);
            if (!plan.found)
                failed.push_back(times.back());
        }
        std::sort(failed.begin(), failed.end());
        std::sort(times.begin(), times.end());
        std::printf("%-52s %10.4f %10.4f %10zu/%d %12.0f %10zu %14.4f %14.4f\n", label.c_str(), times[times.size() / 2],
                    times.back(), found, plans, static_cast<double>(expansions) / plans, mostExpansions,
                    failed.empty() ? 0.0 : failed[failed.size() / 2], failed.empty() ? 0.0 : failed.back());
    }
}  // namespace

int main(int argc, char **argv)
{
    const int steps = argc > 1 ? std::max(10, std::atoi(argv[1])) : 2000;
    Bounds bounds = box(0, 0, 100, 100);
    std::vector<Box> boxes;
    // A T5-like clutter: a grid of 6 m blocks with 9 m streets.
    for (double x = 8; x < 95; x += 15)
        for (double y = 8; y < 95; y += 15)
            boxes.push_back(box(x, y, x + 6, y + 6));
    World world(2, bounds, boxes);
    DistanceField2D field(world, 0.25);

    Config eaT5 = makePreset("ea-dwa");  // thesis T5/T6: v_max 6, w_max pi/4, r1 5, r2 2
    setParameter(eaT5, "max_speed", 6.0);
    setParameter(eaT5, "max_yaw_rate", M_PI / 4);
    setParameter(eaT5, "r1", 5.0);
    Config dwaT5 = makePreset("dwa");
    setParameter(dwaT5, "max_speed", 6.0);
    setParameter(dwaT5, "max_yaw_rate", M_PI / 4);
    Config eaT4 = makePreset("ea-dwa");
    // Random states far from the goal would have their v window collapsed by the goal-approach cap; switch it
    // off so every row samples full windows (the candidates column shows the count actually evaluated).
    for (Config *c : {&eaT5, &dwaT5, &eaT4})
        setParameter(*c, "goal_approach", 0.0);
    Config eaT4NoLayer = eaT4;
    setParameter(eaT4NoLayer, "spacetime_layer", 0.0);
    Config eaT5NoLayer = eaT5;
    setParameter(eaT5NoLayer, "spacetime_layer", 0.0);
    Config ea1600 = eaT5;
    setParameter(ea1600, "v_samples", 40.0);
    setParameter(ea1600, "w_samples", 41.0);

    std::printf("DWA step time, %d random free states on a 100x100 m map (%zu boxes), 2 movers, horizon 3 s, "
                "sub-step 0.1 s, one thread\n",
                steps, boxes.size());
    std::printf("%-44s %10s %10s %10s %12s %11s %11s\n", "configuration", "median ms", "p95 ms", "mean ms",
                "cpu median", "candidates", "admissible");
    const std::vector<Row> rows{
        run("ea-dwa T5 20x21, DistanceField2D 0.25 m", eaT5, field, world, steps),
        run("ea-dwa T5 20x21, space-time layer off", eaT5NoLayer, field, world, steps),
        run("ea-dwa T4 20x21, DistanceField2D 0.25 m", eaT4, field, world, steps),
        run("ea-dwa T4 20x21, space-time layer off", eaT4NoLayer, field, world, steps),
        run("dwa    T5 20x21, DistanceField2D 0.25 m", dwaT5, field, world, steps),
        run("ea-dwa T5 40x41, DistanceField2D 0.25 m", ea1600, field, world, steps),
        run("ea-dwa T5 20x21, World (FCL exact)", eaT5, world, world, std::max(10, steps / 10)),
    };
    for (const Row &r : rows)
        std::printf("%-44s %10.4f %10.4f %10.4f %12.4f %11.1f %11.1f\n", r.label.c_str(), r.median, r.p95, r.mean,
                    r.cpuMedian, r.candidates, r.admissible);
    std::printf("\nOne re-plan of the space-time layer (forecast + search), random starts and targets\n");
    std::printf("%-52s %10s %10s %12s %12s %10s %14s %14s\n", "configuration", "median ms", "max ms", "found",
                "expansions", "most exp.", "failed median", "failed max ms");
    const int plans = std::max(20, steps / 10);
    replanRow("T5 limits, target 10 m away", eaT5, field, world, 10.0, plans);
    replanRow("T5 limits, target 30 m away", eaT5, field, world, 30.0, plans);
    replanRow("T4 limits, target 10 m away", eaT4, field, world, 10.0, plans);
    return 0;
}
