#pragma once

#include "bgonav/dwa/Config.h"
#include "bgonav/dwa/Types.h"

namespace bgonav::dwa
{
    /** \brief The dynamic window: admissible velocities v in [0, max_speed], w in [-max_yaw_rate,
        max_yaw_rate] intersected with what is reachable from (v0, w0) within one control period dt
        (WindowKind::Period, classic V_d) or within the whole horizon T (WindowKind::Horizon, thesis
        V_p). v0, w0 are first clamped into the admissible set. */
    VelocityWindow computeWindow(const Config &config, double v0, double w0);

    /** \brief n evenly spaced values from lo to hi inclusive (one value, lo, when n == 1 or lo == hi). */
    double sampleAt(double lo, double hi, int n, int i);
}  // namespace bgonav::dwa
