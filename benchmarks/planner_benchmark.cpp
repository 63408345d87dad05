// Planner benchmark: BGO-RRT, BGO-RRT-Connect and OMPL's RRT / RRTConnect (raw and + PathSimplifier::simplifyMax)
// on the T3 map and on a Moving AI map, 50 runs each, one validity checker for all (bgonav::useWorld, exact
// capsule motions), steady_clock around solve() (+ simplify). Every path is audited with an analytic
// segment-to-box distance test written here (independent of FCL and of bgonav's validator). A third problem,
// a U-shaped trap opening away from the goal, measures the AttractionSchedule (attraction_decay 0.5 vs 1).
//
// usage: planner_benchmark [runs=50]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "bgonav/ompl_plugins/PlannerRegistry.h"
#include "bgonav/ompl_plugins/WorldValidity.h"
#include "bgonav/world/OccupancyGrid.h"
#include "bgonav/world/Scenario.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    struct Problem
    {
        std::string name;
        std::shared_ptr<const bgonav::World> world;
        double radius;
        Eigen::Vector2d start, goal;
        double timeLimit;
        std::string reference;  // optimum or other reference length, as text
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
        for (const Eigen::Vector2d c : {Eigen::Vector2d(box.min.x(), box.min.y()), Eigen::Vector2d(box.max.x(), box.min.y()),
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

    double median(std::vector<double> v)
    {
        if (v.empty())
            return std::nan("");
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    ob::SpaceInformationPtr makeSpace(const Problem &p)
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
        si->setup();
        return si;
    }

    void run(const Problem &problem, const std::vector<Config> &configs, int runs)
    {
        std::printf("\n== %s: start (%.2f, %.2f) goal (%.2f, %.2f), radius %.2f, %d runs, limit %.1f s; reference: %s\n",
                    problem.name.c_str(), problem.start.x(), problem.start.y(), problem.goal.x(), problem.goal.y(),
                    problem.radius, runs, problem.timeLimit, problem.reference.c_str());
        std::printf("%-34s %10s %10s %12s %9s %8s %8s\n", "planner", "median ms", "max ms", "median len", "vertices",
                    "success", "invalid");
        auto si = makeSpace(problem);
        for (const auto &config : configs)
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
                    std::printf("  (param %s=%s refused)\n", k.c_str(), v.c_str());
            planner->setProblemDefinition(pdef);
            planner->setup();
            og::PathSimplifier simplifier(si);
            std::vector<double> times, lengths, vertices;
            int success = 0, invalid = 0;
            double maxTime = 0.;
            for (int r = 0; r < runs; ++r)
            {
                planner->clear();
                pdef->clearSolutionPaths();
                const auto t0 = std::chrono::steady_clock::now();
                const ob::PlannerStatus status = planner->solve(problem.timeLimit);
                og::PathGeometric path(si);
                const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
                if (exact)
                {
                    path = *pdef->getSolutionPath()->as<og::PathGeometric>();
                    if (config.simplify)
                        simplifier.simplifyMax(path);
                }
                const double ms =
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
                ob::PlannerData data(si);
                planner->getPlannerData(data);
                vertices.push_back(data.numVertices());
                times.push_back(ms);
                maxTime = std::max(maxTime, ms);
                if (!exact)
                    continue;
                ++success;
                lengths.push_back(path.length());
                if (!pathExactlyFree(path, problem))
                    ++invalid;
            }
            std::printf("%-34s %10.3f %10.3f %12.2f %9.0f %5d/%-2d %8d\n", config.label.c_str(), median(times), maxTime,
                        median(lengths), median(vertices), success, runs, invalid);
        }
    }

    std::shared_ptr<const bgonav::World> worldOf(const bgonav::Scenario &s)
    {
        return std::make_shared<const bgonav::World>(s.makeWorld());
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl::RNG::setSeed(42);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 50;

    const std::vector<std::pair<std::string, std::string>> thesis{{"range", "2"}, {"attraction", "2"}};
    const std::vector<Config> configs{
        {"RRT (range 2)", "rrt", {{"range", "2"}}, false},
        {"RRT (range 2) + simplifyMax", "rrt", {{"range", "2"}}, true},
        {"RRTConnect (range 2)", "rrt-connect", {{"range", "2"}}, false},
        {"RRTConnect (range 2) + simplifyMax", "rrt-connect", {{"range", "2"}}, true},
        {"RRTConnect (auto range)", "rrt-connect", {}, false},
        {"RRTConnect (auto) + simplifyMax", "rrt-connect", {}, true},
        {"BGO-RRT (mu 2, alpha 2)", "bgo-rrt", thesis, false},
        {"BGO-RRT-Connect (root)", "bgo-rrt-connect", thesis, false},
        {"BGO-RRT-Connect (nearest)", "bgo-rrt-connect",
         {{"range", "2"}, {"attraction", "2"}, {"attraction_target", "nearest"}}, false},
        {"BGO-RRT-Connect (root, no spline)", "bgo-rrt-connect",
         {{"range", "2"}, {"attraction", "2"}, {"smooth", "false"}}, false},
        {"BGO-RRT-Connect (thesis: no tighten)", "bgo-rrt-connect",
         {{"range", "2"}, {"attraction", "2"}, {"tighten", "false"}}, false},
        {"BGO-RRT (thesis: no tighten)", "bgo-rrt", {{"range", "2"}, {"attraction", "2"}, {"tighten", "false"}},
         false},
    };

    try
    {
        const bgonav::Scenario t3 = bgonav::loadScenario(std::string(BGONAV_SOURCE_DIR) + "/maps/t3_bidirectional.yaml");
        run({"T3 (maps/t3_bidirectional.yaml)", worldOf(t3), t3.planningRadius(), t3.start.head<2>(), t3.goal.head<2>(),
             5.0, "shortest ~114.8 m (visibility graph, per the map file's comment)"},
            configs, runs);
    }
    catch (const std::exception &e)
    {
        std::printf("T3 skipped: %s\n", e.what());
    }

    try
    {
        // den312d, scenario line 'bucket 31: (60,12) -> (63,76), octile optimum 125.971'.
        const std::string map = std::string(BGONAV_SHARED_DATA_DIR) + "/movingai/dao/den312d.map";
        const bgonav::OccupancyGrid grid = bgonav::loadMovingAiMap(map, 1.0);
        const Eigen::Vector2d a = bgonav::movingAiCellCenter(grid, 60, 12), b = bgonav::movingAiCellCenter(grid, 63, 76);
        const std::string yaml = "/tmp/bgonav_planner_benchmark_den312d.yaml";
        std::ofstream(yaml) << "map: {movingai: " << map << "}\nuav: {radius: 0.25}\ninflation: 0\nstart: [" << a.x()
                            << ", " << a.y() << "]\ngoal: [" << b.x() << ", " << b.y() << "]\n";
        const bgonav::Scenario den = bgonav::loadScenario(yaml);
        run({"Moving AI dao/den312d (scen bucket 31)", worldOf(den), den.planningRadius(), den.start.head<2>(),
             den.goal.head<2>(), 5.0, "octile grid optimum 125.97 cells (8-connected, point robot; not any-angle)"},
            configs, runs);
    }
    catch (const std::exception &e)
    {
        std::printf("Moving AI skipped: %s\n", e.what());
    }

    // The completeness mechanism: a U trap around the start opening away from the goal.
    {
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
        const std::vector<Config> trapConfigs{
            {"RRT (range 2)", "rrt", {{"range", "2"}}, false},
            {"RRTConnect (range 2)", "rrt-connect", {{"range", "2"}}, false},
            {"BGO-RRT decay 0.5 (default)", "bgo-rrt", thesis, false},
            {"BGO-RRT decay 1 (mechanism off)", "bgo-rrt", {{"range", "2"}, {"attraction", "2"}, {"attraction_decay", "1"}}, false},
            {"BGO-RRT-Connect decay 0.5 (default)", "bgo-rrt-connect", thesis, false},
            {"BGO-RRT-Connect decay 1 (off)", "bgo-rrt-connect",
             {{"range", "2"}, {"attraction", "2"}, {"attraction_decay", "1"}}, false},
        };
        run({"U trap around (20,50), opening at x<4, goal (80,50)", world, 0.5, {20, 50}, {80, 50}, 1.0,
             "none computed"},
            trapConfigs, std::min(runs, 20));
    }
    return 0;
}
