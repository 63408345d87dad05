#pragma once

// The anytime benchmark's figure: per planner, the fraction of runs that hold a path within 5 % of the best known
// length at each time (a step up at every run's time to 5 %), drawn by SvgPlot on a log time axis.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "bgonav/harness/SvgPlot.h"

namespace bgonav::benchmark
{
    /** The steps of one planner's curve: (time in ms, fraction of runs within 5 % by then). Misses are +inf. */
    inline std::vector<std::pair<double, double>> withinCurve(std::vector<double> secondsToWithin, double budget)
    {
        std::sort(secondsToWithin.begin(), secondsToWithin.end());
        const double n = double(secondsToWithin.size());
        std::vector<std::pair<double, double>> points;
        std::size_t reached = 0;
        for (double t : secondsToWithin)
        {
            if (!std::isfinite(t))
                break;
            // an answer at time 0 is drawn at 1 us, where the log axis can show it
            const double ms = std::max(1e-3, 1e3 * t);
            points.emplace_back(ms, double(reached) / n);
            points.emplace_back(ms, double(++reached) / n);
        }
        points.emplace_back(1e3 * budget, double(reached) / n);
        return points;
    }

    /** "AR0011SR (184,164)->(460,186)" -> "ar0011sr_184_164_460_186". */
    inline std::string fileSlug(const std::string &label)
    {
        std::string slug;
        for (char c : label)
        {
            if (std::isalnum(static_cast<unsigned char>(c)))
                slug += char(std::tolower(static_cast<unsigned char>(c)));
            else if (!slug.empty() && slug.back() != '_')
                slug += '_';
        }
        while (!slug.empty() && slug.back() == '_')
            slug.pop_back();
        return slug;
    }

    inline void writeWithinPlot(const std::string &file, const std::string &title,
                                const std::vector<std::string> &planners,
                                const std::vector<std::vector<double>> &secondsToWithin, double budget)
    {
        SvgPlot plot(title, "fraction of runs within 5 % of the best length");
        plot.setYRange(0.0, 1.0);
        plot.setLogX(true);
        plot.setXLabel("time (ms)");
        for (std::size_t i = 0; i < planners.size(); ++i)
            plot.addLine(planners[i], withinCurve(secondsToWithin[i], budget));
        plot.write(file);
    }
}  // namespace bgonav::benchmark
