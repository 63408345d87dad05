#pragma once
// Test-only worlds with exact, hand-written geometry, independent of the planners under test and of
// bgonav::World: a character grid (Moving AI cells) and a list of axis-aligned boxes. Obstacles are
// closed sets: touching one counts as collision, so a diagonal lattice move through the corner of a
// blocked cell is invalid (no corner cutting), exactly as in the Moving AI octile rules.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

namespace testworlds
{
    using Vec = std::array<double, 3>;

    inline Vec pos(const ompl::base::State *s, unsigned int dim)
    {
        const auto *v = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        return {v[0], v[1], dim == 3 ? v[2] : 0.0};
    }

    /** Closed axis-aligned box lo..hi (z ignored in 2D). */
    struct Box
    {
        Vec lo;
        Vec hi;
    };

    /** Segment a->b meets the closed box (Liang-Barsky, closed intervals). */
    inline bool segmentTouchesBox(const Vec &a, const Vec &b, const Box &box, unsigned int dim)
    {
        double t0 = 0.0, t1 = 1.0;
        for (unsigned int i = 0; i < dim; ++i)
        {
            const double d = b[i] - a[i];
            if (d == 0.0)
            {
                if (a[i] < box.lo[i] || a[i] > box.hi[i])
                    return false;
                continue;
            }
            double ta = (box.lo[i] - a[i]) / d, tb = (box.hi[i] - a[i]) / d;
            if (ta > tb)
                std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
            if (t0 > t1)
                return false;
        }
        return true;
    }

    inline double pointBoxDistance(const Vec &p, const Box &box, unsigned int dim)
    {
        double sum = 0.0;
        for (unsigned int i = 0; i < dim; ++i)
        {
            const double d = std::max({box.lo[i] - p[i], 0.0, p[i] - box.hi[i]});
            sum += d * d;
        }
        return std::sqrt(sum);
    }

    /** A Moving AI style grid: cell (x, y) is the unit square [x, x+1] x [y, y+1]; x = column,
        y = row of the file (the map is not flipped; it is only a coordinate system). */
    struct CharGrid
    {
        int width{0};
        int height{0};
        std::vector<char> cells;

        bool passable(int x, int y) const
        {
            if (x < 0 || y < 0 || x >= width || y >= height)
                return false;
            const char c = cells[std::size_t(y) * width + x];
            return c == '.' || c == 'G' || c == 'S';
        }

        static CharGrid fromRows(const std::vector<std::string> &rows)
        {
            CharGrid g;
            g.height = int(rows.size());
            g.width = int(rows.front().size());
            for (const auto &r : rows)
                g.cells.insert(g.cells.end(), r.begin(), r.end());
            return g;
        }

        static CharGrid load(const std::string &file)
        {
            std::ifstream in(file);
            if (!in)
                throw std::runtime_error("cannot open " + file);
            CharGrid g;
            std::string word;
            while (in >> word && word != "map")
            {
                if (word == "height")
                    in >> g.height;
                else if (word == "width")
                    in >> g.width;
            }
            std::string line;
            std::getline(in, line);
            while (int(g.cells.size()) < g.width * g.height && std::getline(in, line))
            {
                if (!line.empty() && line.back() == '\r')
                    line.pop_back();
                g.cells.insert(g.cells.end(), line.begin(), line.end());
            }
            if (int(g.cells.size()) != g.width * g.height)
                throw std::runtime_error("bad map " + file);
            return g;
        }
    };

    class GridChecker : public ompl::base::StateValidityChecker
    {
    public:
        GridChecker(const ompl::base::SpaceInformationPtr &si, const CharGrid &grid)
          : ompl::base::StateValidityChecker(si), grid_(grid)
        {
        }
        bool isValid(const ompl::base::State *s) const override
        {
            const Vec p = pos(s, 2);
            if (p[0] < 0 || p[1] < 0 || p[0] >= grid_.width || p[1] >= grid_.height)
                return false;
            const int x = int(std::floor(p[0])), y = int(std::floor(p[1]));
            // closed cells: a point on the border of a blocked cell is in collision
            for (int cy = y - 1; cy <= y + 1; ++cy)
                for (int cx = x - 1; cx <= x + 1; ++cx)
                    if (!grid_.passable(cx, cy) && cx >= 0 && cy >= 0 && cx < grid_.width && cy < grid_.height &&
                        pointBoxDistance(p, Box{{double(cx), double(cy), 0}, {cx + 1.0, cy + 1.0, 0}}, 2) == 0.0)
                        return false;
            return true;
        }

    private:
        const CharGrid &grid_;
    };

    /** Exact: the segment touches no blocked cell (and both ends are valid). */
    class GridMotion : public ompl::base::MotionValidator
    {
    public:
        GridMotion(const ompl::base::SpaceInformationPtr &si, const CharGrid &grid)
          : ompl::base::MotionValidator(si), grid_(grid)
        {
        }
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            ++calls;
            if (!si_->isValid(s1) || !si_->isValid(s2))
                return false;
            const Vec a = pos(s1, 2), b = pos(s2, 2);
            const int x0 = int(std::floor(std::min(a[0], b[0]))) - 1, x1 = int(std::floor(std::max(a[0], b[0]))) + 1;
            const int y0 = int(std::floor(std::min(a[1], b[1]))) - 1, y1 = int(std::floor(std::max(a[1], b[1]))) + 1;
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x)
                    if (x >= 0 && y >= 0 && x < grid_.width && y < grid_.height && !grid_.passable(x, y) &&
                        segmentTouchesBox(a, b, Box{{double(x), double(y), 0}, {x + 1.0, y + 1.0, 0}}, 2))
                        return false;
            return true;
        }
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override
        {
            const bool ok = checkMotion(s1, s2);
            if (!ok && lastValid.first)
                si_->copyState(lastValid.first, s1);
            lastValid.second = ok ? 1.0 : 0.0;
            return ok;
        }
        mutable std::uint64_t calls{0};

    private:
        const CharGrid &grid_;
    };

    /** Boxes in 2D or 3D; exact validity, motion and clearance (distance to the nearest box). */
    struct BoxMap
    {
        unsigned int dim{2};
        Vec low{{0, 0, 0}};
        Vec high{{10, 10, 10}};
        std::vector<Box> boxes;

        bool inBounds(const Vec &p) const
        {
            for (unsigned int i = 0; i < dim; ++i)
                if (p[i] < low[i] || p[i] > high[i])
                    return false;
            return true;
        }
        bool pointFree(const Vec &p) const
        {
            if (!inBounds(p))
                return false;
            for (const auto &b : boxes)
                if (pointBoxDistance(p, b, dim) == 0.0)
                    return false;
            return true;
        }
        bool segmentFree(const Vec &a, const Vec &b) const
        {
            if (!inBounds(a) || !inBounds(b))
                return false;
            for (const auto &box : boxes)
                if (segmentTouchesBox(a, b, box, dim))
                    return false;
            return true;
        }
        double clearance(const Vec &p) const
        {
            double best = std::numeric_limits<double>::infinity();
            for (const auto &b : boxes)
                best = std::min(best, pointBoxDistance(p, b, dim));
            return best;
        }
    };

    class BoxChecker : public ompl::base::StateValidityChecker
    {
    public:
        BoxChecker(const ompl::base::SpaceInformationPtr &si, const BoxMap &map)
          : ompl::base::StateValidityChecker(si), map_(map)
        {
            specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
        }
        bool isValid(const ompl::base::State *s) const override
        {
            return map_.pointFree(pos(s, map_.dim));
        }
        double clearance(const ompl::base::State *s) const override
        {
            return map_.clearance(pos(s, map_.dim));
        }

    private:
        const BoxMap &map_;
    };

    class BoxMotion : public ompl::base::MotionValidator
    {
    public:
        BoxMotion(const ompl::base::SpaceInformationPtr &si, const BoxMap &map)
          : ompl::base::MotionValidator(si), map_(map)
        {
        }
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            return map_.segmentFree(pos(s1, map_.dim), pos(s2, map_.dim));
        }
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override
        {
            const bool ok = checkMotion(s1, s2);
            if (!ok && lastValid.first)
                si_->copyState(lastValid.first, s1);
            lastValid.second = ok ? 1.0 : 0.0;
            return ok;
        }

    private:
        const BoxMap &map_;
    };

    /** A SpaceInformation on [low, high]^dim with the given checker and validator types. */
    inline ompl::base::SpaceInformationPtr makeSpace(unsigned int dim, const Vec &low, const Vec &high)
    {
        auto space = std::make_shared<ompl::base::RealVectorStateSpace>(dim);
        ompl::base::RealVectorBounds bounds(dim);
        for (unsigned int i = 0; i < dim; ++i)
        {
            bounds.setLow(i, low[i]);
            bounds.setHigh(i, high[i]);
        }
        space->setBounds(bounds);
        return std::make_shared<ompl::base::SpaceInformation>(space);
    }

    inline ompl::base::SpaceInformationPtr gridSpace(const CharGrid &grid)
    {
        auto si = makeSpace(2, {0, 0, 0}, {double(grid.width), double(grid.height), 0});
        si->setStateValidityChecker(std::make_shared<GridChecker>(si, grid));
        si->setMotionValidator(std::make_shared<GridMotion>(si, grid));
        si->setup();
        return si;
    }

    inline ompl::base::SpaceInformationPtr boxSpace(const BoxMap &map)
    {
        auto si = makeSpace(map.dim, map.low, map.high);
        si->setStateValidityChecker(std::make_shared<BoxChecker>(si, map));
        si->setMotionValidator(std::make_shared<BoxMotion>(si, map));
        si->setup();
        return si;
    }

    inline ompl::base::ProblemDefinitionPtr problem(const ompl::base::SpaceInformationPtr &si, const Vec &start,
                                                    const Vec &goal)
    {
        ompl::base::ScopedState<> s(si->getStateSpace()), g(si->getStateSpace());
        for (unsigned int i = 0; i < si->getStateDimension(); ++i)
        {
            s[i] = start[i];
            g[i] = goal[i];
        }
        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
        pdef->setStartAndGoalStates(s, g);
        return pdef;
    }

    inline std::shared_ptr<ompl::geometric::PathGeometric> solutionPath(const ompl::base::ProblemDefinitionPtr &pdef)
    {
        auto p = pdef->getSolutionPath();
        return p ? std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(p) : nullptr;
    }

    /** What one lattice search (GridAStar, GridDijkstra) returned. */
    struct LatticeResult
    {
        ompl::base::PlannerStatus status;
        double length{std::numeric_limits<double>::quiet_NaN()};
        std::uint64_t expanded{0};
        std::shared_ptr<ompl::geometric::PathGeometric> path;
    };

    /** Runs a lattice planner of type PlannerT (GridAStar or GridDijkstra) at `resolution` from start to goal. */
    template <typename PlannerT>
    LatticeResult runLattice(const ompl::base::SpaceInformationPtr &si, const Vec &start, const Vec &goal,
                             double resolution = 1.0, double seconds = 30.0)
    {
        auto pdef = problem(si, start, goal);
        PlannerT planner(si);
        planner.setResolution(resolution);
        planner.setProblemDefinition(pdef);
        planner.setup();
        LatticeResult r;
        r.status = planner.solve(ompl::base::timedPlannerTerminationCondition(seconds));
        r.expanded = planner.getExpandedNodes();
        r.path = solutionPath(pdef);
        if (r.path)
            r.length = r.path->length();
        return r;
    }

    /** One Moving AI scenario line. */
    struct Scenario
    {
        int bucket;
        int sx, sy, gx, gy;
        double optimal;
        double printedTolerance;  // half a unit of the last printed decimal
    };

    inline std::vector<Scenario> loadScenarios(const std::string &file)
    {
        std::ifstream in(file);
        if (!in)
            throw std::runtime_error("cannot open " + file);
        std::vector<Scenario> out;
        std::string line;
        std::getline(in, line);  // version
        while (std::getline(in, line))
        {
            std::istringstream ls(line);
            Scenario s{};
            std::string map, len;
            int w, h;
            if (!(ls >> s.bucket >> map >> w >> h >> s.sx >> s.sy >> s.gx >> s.gy >> len))
                continue;
            s.optimal = std::stod(len);
            const auto dot = len.find('.');
            const int decimals = dot == std::string::npos ? 0 : int(len.size() - dot - 1);
            s.printedTolerance = 0.5 * std::pow(10.0, -decimals);
            out.push_back(s);
        }
        return out;
    }
}  // namespace testworlds
