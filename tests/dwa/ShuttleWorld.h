#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "TestWorlds.h"
#include "bgonav/dwa/LocalPlanner.h"

namespace bgonav::dwa::test
{
    /** \brief A square mover that goes back and forth between `from` and `to` at `speed`, starting at
        `phase` (fraction of the period) of its cycle: the test's own model of the truth. */
    struct Shuttle
    {
        Eigen::Vector2d from;
        Eigen::Vector2d to;
        double size;
        double speed;
        double phase{0.0};

        Eigen::Vector2d centre(double t) const
        {
            const double length = (to - from).norm();
            const double period = 2.0 * length / speed;
            double s = std::fmod(t / period + phase, 1.0) * 2.0 * length;
            if (s > length)
                s = 2.0 * length - s;
            return from + (to - from) * (s / length);
        }
    };

    /** \brief Surface distance from a disc to a shuttle's box at time t. */
    inline double discToShuttle(const Eigen::Vector2d &p, double radius, const Shuttle &m, double t)
    {
        const Eigen::Vector2d c = m.centre(t);
        const double dx = std::max(std::abs(p.x() - c.x()) - 0.5 * m.size, 0.0);
        const double dy = std::max(std::abs(p.y() - c.y()) - 0.5 * m.size, 0.0);
        return std::hypot(dx, dy) - radius;
    }

    struct ShuttleRun
    {
        bool reached{false};
        double minDistance{std::numeric_limits<double>::infinity()};  ///< to any mover, surface to surface
        double arrival{0.0};                                          ///< s, when the goal was reached
        std::vector<UavState> states;                                 ///< one per control step
        std::vector<double> times;
    };

    /** \brief Closed loop among shuttles: each control step the planner sees every shuttle (its id, its
        true centre, and its velocity as the difference of the last two centres, as a tracking sensor
        reports it); the command is held for dt and integrated with the unicycle model in 10 sub-steps, and
        the distance of the UAV's disc to every shuttle's true box is checked at every sub-step. */
    inline ShuttleRun flyAmongShuttles(LocalPlanner &planner, UavState state, const std::vector<Shuttle> &shuttles,
                                       double timeLimit)
    {
        ShuttleRun run;
        const Config &c = planner.config();
        const int maxSteps = static_cast<int>(std::ceil(timeLimit / c.dt));
        for (int k = 0; k < maxSteps; ++k)
        {
            const double t = k * c.dt;
            std::vector<PerceivedObstacle> seen;
            for (std::size_t i = 0; i < shuttles.size(); ++i)
            {
                PerceivedObstacle o;
                o.id = static_cast<int>(i);
                o.centre = shuttles[i].centre(t);
                o.halfSize = Eigen::Vector2d::Constant(0.5 * shuttles[i].size);
                o.velocity = k == 0 ? Eigen::Vector2d::Zero() : Eigen::Vector2d((o.centre - shuttles[i].centre(t - c.dt)) / c.dt);
                seen.push_back(o);
            }
            run.states.push_back(state);
            run.times.push_back(t);
            const ControlOutput out = planner.step(state, seen);
            if (out.goalReached)
            {
                run.reached = true;
                run.arrival = t;
                return run;
            }
            state.v = out.v;
            state.w = out.w;
            const double h = c.dt / 10.0;
            for (int s = 1; s <= 10; ++s)
            {
                state.x += state.v * std::cos(state.heading) * h;
                state.y += state.v * std::sin(state.heading) * h;
                state.heading += state.w * h;
                for (const Shuttle &m : shuttles)
                    run.minDistance = std::min(run.minDistance, discToShuttle(state.position(), c.radius, m, t + s * h));
            }
        }
        return run;
    }
}  // namespace bgonav::dwa::test
