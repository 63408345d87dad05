// The figures beside each table of results.md: box plots of the per-run samples (as Planner Arena draws them)
// and a bar chart of the successful runs per algorithm, all drawn by SvgPlot.
#include <algorithm>
#include <cctype>
#include <string>

#include "bgonav/harness/Reproduce.h"
#include "bgonav/harness/SvgPlot.h"

namespace bgonav::reproduce
{
    namespace
    {
        struct PlotSpec
        {
            std::string sample;  ///< key of Row::samples
            std::string title;
            std::string axis;
            bool logY;
        };

        std::vector<PlotSpec> plotSpecs(const Table &table)
        {
            if (table.simulated)
                return {{"sim_time", "flight time of the successful runs", "time (s)", false},
                        {"length", "flown length of the successful runs", "length (m)", false}};
            return {{"time_ms", "planning time of the solved runs", "time (ms)", true},
                    {"length", "path length of the solved runs", "length (m)", false}};
        }

        std::string lower(std::string text)
        {
            std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
            return text;
        }
    }  // namespace

    void writePlots(Table &table, const std::string &figuresDir)
    {
        table.plots.clear();
        const std::string stem = lower(table.id);
        for (const PlotSpec &spec : plotSpecs(table))
        {
            SvgPlot plot(table.id + ": " + spec.title + " (" + std::to_string(table.runs) + " runs each)", spec.axis);
            plot.setLogY(spec.logY);
            for (const Row &row : table.rows)
            {
                const auto found = row.samples.find(spec.sample);
                plot.addBox(row.algorithm, found == row.samples.end() ? std::vector<double>{} : found->second);
            }
            const std::string file = stem + "_" + spec.sample + ".svg";
            plot.write(figuresDir + "/" + file);
            table.plots.push_back(file);
        }
        SvgPlot successes(table.id + ": successful runs of " + std::to_string(table.runs), "successful runs (%)");
        successes.setYRange(0.0, 100.0);
        for (const Row &row : table.rows)
        {
            const int ok = table.runs - row.counts.at("failures");
            successes.addBar(row.algorithm, table.runs ? 100.0 * ok / table.runs : 0.0,
                             std::to_string(ok) + "/" + std::to_string(table.runs));
        }
        const std::string file = stem + "_successes.svg";
        successes.write(figuresDir + "/" + file);
        table.plots.push_back(file);
    }
}  // namespace bgonav::reproduce
