#pragma once

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "bgonav/world/World.h"

namespace bgonav
{
    /** \brief How the reference inflates each box by the body radius r. The true free space of a disc of
        radius r is the complement of the boxes grown by a disc (rounded corners). Growing them by a
        polygon instead makes the shortest path exactly computable on a visibility graph:

        - CircumscribedOctagon: the axis-aligned regular octagon with apothem r, which CONTAINS the disc.
          Its obstacles contain the true ones, so the path keeps clearance >= r (it is feasible for the
          disc) and its length is an UPPER bound on the true optimum. Around a corner turned by 90 deg it
          is longer than the round-cornered optimum by (8 tan(pi/8) - pi) r / 2 ~ 0.086 r at most.
        - InscribedOctagon: the octagon with its vertices on the circle, CONTAINED in the disc. Its
          obstacles are contained in the true ones, so its length is a LOWER bound on the optimum.

        The path also stays inside the world bounds (the body's centre may touch them). */
    enum class ReferenceInflation
    {
        CircumscribedOctagon,
        InscribedOctagon
    };

    struct ReferencePath
    {
        double length{std::numeric_limits<double>::infinity()};  ///< +inf when there is no path
        std::vector<Eigen::Vector2d> points;                       ///< start, bends, goal; empty if none
    };

    /** \brief Shortest path from start to goal (x, y; z ignored) in a 2D world around the boxes grown by
        `radius` (> 0) as `inflation` says: the exact shortest path among those polygons (visibility
        graph over their vertices, A* with lazily checked edges). Segments may touch the grown obstacles.
        If start or goal lies inside a grown obstacle or outside the bounds, there is no path (+inf).
        Cost grows with (8 * boxes)^2 in the worst case: meant for box worlds of up to a few hundred
        boxes, not for 512x512 grids. Throws std::invalid_argument for a 3D world or radius <= 0. */
    ReferencePath shortestReferencePath2D(const World &world, const Eigen::Vector3d &start,
                                          const Eigen::Vector3d &goal, double radius,
                                          ReferenceInflation inflation = ReferenceInflation::CircumscribedOctagon);

    /** \brief Length of shortestReferencePath2D with CircumscribedOctagon: a collision-free path for a
        disc of this radius exists with exactly this length, and no disc path is shorter than the
        InscribedOctagon length. Use it as the "optimum" for path-quality figures (it overestimates the
        true optimum by at most ~0.09 r per 90-degree turn). */
    double shortestPathLength2D(const World &world, const Eigen::Vector3d &start, const Eigen::Vector3d &goal,
                                double radius);

    /** \brief Lower bound on the optimum: the InscribedOctagon length. */
    double shortestPathLowerBound2D(const World &world, const Eigen::Vector3d &start, const Eigen::Vector3d &goal,
                                    double radius);
}  // namespace bgonav
