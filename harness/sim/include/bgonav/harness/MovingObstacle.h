#pragma once

#include <vector>

#include <Eigen/Core>

#include "bgonav/world/Geometry.h"

namespace bgonav::harness
{
    /** \brief A moving axis-aligned box (extruded rectangle) of the simulation.

        Two motions, as in thesis 4.1 and 4.5:
        - back and forth: the centre goes from `from` to `to` and back at constant `speed`, forever;
          `phase` in [0, 1) is where on that cycle (fraction of the period 2|to-from|/speed) it is at t = 0,
          0 = at `from` heading to `to`, 0.5 = at `to` heading back;
        - constant heading: the centre starts at `from` and moves with constant `speed` along `heading`
          (radians), never stopping (thesis eq. of 4.1 with constant c and theta).
        A box with speed 0 stands still at `from`. The box never rotates. */
    struct MovingObstacle
    {
        enum class Motion
        {
            BackAndForth,
            ConstantHeading
        };

        Eigen::Vector2d size{1.0, 1.0};  ///< width (x), height (y), metres
        Eigen::Vector2d from{Eigen::Vector2d::Zero()};
        Eigen::Vector2d to{Eigen::Vector2d::Zero()};
        double speed{0.0};
        double phase{0.0};
        double heading{0.0};
        Motion motion{Motion::BackAndForth};

        /** \brief Centre at time t (seconds since the start of the run). */
        Eigen::Vector2d centre(double t) const;
        /** \brief Velocity at time t; at a turning point, the velocity just after it. */
        Eigen::Vector2d velocity(double t) const;
        /** \brief The box at time t (z extent from the world bounds is not known here: [-1, 1]). */
        Box box(double t) const;
        Eigen::Vector2d halfExtents() const { return 0.5 * size; }

        /** \brief Period of the back-and-forth cycle; 0 if it stands still or moves with constant heading. */
        double period() const;
        /** \brief The times strictly inside (t0, t1) at which the velocity changes (turning points), sorted;
            between two of them the centre moves linearly. */
        std::vector<double> turningPoints(double t0, double t1) const;
        /** \brief Axis-aligned bounds of everything the box covers along its segment (its track); for the
            constant-heading motion, only the box at t = 0. */
        Box trackBounds() const;
    };
}  // namespace bgonav::harness
