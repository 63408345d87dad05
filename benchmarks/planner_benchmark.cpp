// Planner benchmark: BGO-RRT, BGO-RRT-Connect and OMPL's RRT / RRTConnect (raw and + PathSimplifier::simplifyMax)
// on the T3 map and on a Moving AI map, 50 runs each, one validity checker for all (bgonav::useWorld, exact
// capsule motions), steady_clock around solve() (+ simplify). Every path is audited with an analytic
// segment-to-box distance test written here (independent of FCL and of bgonav's validator). A third problem,
// a U-shaped trap opening away from the goal, measures the AttractionSchedule. The configurations of one problem
// run interleaved (run r of each before run r + 1) so that machine load hits all alike; compare the ratios.
// "checks" counts si->checkMotion calls per solve (a counting wrapper around the world's validator). On the box
// maps the reference is the visibility-graph shortest path (world/VisibilityGraph.h); on the Moving AI map it is
// the scenario's octile optimum, which is not the any-angle optimum.
//
// usage: planner_benchmark [runs=50] [filter]  the tables (filter: ';'-separated label parts to keep)
//        planner_benchmark sweep [runs=50]    tree vertices by attraction_decay / attraction_target, T1 T2 T3 trap

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "BenchmarkStats.h"
#include "bgonav/harness/Progress.h"
#include "bgonav/ompl_plugins/PlannerRegistry.h"
#include "bgonav/ompl_plugins/WorldValidity.h"
#include "bgonav/world/OccupancyGrid.h"
#include "bgonav/world/Scenario.h"
#include "bgonav/world/VisibilityGraph.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    using bgonav::benchmark::median;

    struct Problem
    {
        std::string name;
        std::shared_ptr<const bgonav::World> world;
        double radius;
        Eigen::Vector2d start, goal;
        double timeLimit;
        std::string reference;  // how the reference length was obtained, as text
        double referenceLength;  // NaN when none
    };

    struct Config
    {
        std::string label;
        std::string planner;
        std::vector<std::pair<std::string, std::string>> params;
        bool simplify;
    };

    // Exact distance from segment ab to an axis-aligned rectangle (2D), > radius means free.
    double pointBoxDistance(const Eigen::Vector2d &p, const bgonav::Box &b)
    {
        const double dx = std::max({b.min.x() - p.x(), 0., p.x() - b.max.x()});
        const double dy = std::max({b.min.y() - p.y(), 0., p.y() - b.max.y()});
        return std::hypot(dx, dy);
    }

    double pointSegmentDistance(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
    {
        const Eigen::Vector2d ab = b - a;
        const double len2 = ab.squaredNorm();
        const double t = len2 > 0. ? std::clamp((p - a).dot(ab) / len2, 0., 1.) : 0.;
        return (a + t * ab - p).norm();
    }

    bool segmentCrossesBox(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const bgonav::Box &box)
    {
        double t0 = 0., t1 = 1.;
        for (int i = 0; i < 2; ++i)
        {
            const double d = b[i] - a[i];
            if (std::abs(d) < 1e-15)
            {
                if (a[i] < box.min[i] || a[i] > box.max[i])
                    return false;
                continue;
            }
            double ta = (box.min[i] - a[i]) / d, tb = (box.max[i] - a[i]) / d;
            if (ta > tb)
                std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
            if (t0 > t1)
                return false;
        }
        return true;
    }

    double segmentBoxDistance(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const bgonav::Box &box)
    {
        if (segmentCrossesBox(a, b, box))
            return 0.;
        double d = std::min(pointBoxDistance(a, box), pointBoxDistance(b, box));
        for (const Eigen::Vector2d &c : {Eigen::Vector2d(box.min.x(), box.min.y()), Eigen::Vector2d(box.max.x(), box.min.y()),
                                        Eigen::Vector2d(box.min.x(), box.max.y()), Eigen::Vector2d(box.max.x(), box.max.y())})
            d = std::min(d, pointSegmentDistance(c, a, b));
        return d;
    }

    bool pathExactlyFree(const og::PathGeometric &path, const Problem &problem)
    {
        auto pos = [](const ob::State *s)
        {
            const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
            return Eigen::Vector2d(v[0], v[1]);
        };
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const Eigen::Vector2d a = pos(path.getState(i)), b = pos(path.getState(i + 1));
            for (const auto &box : problem.world->obstacles())
                if (segmentBoxDistance(a, b, box) <= problem.radius)
                    return false;
        }
        return true;
    }

    /** Forwards to the world's exact validator and counts the calls (the cost model of every planner here). */
    class CountingMotionValidator : public ob::MotionValidator
    {
    public:
        CountingMotionValidator(const ob::SpaceInformationPtr &si, ob::MotionValidatorPtr inner)
          : ob::MotionValidator(si), inner_(std::move(inner))
        {
        }
        bool checkMotion(const ob::State *s1, const ob::State *s2) const override
        {
            ++calls;
            return inner_->checkMotion(s1, s2);
        }
        bool checkMotion(const ob::State *s1, const ob::State *s2,
                         std::pair<ob::State *, double> &lastValid) const override
        {
            ++calls;
            return inner_->checkMotion(s1, s2, lastValid);
        }
        mutable unsigned long calls{0};

    private:
        ob::MotionValidatorPtr inner_;
    };

    struct Space
    {
        ob::SpaceInformationPtr si;
        std::shared_ptr<CountingMotionValidator> counter;
    };

    Space makeSpace(const Problem &p)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        ob::RealVectorBounds bounds(2);
        bounds.setLow(0, p.world->bounds().min.x());
        bounds.setLow(1, p.world->bounds().min.y());
        bounds.setHigh(0, p.world->bounds().max.x());
        bounds.setHigh(1, p.world->bounds().max.y());
        space->setBounds(bounds);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        bgonav::useWorld(si, p.world, p.radius);
        auto counter = std::make_shared<CountingMotionValidator>(si, si->getMotionValidator());
        si->setMotionValidator(counter);
        si->setup();
        return {si, counter};
    }

    struct Row
    {
        std::vector<double> times, lengths, vertices, checks;
        int success{0}, invalid{0};
        double maxTime{0.};
    };

    /** A planner of one configuration with its own problem definition, set up once and cleared before each run. */
    struct Slot
    {
        ob::PlannerPtr planner;
        ob::ProblemDefinitionPtr pdef;
    };

    Slot makeSlot(const Problem &problem, const Config &config, const ob::SpaceInformationPtr &si)
    {
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<> s(si), g(si);
        s[0] = problem.start.x();
        s[1] = problem.start.y();
        g[0] = problem.goal.x();
        g[1] = problem.goal.y();
        pdef->setStartAndGoalStates(s, g);
        auto planner = bgonav::allocatePlanner(config.planner, si);
        for (const auto &[k, v] : config.params)
            if (!planner->params().setParam(k, v))
                std::printf("  (%s: param %s=%s refused)\n", config.label.c_str(), k.c_str(), v.c_str());
        planner->setProblemDefinition(pdef);
        planner->setup();
        return {planner, pdef};
    }

    /** One solve (and simplifyMax where the configuration asks for it), added to row. */
    void runOnce(const Problem &problem, const Config &config, const Slot &slot, const Space &space,
                 og::PathSimplifier &simplifier, Row &row)
    {
        const ob::SpaceInformationPtr &si = space.si;
        slot.planner->clear();
        slot.pdef->clearSolutionPaths();
        const unsigned long checksBefore = space.counter->calls;
        const auto t0 = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = slot.planner->solve(problem.timeLimit);
        og::PathGeometric path(si);
        const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
        if (exact)
        {
            path = *slot.pdef->getSolutionPath()->as<og::PathGeometric>();
            if (config.simplify)
                simplifier.simplifyMax(path);
        }
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        row.checks.push_back(static_cast<double>(space.counter->calls - checksBefore));
        ob::PlannerData data(si);
        slot.planner->getPlannerData(data);
        row.vertices.push_back(data.numVertices());
        row.times.push_back(ms);
        row.maxTime = std::max(row.maxTime, ms);
        if (!exact)
            return;
        ++row.success;
        row.lengths.push_back(path.length());
        if (!pathExactlyFree(path, problem))
            ++row.invalid;
    }

    void printHeader(const Problem &problem, int runs)
    {
        std::printf("\n== %s: start (%.2f, %.2f) goal (%.2f, %.2f), radius %.2f, %d runs (interleaved), limit "
                    "%.1f s\n   reference: %s\n",
                    problem.name.c_str(), problem.start.x(), problem.start.y(), problem.goal.x(), problem.goal.y(),
                    problem.radius, runs, problem.timeLimit, problem.reference.c_str());
        std::printf("%-40s %9s %9s %10s %8s %9s %8s %7s %7s\n", "planner", "median ms", "max ms", "median len",
                    "vs ref", "vertices", "checks", "success", "invalid");
    }

    void printRows(const Problem &problem, const std::vector<Config> &configs, const std::vector<Row> &rows, int runs)
    {
        for (std::size_t c = 0; c < configs.size(); ++c)
        {
            const Row &row = rows[c];
            char gap[32] = "-";
            if (std::isfinite(problem.referenceLength) && !row.lengths.empty())
                std::snprintf(gap, sizeof gap, "%+.1f%%", 100. * (median(row.lengths) / problem.referenceLength - 1.));
            std::printf("%-40s %9.3f %9.3f %10.2f %8s %9.0f %8.0f %4d/%-2d %7d\n", configs[c].label.c_str(),
                        median(row.times), row.maxTime, median(row.lengths), gap, median(row.vertices),
                        median(row.checks), row.success, runs, row.invalid);
        }
    }

    /** Runs every configuration `runs` times, interleaved (run r of every configuration before run r + 1), so
        that the machine's load affects all rows alike; returns the rows in the order of configs. */
    std::vector<Row> run(const Problem &problem, const std::vector<Config> &configs, int runs, bool print = true)
    {
        if (print)
            printHeader(problem, runs);
        const Space space = makeSpace(problem);
        std::vector<Slot> slots;
        for (const auto &config : configs)
            slots.push_back(makeSlot(problem, config, space.si));
        og::PathSimplifier simplifier(space.si);
        std::vector<Row> rows(configs.size());
        bgonav::Progress progress(problem.name, std::size_t(runs) * configs.size());
        for (int r = 0; r < runs; ++r)
            for (std::size_t c = 0; c < configs.size(); ++c, progress.advance())
                runOnce(problem, configs[c], slots[c], space, simplifier, rows[c]);
        progress.finish();
        if (print)
            printRows(problem, configs, rows, runs);
        return rows;
    }

    /** Ratio lines "a / b" for time, length and vertices (the targets), and the 5 % line. */
    void compare(const Problem &problem, const std::vector<Config> &configs, const std::vector<Row> &rows,
                 const std::string &a, const std::string &b)
    {
        auto find = [&](const std::string &label) -> int
        {
            for (std::size_t i = 0; i < configs.size(); ++i)
                if (configs[i].label == label)
                    return static_cast<int>(i);
            return -1;
        };
        const int ia = find(a), ib = find(b);
        if (ia < 0 || ib < 0)
            return;
        const Row &ra = rows[ia], &rb = rows[ib];
        const double t = median(ra.times) / median(rb.times), l = median(ra.lengths) / median(rb.lengths),
                     v = median(ra.vertices) / median(rb.vertices);
        std::printf("   ratio %s / %s: time %.2f (%s), length %.3f (%s), vertices %.2f (%s), invalid %d\n", a.c_str(),
                    b.c_str(), t, t <= 1. ? "met" : "NOT met", l, l <= 1. ? "met" : "NOT met", v,
                    v < 1. ? "met" : "NOT met", ra.invalid);
        if (std::isfinite(problem.referenceLength))
        {
            const double gap = median(ra.lengths) / problem.referenceLength - 1.;
            std::printf("   5%% check: %s median %.2f vs reference %.2f: %+.1f%% (%s)\n", a.c_str(), median(ra.lengths),
                        problem.referenceLength, 100. * gap, gap <= 0.05 ? "within 5%" : "NOT within 5%");
        }
    }

    std::shared_ptr<const bgonav::World> worldOf(const bgonav::Scenario &s)
    {
        return std::make_shared<const bgonav::World>(s.makeWorld());
    }

    Problem boxProblem(const std::string &file, const std::string &name, double timeLimit)
    {
        const bgonav::Scenario sc = bgonav::loadScenario(std::string(BGONAV_SOURCE_DIR) + "/maps/" + file);
        Problem p{name + " (maps/" + file + ")", worldOf(sc), sc.planningRadius(), sc.start.head<2>(), sc.goal.head<2>(),
                  timeLimit, "", std::nan("")};
        const double upper = bgonav::shortestPathLength2D(*p.world, sc.start, sc.goal, p.radius);
        const double lower = bgonav::shortestPathLowerBound2D(*p.world, sc.start, sc.goal, p.radius);
        char text[256];
        std::snprintf(text, sizeof text,
                      "visibility graph on the boxes grown by the radius: feasible path %.2f m (upper bound, 'vs ref' "
                      "uses it), lower bound %.2f m; straight line %.2f m",
                      upper, lower, (p.goal - p.start).norm());
        p.reference = text;
        p.referenceLength = upper;
        return p;
    }

    Problem trapProblem()
    {
        // A U trap around the start opening away from the goal (the completeness mechanism).
        bgonav::Bounds bounds;
        bounds.min = {0, 0, 0};
        bounds.max = {100, 100, 0};
        std::vector<bgonav::Box> trap(3);
        trap[0].min = {22, 30, 0};
        trap[0].max = {24, 70, 1};
        trap[1].min = {4, 68, 0};
        trap[1].max = {24, 70, 1};
        trap[2].min = {4, 30, 0};
        trap[2].max = {24, 32, 1};
        auto world = std::make_shared<const bgonav::World>(2, bounds, trap);
        return {"U trap around (20,50), opening at x<4, goal (80,50)", world, 0.5, {20, 50}, {80, 50}, 1.0,
                "none computed", std::nan("")};
    }

    /** Vertex counts of BGO-RRT-Connect by attraction_decay and attraction_target against RRTConnect at the same
        range and at auto range, on T1, T2, T3 and the U trap: the evidence for the defaults. */
    void sweep(int runs)
    {
        std::vector<Config> configs{{"RRTConnect (range 2)", "rrt-connect", {{"range", "2"}}, false},
                                    {"RRTConnect (auto range)", "rrt-connect", {}, false}};
        for (const char *target : {"root", "nearest"})
            for (const char *decay : {"0.5", "0.8", "0.9", "1"})
                configs.push_back({std::string("BGO-RRT-Connect ") + target + " decay " + decay,
                                   "bgo-rrt-connect",
                                   {{"range", "2"}, {"attraction", "2"}, {"attraction_decay", decay},
                                    {"attraction_target", target}, {"prune", "false"}, {"smooth", "false"}},
                                   false});
        for (const char *target : {"root", "nearest"})
            configs.push_back({std::string("BGO-RRT-Connect ") + target + " 0.5, goal_bias 0", "bgo-rrt-connect",
                               {{"range", "2"}, {"attraction", "2"}, {"attraction_target", target},
                                {"goal_bias", "0"}, {"prune", "false"}, {"smooth", "false"}},
                               false});
        for (const char *decay : {"0.5", "0.8", "0.9", "1"})
            configs.push_back({std::string("BGO-RRT decay ") + decay, "bgo-rrt",
                               {{"range", "2"}, {"attraction", "2"}, {"attraction_decay", decay}, {"prune", "false"},
                                {"smooth", "false"}},
                               false});
        std::vector<Problem> problems{boxProblem("t1_narrow_corridor.yaml", "T1", 5.0),
                                      boxProblem("t2_complex_obstacles.yaml", "T2", 5.0),
                                      boxProblem("t3_bidirectional.yaml", "T3", 5.0), trapProblem()};
        std::vector<std::vector<Row>> all;
        for (const auto &p : problems)
            all.push_back(run(p, configs, p.referenceLength > 0. ? runs : std::min(runs, 20), false));
        std::printf("\n== sweep: median tree vertices (success/runs), trees only (prune and smooth off), %d runs; U trap "
                    "%d runs, 1 s limit\n%-36s %12s %12s %12s %12s\n",
                    runs, std::min(runs, 20), "planner", "T1", "T2", "T3", "U trap");
        for (std::size_t c = 0; c < configs.size(); ++c)
        {
            std::printf("%-36s", configs[c].label.c_str());
            for (std::size_t p = 0; p < problems.size(); ++p)
            {
                const Row &row = all[p][c];
                char cell[32];
                std::snprintf(cell, sizeof cell, "%.0f (%d/%zu)", median(row.vertices), row.success, row.times.size());
                std::printf(" %12s", cell);
            }
            std::printf("\n");
        }
    }

    using Params = std::vector<std::pair<std::string, std::string>>;

    struct Options
    {
        bool sweepOnly{false};
        int runs{50};
        bool filtered{false};  ///< a filter argument was given (the trap problem is then skipped)
        std::string filter;    ///< ';'-separated label parts to keep
    };

    Options parseOptions(int argc, char **argv)
    {
        Options o;
        o.sweepOnly = argc > 1 && std::string(argv[1]) == "sweep";
        const int runArg = o.sweepOnly ? 2 : 1;
        o.runs = argc > runArg ? std::max(1, std::atoi(argv[runArg])) : 50;
        o.filtered = argc > 2;
        if (o.filtered)
            o.filter = argv[2];
        return o;
    }

    const Params kThesis{{"range", "2"}, {"attraction", "2"}};
    const std::string kBgo = "BGO-RRT-Connect (mu 2, alpha 2)";

    Params withThesis(const Params &extra)
    {
        auto p = kThesis;
        p.insert(p.end(), extra.begin(), extra.end());
        return p;
    }

    /** \brief The rows of the T3 and Moving AI tables: OMPL's planners raw and simplified, and BGO's ablations. */
    std::vector<Config> tableConfigs()
    {
        return {
            {"RRT (range 2)", "rrt", {{"range", "2"}}, false},
            {"RRT (range 2) + simplifyMax", "rrt", {{"range", "2"}}, true},
            {"RRTConnect (range 2)", "rrt-connect", {{"range", "2"}}, false},
            {"RRTConnect (range 2) + simplifyMax", "rrt-connect", {{"range", "2"}}, true},
            {"RRTConnect (auto range)", "rrt-connect", {}, false},
            {"RRTConnect (auto) + simplifyMax", "rrt-connect", {}, true},
            {"BGO-RRT (mu 2, alpha 2)", "bgo-rrt", kThesis, false},
            {kBgo, "bgo-rrt-connect", kThesis, false},
            {"BGO-RRT-Connect (target nearest)", "bgo-rrt-connect", withThesis({{"attraction_target", "nearest"}}), false},
            {"BGO-RRT-Connect (tree only)", "bgo-rrt-connect", withThesis({{"prune", "false"}, {"smooth", "false"}}),
             false},
            {"BGO-RRT-Connect (prune only)", "bgo-rrt-connect",
             withThesis({{"tighten", "false"}, {"smooth", "false"}}), false},
            {"BGO-RRT-Connect (prune + tighten)", "bgo-rrt-connect", withThesis({{"smooth", "false"}}), false},
            {"BGO-RRT-Connect (thesis: no tighten)", "bgo-rrt-connect", withThesis({{"tighten", "false"}}), false},
            {"BGO-RRT (thesis: no tighten)", "bgo-rrt", withThesis({{"tighten", "false"}}), false},
        };
    }

    /** \brief The rows of the trap table: the AttractionSchedule's decay on and off. */
    std::vector<Config> trapConfigs()
    {
        return {
            {"RRT (range 2)", "rrt", {{"range", "2"}}, false},
            {"RRTConnect (range 2)", "rrt-connect", {{"range", "2"}}, false},
            {"BGO-RRT (default decay)", "bgo-rrt", kThesis, false},
            {"BGO-RRT decay 1 (mechanism off)", "bgo-rrt", withThesis({{"attraction_decay", "1"}}), false},
            {"BGO-RRT-Connect (default decay)", "bgo-rrt-connect", kThesis, false},
            {"BGO-RRT-Connect decay 1 (off)", "bgo-rrt-connect", withThesis({{"attraction_decay", "1"}}), false},
        };
    }

    /** \brief With a filter, only the configurations whose label contains one of its ';'-separated parts (e.g. to
     * count instructions of two rows under callgrind, which the machine's load cannot distort). */
    std::vector<Config> selectConfigs(const std::vector<Config> &configs, const Options &o)
    {
        if (!o.filtered)
            return configs;
        std::vector<Config> selected;
        const std::string filter = ";" + o.filter + ";";
        for (const auto &c : configs)
        {
            bool keep = false;
            for (std::size_t a = 0, b; (b = filter.find(';', a + 1)) != std::string::npos; a = b)
                keep = keep || (b > a + 1 && c.label.find(filter.substr(a + 1, b - a - 1)) != std::string::npos);
            if (keep)
                selected.push_back(c);
        }
        return selected;
    }

    /** \brief den312d, scenario line 'bucket 31: (60,12) -> (63,76)', with the octile optimum of its .scen file. */
    Problem den312dProblem()
    {
        const std::string dir = std::string(BGONAV_DATA_DIR) + "/movingai/dao/";
        const std::string map = dir + "den312d.map";
        double octile = std::nan("");
        {
            std::ifstream scen(dir + "den312d.map.scen");
            std::string line;
            while (std::getline(scen, line))
            {
                int bucket, w, h, sx, sy, gx, gy;
                char name[256];
                double opt;
                if (std::sscanf(line.c_str(), "%d %255s %d %d %d %d %d %d %lf", &bucket, name, &w, &h, &sx, &sy, &gx,
                                &gy, &opt) == 9 &&
                    sx == 60 && sy == 12 && gx == 63 && gy == 76)
                    octile = opt;
            }
        }
        const bgonav::OccupancyGrid grid = bgonav::loadMovingAiMap(map, 1.0);
        const Eigen::Vector2d a = bgonav::movingAiCellCenter(grid, 60, 12), b = bgonav::movingAiCellCenter(grid, 63, 76);
        const std::string yaml = "/tmp/bgonav_planner_benchmark_den312d.yaml";
        std::ofstream(yaml) << "map: {movingai: " << map << "}\nuav: {radius: 0.25}\ninflation: 0\nstart: [" << a.x()
                            << ", " << a.y() << "]\ngoal: [" << b.x() << ", " << b.y() << "]\n";
        const bgonav::Scenario den = bgonav::loadScenario(yaml);
        char text[256];
        std::snprintf(text, sizeof text,
                      "octile optimum %.3f cells from the .scen line (8-connected grid, point robot). It is NOT the "
                      "any-angle optimum, which is shorter, so 'vs ref' may be negative",
                      octile);
        return {"Moving AI dao/den312d (scen bucket 31, cells 1 m)", worldOf(den), den.planningRadius(),
                den.start.head<2>(), den.goal.head<2>(), 5.0, text, octile};
    }

    /** \brief One problem's table, then BGO-RRT-Connect against both simplified RRTConnect rows. */
    void runAndCompare(const Problem &problem, const std::vector<Config> &selected, int runs)
    {
        const auto rows = run(problem, selected, runs);
        compare(problem, selected, rows, kBgo, "RRTConnect (range 2) + simplifyMax");
        compare(problem, selected, rows, kBgo, "RRTConnect (auto) + simplifyMax");
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl::RNG::setSeed(42);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const Options o = parseOptions(argc, argv);
    if (o.sweepOnly)
    {
        sweep(o.runs);
        return 0;
    }
    const std::vector<Config> selected = selectConfigs(tableConfigs(), o);
    try
    {
        runAndCompare(boxProblem("t3_bidirectional.yaml", "T3", 5.0), selected, o.runs);
    }
    catch (const std::exception &e)
    {
        std::printf("T3 skipped: %s\n", e.what());
    }
    try
    {
        runAndCompare(den312dProblem(), selected, o.runs);
    }
    catch (const std::exception &e)
    {
        std::printf("Moving AI skipped: %s\n", e.what());
    }
    if (!o.filtered)
        run(trapProblem(), trapConfigs(), std::min(o.runs, 20));
    return 0;
}
