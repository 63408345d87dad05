#pragma once

#include <optional>

#include <Eigen/Core>

#include "bgonav/harness/SweptCollision.h"

namespace bgonav::harness
{
    /** \brief Pinhole camera of thesis 2.5: [u v 1]^T = K [X/Z Y/Z 1]^T with K = [fx 0 cx; 0 fy cy; 0 0 1],
        in the usual optical frame (X right, Y down, Z along the optical axis).

        Mounting: the camera sits on the UAV at `offset` in the body frame (x forward, y left, z up) and looks
        along the heading, tilted down by `pitch` (radians). The UAV flies at `flightHeight` above the ground;
        obstacles are detected at their nominal centre height `obstacleHeight`. The fixed transform
        body -> camera is T of thesis 2.5, so P_pixel = K T P_world. */
    struct PinholeCamera
    {
        double fx{400.0};
        double fy{400.0};
        double cx{320.0};
        double cy{240.0};
        int width{640};
        int height{480};
        Eigen::Vector3d offset{Eigen::Vector3d::Zero()};
        double pitch{0.0};
        double flightHeight{0.0};
        double obstacleHeight{0.0};
        double nearPlane{0.05};  ///< points closer than this along the axis are not imaged

        /** \brief Pixel of a point in camera coordinates; empty if it is behind the near plane or falls
            outside [0, width) x [0, height). */
        std::optional<Eigen::Vector2d> project(const Eigen::Vector3d &pCamera) const;
        /** \brief Camera-frame point that images at `pixel` with depth Z = `depth`. */
        Eigen::Vector3d backProject(const Eigen::Vector2d &pixel, double depth) const;

        /** \brief World point (x, y, z above ground) to camera coordinates, for the UAV at `pose`. */
        Eigen::Vector3d worldToCamera(const Pose2 &pose, const Eigen::Vector3d &pWorld) const;
        Eigen::Vector3d cameraToWorld(const Pose2 &pose, const Eigen::Vector3d &pCamera) const;
    };
}  // namespace bgonav::harness
