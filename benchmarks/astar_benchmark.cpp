// GridAStar against a textbook binary-heap A* on a Moving AI map: expanded nodes per second, median
// time per query, and whether both return the scenario's octile optimum.
//
// The textbook A* uses std::priority_queue, std::unordered_map for g and parents and an unordered_set
// for the closed set, on the same lattice (cell centres, 8-connected, no corner cutting) and through the
// same OMPL callbacks (si->isValid, si->checkMotion). Two validity back-ends are measured:
//   grid - a direct occupancy-array lookup (cheap; the search's own overhead dominates),
//   fcl  - bgonav::World (FCL boxes from mergeOccupiedCells; what a real run pays per check).
//
// usage: astar_benchmark [map.map [map.scen [problems [grid|fcl|both [fcl_problems]]]]]
//        defaults: random512-10-0, its 100 problems of the largest buckets on the grid back-end and the
//        first 10 of them on the fcl back-end (an FCL check costs microseconds: 100 would take ~40 min).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <queue>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include <fstream>
#include <sstream>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "bgonav/ompl_plugins/GridAStar.h"
#include "bgonav/world/OccupancyGrid.h"
#include "bgonav/world/World.h"

namespace ob = ompl::base;

namespace
{
    Eigen::Vector3d positionOf(const ob::State *s)
    {
        const auto *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return {v[0], v[1], 0.0};
    }

    // ---- grid back-end: array lookup, exact segment test against closed blocked cells ----
    bool segmentTouchesCell(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double x0, double y0)
    {
        double t0 = 0.0, t1 = 1.0;
        const double lo[2] = {x0, y0}, hi[2] = {x0 + 1.0, y0 + 1.0};
        for (int i = 0; i < 2; ++i)
        {
            const double d = b[i] - a[i];
            if (d == 0.0)
            {
                if (a[i] < lo[i] || a[i] > hi[i])
                    return false;
                continue;
            }
            double ta = (lo[i] - a[i]) / d, tb = (hi[i] - a[i]) / d;
            if (ta > tb)
                std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
            if (t0 > t1)
                return false;
        }
        return true;
    }

    class GridChecker : public ob::StateValidityChecker
    {
    public:
        GridChecker(const ob::SpaceInformationPtr &si, const bgonav::OccupancyGrid &g)
          : ob::StateValidityChecker(si), g_(g)
        {
        }
        bool isValid(const ob::State *s) const override
        {
            const Eigen::Vector3d p = positionOf(s);
            const int c = int(std::floor(p.x())), r = int(std::floor(p.y()));
            return c >= 0 && r >= 0 && c < g_.width && r < g_.height && !g_.isOccupied(c, r);
        }

    private:
        const bgonav::OccupancyGrid &g_;
    };

    class GridMotion : public ob::MotionValidator
    {
    public:
        GridMotion(const ob::SpaceInformationPtr &si, const bgonav::OccupancyGrid &g)
          : ob::MotionValidator(si), g_(g)
        {
        }
        bool checkMotion(const ob::State *s1, const ob::State *s2) const override
        {
            if (!si_->isValid(s2))
                return false;
            const Eigen::Vector3d a = positionOf(s1), b = positionOf(s2);
            const int c0 = int(std::floor(std::min(a.x(), b.x()))) - 1, c1 = int(std::floor(std::max(a.x(), b.x()))) + 1;
            const int r0 = int(std::floor(std::min(a.y(), b.y()))) - 1, r1 = int(std::floor(std::max(a.y(), b.y()))) + 1;
            for (int r = std::max(r0, 0); r <= std::min(r1, g_.height - 1); ++r)
                for (int c = std::max(c0, 0); c <= std::min(c1, g_.width - 1); ++c)
                    if (g_.isOccupied(c, r) && segmentTouchesCell(a, b, c, r))
                        return false;
            return true;
        }
        bool checkMotion(const ob::State *s1, const ob::State *s2, std::pair<ob::State *, double> &) const override
        {
            return checkMotion(s1, s2);
        }

    private:
        const bgonav::OccupancyGrid &g_;
    };

    // ---- fcl back-end: bgonav::World, a disc of tiny radius (touching a cell corner is a collision) ----
    constexpr double bodyRadius = 1e-3;

    class WorldChecker : public ob::StateValidityChecker
    {
    public:
        WorldChecker(const ob::SpaceInformationPtr &si, const bgonav::World &w) : ob::StateValidityChecker(si), w_(w)
        {
        }
        bool isValid(const ob::State *s) const override
        {
            const Eigen::Vector3d p = positionOf(s);
            return w_.inBounds(p) && w_.isFree(p, bodyRadius);
        }

    private:
        const bgonav::World &w_;
    };

    class WorldMotion : public ob::MotionValidator
    {
    public:
        WorldMotion(const ob::SpaceInformationPtr &si, const bgonav::World &w) : ob::MotionValidator(si), w_(w)
        {
        }
        bool checkMotion(const ob::State *s1, const ob::State *s2) const override
        {
            return si_->isValid(s2) && w_.isSegmentFree(positionOf(s1), positionOf(s2), bodyRadius);
        }
        bool checkMotion(const ob::State *s1, const ob::State *s2, std::pair<ob::State *, double> &) const override
        {
            return checkMotion(s1, s2);
        }

    private:
        const bgonav::World &w_;
    };

    struct Problem
    {
        int bucket;
        Eigen::Vector2d start, goal;
        double optimal;
    };

    struct Outcome
    {
        double length{-1.0};
        std::uint64_t expanded{0};
        double seconds{0.0};
    };

    /** Textbook A*: priority_queue of (f, node), unordered_map g-values and parents, unordered_set closed. */
    Outcome textbookAStar(const ob::SpaceInformationPtr &si, const Problem &p, int width, int height)
    {
        const auto t0 = std::chrono::steady_clock::now();
        auto key = [width](int c, int r) { return std::int64_t(r) * width + c; };
        const int sc = int(std::floor(p.start.x())), sr = int(std::floor(p.start.y()));
        const int gc = int(std::floor(p.goal.x())), gr = int(std::floor(p.goal.y()));
        auto h = [&](int c, int r) { return std::hypot(double(c - gc), double(r - gr)); };
        using Entry = std::pair<double, std::int64_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
        std::unordered_map<std::int64_t, double> g;
        std::unordered_map<std::int64_t, std::int64_t> parent;
        std::unordered_set<std::int64_t> closed;
        ob::State *su = si->allocState(), *sv = si->allocState(), *sw = si->allocState();
        auto place = [](ob::State *s, int c, int r)
        {
            auto *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
            v[0] = c + 0.5;
            v[1] = r + 0.5;
        };
        auto valid = [&](int c, int r)
        {
            if (c < 0 || r < 0 || c >= width || r >= height)
                return false;
            place(sw, c, r);
            return si->isValid(sw);
        };
        Outcome out;
        g[key(sc, sr)] = 0.0;
        open.emplace(h(sc, sr), key(sc, sr));
        while (!open.empty())
        {
            const std::int64_t u = open.top().second;
            open.pop();
            if (!closed.insert(u).second)
                continue;
            ++out.expanded;
            const int uc = int(u % width), ur = int(u / width);
            if (uc == gc && ur == gr)
            {
                out.length = g[u];
                break;
            }
            place(su, uc, ur);
            for (int dr = -1; dr <= 1; ++dr)
                for (int dc = -1; dc <= 1; ++dc)
                {
                    if (dc == 0 && dr == 0)
                        continue;
                    const int vc = uc + dc, vr = ur + dr;
                    const std::int64_t v = key(vc, vr);
                    if (vc < 0 || vr < 0 || vc >= width || vr >= height || closed.count(v))
                        continue;
                    if (!valid(vc, vr))
                        continue;
                    if (dc != 0 && dr != 0 && (!valid(uc + dc, ur) || !valid(uc, ur + dr)))
                        continue;
                    place(sv, vc, vr);
                    if (!si->checkMotion(su, sv))
                        continue;
                    const double tentative = g[u] + ((dc != 0 && dr != 0) ? std::sqrt(2.0) : 1.0);
                    auto it = g.find(v);
                    if (it == g.end() || tentative < it->second)
                    {
                        g[v] = tentative;
                        parent[v] = u;
                        open.emplace(tentative + h(vc, vr), v);
                    }
                }
        }
        si->freeState(su);
        si->freeState(sv);
        si->freeState(sw);
        out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return out;
    }

    Outcome ourAStar(bgonav::GridAStar &planner, const ob::SpaceInformationPtr &si, const Problem &p)
    {
        ob::ScopedState<> s(si->getStateSpace()), g(si->getStateSpace());
        s[0] = p.start.x();
        s[1] = p.start.y();
        g[0] = p.goal.x();
        g[1] = p.goal.y();
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        pdef->setStartAndGoalStates(s, g);
        planner.setProblemDefinition(pdef);
        const auto t0 = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = planner.solve(ob::plannerNonTerminatingCondition());
        Outcome out;
        out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        out.expanded = planner.getExpandedNodes();
        if (status == ob::PlannerStatus::EXACT_SOLUTION)
            out.length = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->length();
        return out;
    }

    double median(std::vector<double> v)
    {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
    }

    std::vector<Problem> loadProblems(const std::string &scen, const bgonav::OccupancyGrid &grid, std::size_t count)
    {
        std::ifstream in(scen);
        std::vector<Problem> all;
        std::string line;
        std::getline(in, line);
        while (std::getline(in, line))
        {
            std::istringstream ls(line);
            std::string map;
            int bucket, w, h, sx, sy, gx, gy;
            double opt;
            if (ls >> bucket >> map >> w >> h >> sx >> sy >> gx >> gy >> opt)
                all.push_back(Problem{bucket, bgonav::movingAiCellCenter(grid, sx, sy),
                                      bgonav::movingAiCellCenter(grid, gx, gy), opt});
        }
        std::stable_sort(all.begin(), all.end(), [](const Problem &a, const Problem &b) { return a.bucket > b.bucket; });
        if (all.size() > count)
            all.resize(count);
        return all;
    }
}  // namespace

int main(int argc, char **argv)
{
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::string data = BGONAV_DATA_DIR;
    const std::string mapFile = argc > 1 ? argv[1] : data + "/movingai/random/random512-10-0.map";
    const std::string scenFile = argc > 2 ? argv[2] : mapFile + ".scen";
    const std::size_t count = argc > 3 ? std::stoul(argv[3]) : 100;
    const std::string backends = argc > 4 ? argv[4] : "both";
    const std::size_t fclCount = argc > 5 ? std::stoul(argv[5]) : 10;

    const bgonav::OccupancyGrid grid = bgonav::loadMovingAiMap(mapFile, 1.0);
    const std::vector<Problem> problems = loadProblems(scenFile, grid, count);
    const bgonav::World world(2, grid.bounds(), bgonav::mergeOccupiedCells(grid));
    std::printf("map %s (%dx%d), %zu problems, buckets %d..%d, %zu FCL boxes\n", mapFile.c_str(), grid.width,
                grid.height, problems.size(), problems.back().bucket, problems.front().bucket,
                world.obstacles().size());

    std::printf("\n%-8s %-10s %14s %10s %14s %12s %12s %10s\n", "checks", "planner", "expanded", "total s",
                "expanded/s", "median ms", "mean ms", "optimal");
    for (const std::string backend : {"grid", "fcl"})
    {
        if (backends != "both" && backends != backend)
            continue;
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0.0, double(std::max(grid.width, grid.height)));
        ob::RealVectorBounds b(2);
        b.setLow(0, 0.0);
        b.setHigh(0, grid.width);
        b.setLow(1, 0.0);
        b.setHigh(1, grid.height);
        space->setBounds(b);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        if (backend == "grid")
        {
            si->setStateValidityChecker(std::make_shared<GridChecker>(si, grid));
            si->setMotionValidator(std::make_shared<GridMotion>(si, grid));
        }
        else
        {
            si->setStateValidityChecker(std::make_shared<WorldChecker>(si, world));
            si->setMotionValidator(std::make_shared<WorldMotion>(si, world));
        }
        si->setup();
        bgonav::GridAStar planner(si);
        planner.setResolution(1.0);
        planner.setup();

        struct Totals
        {
            std::uint64_t expanded{0};
            double seconds{0.0};
            std::vector<double> times;
            int optimal{0};
        } ours, textbook;
        int sameLength = 0;
        const std::size_t n = backend == "fcl" ? std::min(fclCount, problems.size()) : problems.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            const Problem &p = problems[i];
            const Outcome a = ourAStar(planner, si, p);
            const Outcome t = textbookAStar(si, p, grid.width, grid.height);
            for (auto pair : {std::make_pair(&ours, &a), std::make_pair(&textbook, &t)})
            {
                pair.first->expanded += pair.second->expanded;
                pair.first->seconds += pair.second->seconds;
                pair.first->times.push_back(pair.second->seconds);
                pair.first->optimal += std::abs(pair.second->length - p.optimal) <= 1e-6 * p.optimal;
            }
            sameLength += std::abs(a.length - t.length) <= 1e-9 * p.optimal;
        }
        for (auto row : {std::make_pair("GridAStar", &ours), std::make_pair("textbook", &textbook)})
            std::printf("%-8s %-10s %14llu %10.3f %14.0f %12.3f %12.3f %6d/%zu\n", backend.c_str(), row.first,
                        static_cast<unsigned long long>(row.second->expanded), row.second->seconds,
                        row.second->expanded / row.second->seconds, 1e3 * median(row.second->times),
                        1e3 * row.second->seconds / n, row.second->optimal, n);
        std::printf("%-8s same length in %d/%zu problems\n", backend.c_str(), sameLength, n);
    }
    return 0;
}
