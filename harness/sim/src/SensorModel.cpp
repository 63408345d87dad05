#include "bgonav/harness/SensorModel.h"

namespace bgonav::harness
{
    SensorModel::SensorModel(SensorConfig config, std::uint64_t seed) : config_(std::move(config)), rng_(seed) {}

    void SensorModel::reset(std::uint64_t seed)
    {
        rng_.seed(seed);
        tracks_.clear();
    }

    std::optional<Eigen::Vector2d> SensorModel::measure(const Pose2 &uav, const Eigen::Vector2d &trueCentre)
    {
        if (!config_.camera)
            return trueCentre;
        const PinholeCamera &cam = *config_.camera;
        const Eigen::Vector3d world(trueCentre.x(), trueCentre.y(), cam.obstacleHeight);
        const Eigen::Vector3d pc = cam.worldToCamera(uav, world);
        const auto pixel = cam.project(pc);
        if (!pixel)
            return std::nullopt;
        Eigen::Vector2d noisy = *pixel;
        if (config_.pixelNoise > 0.0)
        {
            std::normal_distribution<double> noise(0.0, config_.pixelNoise);
            noisy.x() += noise(rng_);
            noisy.y() += noise(rng_);
        }
        const Eigen::Vector3d estimate = cam.cameraToWorld(uav, cam.backProject(noisy, pc.z()));
        return Eigen::Vector2d(estimate.x(), estimate.y());
    }

    std::vector<Detection> SensorModel::sense(const Pose2 &uav, double time,
                                              const std::vector<MovingObstacle> &obstacles)
    {
        if (tracks_.size() != obstacles.size())
            tracks_.assign(obstacles.size(), Track{});
        std::vector<Detection> out;
        for (std::size_t i = 0; i < obstacles.size(); ++i)
        {
            const MovingObstacle &o = obstacles[i];
            const Eigen::Vector2d centre = o.centre(time);
            const Eigen::Vector2d half = o.halfExtents();
            if (pointRectangleDistance(uav.position(), centre - half, centre + half) > config_.range)
                continue;
            const auto measured = measure(uav, centre);
            if (!measured)
                continue;
            Detection d;
            d.id = i;
            d.obstacle.centre = *measured;
            d.obstacle.halfSize = half;
            d.obstacle.id = static_cast<int>(i);
            Track &track = tracks_[i];
            if (track.valid && time > track.time && time - track.time <= config_.trackTimeout)
            {
                d.obstacle.velocity = (*measured - track.centre) / (time - track.time);
                d.velocityKnown = true;
            }
            track = Track{true, time, *measured};
            out.push_back(d);
        }
        return out;
    }
}  // namespace bgonav::harness
