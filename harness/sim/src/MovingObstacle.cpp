#include "bgonav/harness/MovingObstacle.h"

#include <cmath>

namespace bgonav::harness
{
    namespace
    {
        double segmentLength(const MovingObstacle &o) { return (o.to - o.from).norm(); }

        bool oscillates(const MovingObstacle &o)
        {
            return o.motion == MovingObstacle::Motion::BackAndForth && o.speed > 0.0 && segmentLength(o) > 0.0;
        }

        // Time since the start of the current cycle, in [0, period).
        double cycleTime(const MovingObstacle &o, double t)
        {
            const double p = o.period();
            double s = std::fmod(o.phase * p + t, p);
            if (s < 0.0)
                s += p;
            return s;
        }
    }  // namespace

    double MovingObstacle::period() const
    {
        return oscillates(*this) ? 2.0 * segmentLength(*this) / speed : 0.0;
    }

    Eigen::Vector2d MovingObstacle::centre(double t) const
    {
        if (motion == Motion::ConstantHeading)
            return from + speed * t * Eigen::Vector2d(std::cos(heading), std::sin(heading));
        if (!oscillates(*this))
            return from;
        const double length = segmentLength(*this);
        const Eigen::Vector2d dir = (to - from) / length;
        const double travelled = speed * cycleTime(*this, t);
        const double along = travelled <= length ? travelled : 2.0 * length - travelled;
        return from + along * dir;
    }

    Eigen::Vector2d MovingObstacle::velocity(double t) const
    {
        if (motion == Motion::ConstantHeading)
            return speed * Eigen::Vector2d(std::cos(heading), std::sin(heading));
        if (!oscillates(*this))
            return Eigen::Vector2d::Zero();
        const double length = segmentLength(*this);
        const Eigen::Vector2d dir = (to - from) / length;
        const double travelled = speed * cycleTime(*this, t);
        return travelled < length ? Eigen::Vector2d(speed * dir) : Eigen::Vector2d(-speed * dir);
    }

    Box MovingObstacle::box(double t) const
    {
        const Eigen::Vector2d c = centre(t);
        const Eigen::Vector2d h = halfExtents();
        Box b;
        b.min = Eigen::Vector3d(c.x() - h.x(), c.y() - h.y(), -1.0);
        b.max = Eigen::Vector3d(c.x() + h.x(), c.y() + h.y(), 1.0);
        return b;
    }

    std::vector<double> MovingObstacle::turningPoints(double t0, double t1) const
    {
        std::vector<double> out;
        if (!oscillates(*this) || t1 <= t0)
            return out;
        const double half = 0.5 * period();
        // Turning points are where the cycle time is a multiple of half a period.
        const double offset = phase * period();
        double k = std::floor((t0 + offset) / half) + 1.0;
        for (double tk = k * half - offset; tk < t1; k += 1.0, tk = k * half - offset)
            if (tk > t0)
                out.push_back(tk);
        return out;
    }

    Box MovingObstacle::trackBounds() const
    {
        const Eigen::Vector2d h = halfExtents();
        Eigen::Vector2d lo = from, hi = from;
        if (motion == Motion::BackAndForth)
        {
            lo = from.cwiseMin(to);
            hi = from.cwiseMax(to);
        }
        Box b;
        b.min = Eigen::Vector3d(lo.x() - h.x(), lo.y() - h.y(), -1.0);
        b.max = Eigen::Vector3d(hi.x() + h.x(), hi.y() + h.y(), 1.0);
        return b;
    }
}  // namespace bgonav::harness
