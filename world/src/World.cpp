#include "bgonav/world/World.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <fcl/fcl.h>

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
            aliasing shared_ptr (no allocation, no ownership), and its world AABB can be set tightly:
            FCL's own AABB of a rotated shape is the cube around its bounding sphere, which for a long
            diagonal capsule would pull in many boxes the capsule never approaches. */
        class StackQueryObject : public fcl::CollisionObjectd
        {
        public:
            StackQueryObject(fcl::CollisionGeometryd &geometry, const fcl::Transform3d &pose)
              : fcl::CollisionObjectd(std::shared_ptr<fcl::CollisionGeometryd>(std::shared_ptr<void>(), &geometry),
                                      pose)
            {
            }

            void setWorldAABB(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi)
            {
                aabb.min_ = lo;
                aabb.max_ = hi;
            }
        };

        struct AnyContact
        {
            fcl::CollisionRequestd request;  // one contact, no contact details: a boolean query
            bool hit{false};
        };

        bool stopAtFirstContact(fcl::CollisionObjectd *o1, fcl::CollisionObjectd *o2, void *data)
        {
            auto *query = static_cast<AnyContact *>(data);
            if (query->hit)
                return true;
            fcl::CollisionResultd result;
            query->hit = fcl::collide(o1, o2, query->request, result) > 0;
            return query->hit;
        }

        bool collidesWithAny(const fcl::DynamicAABBTreeCollisionManagerd &manager, fcl::CollisionObjectd &query)
        {
            AnyContact data;
            manager.collide(&query, &data, stopAtFirstContact);
            return data.hit;
        }

        void requireRadius(double radius)
        {
            if (!(radius >= 0.0) || !std::isfinite(radius))
                throw std::invalid_argument("bgonav::World: query radius must be finite and >= 0, got " +
                                            std::to_string(radius));
        }

        std::string describeBox(const Box &b, int dimension)
        {
            std::string s = "[" + std::to_string(b.min.x()) + ", " + std::to_string(b.min.y());
            if (dimension == 3)
                s += ", " + std::to_string(b.min.z());
            s += "] .. [" + std::to_string(b.max.x()) + ", " + std::to_string(b.max.y());
            if (dimension == 3)
                s += ", " + std::to_string(b.max.z());
            return s + "]";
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
                                               describeBox(bounds_, dimension_));
        if (dimension_ == 2)
        {
            bounds_.min.z() = 0.0;
            bounds_.max.z() = 0.0;
        }

        // In 2D the boxes are extruded along z. All 2D queries lie in the plane z = 0, and the nearest
        // point of a box that spans z = 0 to any point of that plane lies in the plane too, so any
        // thickness is exact; a thickness of the order of the map keeps GJK well conditioned.
        const double halfThickness =
            std::max(1.0, 0.5 * std::max(bounds_.size().x(), bounds_.size().y()));

        fcl_->objects.reserve(obstacles_.size());
        std::vector<fcl::CollisionObjectd *> raw;
        raw.reserve(obstacles_.size());
        for (std::size_t i = 0; i < obstacles_.size(); ++i)
        {
            Box &b = obstacles_[i];
            if (!hasPositiveExtent(b, dimension_))
                throw InputError("", "boxes[" + std::to_string(i) + "]",
                                 "every extent must be finite and positive, got " + describeBox(b, dimension_));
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
        fcl::Sphered sphere(radius);
        fcl::Transform3d pose = fcl::Transform3d::Identity();
        pose.translation() = centre;
        StackQueryObject query(sphere, pose);
        return !collidesWithAny(fcl_->manager, query);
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
        // Below this length the capsule's orientation is numerically meaningless; the swept volume is
        // then the sphere at the midpoint grown by the half length, which contains the true capsule.
        constexpr double kDegenerateLength = 1e-12;
        if (length <= kDegenerateLength)
            return isFree(0.5 * (from + to), radius + 0.5 * length);

        // fcl::Capsuled is centred on its origin with its axis along local z.
        fcl::Capsuled capsule(radius, length);
        fcl::Transform3d pose = fcl::Transform3d::Identity();
        pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / length).toRotationMatrix();
        pose.translation() = 0.5 * (from + to);
        StackQueryObject query(capsule, pose);
        const Eigen::Vector3d r = Eigen::Vector3d::Constant(radius);
        query.setWorldAABB(from.cwiseMin(to) - r, from.cwiseMax(to) + r);
        return !collidesWithAny(fcl_->manager, query);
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
        fcl::DefaultDistanceData<double> data;
        fcl_->manager.distance(&query, &data, fcl::DefaultDistanceFunction<double>);
        return std::max(0.0, data.result.min_distance);
    }
}  // namespace bgonav
