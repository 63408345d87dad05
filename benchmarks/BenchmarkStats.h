#pragma once

// Small helpers every benchmark program's tables use: the median, a number or "-", a comma-separated list.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace bgonav::benchmark
{
    /** \brief Median (mean of the two middle values for an even count); NaN for no values. */
    inline double median(std::vector<double> v)
    {
        if (v.empty())
            return std::numeric_limits<double>::quiet_NaN();
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    /** \brief value printed with a printf pattern, or "-" when it is not finite (nothing measured). */
    inline std::string fmt(const char *pattern, double value)
    {
        if (!std::isfinite(value))
            return "-";
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, pattern, value);
        return buffer;
    }

    /** \brief "a,b,,c" -> {"a", "b", "c"}. */
    inline std::vector<std::string> splitList(const std::string &text)
    {
        std::vector<std::string> items;
        std::stringstream in(text);
        for (std::string item; std::getline(in, item, ',');)
            if (!item.empty())
                items.push_back(item);
        return items;
    }
}  // namespace bgonav::benchmark
