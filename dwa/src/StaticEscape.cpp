#include "bgonav/dwa/StaticEscape.h"

#include <algorithm>
#include <cmath>

namespace bgonav::dwa
{
    namespace
    {
        constexpr double kStuckTime = 2.0;    // s stuck before an escape starts (a short wait is not a pocket)
        constexpr double kEscapeTime = 10.0;  // s an escape lasts at most
        constexpr double kDistance = 1.0;     // m out from the obstacle
        constexpr double kReached = 0.3;      // m from the escape point: out
        constexpr double kProbe = 0.05;       // m between two clearance probes along a way out
        constexpr int kDirections = 16;       // ways out tried
        constexpr double kPlateau = 1e-3;     // m: a clearance this close to the highest is as high
    }  // namespace

    StaticEscape::StaticEscape(const Config &config, const ClearanceSource &statics) : config_(config), statics_(statics)
    {
    }

    void StaticEscape::observe(const Eigen::Vector2d &position, bool stuck)
    {
        const int perSecond = std::max(1, static_cast<int>(std::lround(1.0 / config_.dt)));
        if (active_)
        {
            ++escape_steps_;
            if ((position - point_).norm() < kReached || escape_steps_ > kEscapeTime * perSecond)
                reset();
            return;
        }
        stuck_steps_ = stuck ? stuck_steps_ + 1 : 0;
        if (stuck_steps_ >= kStuckTime * perSecond)
            start(position);
    }

    void StaticEscape::start(const Eigen::Vector2d &position)
    {
        auto clearance = [&](const Eigen::Vector2d &p) { return statics_.distance(Eigen::Vector3d(p.x(), p.y(), 0.0)); };
        const double here = clearance(position);
        // Only a pocket by a static obstacle: within a radius beyond the margin (a UAV held by movers waits).
        if (here - config_.radius > config_.collision_margin + config_.radius)
            return;
        // Out along the straight way on which the clearance never falls below the current one and rises
        // highest within kDistance (the gradient alone may point into a gap narrower than the UAV).
        double bestClearance = here;
        for (int d = 0; d < kDirections; ++d)
        {
            const double angle = 2.0 * M_PI * d / kDirections;
            const Eigen::Vector2d away(std::cos(angle), std::sin(angle));
            double highest = here, reach = 0.0;
            for (double s = kProbe; s <= kDistance + 1e-9; s += kProbe)
            {
                const double c = clearance(position + s * away);
                if (c < here)
                    break;
                if (c >= highest - kPlateau)  // on along a plateau (a wall beside the way out)
                {
                    highest = std::max(highest, c);
                    reach = s;
                }
            }
            if (reach >= kReached + kProbe && highest > bestClearance + 1e-6)
            {
                bestClearance = highest;
                point_ = position + reach * away;
                active_ = true;
            }
        }
        escape_steps_ = 0;
        stuck_steps_ = 0;
    }
}  // namespace bgonav::dwa
