#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "bgonav/dwa/Types.h"
#include "bgonav/harness/MovingObstacle.h"
#include "bgonav/harness/PinholeCamera.h"
#include "bgonav/harness/SweptCollision.h"

namespace bgonav::harness
{
    /** \brief Scenario `sensor:` block. */
    struct SensorConfig
    {
        double range{10.0};  ///< m, from the UAV centre to the obstacle's surface
        std::optional<PinholeCamera> camera;  ///< when set, only obstacles whose centre images are seen
        double pixelNoise{0.0};               ///< sigma of the detected centre's pixel, px (camera only)
        /** \brief A track older than this is forgotten, so its next detection starts with zero velocity. */
        double trackTimeout{1.0};
    };

    /** \brief One detection of a moving obstacle, in the controller's terms, with the obstacle's index. */
    struct Detection
    {
        std::size_t id{0};
        dwa::PerceivedObstacle obstacle;
        bool velocityKnown{false};
    };

    /** \brief What the UAV knows of the moving obstacles (static ones come from the map).

        An obstacle is detected when its box surface lies within `range` of the UAV centre and, with a
        camera, its centre (at the nominal obstacle height) projects inside the image in front of the camera.
        With a camera the position is measured, not copied: the true centre is projected, Gaussian pixel
        noise (seeded) is added, and the pixel is back-projected at the true optical depth Z of the centre
        (depth as from a range sensor or a known obstacle size; the noise is thus purely lateral/vertical,
        sigma_xy = sigma_px Z / f). The velocity is the finite difference of two successive detected
        centres; on first sight (or after trackTimeout without a detection) it is unknown and reported as
        zero. The box size is taken as known. */
    class SensorModel
    {
    public:
        SensorModel(SensorConfig config, std::uint64_t seed);

        std::vector<Detection> sense(const Pose2 &uav, double time, const std::vector<MovingObstacle> &obstacles);

        /** \brief Forgets all tracks and reseeds the noise. */
        void reset(std::uint64_t seed);

        const SensorConfig &config() const { return config_; }

    private:
        struct Track
        {
            bool valid{false};
            double time{0.0};
            Eigen::Vector2d centre{Eigen::Vector2d::Zero()};
        };

        std::optional<Eigen::Vector2d> measure(const Pose2 &uav, const Eigen::Vector2d &trueCentre);

        SensorConfig config_;
        std::mt19937_64 rng_;
        std::vector<Track> tracks_;
    };
}  // namespace bgonav::harness
