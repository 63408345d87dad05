#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "bgonav/dwa/Config.h"
#include "bgonav/dwa/MoverTracker.h"
#include "bgonav/world/ClearanceSource.h"

namespace bgonav::dwa
{
    /** \brief A point of a timed plan: be at `position` at `time` seconds after the plan's start. */
    struct TimedWaypoint
    {
        Eigen::Vector2d position{Eigen::Vector2d::Zero()};
        double time{0.0};
    };

    /** \brief What SpaceTimePlanner::plan returns: a piecewise-linear motion in space and time, from the start
        (time 0) to the target. Two successive waypoints at the same position are a wait there. */
    struct SpaceTimePlan
    {
        bool found{false};
        std::vector<TimedWaypoint> waypoints;
        std::size_t expansions{0};  ///< search states expanded (the cost of the plan)
        /** \brief The arrival without movers: the static grid distance to the target at full acceleration up to
            max_speed (infinite when the target is walled off); how much later arrival() is is what the movers
            cost. Set whether or not a plan was found. */
        double unhinderedArrival{0.0};

        /** \brief Where the plan is at time t (clamped to its first and last waypoint). */
        Eigen::Vector2d positionAt(double t) const;
        /** \brief Whether the plan stands still at time t (inside a wait, or before the first move). */
        bool waitingAt(double t) const;
        /** \brief The time the plan arrives at its target. */
        double arrival() const { return waypoints.empty() ? 0.0 : waypoints.back().time; }
    };

    /** \brief Safe Interval Path Planning (Phillips & Likhachev, ICRA 2011) on a coarse grid around the way to
        a target, for a UAV with a speed limit and an acceleration limit.

        The grid covers the bounding box of the start and the target, padded. A cell is statically free when
        the UAV's disc at its centre keeps Config::collision_margin from the static obstacles. For each free
        cell the forecast of every mover (MoverForecast boxes at one step apart) gives the safe intervals: the
        maximal runs of forecast instants at which the disc keeps spacetime_margin plus half a cell from every
        box. The search runs A* over (cell, safe interval, speed) states ordered by arrival time, as SIPP
        does: from a state one may move to one of the eight neighbours, arriving within one of its safe
        intervals, and, standing still, wait in the current interval first (the "wait here, then go" the
        layer exists for). As in the acceleration-aware SIPP of Ali & Yakovlev (AAAI 2023), the speed is part
        of the state: a move of length d changes the speed by at most what max_accel allows over d (to the
        highest, the same or the lowest reachable speed), it takes the time of that constant acceleration, and
        only a UAV at rest may wait. The goal is the target's cell, reached in an interval that lasts at least
        spacetime_goal_hold after the arrival. A start at rest whose cell is unsafe now searches from the UAV's
        own position instead: it may wait there while that position keeps the controller's margin from every
        forecast box, and its first move must keep that margin over the whole segment for the move's duration
        (a mover already nearer may not come nearer). The forecast's uncertainty (a track whose ends are not known
        fans out) shortens the intervals; planning ends when no safe interval is left to reach.

        Usable alone (tests); DwaController re-plans with it every spacetime_replan seconds when
        Config::spacetime_layer is on. */
    class SpaceTimePlanner
    {
    public:
        SpaceTimePlanner(const Config &config, const ClearanceSource &statics);

        /** \brief Plans from `start` (moving at `speed` toward the first move) to `target` among the movers'
            forecast (every forecast's step must be the same; its last instant is taken to hold for ever). */
        SpaceTimePlan plan(const Eigen::Vector2d &start, double speed, const Eigen::Vector2d &target,
                           const std::vector<MoverForecast> &movers);

        /** \brief The grid's cell size for a region of the given extent (Config::spacetime_cell, or automatic). */
        double cellSize(double extent) const;

        /** \brief The most states one search expands; a search that reaches it fails. */
        static constexpr std::size_t kMaxExpansions = 10000;

    private:
        struct Interval
        {
            double begin;
            double end;  ///< +inf when safe to the end of the forecast
        };

        /** One search state: in `cell` within its safe interval `interval` from `time` on, at `speed`. */
        struct SearchNode
        {
            int cell;
            int interval;
            double time;       ///< arrival in the cell
            double departure;  ///< when the move into this cell began (after any wait in the parent)
            double speed;
            int parent;
        };

        void buildGrid(const Eigen::Vector2d &start, const Eigen::Vector2d &target);
        void computeIntervals(const std::vector<MoverForecast> &movers);
        static void appendSafeRuns(const unsigned char *unsafe, std::size_t instants, double step,
                                   std::vector<Interval> &out);
        void computeReachability(int goalCell);
        int search(int goalCell, double deadline, std::vector<SearchNode> &nodes, std::size_t &expansions) const;
        double unhinderedTime(double distance, double speed) const;
        /** Whether every point of segment a-b keeps start_floor_ (radius + collision_margin, or less for a mover
            already nearer the start than that) from every mover's box at `time`. */
        bool segmentClearOf(const Eigen::Vector2d &a, const Eigen::Vector2d &b, double time) const;
        /** The last instant up to which the UAV's own start position stays clear (0 when it is not now). */
        double startSafeUntil(const std::vector<MoverForecast> &movers);
        /** Whether the segment from the start to `to` stays clear from departure to arrival. */
        bool moveClear(const Eigen::Vector2d &to, double departure, double arrival) const;
        int cellOf(const Eigen::Vector2d &p) const;
        /** Calls f(neighbour, distance) for each of the up to eight grid neighbours of `cell`. */
        template <class F>
        void forEachNeighbour(int cell, F &&f) const
        {
            const int ci = cell % nx_, cj = cell / nx_;
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di)
                {
                    const int ni = ci + di, nj = cj + dj;
                    if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= nx_ || nj >= ny_)
                        continue;
                    f(nj * nx_ + ni, cell_ * ((di == 0 || dj == 0) ? 1.0 : 1.4142135623730951));
                }
        }
        Eigen::Vector2d centreOf(int cell) const;

        Config config_;
        const ClearanceSource &statics_;
        Eigen::Vector2d origin_{Eigen::Vector2d::Zero()};
        double cell_{1.0};
        int nx_{0};
        int ny_{0};
        std::vector<bool> free_;
        std::vector<std::vector<Interval>> intervals_;  ///< per cell, sorted
        double forecast_end_{0.0};                      ///< time of the forecast's last instant
        std::vector<double> to_goal_;                   ///< per cell, static grid distance to the target (m)
        std::vector<unsigned char> final_reach_;        ///< per cell, target reachable once the movers stand still
        Eigen::Vector2d start_{Eigen::Vector2d::Zero()};
        const std::vector<MoverForecast> *start_movers_{nullptr};  ///< the forecast of the current plan()
        std::vector<double> start_floor_;  ///< per mover, the least distance of the UAV's centre from its box
        /** The start cell is unsafe now: its first interval is the UAV's own position's, not the cell's. */
        bool start_interval_special_{false};
    };
}  // namespace bgonav::dwa
