#include "bgonav/dwa/TrajectoryGenerator.h"

#include <algorithm>
#include <cmath>

#include "bgonav/dwa/Geometry2D.h"

namespace bgonav::dwa
{
    namespace
    {
        // Bilinear interpolation of a 1-Lipschitz grid can change by up to sqrt(2) per metre.
        constexpr double kLipschitz = 1.4142135623730951;
        // m: how much nearer than its start a UAV inside the collision margin may not come (numerical slack).
        constexpr double kEscapeSlack = 1e-3;

        /** One sub-step h of the braking that canStopFrom and canStopAmongMovers both follow: speed down by dv
            (to 0 at most), yaw rate toward 0 by dw, then the pose integrated at the new rates. */
        void brakeSubStep(double &x, double &y, double &theta, double &v, double &w, double dv, double dw, double h)
        {
            v = std::max(0.0, v - dv);
            w = approach(w, 0.0, dw);
            x += v * std::cos(theta) * h;
            y += v * std::sin(theta) * h;
            theta += w * h;
        }
    }

    TrajectoryGenerator::TrajectoryGenerator(const Config &config, const ClearanceSource &statics)
      : config_(config)
      , statics_(&statics)
      , steps_(std::max(1, static_cast<int>(std::ceil(config.horizon / config.sub_step - 1e-9))))
      , cap_(config.effectiveClearanceCap())
      , dwell_steps_(config.safe_stop_movers ? static_cast<std::size_t>(std::ceil(config.stop_dwell / config.sub_step - 1e-9))
                                             : 0)
      , forecast_count_(static_cast<std::size_t>(steps_) + 2 +
                        static_cast<std::size_t>(std::ceil((config.max_speed / config.effectiveBrakeDecel() +
                                                            config.max_yaw_rate / config.max_yaw_accel) /
                                                           config.sub_step)) +
                        dwell_steps_)
      , untracked_(config)
    {
    }

    bool TrajectoryGenerator::generate(const UavState &start, double targetV, double targetW,
                                       const std::vector<PerceivedObstacle> &movers, Trajectory &trajectory) const
    {
        std::vector<MoverForecast> forecasts;
        untracked_.forecast(movers, config_.sub_step, forecast_count_, forecasts);
        return rollout(start, targetV, targetW, forecasts, trajectory);
    }

    bool TrajectoryGenerator::rollout(const UavState &start, double targetV, double targetW,
                                      const std::vector<MoverForecast> &movers, Trajectory &trajectory) const
    {
        return rollout(start, targetV, targetW, steps_, movers, trajectory);
    }

    bool TrajectoryGenerator::rollout(const UavState &start, double targetV, double targetW, int holdSteps,
                                      const std::vector<MoverForecast> &movers, Trajectory &trajectory) const
    {
        const int hold = std::clamp(holdSteps, 0, steps_);
        const double h = config_.sub_step;
        const double dv = config_.max_accel * h;
        const double dw = config_.max_yaw_accel * h;
        const double radius = config_.radius;
        targetV = std::clamp(targetV, 0.0, config_.max_speed);
        targetW = std::clamp(targetW, -config_.max_yaw_rate, config_.max_yaw_rate);

        // What the Velocity critic scores: the target, for the share of the horizon the plan holds it.
        const double held = static_cast<double>(hold) / steps_;
        trajectory.v = targetV * held;
        trajectory.w = targetW * held;
        trajectory.timeStep = h;
        trajectory.poses.resize(static_cast<std::size_t>(steps_) + 1);
        Pose2D *poses = trajectory.poses.data();

        double x = start.x, y = start.y, theta = start.heading;
        double v = std::clamp(start.v, 0.0, config_.max_speed);
        double w = std::clamp(start.w, -config_.max_yaw_rate, config_.max_yaw_rate);
        double c = std::cos(theta), s = std::sin(theta);
        double rotC = 1.0, rotS = 0.0, rotW = 0.0;  // cached rotation by w*h
        poses[0] = {x, y, theta};

        // A UAV already nearer a static obstacle than the margin (pushed there by an evasion, or by the field's
        // interpolation) may turn on the spot and move away: only a pose nearer than where it starts fails.
        double floor = config_.collision_margin;
        if (config_.static_escape)
            floor = std::min(floor, statics_->distance(Eigen::Vector3d(x, y, 0.0)) - radius - kEscapeSlack);
        double minClearance = cap_;
        // Static clearance lower bound, carried forward between queries.
        double lastQuery = -1.0;
        double travelled = 0.0;

        const double brakeStep = config_.effectiveBrakeDecel() * h;
        for (int k = 1; k <= steps_; ++k)
        {
            // Past its hold phase a plan brakes (yaw rate to 0), as the safe-stop test assumes.
            v = k <= hold ? approach(v, targetV, dv) : std::max(0.0, v - brakeStep);
            w = approach(w, k <= hold ? targetW : 0.0, dw);
            x += v * c * h;
            y += v * s * h;
            theta += w * h;
            if (w != rotW)
            {
                rotW = w;
                rotC = std::cos(w * h);
                rotS = std::sin(w * h);
            }
            const double nc = c * rotC - s * rotS;
            s = s * rotC + c * rotS;
            c = nc;
            poses[k] = {x, y, theta};

            travelled += std::abs(v) * h;
            // Poses are one sub-step apart: every point of the chord between two poses lies within half a
            // step's travel of one of them, so a pose must clear the margin by that much too.
            const double halfStep = 0.5 * std::abs(v) * h;
            if (lastQuery < 0.0 || lastQuery - kLipschitz * travelled <= cap_ + halfStep)
            {
                const double clearance = statics_->distance(Eigen::Vector3d(x, y, 0.0)) - radius;
                if (clearance <= floor + halfStep)
                {
                    trajectory.poses.resize(static_cast<std::size_t>(k) + 1);
                    trajectory.minClearance = 0.0;
                    return false;
                }
                minClearance = std::min(minClearance, clearance);
                lastQuery = clearance;
                travelled = 0.0;
            }

            for (const MoverForecast &m : movers)
            {
                const ForecastBox &box = m.boxes[std::min<std::size_t>(k, m.boxes.size() - 1)];
                const double d = pointBoxDistance(x, y, box.centre.x(), box.centre.y(), box.halfSize.x(),
                                                  box.halfSize.y()) -
                                 radius;
                // Between two instants both the UAV and the mover move half a step's travel at most.
                if (d <= config_.collision_margin + halfStep + 0.5 * m.speed * h)
                {
                    trajectory.poses.resize(static_cast<std::size_t>(k) + 1);
                    trajectory.minClearance = 0.0;
                    return false;
                }
                minClearance = std::min(minClearance, d);
            }
        }
        trajectory.minClearance = minClearance;
        if (!config_.safe_stop)
            return true;
        if (!canStopFrom(x, y, theta, v, w, floor))
            return false;
        return !config_.safe_stop_movers || movers.empty() ||
               canStopAmongMovers(x, y, theta, v, w, steps_ * h, movers);
    }

    bool TrajectoryGenerator::canStopAmongMovers(double x, double y, double theta, double v, double w, double t0,
                                                 const std::vector<MoverForecast> &movers) const
    {
        const double h = config_.sub_step;
        const double dv = config_.effectiveBrakeDecel() * h;
        const double dw = config_.max_yaw_accel * h;
        const double radius = config_.radius;
        const double margin = config_.collision_margin;
        std::size_t k = static_cast<std::size_t>(std::lround(t0 / h));
        auto clear = [&](const ForecastBox &box, double slack) {
            return pointBoxDistance(x, y, box.centre.x(), box.centre.y(), box.halfSize.x(), box.halfSize.y()) -
                       radius >
                   margin + slack;
        };
        // Every point of the braking lies within its length of the start: a mover whose whole remaining
        // forecast (and whose `ever`) is farther than that needs no check along it.
        const double reach = v * v / (2.0 * config_.effectiveBrakeDecel()) + v * h;
        constexpr std::size_t kMaxCulled = 64;
        bool near[kMaxCulled];
        bool anyNear = movers.size() > kMaxCulled;
        for (std::size_t i = 0; i < movers.size() && i < kMaxCulled; ++i)
        {
            const MoverForecast &m = movers[i];
            const bool tailNear = m.tail.empty() || !clear(m.tail[std::min(k, m.tail.size() - 1)],
                                                           reach + 0.5 * (v + m.speed) * h);
            near[i] = tailNear;
            anyNear = anyNear || tailNear || (dwell_steps_ == 0 && !clear(m.ever, reach));
        }
        if (!anyNear)
            return true;
        while (v > 0.0)
        {
            brakeSubStep(x, y, theta, v, w, dv, dw, h);
            ++k;
            for (std::size_t i = 0; i < movers.size(); ++i)
            {
                const MoverForecast &m = movers[i];
                if ((i >= kMaxCulled || near[i]) && !clear(m.boxes[std::min(k, m.boxes.size() - 1)], 0.5 * (v + m.speed) * h))
                    return false;
            }
        }
        if (dwell_steps_ == 0)
        {
            for (const MoverForecast &m : movers)
                if (!clear(m.ever, 0.0))
                    return false;
            return true;
        }
        // At rest from instant k on: clear of each mover's forecast for the dwell that follows.
        for (std::size_t i = 0; i < movers.size(); ++i)
        {
            const MoverForecast &m = movers[i];
            if (i < kMaxCulled && !near[i])
                continue;
            const std::size_t last = m.boxes.size() - 1;
            if (!m.tail.empty() && clear(m.tail[std::min(k, last)], 0.5 * m.speed * h))
                continue;
            for (std::size_t j = k; j <= std::min(k + dwell_steps_, last); ++j)
                if (!clear(m.boxes[j], 0.5 * m.speed * h))
                    return false;
        }
        return true;
    }

    bool TrajectoryGenerator::canStopFrom(double x, double y, double theta, double v, double w, double floor) const
    {
        // Brake along the rollout's continuation until standing still; the moving obstacles are not
        // predicted this far ahead. First, in sub-steps, while the yaw rate ramps to 0.
        const double h = config_.sub_step;
        const double brake = config_.effectiveBrakeDecel();
        const double dv = brake * h;
        const double dw = config_.max_yaw_accel * h;
        const double margin = floor;
        const double radius = config_.radius;
        double lastQuery = -1.0, travelled = 0.0;
        while (v > 0.0 && w != 0.0)
        {
            brakeSubStep(x, y, theta, v, w, dv, dw, h);
            travelled += v * h;
            if (lastQuery < 0.0 || lastQuery - kLipschitz * travelled <= margin)
            {
                lastQuery = statics_->distance(Eigen::Vector3d(x, y, 0.0)) - radius;
                if (lastQuery <= margin)
                    return false;
                travelled = 0.0;
            }
        }
        if (v <= 0.0)
            return true;
        // Then straight: the stopping distance of the discrete braking, checked along the ray at points
        // at most one sub-step of travel apart, skipping those the last clearance query proves free.
        const int n = static_cast<int>(std::floor(v / dv));
        const double length = h * (n * v - dv * n * (n + 1) / 2.0);
        const double cx = std::cos(theta), cy = std::sin(theta);
        double along = 0.0;
        double provablyFree = lastQuery >= 0.0 ? (lastQuery - margin) / kLipschitz - travelled : -1.0;
        for (;;)
        {
            if (provablyFree <= 0.0)
            {
                const double c = statics_->distance(Eigen::Vector3d(x + cx * along, y + cy * along, 0.0)) - radius;
                if (c <= margin)
                    return false;
                provablyFree = 0.999 * (c - margin) / kLipschitz;
            }
            if (along >= length)
                return true;
            const double speedHere = std::sqrt(std::max(0.0, v * v - 2.0 * brake * along));
            const double step = std::min(length - along, std::max({speedHere * h, 1e-3, provablyFree}));
            along += step;
            provablyFree -= step;
        }
    }
}  // namespace bgonav::dwa
