#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "bgonav/dwa/LocalPlanner.h"
#include "bgonav/world/ClearanceSource.h"

namespace bgonav::dwa::test
{
    /** \brief Exact analytic clearance to a few axis-aligned rectangles (0 inside), independent of the
        world module. */
    class BoxClearance : public ClearanceSource
    {
    public:
        struct Rect
        {
            double xmin, ymin, xmax, ymax;
        };

        explicit BoxClearance(std::vector<Rect> rects = {}) : rects_(std::move(rects)) {}

        double distance(const Eigen::Vector3d &p) const override
        {
            double best = std::numeric_limits<double>::infinity();
            for (const Rect &r : rects_)
            {
                const double dx = std::max({r.xmin - p.x(), 0.0, p.x() - r.xmax});
                const double dy = std::max({r.ymin - p.y(), 0.0, p.y() - r.ymax});
                best = std::min(best, std::sqrt(dx * dx + dy * dy));
            }
            return best;
        }

        const std::vector<Rect> &rects() const { return rects_; }

    private:
        std::vector<Rect> rects_;
    };

    /** \brief Surface distance of a disc to the nearest rectangle, computed independently of the code
        under test. */
    inline double discToRects(const BoxClearance &world, double x, double y, double radius)
    {
        return world.distance(Eigen::Vector3d(x, y, 0.0)) - radius;
    }

    inline double discToMoverBox(double x, double y, double radius, const PerceivedObstacle &m, double t)
    {
        const double cx = m.centre.x() + m.velocity.x() * t, cy = m.centre.y() + m.velocity.y() * t;
        const double dx = std::max(std::abs(x - cx) - m.halfSize.x(), 0.0);
        const double dy = std::max(std::abs(y - cy) - m.halfSize.y(), 0.0);
        return std::hypot(dx, dy) - radius;
    }

    struct SimResult
    {
        bool reached{false};
        bool collided{false};
        int steps{0};
        std::vector<UavState> states;
    };

    /** \brief Closed loop: the command is held for dt and integrated with the unicycle model in 10
        sub-steps. Movers move with their constant velocities. Collision is checked independently, and so is
        arrival: `reached` needs the controller's goalReached and the simulated position within goal_tolerance
        of the last key point the test set. */
    inline SimResult simulate(LocalPlanner &planner, const BoxClearance &world, UavState state, int maxSteps,
                              std::vector<PerceivedObstacle> movers = {})
    {
        SimResult result;
        const Config &c = planner.config();
        double time = 0.0;
        for (int k = 0; k < maxSteps; ++k)
        {
            std::vector<PerceivedObstacle> now = movers;
            for (auto &m : now)
                m.centre = m.centreAt(time);
            const ControlOutput out = planner.step(state, now);
            if (out.goalReached)
            {
                const Eigen::Vector2d goal = planner.subGoals().keyPoints().back();
                result.reached = (state.position() - goal).norm() <= c.goal_tolerance;
                break;
            }
            const double h = c.dt / 10.0;
            for (int i = 0; i < 10; ++i)
            {
                state.x += out.v * std::cos(state.heading) * h;
                state.y += out.v * std::sin(state.heading) * h;
                state.heading += out.w * h;
                time += h;
                if (discToRects(world, state.x, state.y, c.radius) <= 0.0)
                    result.collided = true;
                for (const auto &m : movers)
                    if (discToMoverBox(state.x, state.y, c.radius, m, time) <= 0.0)
                        result.collided = true;
            }
            state.v = out.v;
            state.w = out.w;
            result.states.push_back(state);
            result.steps = k + 1;
            if (result.collided)
                break;
        }
        return result;
    }
}  // namespace bgonav::dwa::test
