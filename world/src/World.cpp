#include "bgonav/world/World.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <fcl/fcl.h>

#include "bgonav/world/TextFile.h"
#include "bgonav/world/Errors.h"

namespace bgonav
{
    struct World::Fcl
    {
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
        fcl::DynamicAABBTreeCollisionManagerd manager;
    };

    namespace
    {
        /** \brief A query object that lives on the caller's stack. Its geometry is borrowed through an
            aliasing shared_ptr (no allocation, no ownership). */
        class StackQueryObject : public fcl::CollisionObjectd
        {
        public:
            StackQueryObject(fcl::CollisionGeometryd &geometry, const fcl::Transform3d &pose)
              : fcl::CollisionObjectd(std::shared_ptr<fcl::CollisionGeometryd>(std::shared_ptr<void>(), &geometry),
                                      pose)
            {
            }
        };

        /** \brief Squared distance from point p to box b over the first `dim` axes. */
        double pointBoxSquaredDistance(const Eigen::Vector3d &p, const Box &b, int dim)
        {
            double s = 0.0;
            for (int i = 0; i < dim; ++i)
            {
                const double below = b.min[i] - p[i], above = p[i] - b.max[i];
                const double d = below > 0.0 ? below : (above > 0.0 ? above : 0.0);
                s += d * d;
            }
            return s;
        }

        /** \brief Exact squared distance from the segment a + t*d, t in [0, 1], to box b. Along the
            segment the squared point-box distance is convex and piecewise quadratic, with pieces ending
            where a coordinate crosses a face plane; the minimum of each piece is in closed form. */
        double segmentBoxSquaredDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &d, const Box &b, int dim)
        {
            double breaks[8];
            int count = 0;
            breaks[count++] = 0.0;
            breaks[count++] = 1.0;
            for (int i = 0; i < dim; ++i)
            {
                if (d[i] == 0.0)
                    continue;
                for (double plane : {b.min[i], b.max[i]})
                {
                    const double t = (plane - a[i]) / d[i];
                    if (t > 0.0 && t < 1.0)
                        breaks[count++] = t;
                }
            }
            for (int k = 1; k < count; ++k)  // insertion sort of at most 8 values
                for (int m = k; m > 0 && breaks[m] < breaks[m - 1]; --m)
                    std::swap(breaks[m], breaks[m - 1]);
            double best = pointBoxSquaredDistance(a, b, dim);
            for (int k = 0; k + 1 < count; ++k)
            {
                const double t0 = breaks[k], t1 = breaks[k + 1];
                if (!(t1 > t0))
                    continue;
                const double tm = 0.5 * (t0 + t1);
                // On this piece every axis is either inside the slab (no contribution) or on one side of
                // it, contributing (a_i + t d_i - plane)^2. Sum the quadratic A t^2 + B t.
                double quadratic = 0.0, linear = 0.0;
                for (int i = 0; i < dim; ++i)
                {
                    const double x = a[i] + tm * d[i];
                    const double plane = x < b.min[i] ? b.min[i] : (x > b.max[i] ? b.max[i] : x);
                    if (plane == x)
                        continue;
                    const double offset = a[i] - plane;
                    quadratic += d[i] * d[i];
                    linear += 2.0 * offset * d[i];
                }
                double t = quadratic > 0.0 ? -linear / (2.0 * quadratic) : t0;
                t = std::min(std::max(t, t0), t1);
                best = std::min(best, pointBoxSquaredDistance(a + t * d, b, dim));
            }
            return std::min(best, pointBoxSquaredDistance(a + d, b, dim));
        }

        /** \brief Narrow phase of the swept check. FCL's GJK for capsule-box pairs has an absolute
            tolerance, so a segment that penetrates a box face very slightly can be reported free. The
            capsule-box test is therefore done in closed form on the candidate boxes of the manager's AABB
            tree (sweepHits); docs/design.md gives the size of the tolerance. */
        struct ExactSweep
        {
            Eigen::Vector3d from;
            Eigen::Vector3d axis;
            double squaredRadius;
            int dimension;
        };

        /** \brief Narrow phase of distance(): point-box distance in closed form, FCL's broad phase
            pruning with the best distance so far. */
        struct NearestBox
        {
            Eigen::Vector3d point;
            int dimension;
            double distance{std::numeric_limits<double>::infinity()};
        };

        bool nearestBoxDistance(fcl::CollisionObjectd *o1, fcl::CollisionObjectd *o2, void *data, double &best)
        {
            auto *nearest = static_cast<NearestBox *>(data);
            const void *user = o1->getUserData() != nullptr ? o1->getUserData() : o2->getUserData();
            const Box &box = *static_cast<const Box *>(user);
            nearest->distance =
                std::min(nearest->distance, std::sqrt(pointBoxSquaredDistance(nearest->point, box, nearest->dimension)));
            best = nearest->distance;
            return best <= 0.0;
        }

        bool sweptContact(const ExactSweep &sweep, const Box &box)
        {
            return segmentBoxSquaredDistance(sweep.from, sweep.axis, box, sweep.dimension) <= sweep.squaredRadius;
        }

        /** \brief Whether the segment from + t axis, t in [0, 1], meets the AABB grown by `grow` on every axis
            (slab test). The grown AABB contains every point within `grow` of the AABB, so false proves that the
            capsule misses it. */
        bool segmentMeetsGrownAABB(const ExactSweep &sweep, const Eigen::Vector3d &inverseAxis, const fcl::AABBd &bv,
                                   double grow)
        {
            double enter = 0.0, leave = 1.0;
            for (int i = 0; i < sweep.dimension; ++i)
            {
                const double lo = bv.min_[i] - grow, hi = bv.max_[i] + grow;
                if (sweep.axis[i] == 0.0)
                {
                    if (sweep.from[i] < lo || sweep.from[i] > hi)
                        return false;
                    continue;
                }
                double t0 = (lo - sweep.from[i]) * inverseAxis[i], t1 = (hi - sweep.from[i]) * inverseAxis[i];
                if (t0 > t1)
                    std::swap(t0, t1);
                enter = std::max(enter, t0);
                leave = std::min(leave, t1);
                if (enter > leave)
                    return false;
            }
            return true;
        }

        /** \brief Broad and narrow phase of the swept check on the manager's AABB tree. FCL's own traversal
            culls nodes by overlap with the query's AABB, which for a long diagonal segment is a square holding
            most of the map, so the closed-form test would run on most of the boxes of every long motion;
            culling each node by the segment itself keeps only the boxes along it. */
        bool sweepHitsTree(const fcl::DynamicAABBTreeCollisionManagerd::DynamicAABBNode *node, const ExactSweep &sweep,
                           const Eigen::Vector3d &inverseAxis, double grow)
        {
            if (!node || !segmentMeetsGrownAABB(sweep, inverseAxis, node->bv, grow))
                return false;
            if (node->isLeaf())
            {
                const auto *object = static_cast<const fcl::CollisionObjectd *>(node->data);
                return sweptContact(sweep, *static_cast<const Box *>(object->getUserData()));
            }
            return sweepHitsTree(node->children[0], sweep, inverseAxis, grow) ||
                   sweepHitsTree(node->children[1], sweep, inverseAxis, grow);
        }

        bool sweepHits(const fcl::DynamicAABBTreeCollisionManagerd &manager, const ExactSweep &sweep, double radius)
        {
            Eigen::Vector3d inverseAxis = Eigen::Vector3d::Zero();
            for (int i = 0; i < sweep.dimension; ++i)
                if (sweep.axis[i] != 0.0)
                    inverseAxis[i] = 1.0 / sweep.axis[i];
            // The cull is only a filter, so a margin for rounding in the slab parameters costs nothing in
            // exactness: the closed-form test decides every box it lets through.
            const double grow = radius * (1.0 + 1e-9) + 1e-9;
            return sweepHitsTree(manager.getTree().getRoot(), sweep, inverseAxis, grow);
        }

        void requireRadius(double radius)
        {
            if (!(radius >= 0.0) || !std::isfinite(radius))
                throw std::invalid_argument("bgonav::World: query radius must be finite and >= 0, got " +
                                            std::to_string(radius));
        }

        bool hasPositiveExtent(const Box &b, int dimension)
        {
            for (int i = 0; i < dimension; ++i)
            {
                if (!std::isfinite(b.min[i]) || !std::isfinite(b.max[i]) || !(b.max[i] > b.min[i]))
                    return false;
            }
            return true;
        }
    }  // namespace

    World::World(int dimension, const Bounds &bounds, std::vector<Box> obstacles)
      : dimension_(dimension), bounds_(bounds), obstacles_(std::move(obstacles)), fcl_(std::make_unique<Fcl>())
    {
        if (dimension_ != 2 && dimension_ != 3)
            throw InputError("", "dimension", "must be 2 or 3, got " + std::to_string(dimension_));
        if (!hasPositiveExtent(bounds_, dimension_))
            throw InputError("", "bounds", "every extent must be finite and positive, got " +
                                               detail::formatBox(bounds_, dimension_));
        if (dimension_ == 2)
        {
            bounds_.min.z() = 0.0;
            bounds_.max.z() = 0.0;
        }

        // In 2D the boxes are extruded along z. All 2D queries lie in the plane z = 0, and the nearest
        // point of a box that spans z = 0 to any point of that plane lies in the plane too, so any
        // thickness is exact (sphere-box tests and distances are closed-form in FCL; the swept test is
        // ours). The slab is kept thin on purpose: FCL's AABB tree splits nodes along their longest
        // axis, and a thick extrusion would make that z for every node below the map's size, degrading
        // the tree to a near-linear scan.
        const double halfThickness = 1e-3;

        fcl_->objects.reserve(obstacles_.size());
        std::vector<fcl::CollisionObjectd *> raw;
        raw.reserve(obstacles_.size());
        for (std::size_t i = 0; i < obstacles_.size(); ++i)
        {
            Box &b = obstacles_[i];
            if (!hasPositiveExtent(b, dimension_))
                throw InputError("", "boxes[" + std::to_string(i) + "]",
                                 "every extent must be finite and positive, got " + detail::formatBox(b, dimension_));
            if (dimension_ == 2)
            {
                b.min.z() = 0.0;
                b.max.z() = 0.0;
            }
            Eigen::Vector3d size = b.size();
            if (dimension_ == 2)
                size.z() = 2.0 * halfThickness;
            auto geometry = std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z());
            fcl::Transform3d pose = fcl::Transform3d::Identity();
            pose.translation() = b.center();
            fcl_->objects.push_back(std::make_unique<fcl::CollisionObjectd>(geometry, pose));
            // The exact swept narrow phase reads the box back from here; obstacles_ is never resized
            // after construction and its buffer survives moves of the World.
            fcl_->objects.back()->setUserData(&b);
            raw.push_back(fcl_->objects.back().get());
        }
        fcl_->manager.registerObjects(raw);
        fcl_->manager.setup();
    }

    World::~World() = default;
    World::World(World &&) noexcept = default;
    World &World::operator=(World &&) noexcept = default;

    bool World::inBounds(const Eigen::Vector3d &p) const
    {
        for (int i = 0; i < dimension_; ++i)
        {
            if (!(p[i] >= bounds_.min[i] && p[i] <= bounds_.max[i]))
                return false;
        }
        return true;
    }

    bool World::isFree(const Eigen::Vector3d &p, double radius) const
    {
        requireRadius(radius);
        if (obstacles_.empty())
            return true;
        Eigen::Vector3d centre = p;
        if (dimension_ == 2)
            centre.z() = 0.0;
        // Same closed-form narrow phase as the swept check (a segment of length 0); it agrees with
        // FCL's sphere-box test (collision iff squared distance <= r^2) without its per-pair overhead.
        const ExactSweep sweep{centre, Eigen::Vector3d::Zero(), radius * radius, dimension_};
        return !sweepHits(fcl_->manager, sweep, radius);
    }

    bool World::isPolylineFree(const std::vector<Eigen::Vector3d> &points, double radius) const
    {
        for (std::size_t i = 1; i < points.size(); ++i)
            if (!isSegmentFree(points[i - 1], points[i], radius))
                return false;
        return true;
    }

    bool World::isSegmentFree(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double radius) const
    {
        requireRadius(radius);
        if (obstacles_.empty())
            return true;
        Eigen::Vector3d from = a, to = b;
        if (dimension_ == 2)
        {
            from.z() = 0.0;
            to.z() = 0.0;
        }
        const Eigen::Vector3d axis = to - from;
        const double length = axis.norm();
        // Below this length the slab test's inverse axis components overflow; the swept volume is then
        // checked as the sphere at the midpoint grown by the half length, which contains the true capsule.
        constexpr double kDegenerateLength = 1e-12;
        if (length <= kDegenerateLength)
            return isFree(0.5 * (from + to), radius + 0.5 * length);

        const ExactSweep sweep{from, axis, radius * radius, dimension_};
        return !sweepHits(fcl_->manager, sweep, radius);
    }

    double World::distance(const Eigen::Vector3d &p) const
    {
        if (obstacles_.empty())
            return std::numeric_limits<double>::infinity();
        Eigen::Vector3d point = p;
        if (dimension_ == 2)
            point.z() = 0.0;
        fcl::Sphered sphere(0.0);
        fcl::Transform3d pose = fcl::Transform3d::Identity();
        pose.translation() = point;
        StackQueryObject query(sphere, pose);
        NearestBox nearest{point, dimension_};
        fcl_->manager.distance(&query, &nearest, nearestBoxDistance);
        return nearest.distance;
    }
}  // namespace bgonav
