// Anytime benchmark (issue 4): how long each planner takes until it holds a path within 5 % of the best length
// known for the problem. BGO-RRT-Connect's first solution (with its own pruning, tightening and B-spline), at its
// defaults and at the large-map setting (graph_neighbors 6, explore_factor 4: more exploration after the first
// connection and the shortest path over the explored states; see BGORRTConnect.h), and in anytime mode (the
// defaults' first path, then the graph searched each time the trees grew by 1.25, every shorter path timed in the
// intermediate-solution callback like RRT*'s), against OMPL's RRTConnect +
// PathSimplifier::simplifyMax (time = solve + simplify) at the scenario's range and at OMPL's
// automatic range, and against RRT* and BIT*, which run for the whole budget and report every improvement through
// ProblemDefinition::setIntermediateSolutionCallback (the time of an improvement is taken inside the callback).
//
// Problems: the thesis maps T1, T2, T3 (scenario files, their `planner:` block gives BGO-RRT-Connect's range and
// attraction) and the largest-bucket problems of Moving AI den312d (between cell centres, as the octile optimum
// is defined) and of the GPPC any-angle AcrosstheCape set (between cell corners, as the any-angle optimum is
// defined). 1 m cells, planning radius 1 mm as in public_maps_benchmark; no planner block, so every planner keeps
// its defaults (BGO-RRT-Connect's range is then automatic, and a "scenario range" RRTConnect row would repeat the
// automatic one).
//
// Best length known = the minimum over the usable references and over every valid path any planner returned in
// this run (RRT* and BIT* at the end of their budget included). References: on the box maps and den312d the
// visibility graph over the boxes grown by a polygon containing the disc of radius r + 1 mm (a path with 1 mm to
// spare, audited; at r itself it may squeeze through gaps exactly 2 r wide, which T2 has and no valid path can use)
// and on den312d also the octile optimum (feasible, much longer); on AcrosstheCape the GPPC any-angle optimum, a
// lower bound on this problem that is exact up to the 1 mm clearance (the visibility graph over its 4507 merged
// boxes did not finish in 7 minutes).
//
// Every path returned is audited with World::isSegmentFree at the planning radius; an invalid path never counts.
// Run r of every planner uses seed S + r (bgonav::reseedOmpl before the setup and the planner are built), and the
// planners of one problem run interleaved (run r of each before run r + 1) so that machine load hits all alike.
// All planners get the same path-length objective with a cost threshold of 0 (never satisfied, so RRT* and BIT*
// use the whole budget); the one-shot planners get the budget as their time limit.
//
// usage: anytime_benchmark [--runs N] [--budget S] [--seed S] [--quick] [--problem TEXT] [--one-shot-only]
//                          [--held-out | --validation | --3d] [--bgo-param KEY=VALUE]... [--out FILE.md]
//   defaults: 50 runs, budget 5 s, seed 1, two problems per Moving AI map. --quick: at most 5 runs and 1 s, one
//   problem per Moving AI map. --problem: only problems whose label contains TEXT; --one-shot-only: leave out
//   RRT* and BIT* (which use the whole budget; best known then comes from the references and the one-shot rows);
//   --held-out: instead, problems the large-map setting was not chosen on (the third AcrosstheCape query of the
//   largest bucket, two of arena2's and two of AR0011SR's largest bucket); --validation: instead, maps no setting
//   was chosen on (two queries of the largest bucket of Berlin_0_256, 8room_000, random512-10-0); --3d: instead,
//   the public 3D maps (the two longest problems of Moving AI's Complex voxel map and of ETH's forest0); --bgo-param: a
//   parameter of the first BGO-RRT-Connect row over the scenario's (repeatable; the row's label says so). --out writes the markdown
//   fragment (docs/anytime.md; `bgonav reproduce` includes it).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>

#include "AnytimePlot.h"
#include "AnytimeProblems.h"
#include "BenchmarkProvenance.h"
#include "BenchmarkStats.h"
#include "bgonav/harness/BenchSetup.h"
#include "bgonav/harness/OmplPathAdapter.h"
#include "bgonav/harness/Progress.h"
#include "bgonav/ompl_plugins/BGORRTConnect.h"
#include "bgonav/ompl_plugins/PlannerRegistry.h"
#include "bgonav/ompl_plugins/WorldValidity.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    using bgonav::benchmark::median;

    using anytime::Problem;
    using anytime::Reference;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    constexpr double kWithin = 1.05;
    // BGO-RRT-Connect's setting for large maps with many routes, chosen on AcrosstheCape (docs/design.md).
    constexpr const char *kLargeMapNeighbors = "6";
    constexpr const char *kLargeMapExplore = "4";
    // The anytime row's growth between graph searches, set explicitly so that the label stays true.
    constexpr const char *kAnytimeGrowth = "1.25";

    enum class Kind
    {
        FirstSolution,
        Simplified,
        Anytime
    };

    struct Config
    {
        std::string label;
        std::string planner;
        bgonav::ParamMap params;
        Kind kind;
        bool scenarioDefaults; ///< apply the scenario's planner block where the planner declares the key
    };

    /** One run: every improvement as (seconds since solve() began, length); one point for one-shot planners. */
    struct Run
    {
        bool solved{false};
        bool valid{false};
        double finalLength{kInf};
        std::vector<std::pair<double, double>> trace;
    };

    bool pathFree(const bgonav::World &world, const og::PathGeometric &path, double radius)
    {
        return path.getStateCount() >= 2 && world.isPolylineFree(bgonav::pathPoints3(path), radius);
    }

    Run runOnce(const Problem &problem, const Config &config, std::uint32_t seed, double budget)
    {
        bgonav::reseedOmpl(seed);
        auto setup =
            bgonav::makeScenarioSetup(problem.scenario, problem.world, problem.radius, problem.start, problem.goal);
        const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
        auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
        objective->setCostThreshold(objective->identityCost());
        setup->setOptimizationObjective(objective);
        ob::PlannerPtr planner = bgonav::allocatePlanner(config.planner, si);
        if (config.scenarioDefaults)
            for (const auto &[key, value] : problem.bgoDefaults)
                bgonav::applyPlannerParam(*planner, config.planner, key, value, false, problem.scenario.file,
                                          "planner." + key);
        for (const auto &[key, value] : config.params)
            bgonav::applyPlannerParam(*planner, config.planner, key, value, true, "", key);
        setup->setPlanner(planner);
        setup->setup();
        og::PathSimplifier simplifier(si);

        Run run;
        auto t0 = std::chrono::steady_clock::now();
        auto elapsed = [&t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
        if (config.kind == Kind::Anytime)
            setup->getProblemDefinition()->setIntermediateSolutionCallback(
                [&](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost &cost)
                { run.trace.emplace_back(elapsed(), cost.value()); });
        t0 = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(budget));
        run.solved = status == ob::PlannerStatus::EXACT_SOLUTION && setup->haveExactSolutionPath();
        if (!run.solved)
            return run;
        og::PathGeometric path = setup->getSolutionPath();
        if (config.kind == Kind::Simplified)
        {
            // simplifyMax's loop; the budget only guards against a loop that would not end
            const double before = elapsed();
            simplifier.simplify(path, ob::timedPlannerTerminationCondition(budget));
            if (elapsed() - before >= budget)
                std::cerr << "  warning: " << config.label << " seed " << seed << ": simplify stopped by the budget"
                          << std::endl;
        }
        const double seconds = elapsed();
        run.finalLength = path.length();
        run.valid = pathFree(*problem.world, path, problem.radius);
        if (config.kind != Kind::Anytime)
            run.trace = {{seconds, run.finalLength}};
        else if (run.trace.empty() || std::abs(run.trace.back().second - run.finalLength) > 1e-6 * run.finalLength)
            std::cerr << "  warning: " << config.label << " seed " << seed << ": last reported cost "
                      << (run.trace.empty() ? kInf : run.trace.back().second) << " != returned path length "
                      << run.finalLength << std::endl;
        return run;
    }

    /** Seconds until the run first held a valid path no longer than limit; +inf when it never did. */
    double timeToWithin(const Run &run, double limit)
    {
        if (!run.valid)
            return kInf;
        for (const auto &[seconds, length] : run.trace)
            if (length <= limit)
                return seconds;
        return kInf;
    }

    struct Summary
    {
        int runs{0}, solved{0}, invalid{0}, reached{0};
        double reachedMedian{kInf}, missesInfMedian{kInf}, firstTime{kInf}, firstRatio{kInf}, finalRatio{kInf};
        std::vector<double> timesToWithin;  ///< every run's time to 5 %, misses as ∞
    };

    Summary summarize(const std::vector<Run> &runs, double best)
    {
        Summary s;
        s.runs = int(runs.size());
        std::vector<double> reached, firstTimes, firstRatios, finalRatios;
        for (const Run &run : runs)
        {
            const double t = timeToWithin(run, kWithin * best);
            s.timesToWithin.push_back(t);
            if (std::isfinite(t))
                reached.push_back(t);
            if (!run.solved)
                continue;
            ++s.solved;
            s.invalid += run.valid ? 0 : 1;
            if (!run.valid || run.trace.empty())
                continue;
            firstTimes.push_back(run.trace.front().first);
            firstRatios.push_back(run.trace.front().second / best);
            finalRatios.push_back(run.finalLength / best);
        }
        s.reached = int(reached.size());
        s.reachedMedian = median(reached);
        s.missesInfMedian = median(s.timesToWithin);
        s.firstTime = median(firstTimes);
        s.firstRatio = median(firstRatios);
        s.finalRatio = median(finalRatios);
        return s;
    }

    std::string fmt(const char *pattern, double value)
    {
        if (std::isnan(value))
            return "-";
        if (std::isinf(value))
            return "∞";
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, pattern, value);
        return buffer;
    }

    bool isBgo(const Config &config) { return config.planner == "bgo-rrt-connect"; }

    std::string ratioText(double r)
    {
        return std::isnan(r) ? "n/a" : std::isinf(r) ? "∞" : fmt("%.2f", r);
    }

    /** How sure the verdict is against the OMPL row with the smallest ratio (misses = ∞): the percentile
        bootstrap interval of that ratio. Ratios > 1 mean BGO-RRT-Connect's row is faster. */
    std::string closestRival(const std::vector<Config> &configs, const std::vector<Summary> &summaries,
                             std::size_t bgoRow, std::uint32_t seed)
    {
        constexpr int kResamples = 2000;
        const Summary &own = summaries[bgoRow];
        std::size_t rival = configs.size();
        double smallest = kInf;
        for (std::size_t c = 0; c < configs.size(); ++c)
        {
            const double r = bgonav::benchmark::medianRatio(summaries[c].missesInfMedian, own.missesInfMedian);
            if (!isBgo(configs[c]) && (rival == configs.size() || r < smallest))
                rival = c, smallest = r;
        }
        if (rival == configs.size())
            return "";
        const bgonav::benchmark::Interval interval = bgonav::benchmark::bootstrapMedianRatio(
            summaries[rival].timesToWithin, own.timesToWithin, kResamples, 0.95, seed);
        const std::string order = interval.lo > 1.   ? "ahead, resolved by these runs"
                                  : interval.hi < 1. ? "behind, resolved by these runs"
                                                     : "the order is not resolved by these runs (the interval holds 1)";
        return "; closest OMPL row at misses = ∞: " + configs[rival].label + ", ratio " + ratioText(smallest) +
               ", 95 % bootstrap interval " + ratioText(interval.lo) + "–" + ratioText(interval.hi) + " (" +
               std::to_string(kResamples) + " resamples of each row's runs): " + order;
    }

    /** planner / BGO: > 1 means BGO-RRT-Connect is faster. */
    std::string ratio(double planner, double bgo)
    {
        if (std::isnan(planner) || std::isnan(bgo) || (std::isinf(planner) && std::isinf(bgo)))
            return "n/a";
        if (std::isinf(planner))
            return "∞";
        return fmt("%.2f", planner / bgo);
    }

    std::vector<Config> configsFor(const Problem &problem)
    {
        std::vector<Config> configs{
            {"BGO-RRT-Connect (first solution)", "bgo-rrt-connect", {}, Kind::FirstSolution, true},
            {"BGO-RRT-Connect (first solution), graph_neighbors " + std::string(kLargeMapNeighbors) +
                 ", explore_factor " + kLargeMapExplore,
             "bgo-rrt-connect",
             {{"graph_neighbors", kLargeMapNeighbors}, {"explore_factor", kLargeMapExplore}},
             Kind::FirstSolution,
             true},
            // One setting for every map: the defaults' first path, then the graph over ever more states.
            {"BGO-RRT-Connect anytime (graph_neighbors " + std::to_string(bgonav::BGORRTConnect::kAnytimeGraphNeighbors) +
                 ", anytime_growth " + kAnytimeGrowth + ")",
             "bgo-rrt-connect",
             {{"anytime", "1"}, {"anytime_growth", kAnytimeGrowth}},
             Kind::Anytime,
             true}};
        const auto range = problem.bgoDefaults.find("range");
        if (range != problem.bgoDefaults.end())
            configs.push_back({"RRTConnect (range " + range->second + ") + simplifyMax",
                               "rrt-connect",
                               {{"range", range->second}},
                               Kind::Simplified,
                               false});
        configs.push_back({"RRTConnect (auto range) + simplifyMax", "rrt-connect", {}, Kind::Simplified, false});
        configs.push_back({"RRT* (OMPL defaults)", "rrt-star", {}, Kind::Anytime, false});
        configs.push_back({"BIT* (OMPL defaults)", "bit-star", {}, Kind::Anytime, false});
        return configs;
    }

    int usage(const std::string &error)
    {
        std::cerr << "anytime_benchmark: " << error
                  << "\nusage: anytime_benchmark [--runs N] [--budget S] [--seed S] [--quick] [--problem TEXT] "
                     "[--one-shot-only] [--held-out | --validation | --3d] [--bgo-param KEY=VALUE]... [--out FILE.md] [--svg PREFIX]\n";
        return 2;
    }
    struct Options
    {
        int runs = 50;
        double budget = 5.0;
        std::uint32_t seed = 1;
        bool quick = false;
        std::string outFile, problemFilter, svgPrefix;
        bool oneShotOnly = false, heldOut = false, validation = false, voxels = false;
        bgonav::ParamMap bgoParams;
    };

    /** \brief Reads the command line into options; returns the exit code of a usage error, or -1. */
    int parseOptions(int argc, char **argv, Options &o)
    {
        std::vector<std::string> bgoAssignments;
        for (int i = 1; i < argc; ++i)
        {
            const std::string arg = argv[i];
            const bool hasValue = i + 1 < argc;
            if (arg == "--quick")
                o.quick = true;
            else if (arg == "--runs" && hasValue)
                o.runs = std::atoi(argv[++i]);
            else if (arg == "--budget" && hasValue)
                o.budget = std::atof(argv[++i]);
            else if (arg == "--seed" && hasValue)
                o.seed = std::uint32_t(std::atol(argv[++i]));
            else if (arg == "--out" && hasValue)
                o.outFile = argv[++i];
            else if (arg == "--svg" && hasValue)
                o.svgPrefix = argv[++i];
            else if (arg == "--problem" && hasValue)
                o.problemFilter = argv[++i];
            else if (arg == "--one-shot-only")
                o.oneShotOnly = true;
            else if (arg == "--held-out")
                o.heldOut = true;
            else if (arg == "--validation")
                o.validation = true;
            else if (arg == "--3d")
                o.voxels = true;
            else if (arg == "--bgo-param" && hasValue)
                bgoAssignments.emplace_back(argv[++i]);
            else
                return usage("unknown or incomplete option " + arg);
        }
        if (o.runs < 1)
            return usage("--runs must be at least 1");
        if (int(o.heldOut) + int(o.validation) + int(o.voxels) > 1)
            return usage("--held-out, --validation and --3d are different problem sets; give one");
        if (!(o.budget > 0.))
            return usage("--budget must be positive");
        if (o.seed < 1)
            return usage("--seed must be at least 1");
        if (!o.svgPrefix.empty() &&
            !std::filesystem::is_directory(std::filesystem::absolute(o.svgPrefix).parent_path()))
            return usage("--svg " + o.svgPrefix + ": the folder of the figures does not exist");
        try
        {
            o.bgoParams = bgonav::parseParamAssignments(bgoAssignments, "--bgo-param");
        }
        catch (const std::exception &e)
        {
            return usage(e.what());
        }
        if (o.quick)
        {
            o.runs = std::min(o.runs, 5);
            o.budget = std::min(o.budget, 1.0);
        }
        return -1;
    }

    /** \brief The paragraph that says what the tables measure. */
    std::string methodText(const Options &o)
    {
        std::ostringstream md;
        md << "Time until each planner holds a valid path within 5 % of the best length known, " << o.runs
           << " runs per planner and problem (run r: seed " << o.seed << " + r for every planner, planners interleaved "
           << "run by run), budget " << o.budget << " s per run. BGO-RRT-Connect and RRTConnect + simplifyMax produce one "
           << "path (time = solve, resp. solve + simplify); RRT* and BIT* run for the whole budget and every improvement "
           << "is timed in OMPL's intermediate-solution callback. Best known = minimum of the feasible references and of "
           << "every valid path any planner returned in this run. \"t5\" = time to within 5 %; the median over "
           << "reaching runs ignores the misses, the median with misses as ∞ counts them (the fairer statistic: a "
           << "planner that reaches 5 % in few runs cannot look fast). Ratios are planner / BGO-RRT-Connect at its "
           << "defaults (first row; > 1: that row faster). BGO-RRT-Connect's second row is its large-map setting, "
           << "graph_neighbors " << kLargeMapNeighbors << " and explore_factor " << kLargeMapExplore << " (off by "
           << "default): the trees grow on to " << kLargeMapExplore << "x their size at the first connection and the "
           << "path is the shortest over the explored states, each joined to its " << kLargeMapNeighbors
           << " nearest in each tree. Its third row is anytime mode (anytime 1: graph_neighbors "
           << bgonav::BGORRTConnect::kAnytimeGraphNeighbors << ", explore_factor 1, anytime_growth " << kAnytimeGrowth
           << "): the same first path as the defaults (same seed), reported at once, then the trees grow on for the "
           << "whole budget and the graph over them is searched each time they grew by " << kAnytimeGrowth
           << ", every shorter path timed in the callback as "
           << "RRT*'s and BIT*'s are. Lengths are relative to the best known.\n";
        return md.str();
    }

    /** \brief The planners of a problem: configsFor()'s, with --bgo-param and --one-shot-only applied. */
    std::vector<Config> configsToRun(const Problem &problem, const Options &o)
    {
        std::vector<Config> configs = configsFor(problem);
        for (const auto &[key, value] : o.bgoParams)
            configs.front().params[key] = value;
        if (!o.bgoParams.empty())
            configs.front().label += " (--bgo-param)";
        if (o.oneShotOnly)
            configs.erase(std::remove_if(configs.begin(), configs.end(),
                                         [](const Config &c) { return c.kind == Kind::Anytime && !isBgo(c); }),
                          configs.end());
        return configs;
    }

    /** \brief The best length known for a problem: the feasible references' and every valid path found. */
    struct BestKnown
    {
        double length{kInf};
        std::string source;
        double found{kInf};  ///< shortest valid path any planner returned
        std::string foundBy;
    };

    BestKnown bestKnown(const Problem &problem, const std::vector<Config> &configs,
                        const std::vector<std::vector<Run>> &results)
    {
        BestKnown b;
        for (const Reference &ref : problem.references)
            if (ref.feasible && ref.length < b.length)
                b.length = ref.length, b.source = "reference: " + ref.text;
        for (std::size_t c = 0; c < configs.size(); ++c)
            for (const Run &run : results[c])
                if (run.valid && run.finalLength < b.found)
                    b.found = run.finalLength, b.foundBy = configs[c].label;
        if (b.found < b.length)
            b.source =
                anytime::lengthText(("shortest path found in this run, by " + b.foundBy + ":").c_str(), b.found),
            b.length = b.found;
        return b;
    }

    /** \brief A problem's section: its query, references and best length, and one table row per planner. */
    void writeProblemSection(std::ostringstream &md, const Problem &problem, const std::vector<Config> &configs,
                             const std::vector<Summary> &summaries, const BestKnown &known)
    {
        const bool threeD = problem.scenario.dimension == 3;
        auto point = [&](const Eigen::Vector3d &p) {
            std::ostringstream text;
            text << "(" << p.x() << ", " << p.y();
            if (threeD)
                text << ", " << p.z();
            return text.str() + ")";
        };
        md << "\n### " << problem.label << "\n\nStart " << point(problem.start) << ", goal " << point(problem.goal)
           << ", planning radius " << problem.radius
           << " m. BGO-RRT-Connect parameters from the scenario:";
        for (const auto &[key, value] : problem.bgoDefaults)
            md << " " << key << " " << value;
        if (problem.bgoDefaults.empty())
            md << " none (defaults)";
        md << ".\n\n";
        for (const Reference &ref : problem.references)
            md << "- " << ref.text << "\n";
        for (const Reference &ref : problem.references)
            if (ref.lowerBound && known.found < ref.length - 1e-6)
                md << "- **WARNING: a path shorter than this lower bound was found; check the validity model**\n";
        md << "- shortest valid path found in this run: " << fmt("%.3f", known.found) << " m (" << known.foundBy << ")\n"
           << "- **best known: " << fmt("%.3f", known.length) << " m**, " << known.source << "; 5 % limit "
           << fmt("%.3f", kWithin * known.length) << " m\n\n"
           << "| planner | runs | solved | invalid | within 5 % | median t5, reaching runs (ms) "
              "| median t5, misses = ∞ (ms) | ratio (reaching) | ratio (misses = ∞) | median first solution (ms) "
              "| median first length / best | median final length / best |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        const Summary &bgo = summaries.front();
        for (std::size_t c = 0; c < configs.size(); ++c)
        {
            const Summary &s = summaries[c];
            md << "| " << configs[c].label << " | " << s.runs << " | " << s.solved << " | " << s.invalid << " | "
               << s.reached << "/" << s.runs << " (" << fmt("%.0f", 100. * s.reached / s.runs) << " %) | "
               << fmt("%.1f", 1e3 * s.reachedMedian) << " | " << fmt("%.1f", 1e3 * s.missesInfMedian) << " | "
               << (c ? ratio(s.reachedMedian, bgo.reachedMedian) : "1") << " | "
               << (c ? ratio(s.missesInfMedian, bgo.missesInfMedian) : "1") << " | " << fmt("%.1f", 1e3 * s.firstTime)
               << " | " << fmt("%.3f", s.firstRatio) << " | " << fmt("%.3f", s.finalRatio) << " |\n";
        }
    }

    /** \brief With --svg: the fraction of runs within 5 % over time of a problem, as a figure linked below its table. */
    void writeWithinFigure(std::ostringstream &md, const Problem &problem, const std::vector<Config> &configs,
                           const std::vector<Summary> &summaries, const Options &o)
    {
        if (o.svgPrefix.empty())
            return;
        const std::string file = o.svgPrefix + "_" + bgonav::benchmark::fileSlug(problem.label) + ".svg";
        std::vector<std::string> labels;
        std::vector<std::vector<double>> times;
        for (std::size_t c = 0; c < configs.size(); ++c)
            labels.push_back(configs[c].label), times.push_back(summaries[c].timesToWithin);
        bgonav::benchmark::writeWithinPlot(file, problem.label + ": runs within 5 % of the best length", labels, times,
                                           o.budget);
        // the figure's address as seen from the markdown file
        const auto mdDir = std::filesystem::absolute(o.outFile.empty() ? "." : o.outFile).parent_path();
        md << "\n![" << problem.label << "](" << std::filesystem::proximate(std::filesystem::absolute(file), mdDir).string()
           << ")\n";
    }

    /** \brief One verdict line per BGO-RRT-Connect row: is it ahead of every OMPL row on time to 5 %? */
    void appendVerdicts(std::vector<std::string> &verdicts, const Problem &problem, const std::vector<Config> &configs,
                        const std::vector<Summary> &summaries, std::uint32_t seed)
    {
        // Ahead = strictly lower median time to 5 %; with misses as ∞, two ∞ medians are no lead.
        for (std::size_t b = 0; b < configs.size(); ++b)
        {
            if (!isBgo(configs[b]))
                continue;
            const Summary &own = summaries[b];
            bool aheadReaching = true, aheadInf = true;
            std::string behind;
            for (std::size_t c = 0; c < configs.size(); ++c)
            {
                if (isBgo(configs[c]))
                    continue;
                const Summary &s = summaries[c];
                const bool reachingAhead =
                    own.reached > 0 && (s.reached == 0 || own.reachedMedian < s.reachedMedian);
                const bool infAhead = std::isfinite(own.missesInfMedian) && own.missesInfMedian < s.missesInfMedian;
                aheadReaching = aheadReaching && reachingAhead;
                aheadInf = aheadInf && infAhead;
                if (!infAhead)
                    behind += (behind.empty() ? "" : ", ") + configs[c].label +
                              (std::isinf(s.missesInfMedian) && std::isinf(own.missesInfMedian)
                                   ? " (both ∞)"
                                   : " (ratio " + ratio(s.missesInfMedian, own.missesInfMedian) + ")");
            }
            std::ostringstream verdict;
            verdict << "- " << problem.label << ", " << configs[b].label
                    << ": misses = ∞: " << (aheadInf ? "**ahead of every OMPL planner**" : "not ahead")
                    << (behind.empty() ? "" : " (not ahead of: " + behind + ")")
                    << "; reaching runs only: " << (aheadReaching ? "ahead" : "not ahead") << "; within 5 % in "
                    << own.reached << "/" << own.runs << " runs" << closestRival(configs, summaries, b, seed)
                    << ".\n";
            verdicts.push_back(verdict.str());
        }
    }
} // namespace

int main(int argc, char **argv)
{
    Options o;
    if (const int code = parseOptions(argc, argv, o); code >= 0)
        return code;
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const auto wall0 = std::chrono::steady_clock::now();
    const std::string loadBefore = bgonav::benchmark::loadAverage();

    std::vector<Problem> problems;
    try
    {
        const anytime::ProblemSet set = o.voxels       ? anytime::ProblemSet::Voxels
                                        : o.validation ? anytime::ProblemSet::Validation
                                        : o.heldOut    ? anytime::ProblemSet::HeldOut
                                                       : anytime::ProblemSet::Main;
        problems = anytime::problemSet(set, o.quick);
    }
    catch (const std::exception &e)
    {
        std::cerr << "anytime_benchmark: " << e.what() << std::endl;
        return 1;
    }
    problems.erase(std::remove_if(problems.begin(), problems.end(), [&](const Problem &p)
                                  { return p.label.find(o.problemFilter) == std::string::npos; }),
                   problems.end());
    if (problems.empty())
        return usage("no problem label contains '" + o.problemFilter + "'");

    std::ostringstream md;
    md << methodText(o);
    std::vector<std::string> verdicts;
    for (const Problem &problem : problems)
    {
        const std::vector<Config> configs = configsToRun(problem, o);
        std::vector<std::vector<Run>> results(configs.size());
        bgonav::Progress progress(problem.label, std::size_t(o.runs));
        for (int r = 0; r < o.runs; ++r)
        {
            for (std::size_t c = 0; c < configs.size(); ++c)
                results[c].push_back(runOnce(problem, configs[c], o.seed + std::uint32_t(r), o.budget));
            progress.advance();
        }
        progress.finish();

        const BestKnown known = bestKnown(problem, configs, results);
        std::vector<Summary> summaries;
        for (const auto &r : results)
            summaries.push_back(summarize(r, known.length));
        writeProblemSection(md, problem, configs, summaries, known);
        writeWithinFigure(md, problem, configs, summaries, o);
        appendVerdicts(verdicts, problem, configs, summaries, o.seed);
        std::cout << md.str().substr(md.str().rfind("\n### ")) << std::flush;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    md << "\n### Is BGO-RRT-Connect ahead on time to 5 %?\n\n";
    for (const auto &v : verdicts)
        md << v;
    const std::string provenance =
        bgonav::benchmark::provenanceLine(bgonav::benchmark::commandLine(argc, argv), wall, loadBefore);
    std::cout << "\n" << md.str().substr(md.str().rfind("\n### Is")) << "\n" << provenance << std::endl;
    if (!o.outFile.empty())
    {
        std::ofstream out(o.outFile);
        out << provenance << " The process is single-threaded: CPU below wall time is other load on the machine.\n\n"
            << md.str();
        if (!out)
        {
            std::cerr << "anytime_benchmark: cannot write " << o.outFile << std::endl;
            return 1;
        }
    }
    return 0;
}
