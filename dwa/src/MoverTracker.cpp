#include "bgonav/dwa/MoverTracker.h"

#include <algorithm>
#include <cmath>

namespace bgonav::dwa
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        constexpr double kMovingSpeed = 1e-6;  // m/s: slower counts as standing still
        const double kOffAxisSine = std::sin(10.0 * M_PI / 180.0);

        /** The box covering the footprint (half size h) at every centre of the segment a -> b. */
        ForecastBox sweptBox(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &h)
        {
            return {0.5 * (a + b), h + 0.5 * (b - a).cwiseAbs()};
        }

        /** Infinite where the motion along `direction` is unbounded, i.e. in every coordinate it changes. */
        ForecastBox unboundedAlong(const Eigen::Vector2d &centre, const Eigen::Vector2d &h,
                                   const Eigen::Vector2d &direction)
        {
            ForecastBox box{centre, h};
            for (int i = 0; i < 2; ++i)
                if (std::abs(direction[i]) > 1e-12)
                    box.halfSize[i] = kInf;
            return box;
        }

        struct Interval
        {
            double low;
            double high;
        };
    }  // namespace

    MoverTracker::MoverTracker(const Config &config) : config_(config) {}

    const TrackKnowledge *MoverTracker::knowledge(int id) const
    {
        const auto it = tracks_.find(id);
        return it == tracks_.end() ? nullptr : &it->second;
    }

    void MoverTracker::update(const std::vector<PerceivedObstacle> &movers)
    {
        ++updates_;
        for (const PerceivedObstacle &m : movers)
        {
            if (m.id < 0)
                continue;
            TrackKnowledge &k = tracks_[m.id];
            k.reacquired = k.lastSeen != 0 && k.lastSeen + 1 != updates_;
            k.lastSeen = updates_;
            if (k.reacquired)
                k.direction = 0;  // its last direction before the gap proves nothing now
            const double speed = m.velocity.norm();
            auto startTrack = [&]() {
                k = TrackKnowledge{};
                k.axis = m.velocity / speed;
                k.hasAxis = true;
                k.low = k.high = m.centre.dot(k.axis);
                k.direction = 1;
                k.speed = speed;
                k.lastSeen = updates_;
            };
            if (speed < kMovingSpeed)
            {
                if (k.hasAxis)
                {
                    const double p = m.centre.dot(k.axis);
                    k.low = std::min(k.low, p);
                    k.high = std::max(k.high, p);
                }
                continue;
            }
            if (!k.hasAxis)
            {
                startTrack();
                continue;
            }
            const double along = m.velocity.dot(k.axis);
            const double across = std::abs(k.axis.x() * m.velocity.y() - k.axis.y() * m.velocity.x());
            if (across > kOffAxisSine * speed)
            {
                startTrack();  // not moving on its line any more: what was learnt no longer holds
                continue;
            }
            const double p = m.centre.dot(k.axis);
            const int direction = along > 0.0 ? 1 : -1;
            if (k.direction != 0 && direction != k.direction && !k.reacquired)
            {
                // It turned back at the extreme it was heading for; the sample nearest that end is the extreme.
                if (k.direction > 0)
                    k.highIsEnd = true;
                else
                    k.lowIsEnd = true;
            }
            k.low = std::min(k.low, p);
            k.high = std::max(k.high, p);
            // After a gap the velocity's sign may be stale: the next change of direction proves no turn here.
            k.direction = k.reacquired ? 0 : direction;
            k.speed = std::max(k.speed, speed);
        }
    }

    MoverForecast MoverTracker::forecastOne(const PerceivedObstacle &mover, const TrackKnowledge *knowledge,
                                            double step, std::size_t count) const
    {
        MoverForecast f;
        f.step = step;
        f.boxes.resize(std::max<std::size_t>(count, 1));
        const Eigen::Vector2d &c = mover.centre;
        const Eigen::Vector2d &u = mover.velocity;
        const Eigen::Vector2d h = mover.halfSize;
        const double speed = u.norm();
        const double growth = config_.mover_uncertainty * speed;  // extra inflation per second (an option)
        auto grown = [growth](ForecastBox box, double t) {
            box.halfSize.array() += growth * t;
            return box;
        };

        MoverPrediction model = config_.mover_prediction;
        const bool learnt = model == MoverPrediction::Track && knowledge != nullptr && knowledge->hasAxis;
        if (model == MoverPrediction::Track && !learnt)
            model = MoverPrediction::Reversible;

        if (model == MoverPrediction::ConstantVelocity || speed < kMovingSpeed)
        {
            f.speed = speed;
            for (std::size_t k = 0; k < f.boxes.size(); ++k)
                f.boxes[k] = grown({c + u * (k * step), h}, k * step);
            if (speed >= kMovingSpeed)
                f.ever = unboundedAlong(c, h, u);
            else
                f.ever = growth > 0.0 ? ForecastBox{c, Eigen::Vector2d::Constant(kInf)} : ForecastBox{c, h};
            return f;
        }
        if (model == MoverPrediction::Reversible)
        {
            f.speed = speed;
            for (std::size_t k = 0; k < f.boxes.size(); ++k)
            {
                const double t = k * step;
                f.boxes[k] = grown({c, h + u.cwiseAbs() * t}, t);
            }
            f.ever = unboundedAlong(c, h, u);
            return f;
        }

        // Track model: move along the axis, turn back at known ends, fan out beyond an extreme not known as an end.
        const TrackKnowledge &k = *knowledge;
        const Eigen::Vector2d &a = k.axis;
        const double s = std::max(k.speed, speed);
        f.speed = s;
        const double p0 = c.dot(a);
        const Eigen::Vector2d lateral = c - p0 * a;
        const int d0 = u.dot(a) >= 0.0 ? 1 : -1;
        // An end is only sampled once per control period: the true end lies up to s * dt beyond the extreme seen.
        const double slack = s * config_.dt;
        const double lowEnd = k.lowIsEnd ? k.low - slack : -kInf;
        const double highEnd = k.highIsEnd ? k.high + slack : kInf;

        auto intervalAt = [&](double t) -> Interval {
            double position = p0, remaining = t, widen = 0.0;
            int direction = d0;
            // Within one period's travel of a known end it may already have turned (the velocity is a difference
            // over the last period).
            const double endAhead = d0 > 0 ? k.high : k.low;
            if ((d0 > 0 ? k.highIsEnd : k.lowIsEnd) && std::abs(endAhead - p0) <= slack)
                widen = 2.0 * slack;
            for (int turn = 0; turn < 256; ++turn)
            {
                const double extreme = direction > 0 ? k.high : k.low;
                const bool known = direction > 0 ? k.highIsEnd : k.lowIsEnd;
                const double ahead = std::max(0.0, (extreme - position) * direction);
                if (s * remaining <= ahead)
                {
                    const double x = position + direction * s * remaining;
                    return {std::max(lowEnd, x - widen), std::min(highEnd, x + widen)};
                }
                remaining -= ahead / s;
                position = extreme;
                if (known)
                {
                    direction = -direction;
                    widen += 2.0 * slack;  // it turned somewhere in [extreme, extreme + slack]
                    continue;
                }
                // Past everything seen so far it may turn back at any instant.
                return {std::max(lowEnd, position - s * remaining - widen),
                        std::min(highEnd, position + s * remaining + widen)};
            }
            return {std::max(lowEnd, k.low - slack), std::min(highEnd, k.high + slack)};
        };

        for (std::size_t i = 0; i < f.boxes.size(); ++i)
        {
            const double t = i * step;
            const Interval span = intervalAt(t);
            f.boxes[i] = grown(sweptBox(lateral + span.low * a, lateral + span.high * a, h), t);
        }
        if (k.lowIsEnd && k.highIsEnd && growth == 0.0)
            f.ever = sweptBox(lateral + lowEnd * a, lateral + highEnd * a, h);
        else
            f.ever = unboundedAlong(c, h, a);
        return f;
    }

    namespace
    {
        ForecastBox hull(const ForecastBox &a, const ForecastBox &b)
        {
            const Eigen::Vector2d low = (a.centre - a.halfSize).cwiseMin(b.centre - b.halfSize);
            const Eigen::Vector2d high = (a.centre + a.halfSize).cwiseMax(b.centre + b.halfSize);
            return {0.5 * (low + high), 0.5 * (high - low)};
        }

        void fillTail(MoverForecast &f)
        {
            f.tail.resize(f.boxes.size());
            f.tail.back() = f.boxes.back();
            for (std::size_t k = f.boxes.size() - 1; k-- > 0;)
                f.tail[k] = hull(f.boxes[k], f.tail[k + 1]);
        }
    }  // namespace

    void MoverTracker::forecast(const std::vector<PerceivedObstacle> &movers, double step, std::size_t count,
                                std::vector<MoverForecast> &out) const
    {
        out.resize(movers.size());
        for (std::size_t i = 0; i < movers.size(); ++i)
        {
            const TrackKnowledge *k = movers[i].id >= 0 ? knowledge(movers[i].id) : nullptr;
            out[i] = forecastOne(movers[i], k != nullptr && !k->reacquired ? k : nullptr, step, count);
            fillTail(out[i]);
        }
    }
}  // namespace bgonav::dwa
