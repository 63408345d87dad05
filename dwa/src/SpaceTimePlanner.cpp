#include "bgonav/dwa/SpaceTimePlanner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>

#include "bgonav/dwa/Geometry2D.h"

namespace bgonav::dwa
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        constexpr double kAtRest = 1e-6;      // m/s: slower counts as standing still
        constexpr int kSpeedLevels = 4;       // speed classes of the duplicate test
        constexpr int kMaxCellsPerSide = 64;  // the automatic cell grows rather than the grid
        constexpr std::size_t kMaxExpansions = 10000;

        /** One search state: in `cell` within its safe interval `interval` from `time` on, at `speed`. */
        struct Node
        {
            int cell;
            int interval;
            double time;       ///< arrival in the cell
            double departure;  ///< when the move into this cell began (after any wait in the parent)
            double speed;
            int parent;
        };

        /** The time of a move of length d that changes the speed from v0 to v1 at a constant rate. */
        double moveTime(double d, double v0, double v1, double accel)
        {
            if (v0 + v1 > kAtRest)
                return 2.0 * d / (v0 + v1);
            return 2.0 * std::sqrt(d / accel);  // from rest to rest: accelerate half way, brake the rest
        }
    }  // namespace

    Eigen::Vector2d SpaceTimePlan::positionAt(double t) const
    {
        if (waypoints.empty())
            return Eigen::Vector2d::Zero();
        if (t <= waypoints.front().time)
            return waypoints.front().position;
        for (std::size_t i = 1; i < waypoints.size(); ++i)
        {
            const TimedWaypoint &a = waypoints[i - 1], &b = waypoints[i];
            if (t <= b.time)
            {
                const double span = b.time - a.time;
                const double s = span > 0.0 ? (t - a.time) / span : 1.0;
                return a.position + s * (b.position - a.position);
            }
        }
        return waypoints.back().position;
    }

    bool SpaceTimePlan::waitingAt(double t) const
    {
        for (std::size_t i = 1; i < waypoints.size(); ++i)
        {
            const TimedWaypoint &a = waypoints[i - 1], &b = waypoints[i];
            if (t < b.time)
                return t >= a.time && (b.position - a.position).squaredNorm() < 1e-12;
        }
        return false;
    }

    SpaceTimePlanner::SpaceTimePlanner(const Config &config, const ClearanceSource &statics)
      : config_(config), statics_(statics)
    {
    }

    double SpaceTimePlanner::cellSize(double extent) const
    {
        if (config_.spacetime_cell > 0.0)
            return config_.spacetime_cell;
        return std::max({2.0 * config_.radius, extent / 48.0, extent / kMaxCellsPerSide});
    }

    int SpaceTimePlanner::cellOf(const Eigen::Vector2d &p) const
    {
        const int i = std::clamp(static_cast<int>(std::floor((p.x() - origin_.x()) / cell_)), 0, nx_ - 1);
        const int j = std::clamp(static_cast<int>(std::floor((p.y() - origin_.y()) / cell_)), 0, ny_ - 1);
        return j * nx_ + i;
    }

    Eigen::Vector2d SpaceTimePlanner::centreOf(int cell) const
    {
        return origin_ + cell_ * Eigen::Vector2d(cell % nx_ + 0.5, cell / nx_ + 0.5);
    }

    void SpaceTimePlanner::buildGrid(const Eigen::Vector2d &start, const Eigen::Vector2d &target)
    {
        const Eigen::Vector2d low = start.cwiseMin(target).array() - config_.spacetime_pad;
        const Eigen::Vector2d high = start.cwiseMax(target).array() + config_.spacetime_pad;
        const Eigen::Vector2d extent = high - low;
        cell_ = cellSize(extent.maxCoeff());
        nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cell_)));
        ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cell_)));
        // Centre the grid on the region so that start and target sit alike in their cells.
        origin_ = 0.5 * (low + high) - 0.5 * cell_ * Eigen::Vector2d(nx_, ny_);
        free_.assign(static_cast<std::size_t>(nx_ * ny_), false);
        const double needed = config_.radius + config_.collision_margin;
        for (int c = 0; c < nx_ * ny_; ++c)
        {
            const Eigen::Vector2d p = centreOf(c);
            free_[c] = statics_.distance(Eigen::Vector3d(p.x(), p.y(), 0.0)) > needed;
        }
        free_[cellOf(start)] = true;
        free_[cellOf(target)] = true;
    }

    void SpaceTimePlanner::computeIntervals(const std::vector<MoverForecast> &movers)
    {
        const int cells = nx_ * ny_;
        intervals_.assign(static_cast<std::size_t>(cells), {});
        std::size_t instants = 0;
        for (const MoverForecast &m : movers)
            instants = std::max(instants, m.boxes.size());
        if (instants == 0)
        {
            for (int c = 0; c < cells; ++c)
                intervals_[c].push_back({0.0, kInf});
            return;
        }
        const double step = movers.front().step;
        // unsafe[c * instants + k]: some mover's box at instant k comes too near the cell's centre.
        std::vector<unsigned char> unsafe(static_cast<std::size_t>(cells) * instants, 0);
        std::vector<unsigned char> touched(static_cast<std::size_t>(cells), 0);
        const double halfDiagonal = 0.5 * std::sqrt(2.0) * cell_;
        for (const MoverForecast &m : movers)
        {
            const double reach = config_.radius + config_.spacetime_margin + halfDiagonal + 0.5 * m.speed * step;
            for (std::size_t k = 0; k < instants; ++k)
            {
                const ForecastBox &box = m.boxes[std::min(k, m.boxes.size() - 1)];
                const Eigen::Vector2d lo = box.centre - box.halfSize - Eigen::Vector2d::Constant(reach);
                const Eigen::Vector2d hi = box.centre + box.halfSize + Eigen::Vector2d::Constant(reach);
                auto index = [&](double x, double o, int n) {
                    return static_cast<int>(std::clamp(std::floor((x - o) / cell_), 0.0, n - 1.0));
                };
                if (hi.x() < origin_.x() || hi.y() < origin_.y() || lo.x() > origin_.x() + nx_ * cell_ ||
                    lo.y() > origin_.y() + ny_ * cell_)
                    continue;
                const int i0 = index(lo.x(), origin_.x(), nx_), i1 = index(hi.x(), origin_.x(), nx_);
                const int j0 = index(lo.y(), origin_.y(), ny_), j1 = index(hi.y(), origin_.y(), ny_);
                for (int j = j0; j <= j1; ++j)
                    for (int i = i0; i <= i1; ++i)
                    {
                        const int c = j * nx_ + i;
                        const Eigen::Vector2d p = centreOf(c);
                        if (pointBoxDistance(p.x(), p.y(), box.centre.x(), box.centre.y(), box.halfSize.x(),
                                             box.halfSize.y()) <= reach)
                        {
                            unsafe[static_cast<std::size_t>(c) * instants + k] = 1;
                            touched[c] = 1;
                        }
                    }
            }
        }
        for (int c = 0; c < cells; ++c)
        {
            if (!touched[c])
            {
                intervals_[c].push_back({0.0, kInf});
                continue;
            }
            const unsigned char *row = &unsafe[static_cast<std::size_t>(c) * instants];
            std::size_t k = 0;
            while (k < instants)
            {
                while (k < instants && row[k])
                    ++k;
                if (k == instants)
                    break;
                const std::size_t first = k;
                while (k < instants && !row[k])
                    ++k;
                // Safe from one instant after the last unsafe one (the box may be near until then) to the
                // instant before the next unsafe one; the last instant holds for ever.
                const double begin = first == 0 ? 0.0 : first * step;
                const double end = k == instants ? kInf : (k - 1) * step;
                intervals_[c].push_back({begin, end});
            }
        }
    }

    SpaceTimePlan SpaceTimePlanner::plan(const Eigen::Vector2d &start, double speed, const Eigen::Vector2d &target,
                                         const std::vector<MoverForecast> &movers)
    {
        SpaceTimePlan result;
        buildGrid(start, target);
        computeIntervals(movers);
        const int startCell = cellOf(start), goalCell = cellOf(target);
        // The UAV is where it is: it may always leave its cell at once, even when a mover is near it now.
        auto &startIntervals = intervals_[startCell];
        if (startIntervals.empty() || startIntervals.front().begin > 0.0)
            startIntervals.insert(startIntervals.begin(), {0.0, 0.0});

        const double vmax = config_.max_speed, accel = config_.max_accel;
        auto level = [&](double v) { return static_cast<int>(std::lround(v / vmax * kSpeedLevels)); };
        auto heuristic = [&](int cell) { return (centreOf(cell) - centreOf(goalCell)).norm() / vmax; };
        std::vector<Node> nodes;
        nodes.push_back({startCell, 0, 0.0, 0.0, std::clamp(speed, 0.0, vmax), -1});
        std::unordered_map<long long, double> best;  // (cell, interval, speed level) -> earliest arrival
        auto key = [&](int cell, int interval, double v) {
            return (static_cast<long long>(cell) * 1024 + interval) * (kSpeedLevels + 1) + level(v);
        };
        using Entry = std::pair<double, int>;  // (f, node)
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
        open.push({heuristic(startCell), 0});
        best[key(startCell, 0, nodes[0].speed)] = 0.0;
        int goal = -1;
        const double latest = 4.0 * config_.spacetime_horizon;
        while (!open.empty() && result.expansions < kMaxExpansions)
        {
            const int index = open.top().second;
            open.pop();
            const Node node = nodes[index];
            if (best[key(node.cell, node.interval, node.speed)] < node.time)
                continue;  // superseded by an earlier arrival
            ++result.expansions;
            const Interval here = intervals_[node.cell][node.interval];
            if (node.cell == goalCell && here.end - node.time >= config_.spacetime_goal_hold)
            {
                goal = index;
                break;
            }
            const int ci = node.cell % nx_, cj = node.cell / nx_;
            const bool atRest = node.speed <= kAtRest;
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di)
                {
                    const int ni = ci + di, nj = cj + dj;
                    if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= nx_ || nj >= ny_)
                        continue;
                    const int next = nj * nx_ + ni;
                    if (!free_[next])
                        continue;
                    const double d = cell_ * std::sqrt(static_cast<double>(di * di + dj * dj));
                    const double v0 = node.speed;
                    const double faster = std::min(vmax, std::sqrt(v0 * v0 + 2.0 * accel * d));
                    const double slower = std::sqrt(std::max(0.0, v0 * v0 - 2.0 * accel * d));
                    const double options[3] = {faster, atRest ? 0.0 : std::min(v0, vmax), slower};
                    for (int o = 0; o < 3; ++o)
                    {
                        const double v1 = options[o];
                        if ((o > 0 && level(v1) == level(options[0])) || (o == 2 && level(v1) == level(options[1])))
                            continue;
                        const double duration = moveTime(d, v0, v1, accel);
                        const double half = 0.5 * duration;
                        const auto &there = intervals_[next];
                        for (int n = 0; n < static_cast<int>(there.size()); ++n)
                        {
                            const Interval &target = there[n];
                            // Leave now, or (at rest) wait in this cell until the neighbour is safe by the time
                            // the UAV crosses into it; in its cell until half way, in the neighbour from then on.
                            double departure = node.time;
                            if (target.begin > departure + half)
                            {
                                if (!atRest)
                                    continue;
                                departure = target.begin - half;
                            }
                            if (departure + half > here.end || departure + duration > target.end ||
                                departure + duration > latest)
                                continue;
                            const double arrival = departure + duration;
                            const long long k = key(next, n, v1);
                            const auto found = best.find(k);
                            if (found != best.end() && found->second <= arrival)
                                continue;
                            best[k] = arrival;
                            nodes.push_back({next, n, arrival, departure, v1, index});
                            open.push({arrival + heuristic(next), static_cast<int>(nodes.size()) - 1});
                        }
                    }
                }
        }
        if (goal < 0)
            return result;

        std::vector<int> chain;
        for (int i = goal; i >= 0; i = nodes[i].parent)
            chain.push_back(i);
        std::reverse(chain.begin(), chain.end());
        result.found = true;
        result.waypoints.push_back({start, 0.0});
        for (std::size_t i = 1; i < chain.size(); ++i)
        {
            const Node &n = nodes[chain[i]];
            const Eigen::Vector2d from = result.waypoints.back().position;
            if (n.departure > result.waypoints.back().time + 1e-9)
                result.waypoints.push_back({from, n.departure});  // a wait
            const Eigen::Vector2d to = i + 1 == chain.size() ? target : centreOf(n.cell);
            result.waypoints.push_back({to, n.time});
        }
        if (chain.size() == 1)
            result.waypoints.push_back({target, 0.0});
        return result;
    }
}  // namespace bgonav::dwa
