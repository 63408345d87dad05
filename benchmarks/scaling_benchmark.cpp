// How planning cost grows with the map: solve time and peak memory of BGO-RRT-Connect, RRTConnect and lattice A*
//   (a) as a random grid map grows from 64x64 to 1024x1024 cells (10 % of the cells blocked, i.i.d., fixed seed;
//       1 cell = 1 m; start and goal near opposite corners; planning radius 1 mm as on the Moving AI maps; A* on the
//       cell-centre lattice, resolution 1 m), and
//   (b) as the number of obstacles grows in a 1000 m x 1000 m box world (10 ... 10000 boxes with sides of 2-6 m at
//       random positions, fixed seed; planning radius 0.5 m; A* resolution 5 m, so its lattice stays the same and
//       only the collision checks get dearer).
// Every measurement runs in a forked child process. Memory, two ways: the C++ heap bytes live at the peak of solve()
// above those live at its start (HeapCounter.h replaces the global operator new/delete; exact), and the peak RSS
// counter reset after building the planner (/proc/self/clear_refs), VmHWM minus VmRSS at the start of solve()
// (whole pages; near zero while the allocator reuses memory it already holds). Time is steady_clock around
// Planner::solve(). The growth exponent is the least-squares slope of log(median) against log(cells) or log(boxes).
//
// usage: scaling_benchmark [--quick] [--runs N] [--time-limit S] [--out FILE.md]
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include "BenchmarkProvenance.h"
#include "BenchmarkStats.h"
#include "HeapCounter.h"
#include "bgonav/harness/Progress.h"
#include "bgonav/harness/BenchSetup.h"
#include "bgonav/ompl_plugins/PlannerRegistry.h"
#include "bgonav/world/OccupancyGrid.h"
#include "bgonav/world/Scenario.h"

namespace ob = ompl::base;

namespace
{
    using bgonav::benchmark::median;
    using bgonav::benchmark::fmt;

    struct Measurement
    {
        int solved{0};
        double seconds{0.0};
        double peakMB{0.0};
        double heapMB{0.0};
        double vertices{0.0};
    };

    long statusKb(const char *key)
    {
        std::ifstream in("/proc/self/status");
        std::string line;
        const std::size_t n = std::strlen(key);
        while (std::getline(in, line))
            if (line.compare(0, n, key) == 0)
                return std::atol(line.c_str() + n);
        return -1;
    }

    struct Problem
    {
        bgonav::Scenario scenario;
        std::shared_ptr<const bgonav::World> world;
        double radius{0.0};
        std::string astarResolution;
    };

    /** One planning run in a child process (fresh heap accounting; a crash or hang cannot take the table down). */
    Measurement measure(const Problem &problem, const std::string &planner, double timeLimit, std::uint32_t seed)
    {
        int fds[2];
        if (::pipe(fds) != 0)
            return {};
        const pid_t pid = ::fork();
        if (pid == 0)
        {
            ::close(fds[0]);
            Measurement m;
            try
            {
                bgonav::reseedOmpl(seed);
                auto setup = bgonav::makeScenarioSetup(problem.scenario, problem.world, problem.radius,
                                                       problem.scenario.start, problem.scenario.goal);
                ob::PlannerPtr p = bgonav::allocatePlanner(planner, setup->getSpaceInformation());
                if (planner == "astar")
                    bgonav::applyPlannerParam(*p, planner, "resolution", problem.astarResolution, true, "", "resolution");
                setup->setPlanner(p);
                setup->setup();
                std::ofstream("/proc/self/clear_refs") << "5";  // reset VmHWM to the current RSS
                const long before = statusKb("VmRSS:");
                bgonav::benchmark::resetHeapPeak();
                const std::size_t heapBefore = bgonav::benchmark::heapLiveBytes();
                const auto t0 = std::chrono::steady_clock::now();
                const ob::PlannerStatus status = p->solve(ob::timedPlannerTerminationCondition(timeLimit));
                m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                m.peakMB = double(statusKb("VmHWM:") - before) / 1024.0;
                m.heapMB = double(bgonav::benchmark::heapPeakBytes() - heapBefore) / (1024.0 * 1024.0);
                m.solved = status == ob::PlannerStatus::EXACT_SOLUTION ? 1 : 0;
                ob::PlannerData data(setup->getSpaceInformation());
                p->getPlannerData(data);
                m.vertices = double(data.numVertices());
            }
            catch (const std::exception &e)
            {
                std::cerr << "child: " << e.what() << std::endl;
                m.solved = -1;
            }
            [[maybe_unused]] auto written = ::write(fds[1], &m, sizeof m);
            ::_exit(0);
        }
        ::close(fds[1]);
        Measurement m;
        m.solved = -1;
        if (pid > 0 && ::read(fds[0], &m, sizeof m) != ssize_t(sizeof m))
            m.solved = -1;
        ::close(fds[0]);
        if (pid > 0)
            ::waitpid(pid, nullptr, 0);
        return m;
    }

    Problem randomGrid(int n, std::uint64_t seed)
    {
        bgonav::OccupancyGrid grid;
        grid.width = grid.height = n;
        grid.occupied.assign(std::size_t(n) * n, 0);
        std::mt19937_64 rng(seed);
        std::bernoulli_distribution blocked(0.10);
        for (auto &cell : grid.occupied)
            cell = blocked(rng) ? 1 : 0;
        for (int c : {1, n - 2})  // keep the 3x3 neighbourhoods of start (1,1) and goal (n-2,n-2) free
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    grid.occupied[std::size_t(c + dy) * n + (c + dx)] = 0;
        Problem p;
        p.scenario.dimension = 2;
        p.scenario.bounds = grid.bounds();
        p.scenario.boxes = bgonav::mergeOccupiedCells(grid);
        const Eigen::Vector2d s = grid.cellCenter(1, 1), g = grid.cellCenter(n - 2, n - 2);
        p.scenario.start = {s.x(), s.y(), 0.0};
        p.scenario.goal = {g.x(), g.y(), 0.0};
        p.scenario.uavRadius = 0.0;
        p.scenario.inflation = 0.0;
        p.world = std::make_shared<const bgonav::World>(p.scenario.makeWorld());
        p.radius = 1e-3;
        p.astarResolution = "1";
        return p;
    }

    Problem boxWorld(int boxes, std::uint64_t seed)
    {
        Problem p;
        p.scenario.dimension = 2;
        p.scenario.bounds.min = {0.0, 0.0, 0.0};
        p.scenario.bounds.max = {1000.0, 1000.0, 0.0};
        p.scenario.start = {5.0, 5.0, 0.0};
        p.scenario.goal = {995.0, 995.0, 0.0};
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> position(0.0, 1000.0), side(2.0, 6.0);
        while (int(p.scenario.boxes.size()) < boxes)
        {
            bgonav::Box b;
            b.min = {position(rng), position(rng), 0.0};
            b.max = b.min + Eigen::Vector3d(side(rng), side(rng), 0.0);
            bool nearEnd = false;
            for (const auto &end : {p.scenario.start, p.scenario.goal})
                nearEnd = nearEnd || (end.x() > b.min.x() - 10 && end.x() < b.max.x() + 10 && end.y() > b.min.y() - 10 &&
                                      end.y() < b.max.y() + 10);
            if (!nearEnd)
                p.scenario.boxes.push_back(b);
        }
        p.scenario.uavRadius = 0.5;
        p.scenario.inflation = 0.0;
        p.world = std::make_shared<const bgonav::World>(p.scenario.makeWorld());
        p.radius = 0.5;
        p.astarResolution = "5";
        return p;
    }

    /** Least-squares slope of log(y) on log(x) (NaN with fewer than two points). */
    double slope(const std::vector<double> &x, const std::vector<double> &y)
    {
        std::vector<std::pair<double, double>> points;
        for (std::size_t i = 0; i < x.size(); ++i)
            if (std::isfinite(y[i]) && y[i] > 0.0)
                points.emplace_back(std::log(x[i]), std::log(y[i]));
        if (points.size() < 2)
            return std::numeric_limits<double>::quiet_NaN();
        double mx = 0, my = 0;
        for (const auto &[a, b] : points)
            mx += a, my += b;
        mx /= double(points.size());
        my /= double(points.size());
        double sxy = 0, sxx = 0;
        for (const auto &[a, b] : points)
            sxy += (a - mx) * (b - my), sxx += (a - mx) * (a - mx);
        return sxy / sxx;
    }

    /** How a fitted exponent reads in words. */
    std::string growthWords(double b)
    {
        if (!std::isfinite(b))
            return "not fitted (fewer than two solved sizes)";
        if (b < -0.1)
            return "falling";
        if (b < 0.25)
            return "nearly flat";
        if (b < 0.8)
            return "sublinear";
        if (b <= 1.2)
            return "about linear";
        if (b < 1.8)
            return "between linear and quadratic";
        if (b <= 2.2)
            return "about quadratic";
        return "faster than quadratic";
    }

    struct Row
    {
        std::string family, size, planner;
        double x{0};  // cells or boxes
        std::size_t boxes{0};
        int solved{0}, runs{0};
        double time{0}, peak{0}, heap{0}, vertices{0};
    };

    struct Options
    {
        int runs = 3;
        double timeLimit = 60.0;  // the sampling planners need about 20-60 s on the 1024 x 1024 grid
        bool quick = false;
        std::string outFile;
    };

    /** \brief Reads the flags into \a o; returns the exit code for a usage error, or -1 to go on. */
    int parseOptions(int argc, char **argv, Options &o)
    {
        for (int i = 1; i < argc; ++i)
        {
            const std::string arg = argv[i];
            if (arg == "--quick")
                o.quick = true;
            else if (arg == "--runs" && i + 1 < argc)
                o.runs = std::max(1, std::atoi(argv[++i]));
            else if (arg == "--time-limit" && i + 1 < argc)
                o.timeLimit = std::atof(argv[++i]);
            else if (arg == "--out" && i + 1 < argc)
                o.outFile = argv[++i];
            else
            {
                std::cerr << "usage: scaling_benchmark [--quick] [--runs N] [--time-limit S] [--out FILE.md]\n";
                return 2;
            }
        }
        return -1;
    }

    const std::vector<std::string> kPlanners{"bgo-rrt-connect", "rrt-connect", "astar"};

    /** \brief Runs every planner on one problem and appends one row per planner. */
    void runProblem(std::vector<Row> &rows, const std::string &family, const std::string &size, double x,
                    const Problem &problem, const Options &o)
    {
        for (const auto &planner : kPlanners)
        {
            const int count = planner == "astar" ? 1 : o.runs;  // A* is deterministic
            std::vector<double> times, peaks, heaps, vertices;
            Row row{family, size, planner, x, problem.scenario.boxes.size()};
            bgonav::Progress progress(family + " " + size + " " + planner, std::size_t(count));
            for (int r = 0; r < count; ++r, progress.advance())
            {
                const Measurement m = measure(problem, planner, o.timeLimit, std::uint32_t(1 + r));
                ++row.runs;
                if (m.solved != 1)
                    continue;
                ++row.solved;
                times.push_back(m.seconds);
                peaks.push_back(m.peakMB);
                heaps.push_back(m.heapMB);
                vertices.push_back(m.vertices);
            }
            progress.finish();
            row.time = median(times);
            row.peak = median(peaks);
            row.heap = median(heaps);
            row.vertices = median(vertices);
            std::cerr << family << " " << size << " " << planner << ": " << row.solved << "/" << row.runs << ", "
                      << fmt("%.1f", row.time * 1000) << " ms" << std::endl;
            rows.push_back(row);
        }
    }

    /** \brief Both families: the growing grids, then the box worlds with more and more boxes. */
    std::vector<Row> runAll(const Options &o)
    {
        const std::vector<int> sizes = o.quick ? std::vector<int>{64, 128} : std::vector<int>{64, 128, 256, 512, 1024};
        const std::vector<int> boxCounts =
            o.quick ? std::vector<int>{10, 100} : std::vector<int>{10, 100, 1000, 10000};
        std::vector<Row> rows;
        for (int n : sizes)
            runProblem(rows, "grid", std::to_string(n) + "x" + std::to_string(n), double(n) * n, randomGrid(n, 7), o);
        for (int k : boxCounts)
            runProblem(rows, "boxes", "1000 m, " + std::to_string(k) + " boxes", double(k), boxWorld(k, 11), o);
        return rows;
    }

    struct Fit
    {
        std::string planner;
        double gridTime, gridMemory, boxTime, boxMemory;
        std::string unsolved;  // sizes without a solved run (left out of the fits)
        std::string gridSteps, boxSteps;  // time exponents between consecutive sizes
    };

    /** \brief The slope between each pair of consecutive sizes: a single power law can hide a knee. */
    std::string steps(const std::vector<double> &x, const std::vector<double> &y)
    {
        std::string text;
        for (std::size_t i = 1; i < x.size(); ++i)
            text += (i > 1 ? ", " : "") + fmt("%.2f", slope({x[i - 1], x[i]}, {y[i - 1], y[i]}));
        return text;
    }

    /** \brief Per planner, the growth exponents of time and heap over both families. */
    std::vector<Fit> fitGrowth(const std::vector<Row> &rows)
    {
        std::vector<Fit> fits;
        for (const auto &planner : kPlanners)
        {
            std::vector<double> gx, gt, gm, bx, bt, bm;
            std::string unsolved;
            for (const auto &r : rows)
            {
                if (r.planner != planner)
                    continue;
                if (r.solved == 0)
                    unsolved += (unsolved.empty() ? "" : ", ") + r.size;
                if (r.family == "grid")
                    gx.push_back(r.x), gt.push_back(r.time), gm.push_back(r.heap);
                else
                    bx.push_back(r.x), bt.push_back(r.time), bm.push_back(r.heap);
            }
            fits.push_back({planner, slope(gx, gt), slope(gx, gm), slope(bx, bt), slope(bx, bm), unsolved,
                            steps(gx, gt), steps(bx, bt)});
        }
        return fits;
    }

    /** \brief The method paragraph and the table of every measured row. */
    void writeRows(std::ostringstream &out, const std::vector<Row> &rows, const Options &o)
    {
        out << "Scaling: " << o.runs << " runs per sampling planner (1 for A*, which is deterministic), time limit "
            << o.timeLimit << " s, medians of the solved runs. (a) Random grids of n x n cells, 10 % blocked (i.i.d., seed "
               "7), 1 cell = 1 m, start and goal near opposite corners, planning radius 1 mm, A* on the cell-centre "
               "lattice (1 m); the FCL world holds the blocked cells merged into boxes. (b) A 1000 m x 1000 m world "
               "with k random boxes of 2-6 m (seed 11), planning radius 0.5 m, A* lattice 5 m (the same lattice for "
               "every k, so only its collision checks get dearer). Every run is a forked child. Memory: \"heap peak "
               "added\" = the most C++ heap bytes live during solve() above those live at its start (every operator "
               "new of the program, OMPL and FCL included; exact); \"RSS peak added\" = VmHWM - VmRSS at the start of "
               "solve() (whole pages; near 0 while the allocator reuses memory it already holds, so it is coarse).\n\n"
            << "| family | map | FCL boxes | planner | solved | median time (ms) | median heap peak added (MB) | median "
               "RSS peak added (MB) | median graph vertices |\n|---|---|---|---|---|---:|---:|---:|---:|\n";
        for (const auto &r : rows)
            out << "| " << r.family << " | " << r.size << " | " << r.boxes << " | " << r.planner << " | " << r.solved
                << "/" << r.runs << " | " << fmt("%.2f", r.time * 1000) << " | " << fmt("%.3f", r.heap) << " | "
                << fmt("%.2f", r.peak) << " | " << fmt("%.0f", r.vertices) << " |\n";
    }

    /** \brief The table of growth exponents and one sentence per planner saying how its cost grows. */
    void writeFits(std::ostringstream &out, const std::vector<Fit> &fits)
    {
        out << "\nGrowth exponent b in cost ~ n^b (least-squares slope of log(median) on log(n) over the solved sizes; "
               "n = cells for the grids, boxes for the box worlds; memory = heap peak added):\n\n"
            << "| planner | grid: time b vs cells | grid: memory b vs cells | boxes: time b vs boxes | boxes: memory b vs "
               "boxes | grid: time b per step (cells x4) | boxes: time b per step (boxes x10) | sizes not solved "
               "(left out of the fit) |\n|---|---:|---:|---:|---:|---|---|---|\n";
        for (const auto &f : fits)
            out << "| " << f.planner << " | " << fmt("%.2f", f.gridTime) << " | " << fmt("%.2f", f.gridMemory) << " | "
                << fmt("%.2f", f.boxTime) << " | " << fmt("%.2f", f.boxMemory) << " | " << f.gridSteps << " | "
                << f.boxSteps << " | " << (f.unsolved.empty() ? std::string("none") : f.unsolved) << " |\n";
        out << "\nHow the cost grows (from the exponents above; on the grids the number of FCL boxes grows with the "
               "cells too, so a sampling planner's time mixes more collision geometry with longer paths):\n\n";
        for (const auto &f : fits)
            out << "- " << f.planner << ": time " << growthWords(f.gridTime) << " in the number of cells (b = "
                << fmt("%.2f", f.gridTime) << "; per fourfold step " << f.gridSteps << "), memory "
                << growthWords(f.gridMemory) << " (b = " << fmt("%.2f", f.gridMemory) << "); in the number of boxes time "
                << growthWords(f.boxTime) << " (b = " << fmt("%.2f", f.boxTime) << "; per tenfold step " << f.boxSteps
                << "), memory "
                << growthWords(f.boxMemory) << " (b = " << fmt("%.2f", f.boxMemory) << ")"
                << (f.unsolved.empty() ? std::string(".")
                                       : "; no run solved " + f.unsolved + " within the limit, so b is fitted without it.")
                << "\n";
    }
}  // namespace

int main(int argc, char **argv)
{
    const bgonav::benchmark::RunStart start;
    Options o;
    if (const int code = parseOptions(argc, argv, o); code >= 0)
        return code;
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const std::vector<Row> rows = runAll(o);
    const std::vector<Fit> fits = fitGrowth(rows);

    std::ostringstream out;
    out << start.provenance(argc, argv, start.wallSeconds()) << "\n\n";
    writeRows(out, rows, o);
    writeFits(out, fits);
    std::cout << out.str();
    if (!o.outFile.empty() && !bgonav::benchmark::writeText(o.outFile, out.str(), "scaling_benchmark"))
        return 1;
    return 0;
}
