#pragma once

#include <cstddef>
#include <limits>
#include <map>
#include <vector>

#include <Eigen/Core>

#include "bgonav/dwa/Config.h"
#include "bgonav/dwa/Types.h"

namespace bgonav::dwa
{
    /** \brief An axis-aligned box: where a mover may be at one instant of the forecast (its footprint swept over
        every position the prediction model allows at that instant). */
    struct ForecastBox
    {
        Eigen::Vector2d centre{Eigen::Vector2d::Zero()};
        Eigen::Vector2d halfSize{Eigen::Vector2d::Zero()};
    };

    /** \brief One mover's predicted footprint: boxes[k] covers it at time k * step (k = 0 .. boxes.size() - 1);
        `ever` covers every place it may reach at any later time (infinite along an axis it may travel without
        a known end). `speed` is the mover's speed, to widen the boxes between two instants. */
    struct MoverForecast
    {
        double step{0.1};
        double speed{0.0};
        std::vector<ForecastBox> boxes;
        /** \brief tail[k] covers boxes[k .. end]: one test rules the mover out of a whole braking continuation. */
        std::vector<ForecastBox> tail;
        ForecastBox ever;

        /** \brief The box at time t >= 0: the instant at or before t, or the last box beyond the table. */
        const ForecastBox &at(double t) const
        {
            const std::size_t k = static_cast<std::size_t>(std::max(0.0, t / step + 1e-9));
            return boxes[std::min(k, boxes.size() - 1)];
        }
    };

    /** \brief What has been observed of one mover's track: the line it moves on, the extent of its centre's
        positions along that line, and which ends of that extent it has been seen to turn back at. */
    struct TrackKnowledge
    {
        Eigen::Vector2d axis{Eigen::Vector2d::UnitX()};  ///< unit direction of motion when first seen moving
        bool hasAxis{false};
        double low{0.0};   ///< smallest projection of the centre on the axis observed so far
        double high{0.0};  ///< largest projection observed so far
        bool lowIsEnd{false};   ///< seen to reverse at `low`: it turns back there again
        bool highIsEnd{false};  ///< seen to reverse at `high`
        int direction{0};       ///< sign of the last velocity along the axis (0: not yet moving)
        double speed{0.0};      ///< the largest speed observed (a reversal inside a period lowers the estimate)
        std::size_t lastSeen{0};  ///< the update() in which it was last detected
        /** \brief Detected now but not in the update before: it moved unobserved (out of range or view), so its
            velocity is a difference over the gap and this update learns no end from a change of direction. */
        bool reacquired{false};
    };

    /** \brief Learns the tracks of moving obstacles from successive detections (by PerceivedObstacle::id) and
        forecasts where each may be over the horizon, for the prediction model of the Config:

        - ConstantVelocity: the box at c + u t.
        - Reversible: anywhere on [c - u t, c + u t] (it may reverse at any instant).
        - Track: a mover that goes back and forth between two fixed ends at a constant speed covers at least the
          extent it has been seen to cover before it turns back; so it moves on at its velocity until it reaches
          the observed extreme ahead of it, turns back exactly there if it has been seen to reverse there before
          (known end), and beyond an extreme not known as an end may reverse at any instant (Reversible from
          there). Before anything is learnt this is the Reversible model; once both ends are known it is
          deterministic up to the end-point resolution (speed * dt per turn). A mover that leaves its line (its
          velocity turns more than ~10 deg off the axis) loses what was learnt of it.
        Detections without an id (id < 0), and a mover just re-detected after a gap in its detections, are
        forecast with the Reversible model for Track.

        The forecast ignores the static obstacles (a mover is not stopped by them in the prediction). */
    class MoverTracker
    {
    public:
        explicit MoverTracker(const Config &config);

        /** \brief Records this step's detections (call once per control step, before forecast()). */
        void update(const std::vector<PerceivedObstacle> &movers);

        /** \brief Forecasts every mover of the last update() in order, `count` instants `step` apart. */
        void forecast(const std::vector<PerceivedObstacle> &movers, double step, std::size_t count,
                      std::vector<MoverForecast> &out) const;

        /** \brief The forecast of one mover with given knowledge (nullptr: none); exposed for tests. */
        MoverForecast forecastOne(const PerceivedObstacle &mover, const TrackKnowledge *knowledge, double step,
                                  std::size_t count) const;

        const TrackKnowledge *knowledge(int id) const;

        void reset()
        {
            tracks_.clear();
            updates_ = 0;
        }

    private:
        Config config_;
        std::size_t updates_{0};
        std::map<int, TrackKnowledge> tracks_;
    };
}  // namespace bgonav::dwa
