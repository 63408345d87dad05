#include "bgonav/dwa/SpaceTimePlanner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>
#include <utility>

#include "bgonav/dwa/Geometry2D.h"

namespace bgonav::dwa
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        constexpr double kAtRest = 1e-6;      // m/s: slower counts as standing still
        constexpr int kSpeedLevels = 4;       // speed classes of the duplicate test
        constexpr int kMaxCellsPerSide = 64;  // the automatic cell grows rather than the grid
        // m: points at most this far apart cover a segment tested against the movers (every point of it lies
        // within half of it of one).
        constexpr double kSample = 0.05;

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
        forecast_end_ = 0.0;
        if (instants == 0)
        {
            for (int c = 0; c < cells; ++c)
                intervals_[c].push_back({0.0, kInf});
            return;
        }
        const double step = movers.front().step;
        forecast_end_ = static_cast<double>(instants - 1) * step;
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
            appendSafeRuns(&unsafe[static_cast<std::size_t>(c) * instants], instants, step, intervals_[c]);
        }
    }

    void SpaceTimePlanner::appendSafeRuns(const unsigned char *unsafe, std::size_t instants, double step,
                                          std::vector<Interval> &out)
    {
        std::size_t k = 0;
        while (k < instants)
        {
            while (k < instants && unsafe[k])
                ++k;
            if (k == instants)
                break;
            const std::size_t first = k;
            while (k < instants && !unsafe[k])
                ++k;
            // Safe from one instant after the last unsafe one (the box may be near until then) to the
            // instant before the next unsafe one; the last instant holds for ever.
            const double begin = first == 0 ? 0.0 : first * step;
            const double end = k == instants ? kInf : (k - 1) * step;
            out.push_back({begin, end});
        }
    }

    void SpaceTimePlanner::computeReachability(int goalCell)
    {
        // Dijkstra from the target over the statically free cells (8-neighbours): the static grid distance,
        // a lower bound of the way any timed plan still has to go.
        const int cells = nx_ * ny_;
        to_goal_.assign(static_cast<std::size_t>(cells), kInf);
        using Entry = std::pair<double, int>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
        to_goal_[goalCell] = 0.0;
        open.push({0.0, goalCell});
        while (!open.empty())
        {
            const double d = open.top().first;
            const int cell = open.top().second;
            open.pop();
            if (d > to_goal_[cell])
                continue;
            forEachNeighbour(cell, [&](int next, double step) {
                const double nd = d + step;
                if (free_[next] && nd < to_goal_[next])
                {
                    to_goal_[next] = nd;
                    open.push({nd, next});
                }
            });
        }
        // Past the forecast's last instant nothing changes any more: from then on the target is reached only
        // through cells whose last safe interval lasts for ever, connected to a target safe for ever.
        final_reach_.assign(static_cast<std::size_t>(cells), 0);
        auto forever = [&](int cell) { return !intervals_[cell].empty() && intervals_[cell].back().end == kInf; };
        if (!forever(goalCell))
            return;
        std::vector<int> stack{goalCell};
        final_reach_[goalCell] = 1;
        while (!stack.empty())
        {
            const int cell = stack.back();
            stack.pop_back();
            forEachNeighbour(cell, [&](int next, double) {
                if (free_[next] && !final_reach_[next] && forever(next))
                {
                    final_reach_[next] = 1;
                    stack.push_back(next);
                }
            });
        }
    }

    double SpaceTimePlanner::unhinderedTime(double distance, double speed) const
    {
        // Accelerate at max_accel up to max_speed, then cruise: the fastest way over the static grid distance.
        const double vmax = config_.max_speed, accel = config_.max_accel;
        const double v0 = std::clamp(speed, 0.0, vmax);
        const double rampLength = (vmax * vmax - v0 * v0) / (2.0 * accel);
        if (distance <= rampLength)
            return (std::sqrt(v0 * v0 + 2.0 * accel * distance) - v0) / accel;
        return (vmax - v0) / accel + (distance - rampLength) / vmax;
    }

    SpaceTimePlan SpaceTimePlanner::plan(const Eigen::Vector2d &start, double speed, const Eigen::Vector2d &target,
                                         const std::vector<MoverForecast> &movers)
    {
        SpaceTimePlan result;
        buildGrid(start, target);
        computeIntervals(movers);
        const int startCell = cellOf(start), goalCell = cellOf(target);
        // The UAV is where it is, even when its cell is unsafe now (a mover near the cell, not necessarily near
        // the UAV). A UAV at rest may stay at its own position as long as that keeps the DWA's margin from every
        // forecast box, and leave it along a move that keeps the margin over the whole segment for the move's
        // duration (checked in search()); a moving one has no start, and the DWA alone flies on.
        auto &startIntervals = intervals_[startCell];
        start_ = start;
        start_movers_ = &movers;
        const bool unsafeNow = startIntervals.empty() || startIntervals.front().begin > 0.0;
        start_interval_special_ = unsafeNow && speed <= kAtRest;
        if (unsafeNow)
            startIntervals.insert(startIntervals.begin(), {0.0, start_interval_special_ ? startSafeUntil(movers) : 0.0});
        computeReachability(goalCell);
        const double vmax = config_.max_speed;
        speed = std::clamp(speed, 0.0, vmax);
        result.unhinderedArrival = unhinderedTime(to_goal_[startCell], speed);

        // The last moment an arrival in the target's cell can still be held there for spacetime_goal_hold: no
        // state that cannot reach the target by then (at full speed over the static distance) is searched.
        double deadline = -kInf;
        for (const Interval &i : intervals_[goalCell])
            if (i.end - i.begin >= config_.spacetime_goal_hold)
                deadline = std::max(deadline, i.end - config_.spacetime_goal_hold);
        deadline = std::min(deadline, 4.0 * config_.spacetime_horizon);
        if (!std::isfinite(result.unhinderedArrival) || result.unhinderedArrival > deadline)
            return result;  // walled off from the target, or the target is never safe for long enough

        std::vector<SearchNode> nodes;
        nodes.push_back({startCell, 0, 0.0, 0.0, speed, -1});
        const int goal = search(goalCell, deadline, nodes, result.expansions);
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
            const SearchNode &n = nodes[chain[i]];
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

    bool SpaceTimePlanner::segmentClearOf(const Eigen::Vector2d &a, const Eigen::Vector2d &b, double time) const
    {
        const int samples = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kSample)));
        const double spacing = (b - a).norm() / samples;
        for (std::size_t i = 0; i < start_movers_->size(); ++i)
        {
            const MoverForecast &m = (*start_movers_)[i];
            const double instant = time / m.step;
            const double needed = start_floor_[i] + 0.5 * spacing;
            for (const std::size_t k : {static_cast<std::size_t>(std::floor(instant)),
                                        static_cast<std::size_t>(std::ceil(instant))})
            {
                const ForecastBox &box = m.boxes[std::min(k, m.boxes.size() - 1)];
                for (int j = 0; j <= samples; ++j)
                {
                    const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(j) / samples);
                    if (pointBoxDistance(p.x(), p.y(), box.centre.x(), box.centre.y(), box.halfSize.x(),
                                         box.halfSize.y()) <= needed)
                        return false;
                }
            }
        }
        return true;
    }

    double SpaceTimePlanner::startSafeUntil(const std::vector<MoverForecast> &movers)
    {
        if (movers.empty())
            return kInf;
        // The DWA's margin from each box, and between two instants half a step's travel of the box; a mover
        // nearer than that now (the UAV is where it is) must not come nearer than it is, less half a sample.
        start_floor_.clear();
        for (const MoverForecast &m : movers)
        {
            const ForecastBox &box = m.boxes.front();
            const double now = pointBoxDistance(start_.x(), start_.y(), box.centre.x(), box.centre.y(),
                                                box.halfSize.x(), box.halfSize.y());
            const double needed = config_.radius + config_.collision_margin + 0.5 * m.speed * m.step;
            start_floor_.push_back(std::max(config_.radius, std::min(needed, now - 0.5 * kSample - 1e-3)));
        }
        const double step = movers.front().step;
        for (double t = 0.0; t <= forecast_end_ + 1e-9; t += step)
            if (!segmentClearOf(start_, start_, t))
                return std::max(0.0, t - step);
        return kInf;
    }

    bool SpaceTimePlanner::moveClear(const Eigen::Vector2d &to, double departure, double arrival) const
    {
        // The whole segment, at every instant of the move (the DWA does not follow the grid's motion exactly).
        const double step = start_movers_->empty() ? arrival - departure : start_movers_->front().step;
        for (double t = departure; t < arrival + step; t += step)
            if (!segmentClearOf(start_, to, std::min(t, arrival)))
                return false;
        return true;
    }

    int SpaceTimePlanner::search(int goalCell, double deadline, std::vector<SearchNode> &nodes, std::size_t &expansions) const
    {
        const double vmax = config_.max_speed, accel = config_.max_accel;
        auto level = [&](double v) { return static_cast<int>(std::lround(v / vmax * kSpeedLevels)); };
        // Admissible: no plan covers the static grid distance faster than at full speed.
        auto heuristic = [&](int cell) { return to_goal_[cell] / vmax; };
        std::unordered_map<long long, double> best;  // (cell, interval, speed level) -> earliest arrival
        auto key = [&](int cell, int interval, double v) {
            return (static_cast<long long>(cell) * 1024 + interval) * (kSpeedLevels + 1) + level(v);
        };
        using Entry = std::pair<double, int>;  // (f, node)
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
        open.push({heuristic(nodes[0].cell), 0});
        best[key(nodes[0].cell, 0, nodes[0].speed)] = 0.0;
        while (!open.empty() && expansions < kMaxExpansions)
        {
            const int index = open.top().second;
            open.pop();
            const SearchNode node = nodes[index];
            if (best[key(node.cell, node.interval, node.speed)] < node.time)
                continue;  // superseded by an earlier arrival
            ++expansions;
            const Interval here = intervals_[node.cell][node.interval];
            if (node.cell == goalCell && here.end - node.time >= config_.spacetime_goal_hold)
                return index;
            const bool atRest = node.speed <= kAtRest;
            forEachNeighbour(node.cell, [&](int next, double d) {
                if (!std::isfinite(to_goal_[next]))
                    return;  // statically blocked, or walled off from the target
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
                        if (n == 0 && next == nodes[0].cell && start_interval_special_)
                            continue;  // the UAV's own position is safe then, not the cell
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
                        const double arrival = departure + duration;
                        // From the UAV's own position (an unsafe start cell) the move itself is checked below:
                        // it has only to set off while that position is still clear.
                        const bool ownStart = index == 0 && start_interval_special_;
                        if (departure + (ownStart ? 0.0 : half) > here.end || arrival > target.end ||
                            arrival + heuristic(next) > deadline)
                            continue;
                        // Past the forecast's end the movers stand still: a cell from which the target
                        // cannot then be reached is a dead end.
                        if (arrival >= forecast_end_ && !final_reach_[next])
                            continue;
                        if (ownStart && !moveClear(centreOf(next), departure, arrival))
                            continue;
                        const long long k = key(next, n, v1);
                        const auto found = best.find(k);
                        if (found != best.end() && found->second <= arrival)
                            continue;
                        best[k] = arrival;
                        nodes.push_back({next, n, arrival, departure, v1, index});
                        open.push({arrival + heuristic(next), static_cast<int>(nodes.size()) - 1});
                    }
                }
            });
        }
        return -1;
    }
}  // namespace bgonav::dwa
