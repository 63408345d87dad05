#pragma once

// Small helpers every benchmark program's tables use: the median, a number or "-", a comma-separated list, and a
// bootstrap interval for a ratio of medians.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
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

    /** \brief numerator / denominator for medians that may be infinite (a planner that misses in most runs):
        ∞ / ∞ = 1 (neither leads), finite / ∞ = 0, ∞ / finite = ∞. */
    inline double medianRatio(double numerator, double denominator)
    {
        if (std::isinf(numerator) && std::isinf(denominator))
            return 1.;
        return numerator / denominator;
    }

    struct Interval
    {
        double lo{std::numeric_limits<double>::quiet_NaN()}, hi{std::numeric_limits<double>::quiet_NaN()};
    };

    /** \brief Percentile bootstrap interval (central `level`, e.g. 0.95) of medianRatio(median(numerator),
        median(denominator)): each resample draws every sample's values again with replacement, independently
        (the two are separate sets of runs). Values may be +∞ (misses). Deterministic for a given seed on one
        standard library. NaNs if either sample is empty. */
    inline Interval bootstrapMedianRatio(const std::vector<double> &numerator, const std::vector<double> &denominator,
                                         int resamples, double level, std::uint64_t seed)
    {
        Interval interval;
        if (numerator.empty() || denominator.empty() || resamples < 1)
            return interval;
        std::mt19937_64 rng(seed);
        auto resampledMedian = [&rng](const std::vector<double> &values, std::vector<double> &scratch)
        {
            std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
            scratch.resize(values.size());
            for (double &v : scratch)
                v = values[pick(rng)];
            return median(scratch);
        };
        std::vector<double> ratios, a, b;
        ratios.reserve(std::size_t(resamples));
        for (int r = 0; r < resamples; ++r)
        {
            const double top = resampledMedian(numerator, a);
            ratios.push_back(medianRatio(top, resampledMedian(denominator, b)));
        }
        std::sort(ratios.begin(), ratios.end());
        auto quantile = [&ratios](double q)
        {
            const std::size_t i = std::size_t(std::floor(q * double(ratios.size() - 1) + 0.5));
            return ratios[std::min(i, ratios.size() - 1)];
        };
        interval.lo = quantile(0.5 * (1. - level));
        interval.hi = quantile(1. - 0.5 * (1. - level));
        return interval;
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
