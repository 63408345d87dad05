#include "bgonav/world/InputLimits.h"

#include <cmath>
#include <cstdio>

#include "bgonav/world/Errors.h"

std::string bgonav::formatCount(double count)
{
    char buffer[64];
    if (std::isfinite(count) && std::abs(count) < 1e7 && count == std::floor(count))
        std::snprintf(buffer, sizeof buffer, "%.0f", count);
    else
        std::snprintf(buffer, sizeof buffer, "%.3g", count);
    return buffer;
}

void bgonav::requireWithinLimit(const std::string &file, const std::string &field, const std::string &what,
                                double cost, double limit, const std::string &key)
{
    // NaN counts as over the limit: it only comes from an overflowing product.
    if (cost <= limit)
        return;
    throw InputError(file, field,
                     what + " = " + formatCount(cost) + ", more than the limit of " + formatCount(limit) +
                         " (raise it with 'limits: {" + key + ": N}' in the scenario)");
}
