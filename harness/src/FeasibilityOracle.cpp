// The feasibility oracle's search (FeasibilityOracle.h): A* on arrival time over motion primitives of the
// simulation's unicycle among the movers' true motion.
#include "bgonav/harness/FeasibilityOracle.h"

#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>

#include "OracleGeometry.h"
#include "bgonav/harness/Simulation.h"

namespace bgonav::harness
{
    namespace
    {
        using oracle::ObstacleField;
        using oracle::UavLimits;

        constexpr double kInf = std::numeric_limits<double>::infinity();
        constexpr int kAccelChoices = 3;  // max_accel, 0, -brake_decel
        constexpr int kSteerChoices = 5;  // yaw-rate targets -1, -1/2, 0, 1/2, 1 of max_yaw_rate
        // The 8-connected grid's paths are at most this much longer than the straight line (1 / cos 22.5 deg).
        constexpr double kOctileStretch = 1.0824;

        /** Shortest static distance to the goal on a grid whose cells are blocked only where every point of
            the cell is in contact (so the grid never cuts a real passage), divided by the grid's stretch: a
            lower bound, up to one cell, on the length of any flight to the goal. */
        class StaticDistance
        {
        public:
            StaticDistance(const ObstacleField &field, const Bounds &bounds, const Eigen::Vector2d &goal, double cell)
              : lo_(bounds.min.head<2>()), cell_(cell)
            {
                nx_ = std::max(1, int(std::ceil((bounds.max.x() - lo_.x()) / cell)));
                ny_ = std::max(1, int(std::ceil((bounds.max.y() - lo_.y()) / cell)));
                distance_.assign(std::size_t(nx_) * ny_, kInf);
                std::vector<char> blocked(distance_.size());
                for (int j = 0; j < ny_; ++j)
                    for (int i = 0; i < nx_; ++i)
                        blocked[index(i, j)] = field.staticClearance(centre(i, j)) < -0.7072 * cell;
                dijkstra(blocked, cellOf(goal));
            }

            double at(const Eigen::Vector2d &p, const Eigen::Vector2d &goal) const
            {
                const double grid = distance_[index(cellOf(p))];
                return std::max((p - goal).norm(), grid / kOctileStretch - 1.5 * cell_);
            }

        private:
            std::size_t index(int i, int j) const { return std::size_t(j) * nx_ + i; }
            std::size_t index(const Eigen::Vector2i &c) const { return index(c.x(), c.y()); }
            Eigen::Vector2d centre(int i, int j) const { return lo_ + cell_ * Eigen::Vector2d(i + 0.5, j + 0.5); }
            Eigen::Vector2i cellOf(const Eigen::Vector2d &p) const
            {
                return {std::clamp(int((p.x() - lo_.x()) / cell_), 0, nx_ - 1),
                        std::clamp(int((p.y() - lo_.y()) / cell_), 0, ny_ - 1)};
            }

            void dijkstra(const std::vector<char> &blocked, const Eigen::Vector2i &goal)
            {
                using Item = std::pair<double, std::size_t>;
                std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
                distance_[index(goal)] = 0.0;
                open.push({0.0, index(goal)});
                while (!open.empty())
                {
                    const auto [d, k] = open.top();
                    open.pop();
                    if (d > distance_[k])
                        continue;
                    const int i = int(k % std::size_t(nx_)), j = int(k / std::size_t(nx_));
                    for (int di = -1; di <= 1; ++di)
                        for (int dj = -1; dj <= 1; ++dj)
                        {
                            const int u = i + di, v = j + dj;
                            if ((di == 0 && dj == 0) || u < 0 || v < 0 || u >= nx_ || v >= ny_ || blocked[index(u, v)])
                                continue;
                            const double next = d + cell_ * ((di != 0 && dj != 0) ? M_SQRT2 : 1.0);
                            if (next < distance_[index(u, v)])
                            {
                                distance_[index(u, v)] = next;
                                open.push({next, index(u, v)});
                            }
                        }
                }
            }

            Eigen::Vector2d lo_;
            double cell_;
            int nx_{0}, ny_{0};
            std::vector<double> distance_;
        };

        struct Node
        {
            Pose2 pose;
            double v, w;
            int layer;             ///< primitives flown since the start; the time is layer * primitiveDuration
            std::uint32_t parent;
            std::uint8_t primitive;
        };

        struct Outcome
        {
            bool valid{false};
            int goalStep{-1};  ///< step of the primitive at whose end the goal is reached, or -1
            Node end{};
        };

        class Search
        {
        public:
            Search(const SimScenario &scenario, const World &world, std::uint64_t seed, const OracleOptions &options)
              : scenario_(scenario), options_(options), limits_(UavLimits::of(scenario, oracleTimeLimit(scenario))),
                field_(world, Simulation(scenario, world).moversForSeed(seed), scenario.scenario.uavRadius),
                goal_(scenario.scenario.goal.head<2>()),
                steps_(std::max(1, int(std::lround(options.primitiveDuration / limits_.dt)))),
                cell_(options.cellSize > 0.0 ? options.cellSize
                                             : std::max({0.25, limits_.radius, limits_.maxSpeed * options.primitiveDuration / 8.0})),
                distance_(field_, world.bounds(), goal_, 0.5 * cell_), boundsMin_(world.bounds().min.head<2>()),
                intervals_(field_, boundsMin_, cell_, limits_.dt, double(limits_.maxSteps) * limits_.dt,
                           0.7072 * cell_ + options.margin)
            {
            }

            OracleResult run();

        private:
            Node advance(const Node &n, int primitive) const;
            bool stepClear(const Pose2 &pose, const Node &next, double t0) const;
            Outcome fly(const Node &from, int primitive) const;
            double heuristic(const Node &n) const;
            std::uint64_t key(const Node &n);
            std::vector<TrajectorySample> witness(std::uint32_t last, int lastPrimitive, int goalStep) const;

            const SimScenario &scenario_;
            OracleOptions options_;
            UavLimits limits_;
            ObstacleField field_;
            Eigen::Vector2d goal_;
            int steps_;    ///< sim steps per primitive
            double cell_;
            StaticDistance distance_;
            Eigen::Vector2d boundsMin_;
            oracle::SafeIntervals intervals_;
            std::vector<Node> nodes_;
        };

        // One sim step of a primitive from n: the command it holds and the pose at its end.
        Node Search::advance(const Node &n, int primitive) const
        {
            const double accel[kAccelChoices] = {limits_.maxAccel, 0.0, -limits_.brakeDecel};
            const double steer = 0.5 * limits_.maxYawRate * (primitive % kSteerChoices - 2);
            Node next = n;
            next.v = std::clamp(n.v + accel[primitive / kSteerChoices] * limits_.dt, 0.0, limits_.maxSpeed);
            const double dw = std::clamp(steer - n.w, -limits_.maxYawAccel * limits_.dt, limits_.maxYawAccel * limits_.dt);
            next.w = std::clamp(n.w + dw, -limits_.maxYawRate, limits_.maxYawRate);
            next.pose = integrateUnicycle(n.pose, next.v, next.w, limits_.dt);
            return next;
        }

        // The step from `pose` with next's command starting at t0 keeps the margin: first one sample at the step's
        // middle, which bounds the whole step (every instant is within dt / 2 of it); only when that cannot
        // clear it, samples at most sampleMotion of relative motion apart.
        bool Search::stepClear(const Pose2 &pose, const Node &next, double t0) const
        {
            if (!field_.inside(next.pose.position()))
                return false;
            const double half = 0.5 * limits_.dt;
            const Eigen::Vector2d mid = integrateUnicycle(pose, next.v, next.w, half).position();
            const double s = field_.staticClearance(mid) - next.v * half;
            if (s > options_.margin && field_.moverClearance(mid, t0 + half) - (next.v + field_.moverSpeed()) * half > options_.margin)
                return true;
            if (s + next.v * half <= options_.margin)
                return false;
            const int samples = std::max(1, int(std::ceil((next.v + field_.moverSpeed()) * limits_.dt /
                                                          (2.0 * options_.sampleMotion))));
            const auto c = oracle::stepClearance(field_, pose, next.v, next.w, t0, limits_.dt, samples);
            return !c.outside && c.certified > options_.margin;
        }

        // Flies one primitive from `from`, checking every step for clearance; stops early at the goal.
        Outcome Search::fly(const Node &from, int primitive) const
        {
            Outcome out;
            Node n = from;
            const long firstStep = long(from.layer) * steps_;
            for (int k = 0; k < steps_; ++k)
            {
                if (firstStep + k + 1 > limits_.maxSteps)
                    return out;
                const Node next = advance(n, primitive);
                if (!stepClear(n.pose, next, double(firstStep + k) * limits_.dt))
                    return out;
                n = next;
                if ((n.pose.position() - goal_).norm() <= limits_.goalTolerance)
                {
                    out.goalStep = k;
                    break;
                }
            }
            n.layer = from.layer + 1;
            out.valid = true;
            out.end = n;
            return out;
        }

        // Least time to cover the static distance to the goal disc from speed v at max_accel, max_speed.
        double Search::heuristic(const Node &n) const
        {
            const double d = std::max(0.0, distance_.at(n.pose.position(), goal_) - limits_.goalTolerance);
            const double a = limits_.maxAccel, vmax = limits_.maxSpeed, v = n.v;
            const double rampTime = (vmax - v) / a, rampLength = 0.5 * (v + vmax) * rampTime;
            if (d <= rampLength)
                return (-v + std::sqrt(v * v + 2.0 * a * d)) / a;
            return rampTime + (d - rampLength) / vmax;
        }

        std::uint64_t Search::key(const Node &n)
        {
            const auto clampBits = [](long value, int bits) { return std::uint64_t(std::clamp(value, 0L, (1L << bits) - 1)); };
            const Eigen::Vector2d p = (n.pose.position() - boundsMin_) / cell_;
            double heading = std::fmod(n.pose.heading, 2.0 * M_PI);
            if (heading < 0.0)
                heading += 2.0 * M_PI;
            const long ih = long(heading / (2.0 * M_PI) * options_.headingBins) % options_.headingBins;
            const long iv = std::lround(n.v / (limits_.maxAccel * steps_ * limits_.dt));
            const long iw = std::lround(n.w / (0.5 * limits_.maxYawRate)) + 2;
            // At rest the time itself tells states apart (waiting is how the UAV lets a mover pass); in motion the
            // safe interval of the cell does, so that the same manoeuvre a little later is not searched again.
            const bool rest = n.v == 0.0 && n.w == 0.0;
            const long when = rest ? n.layer : intervals_.index(n.pose.position(), n.layer * steps_ * limits_.dt);
            std::uint64_t k = (rest ? 1u : 0u);
            k = (k << 12) | clampBits(when, 12);
            k = (k << 12) | clampBits(long(std::floor(p.x())), 12);
            k = (k << 12) | clampBits(long(std::floor(p.y())), 12);
            k = (k << 7) | clampBits(ih, 7);
            k = (k << 7) | clampBits(iv, 7);
            return (k << 3) | clampBits(iw, 3);
        }

        // The flight of the path ending with `lastPrimitive` from node `last`, replayed step by step with the
        // search's own arithmetic (advance), so that it is the flight the search checked.
        std::vector<TrajectorySample> Search::witness(std::uint32_t last, int lastPrimitive, int goalStep) const
        {
            std::vector<int> primitives{lastPrimitive};
            for (std::uint32_t i = last; i != 0; i = nodes_[i].parent)
                primitives.push_back(nodes_[i].primitive);
            Node n = nodes_[0];
            std::vector<TrajectorySample> flight{{0.0, n.pose.x, n.pose.y, n.pose.heading, 0.0, 0.0}};
            for (auto p = primitives.rbegin(); p != primitives.rend(); ++p)
            {
                const int count = p + 1 == primitives.rend() ? goalStep + 1 : steps_;
                for (int k = 0; k < count; ++k)
                {
                    n = advance(n, *p);
                    flight.push_back({double(flight.size()) * limits_.dt, n.pose.x, n.pose.y, n.pose.heading, n.v, n.w});
                }
            }
            return flight;
        }

        OracleResult Search::run()
        {
            OracleResult result;
            result.timeLimit = double(limits_.maxSteps) * limits_.dt;
            nodes_.push_back({{goal_.x(), goal_.y(), 0.0}, 0.0, 0.0, 0, 0, 0});
            const Eigen::Vector2d start = scenario_.scenario.start.head<2>();
            nodes_[0].pose = {start.x(), start.y(), scenario_.startHeading()};
            if (field_.staticClearance(start) <= options_.margin || field_.moverClearance(start, 0.0) <= options_.margin)
                return result.searchExhausted = true, result;
            if ((start - goal_).norm() <= limits_.goalTolerance)
            {
                result.feasibility = Feasibility::Solvable;
                result.witness = {{0.0, start.x(), start.y(), nodes_[0].pose.heading, 0.0, 0.0}};
                return result;
            }
            struct Open
            {
                double f;
                int layer;
                std::uint32_t node;
                bool operator<(const Open &o) const { return f != o.f ? f > o.f : layer < o.layer; }
            };
            std::priority_queue<Open> open;
            std::unordered_map<std::uint64_t, std::uint32_t> seen{{key(nodes_[0]), 0}};
            open.push({heuristic(nodes_[0]), 0, 0});
            const double primitiveTime = steps_ * limits_.dt;
            while (!open.empty())
            {
                if (result.expansions >= options_.maxExpansions)
                    return result.budgetExhausted = true, result;
                const std::uint32_t index = open.top().node;
                open.pop();
                ++result.expansions;
                for (int primitive = 0; primitive < kAccelChoices * kSteerChoices; ++primitive)
                {
                    const Outcome o = fly(nodes_[index], primitive);
                    if (!o.valid)
                        continue;
                    if (o.goalStep >= 0)
                    {
                        result.witness = witness(index, primitive, o.goalStep);
                        return result;
                    }
                    Node child = o.end;
                    child.parent = index;
                    child.primitive = std::uint8_t(primitive);
                    const double h = heuristic(child);
                    if (!std::isfinite(h) || !seen.emplace(key(child), std::uint32_t(nodes_.size())).second)
                        continue;
                    nodes_.push_back(child);
                    open.push({child.layer * primitiveTime + options_.heuristicWeight * h, child.layer,
                               std::uint32_t(nodes_.size() - 1)});
                }
            }
            result.searchExhausted = true;
            return result;
        }
    }  // namespace
}  // namespace bgonav::harness

namespace bgonav::harness
{
    OracleResult findWitness(const SimScenario &scenario, const World &world, std::uint64_t seed,
                             const OracleOptions &options)
    {
        Search search(scenario, world, seed, options);
        OracleResult result = search.run();
        if (result.witness.empty())
            return result;
        // Solvable only when both checks accept the witness.
        const std::vector<MovingObstacle> movers = Simulation(scenario, world).moversForSeed(seed);
        const WitnessCheck check = checkWitness(scenario, world, movers, result.witness);
        const bool simulated = check.valid && oracle::simulatorAccepts(scenario, world, seed, result.witness);
        if (!simulated)
        {
            result.rejectedWitness = check.valid ? "the simulator reported a contact or no goal" : check.problem;
            result.witness.clear();
            return result;
        }
        result.feasibility = Feasibility::Solvable;
        result.witnessClearance = check.minClearance;
        result.arrivalTime = result.witness.back().t;
        double wait = 0.0;
        for (std::size_t k = 1; k < result.witness.size(); ++k)
        {
            wait = result.witness[k].v == 0.0 ? wait + (result.witness[k].t - result.witness[k - 1].t) : 0.0;
            result.longestWait = std::max(result.longestWait, wait);
        }
        return result;
    }
}  // namespace bgonav::harness
