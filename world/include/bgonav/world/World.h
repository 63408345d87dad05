#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "bgonav/world/ClearanceSource.h"
#include "bgonav/world/Geometry.h"

namespace bgonav
{
    /** \brief A world of static obstacles held as FCL boxes in a dynamic AABB tree.

        The boxes live in FCL's broad phase (fcl::DynamicAABBTreeCollisionManagerd). Its AABB tree selects
        the candidate boxes, culled by the query sphere or swept segment itself; the narrow phase is
        closed-form point/segment-box distance, exact up to rounding (FCL's own GJK capsule-box test has a
        ~1e-7 m tolerance).

        Queries take the radius of the body (a sphere; a disc in 2D, where boxes are extruded along
        z and every query point has z = 0). All queries are const and thread-safe: each keeps its state on
        its own stack (the tree walk of the checks, an FCL query object for distance()), as OMPL's parallel
        planners and MoveIt's ParallelPlan require. */
    class World : public ClearanceSource
    {
    public:
        /** \brief dimension is 2 or 3. Boxes with a zero or negative extent throw InputError. */
        World(int dimension, const Bounds &bounds, std::vector<Box> obstacles);
        ~World() override;
        World(World &&) noexcept;
        World &operator=(World &&) noexcept;

        int dimension() const { return dimension_; }
        const Bounds &bounds() const { return bounds_; }
        const std::vector<Box> &obstacles() const { return obstacles_; }

        /** \brief p lies inside the bounds (x, y only in 2D). */
        bool inBounds(const Eigen::Vector3d &p) const;

        /** \brief A sphere of the given radius centred at p touches no obstacle (touching counts as
            collision). Does not look at the bounds. */
        bool isFree(const Eigen::Vector3d &p, double radius) const;

        /** \brief Exact swept check: the sphere moved along the straight segment a -> b (a capsule)
            touches no obstacle (touching counts as collision). The manager's AABB tree is walked with a
            slab test of the segment against each node grown by the radius; each box left is tested in closed form
            (segment-box distance <= radius), because FCL's GJK capsule-box test has a tolerance of about
            1e-7 m and would accept motions that just touch or graze a box. */
        bool isSegmentFree(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius) const;

        /** \brief Every segment of the polyline points[0] -> points[1] -> ... passes isSegmentFree (true for
            fewer than two points: callers that need a path require two themselves). */
        bool isPolylineFree(const std::vector<Eigen::Vector3d> &points, double radius) const;

        double distance(const Eigen::Vector3d &p) const override;

    private:
        struct Fcl;
        int dimension_;
        Bounds bounds_;
        std::vector<Box> obstacles_;
        std::unique_ptr<Fcl> fcl_;
    };
}  // namespace bgonav
