// First path on random forests: BGO-RRT-Connect (defaults) against OMPL's RRTConnect + PathSimplifier::simplifyMax,
// set up as a plain OMPL program would (RealVectorStateSpace 2D, bgonav::useWorld's exact segment-box validator),
// in the same process, interleaved run by run (the order of the two alternates).
//
// A layout is 100 x 100 m with 40-120 axis-aligned boxes of 1-8 m (the thesis's "complex obstacles" scenario),
// start and goal in opposite corners and kept free; a layout with no path is drawn again. For each layout: the
// median time to the first returned path (BGO: solve(); RRTConnect: solve() + simplifyMax()) and the median length
// relative to the visibility-graph reference (bgonav::shortestPathLength2D), then the ratio BGO / RRTConnect.
// Overall: pooled medians over every run and the median of the per-layout time ratios. BGO's post-processing
// stage times (PostProcessingTimes, steady clock) are summed over its runs; "trees" is solve() minus them.
//
// usage: forest_first_path_benchmark [--layouts N] [--runs N] [--seed S] [--quick] [--bgo-only] [--param K=V]...
//   defaults: 24 layouts, 50 runs per layout, layout seeds S .. S+N-1 (S = 1). --quick: 4 layouts, 10 runs.
//   --bgo-only skips RRTConnect (for profiling BGO alone); --param sets a BGO-RRT-Connect parameter.
//   --breakdown: after each timed run, the returned path's homotopy class against the reference's and its converged
//   local optimum (ForestHomotopy.h), to split the excess length into slack within the class and the class.

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "BenchmarkStats.h"
#include "ForestHomotopy.h"
#include "bgonav/harness/BenchSetup.h"
#include "bgonav/ompl_plugins/BGORRTConnect.h"
#include "bgonav/ompl_plugins/WorldValidity.h"
#include "bgonav/world/VisibilityGraph.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    constexpr double kSide = 100.;
    constexpr double kRadius = 0.5;
    constexpr double kCornerInset = 2.;  // start and goal sit this far from the corners
    constexpr double kKeepFree = 3.;     // no box comes closer than this to start or goal
    constexpr double kBudget = 5.;       // per solve, seconds; only guards against a run that would not end

    struct Layout
    {
        std::uint32_t seed{0};
        std::shared_ptr<const bgonav::World> world;
        Eigen::Vector3d start, goal;
        double reference{0.};
        bgonav::benchmark::HomotopyWord referenceWord;  // the reference path's class (ForestHomotopy.h)
    };

    bgonav::Box box2(double x0, double y0, double x1, double y1)
    {
        bgonav::Box b;
        b.min = {x0, y0, 0.};
        b.max = {x1, y1, 0.};
        return b;
    }

    double distanceToBox(const Eigen::Vector3d &p, const bgonav::Box &b)
    {
        const double dx = std::max({b.min.x() - p.x(), 0., p.x() - b.max.x()});
        const double dy = std::max({b.min.y() - p.y(), 0., p.y() - b.max.y()});
        return std::hypot(dx, dy);
    }

    /** The layout of `seed`, or one with world == null when it has no path. */
    Layout drawLayout(std::uint32_t seed)
    {
        std::mt19937 rng(seed);
        std::uniform_int_distribution<int> count(40, 120);
        std::uniform_real_distribution<double> size(1., 8.), centre(0., kSide);
        Layout layout;
        layout.seed = seed;
        layout.start = {kCornerInset, kCornerInset, 0.};
        layout.goal = {kSide - kCornerInset, kSide - kCornerInset, 0.};
        std::vector<bgonav::Box> boxes;
        const int n = count(rng);
        while (static_cast<int>(boxes.size()) < n)
        {
            const double cx = centre(rng), cy = centre(rng), w = size(rng), h = size(rng);
            const bgonav::Box b = box2(std::max(0., cx - w / 2), std::max(0., cy - h / 2), std::min(kSide, cx + w / 2),
                                       std::min(kSide, cy + h / 2));
            if (b.max.x() - b.min.x() < 0.5 || b.max.y() - b.min.y() < 0.5)
                continue;
            if (distanceToBox(layout.start, b) < kKeepFree || distanceToBox(layout.goal, b) < kKeepFree)
                continue;
            boxes.push_back(b);
        }
        auto world = std::make_shared<bgonav::World>(2, box2(0., 0., kSide, kSide), std::move(boxes));
        const bgonav::ReferencePath reference =
            bgonav::shortestReferencePath2D(*world, layout.start, layout.goal, kRadius);
        layout.reference = reference.length;
        if (std::isfinite(layout.reference))
        {
            layout.referenceWord = bgonav::benchmark::homotopyWord(*world, reference.points);
            layout.world = std::move(world);
        }
        return layout;
    }

    struct Run
    {
        double seconds{std::numeric_limits<double>::infinity()};
        double relativeLength{std::numeric_limits<double>::infinity()};
        bool valid{false};
        // --breakdown only: the converged local optimum of the returned path, relative to the reference, and
        // whether the returned path and that optimum are in the reference's class.
        double relativeOptimum{std::numeric_limits<double>::quiet_NaN()};
        bool referenceClass{false}, optimumInClass{false};
    };

    bool pathFree(const bgonav::World &world, const og::PathGeometric &path)
    {
        const auto &space = *path.getSpaceInformation()->getStateSpace();
        for (std::size_t i = 1; i < path.getStateCount(); ++i)
            if (!world.isSegmentFree(bgonav::statePosition(space, path.getState(i - 1)),
                                     bgonav::statePosition(space, path.getState(i)), kRadius))
                return false;
        return path.getStateCount() >= 2;
    }

    using Params = std::vector<std::pair<std::string, std::string>>;

    /** One run; bgo selects BGO-RRT-Connect (stage times added to *times), else RRTConnect + simplifyMax. */
    Run runOnce(const Layout &layout, bool bgo, std::uint32_t seed, const Params &params,
                bgonav::PostProcessingTimes *times, bool breakdown)
    {
        bgonav::reseedOmpl(seed);
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0., kSide);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        bgonav::useWorld(si, layout.world, kRadius);
        si->setup();
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<> start(space), goal(space);
        start[0] = layout.start.x();
        start[1] = layout.start.y();
        goal[0] = layout.goal.x();
        goal[1] = layout.goal.y();
        pdef->setStartAndGoalStates(start, goal);
        ob::PlannerPtr planner;
        if (bgo)
        {
            auto p = std::make_shared<bgonav::BGORRTConnect>(si);
            p->setPostProcessingTimes(times);
            for (const auto &[key, value] : params)
                if (!p->params().setParam(key, value))
                {
                    std::cerr << "error: --param " << key << "=" << value << " refused by BGORRTConnect\n";
                    std::exit(2);
                }
            planner = p;
        }
        else
            planner = std::make_shared<og::RRTConnect>(si);
        planner->setProblemDefinition(pdef);
        planner->setup();
        og::PathSimplifier simplifier(si);

        Run run;
        const auto t0 = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(kBudget));
        if (status != ob::PlannerStatus::EXACT_SOLUTION)
            return run;
        og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
        if (!bgo)
            simplifier.simplifyMax(path);
        run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        run.relativeLength = path.length() / layout.reference;
        run.valid = pathFree(*layout.world, path);
        if (breakdown)
        {
            namespace bb = bgonav::benchmark;
            const bb::HomotopyWord word = bb::homotopyWord(*layout.world, bb::pathPoints(path));
            run.referenceClass = word == layout.referenceWord;
            bb::convergedLocalOptimum(path);
            run.relativeOptimum = path.length() / layout.reference;
            run.optimumInClass = bb::homotopyWord(*layout.world, bb::pathPoints(path)) == word;
        }
        return run;
    }

    struct Sample
    {
        std::vector<double> seconds, relativeLength, relativeOptimum;
        int invalid{0}, referenceClass{0}, optimumInClass{0};
        void add(const Run &run)
        {
            seconds.push_back(run.seconds);
            relativeLength.push_back(run.relativeLength);
            invalid += run.valid ? 0 : 1;
            relativeOptimum.push_back(run.relativeOptimum);
            referenceClass += run.referenceClass ? 1 : 0;
            optimumInClass += run.optimumInClass ? 1 : 0;
        }
    };

    /** Per-run stage times of BGO's runs: "trees" is solve() minus post-processing. */
    struct StageSamples
    {
        std::vector<double> trees, prune, tighten, spline, validity, repair, revalidation, repairRounds;
        void add(double solveSeconds, const bgonav::PostProcessingTimes &t)
        {
            trees.push_back(solveSeconds - t.total());
            prune.push_back(t.prune);
            tighten.push_back(t.tighten);
            spline.push_back(t.spline);
            validity.push_back(t.splineValidity);
            repair.push_back(t.repair);
            revalidation.push_back(t.revalidation);
            repairRounds.push_back(static_cast<double>(t.repairRounds));
        }
    };

    double sum(const std::vector<double> &v)
    {
        double s = 0.;
        for (double x : v)
            s += x;
        return s;
    }

    void printStages(const StageSamples &s)
    {
        const double all = sum(s.trees) + sum(s.prune) + sum(s.tighten) + sum(s.spline) + sum(s.validity) +
                           sum(s.repair) + sum(s.revalidation);
        std::printf("\nBGO-RRT-Connect stages over %zu runs (median us per run; share of the summed solve() time):\n",
                    s.trees.size());
        auto row = [&](const char *name, const std::vector<double> &v)
        {
            std::printf("  %-26s %9.1f  %5.1f %%\n", name, 1e6 * bgonav::benchmark::median(v),
                        100. * sum(v) / all);
        };
        row("trees + connection", s.trees);
        row("pruning", s.prune);
        row("tightening", s.tighten);
        row("spline (first round)", s.spline);
        row("spline validity", s.validity);
        row("repair rounds", s.repair);
        row("re-validation (discrete)", s.revalidation);
        std::printf("  repair rounds per run (median): %.1f\n", bgonav::benchmark::median(s.repairRounds));
    }

    struct Options
    {
        int layouts = 24, runs = 50;
        std::uint32_t seed = 1;
        bool bgoOnly = false;
        bool breakdown = false;
        Params params;
    };

    /** \brief Reads the command line into \a o; returns the exit code of a usage error, or -1 to go on. */
    int parseOptions(int argc, char **argv, Options &o)
    {
        for (int i = 1; i < argc; ++i)
        {
            const std::string arg = argv[i];
            const bool hasValue = i + 1 < argc;
            if (arg == "--layouts" && hasValue)
                o.layouts = std::atoi(argv[++i]);
            else if (arg == "--runs" && hasValue)
                o.runs = std::atoi(argv[++i]);
            else if (arg == "--seed" && hasValue)
                o.seed = static_cast<std::uint32_t>(std::atol(argv[++i]));
            else if (arg == "--quick")
            {
                o.layouts = 4;
                o.runs = 10;
            }
            else if (arg == "--bgo-only")
                o.bgoOnly = true;
            else if (arg == "--breakdown")
                o.breakdown = true;
            else if (arg == "--param" && hasValue)
            {
                const std::string kv = argv[++i];
                const auto eq = kv.find('=');
                if (eq == std::string::npos)
                {
                    std::cerr << "error: --param expects KEY=VALUE, got '" << kv << "'\n";
                    return 2;
                }
                o.params.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
            }
            else
            {
                std::cerr << "error: unknown or incomplete argument '" << arg
                          << "'\nusage: forest_first_path_benchmark [--layouts N] [--runs N] [--seed S] [--quick] "
                          << "[--bgo-only] [--breakdown] [--param K=V]...\n";
                return 2;
            }
        }
        if (o.layouts < 1 || o.runs < 1 || o.seed < 1)
        {
            std::cerr << "error: --layouts and --runs must be >= 1 and --seed >= 1\n";
            return 2;
        }
        return -1;
    }

    /** \brief Both planners' samples over all layouts, the per-layout time ratios and BGO's stage times. */
    struct Totals
    {
        Sample bgo, rrtc;
        std::vector<double> timeRatios;
        StageSamples stages;
    };

    void append(Sample &all, const Sample &one)
    {
        all.seconds.insert(all.seconds.end(), one.seconds.begin(), one.seconds.end());
        all.relativeLength.insert(all.relativeLength.end(), one.relativeLength.begin(), one.relativeLength.end());
        all.invalid += one.invalid;
        all.relativeOptimum.insert(all.relativeOptimum.end(), one.relativeOptimum.begin(), one.relativeOptimum.end());
        all.referenceClass += one.referenceClass;
        all.optimumInClass += one.optimumInClass;
    }

    /** \brief Mean excess over the reference split into slack within the path's class (length over its converged
        local optimum) and the class (local optimum over the reference), with the share of runs in the
        reference's class; --breakdown only. */
    void printBreakdown(const char *name, const Sample &s)
    {
        if (s.seconds.empty())
            return;
        double slack = 0., cls = 0.;
        for (std::size_t i = 0; i < s.relativeLength.size(); ++i)
        {
            slack += s.relativeLength[i] - s.relativeOptimum[i];
            cls += s.relativeOptimum[i] - 1.;
        }
        const double n = static_cast<double>(s.relativeLength.size());
        std::printf("  %-20s length %.4f, local optimum %.4f (medians); mean excess %.4f = within class %.4f + class "
                    "%.4f; in the reference's class %d of %zu; optimum kept the class %d\n",
                    name, bgonav::benchmark::median(s.relativeLength), bgonav::benchmark::median(s.relativeOptimum),
                    (slack + cls) / n, slack / n, cls / n, s.referenceClass, s.relativeLength.size(), s.optimumInClass);
    }

    /** \brief The runs of one layout, the two planners interleaved (alternating which goes first), and its table line. */
    void runLayout(const Layout &layout, const Options &o, Totals &totals)
    {
        Sample bgo, rrtc;
        for (int r = 0; r < o.runs; ++r)
        {
            const std::uint32_t runSeed = 1000u * layout.seed + static_cast<std::uint32_t>(r) + 1u;
            const bool bgoFirst = r % 2 == 0;
            for (int k = 0; k < 2; ++k)
            {
                const bool isBgo = (k == 0) == bgoFirst;
                if (!isBgo && o.bgoOnly)
                    continue;
                bgonav::PostProcessingTimes times;
                const Run run = runOnce(layout, isBgo, runSeed, o.params, isBgo ? &times : nullptr, o.breakdown);
                (isBgo ? bgo : rrtc).add(run);
                if (isBgo && std::isfinite(run.seconds))
                    totals.stages.add(run.seconds, times);
            }
        }
        const double tb = bgonav::benchmark::median(bgo.seconds), tr = bgonav::benchmark::median(rrtc.seconds);
        totals.timeRatios.push_back(tb / tr);
        std::printf("%-6u %5zu %9.2f | %10.3f %10.3f %7.2f | %8.4f %8.4f%s\n", layout.seed,
                    layout.world->obstacles().size(), layout.reference, 1e3 * tb, 1e3 * tr, tb / tr,
                    bgonav::benchmark::median(bgo.relativeLength), bgonav::benchmark::median(rrtc.relativeLength),
                    bgo.invalid + rrtc.invalid ? "  (invalid paths!)" : "");
        if (o.breakdown)
        {
            printBreakdown("BGO-RRT-Connect", bgo);
            printBreakdown("RRTC + simplifyMax", rrtc);
        }
        append(totals.bgo, bgo);
        append(totals.rrtc, rrtc);
    }

    /** \brief The pooled times and lengths over every layout, then BGO's stage times. */
    void printSummary(const Totals &totals, bool breakdown)
    {
        const double tb = bgonav::benchmark::median(totals.bgo.seconds),
                     tr = bgonav::benchmark::median(totals.rrtc.seconds);
        std::printf("\noverall (%zu runs each): BGO %.3f ms, RRTC + simplifyMax %.3f ms, pooled ratio %.2f; median of "
                    "the per-layout ratios %.2f\n",
                    totals.bgo.seconds.size(), 1e3 * tb, 1e3 * tr, tb / tr,
                    bgonav::benchmark::median(totals.timeRatios));
        std::printf("length / reference (median): BGO %.4f, RRTC + simplifyMax %.4f; invalid paths: BGO %d, RRTC %d\n",
                    bgonav::benchmark::median(totals.bgo.relativeLength),
                    bgonav::benchmark::median(totals.rrtc.relativeLength), totals.bgo.invalid, totals.rrtc.invalid);
        if (breakdown)
        {
            std::printf("class breakdown over all runs:\n");
            printBreakdown("BGO-RRT-Connect", totals.bgo);
            printBreakdown("RRTC + simplifyMax", totals.rrtc);
        }
        printStages(totals.stages);
    }
}  // namespace

int main(int argc, char **argv)
{
    Options o;
    if (const int code = parseOptions(argc, argv, o); code >= 0)
        return code;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    std::printf("forests: 100 x 100 m, 40-120 boxes of 1-8 m, disc radius %.1f m, %d layouts x %d runs, interleaved\n",
                kRadius, o.layouts, o.runs);
    std::printf("%-6s %5s %9s | %10s %10s %7s | %8s %8s\n", "layout", "boxes", "ref (m)", "BGO ms", "RRTC ms",
                "ratio", "BGO len", "RRTC len");
    Totals totals;
    std::uint32_t layoutSeed = o.seed;
    for (int l = 0; l < o.layouts; ++l)
    {
        Layout layout;
        do
            layout = drawLayout(layoutSeed++);
        while (!layout.world);
        runLayout(layout, o, totals);
    }
    printSummary(totals, o.breakdown);
    return 0;
}
