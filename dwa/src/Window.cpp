#include "bgonav/dwa/Window.h"

#include <algorithm>
#include <cmath>

#include "bgonav/dwa/Geometry2D.h"

namespace bgonav::dwa
{
    VelocityWindow computeWindow(const Config &config, double v0, double w0)
    {
        const double reach = config.window == WindowKind::Period ? config.dt : config.horizon;
        v0 = std::clamp(v0, 0.0, config.max_speed);
        w0 = std::clamp(w0, -config.max_yaw_rate, config.max_yaw_rate);
        VelocityWindow window;
        window.vMin = std::max(0.0, v0 - config.max_accel * reach);
        window.vMax = std::min(config.max_speed, v0 + config.max_accel * reach);
        window.wMin = std::max(-config.max_yaw_rate, w0 - config.max_yaw_accel * reach);
        window.wMax = std::min(config.max_yaw_rate, w0 + config.max_yaw_accel * reach);
        return window;
    }

    double sampleAt(double lo, double hi, int n, int i)
    {
        if (n <= 1 || hi <= lo)
            return lo;
        if (i >= n - 1)
            return hi;  // exact upper bound, no rounding drift
        return lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1);
    }

    double wrapAngle(double angle)
    {
        angle = std::remainder(angle, 2.0 * M_PI);
        if (angle <= -M_PI)
            angle += 2.0 * M_PI;
        return angle;
    }

    std::string toString(DangerZone zone)
    {
        switch (zone)
        {
            case DangerZone::Safe:
                return "safe";
            case DangerZone::Controllable:
                return "controllable";
            case DangerZone::Extreme:
                return "extreme";
        }
        return "unknown";
    }
}  // namespace bgonav::dwa
