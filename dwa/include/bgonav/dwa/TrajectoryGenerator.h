#pragma once

#include <vector>

#include "bgonav/dwa/Config.h"
#include "bgonav/dwa/MoverTracker.h"
#include "bgonav/dwa/Types.h"
#include "bgonav/world/ClearanceSource.h"

namespace bgonav::dwa
{
    /** \brief Rolls a target velocity out over the horizon with the unicycle model and checks it for
        collision (docs/thesis.md, decision 1). Per sub-step h: the simulated velocity is ramped toward the target by at most
        max_accel*h (max_yaw_accel*h), as Nav2's StandardTrajectoryGenerator does, then
        x += v cos(theta) h, y += v sin(theta) h, theta += w h. Every pose after the start is checked
        against the static obstacles (ClearanceSource::distance - radius <= collision_margin) and every mover
        box at that pose's time (constant-velocity prediction); the first collision ends the rollout.
        With safe_stop, a rollout is also inadmissible when the UAV could not brake to a standstill from
        its end state without hitting a static obstacle (canStopFrom): the horizon alone does not protect
        a UAV whose stopping distance (v^2 / 2a, 10 m at 2 m/s and 0.2 m/s^2) exceeds it.

        Static clearance is queried only where it can matter: the clearance of a point is Lipschitz, so
        after a query at distance c the next query is skipped while c - sqrt(2) * travelled > cap
        (sqrt(2) covers bilinear distance fields); the capped minimum stays exact. */
    class TrajectoryGenerator
    {
    public:
        TrajectoryGenerator(const Config &config, const ClearanceSource &statics);

        /** \brief Fills trajectory (poses reserved once, no allocation after the first call) and returns
            false when it collides within the horizon. trajectory.minClearance is the capped minimum
            surface distance to static and moving obstacles. */
        bool generate(const UavState &start, double targetV, double targetW,
                      const std::vector<PerceivedObstacle> &movers, Trajectory &trajectory) const;

        /** \brief As generate(), against movers already forecast (MoverTracker::forecast with step sub_step and
            at least forecastCount() instants): the controller's path, which forecasts once per control step. */
        bool rollout(const UavState &start, double targetV, double targetW,
                     const std::vector<MoverForecast> &movers, Trajectory &trajectory) const;

        /** \brief As rollout(), but the target is held for only holdSteps sub-steps (0 .. steps()) before the
            braking (yaw rate ramped to 0) that goes on through the rest of the horizon and then into the
            safe-stop test: the rest of a plan chosen earlier, whose hold phase has partly elapsed. The poses
            still cover the whole horizon, so critics score it like a fresh rollout. */
        bool rollout(const UavState &start, double targetV, double targetW, int holdSteps,
                     const std::vector<MoverForecast> &movers, Trajectory &trajectory) const;

        int steps() const { return steps_; }

        /** \brief Forecast instants needed: the horizon plus the longest braking that may follow it. */
        std::size_t forecastCount() const { return forecast_count_; }

        /** \brief The safe-velocity condition (thesis V_s, v <= sqrt(2 D a_b), taken literally as "can
            still stop"): braking at brake_decel from (x, y, theta, v, w), yaw rate ramped to 0, reaches
            standstill without touching a static obstacle (its clearance stays above the collision margin). */
        bool canStopFrom(double x, double y, double theta, double v, double w) const
        {
            return canStopFrom(x, y, theta, v, w, config_.collision_margin);
        }
        /** \brief The same with the clearance kept above `floor` (below the margin for a UAV inside it). */
        bool canStopFrom(double x, double y, double theta, double v, double w, double floor) const;

        /** \brief With safe_stop_movers: the same braking, started at time t0, also stays clear of the movers'
            forecast at each instant, and the standstill pose stays clear of it for Config::stop_dwell seconds
            (with stop_dwell 0: lies outside every place a mover may ever reach). */
        bool canStopAmongMovers(double x, double y, double theta, double v, double w, double t0,
                                const std::vector<MoverForecast> &movers) const;

    private:
        Config config_;
        const ClearanceSource *statics_;
        int steps_;
        double cap_;
        std::size_t dwell_steps_;  ///< forecast instants the standstill must stay clear (0: MoverForecast::ever)
        std::size_t forecast_count_;
        MoverTracker untracked_;  // forecasts for generate(), which has no history
    };
}  // namespace bgonav::dwa
