#include "bgonav/harness/PinholeCamera.h"

#include <cmath>

#include <Eigen/Geometry>

namespace bgonav::harness
{
    namespace
    {
        // Rotation taking body-frame vectors (x fwd, y left, z up) to the optical frame of a camera pitched
        // down by `pitch` about the body y axis.
        Eigen::Matrix3d bodyToCamera(double pitch)
        {
            Eigen::Matrix3d axes;  // optical X = -body y, Y = -body z, Z = body x
            axes << 0, -1, 0, 0, 0, -1, 1, 0, 0;
            // R_y(pitch) turns body x into the tilted optical axis (cos p, 0, -sin p); undo it first.
            const Eigen::Matrix3d tilt = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
            return axes * tilt.transpose();
        }

        Eigen::Matrix3d yawRotation(double heading)
        {
            return Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        }
    }  // namespace

    std::optional<Eigen::Vector2d> PinholeCamera::project(const Eigen::Vector3d &p) const
    {
        if (p.z() < nearPlane)
            return std::nullopt;
        const Eigen::Vector2d uv(fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy);
        if (uv.x() < 0.0 || uv.x() >= width || uv.y() < 0.0 || uv.y() >= height)
            return std::nullopt;
        return uv;
    }

    Eigen::Vector3d PinholeCamera::backProject(const Eigen::Vector2d &pixel, double depth) const
    {
        return {(pixel.x() - cx) * depth / fx, (pixel.y() - cy) * depth / fy, depth};
    }

    Eigen::Vector3d PinholeCamera::worldToCamera(const Pose2 &pose, const Eigen::Vector3d &pWorld) const
    {
        const Eigen::Vector3d uav(pose.x, pose.y, flightHeight);
        const Eigen::Vector3d body = yawRotation(pose.heading).transpose() * (pWorld - uav) - offset;
        return bodyToCamera(pitch) * body;
    }

    Eigen::Vector3d PinholeCamera::cameraToWorld(const Pose2 &pose, const Eigen::Vector3d &pCamera) const
    {
        const Eigen::Vector3d uav(pose.x, pose.y, flightHeight);
        const Eigen::Vector3d body = bodyToCamera(pitch).transpose() * pCamera + offset;
        return yawRotation(pose.heading) * body + uav;
    }
}  // namespace bgonav::harness
