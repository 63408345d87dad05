// The feasibility oracle's safe intervals per grid cell (OracleGeometry.h).
#include <algorithm>
#include <cmath>

#include "OracleGeometry.h"

namespace bgonav::harness::oracle
{
    SafeIntervals::SafeIntervals(const ObstacleField &field, const Eigen::Vector2d &origin, double cell, double dt,
                                 double horizon, double threshold)
      : field_(field), origin_(origin), cell_(cell), dt_(dt), horizon_(horizon), threshold_(threshold)
    {
    }

    int SafeIntervals::index(const Eigen::Vector2d &p, double t)
    {
        const long i = long(std::floor((p.x() - origin_.x()) / cell_)), j = long(std::floor((p.y() - origin_.y()) / cell_));
        const std::uint64_t key = (std::uint64_t(i + (1L << 20)) << 32) | std::uint64_t(j + (1L << 20));
        auto found = switches_.find(key);
        if (found == switches_.end())
        {
            const Eigen::Vector2d centre = origin_ + cell_ * Eigen::Vector2d(double(i) + 0.5, double(j) + 0.5);
            std::vector<float> switches;
            bool clear = field_.moverClearance(centre, 0.0) > threshold_;
            const long steps = long(std::ceil(horizon_ / dt_));
            for (long k = 1; k <= steps; ++k)
            {
                const double tk = double(k) * dt_;
                const bool now = field_.moverClearance(centre, tk) > threshold_;
                if (now != clear)
                    switches.push_back(float(tk));
                clear = now;
            }
            found = switches_.emplace(key, std::move(switches)).first;
        }
        const std::vector<float> &s = found->second;
        return int(std::upper_bound(s.begin(), s.end(), float(t)) - s.begin());
    }
}  // namespace bgonav::harness::oracle
