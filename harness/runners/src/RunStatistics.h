#pragma once
// Statistics the runners' summaries share (private to harness/runners).

#include <algorithm>
#include <limits>
#include <vector>

namespace bgonav::detail
{
    /** \brief The median of values (the mean of the middle two for an even count); NaN when there are none, so
        that a summary of no successful run says "not measured" rather than zero. */
    inline double medianOrNaN(std::vector<double> values)
    {
        if (values.empty())
            return std::numeric_limits<double>::quiet_NaN();
        std::sort(values.begin(), values.end());
        const std::size_t n = values.size();
        return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
    }
}  // namespace bgonav::detail
