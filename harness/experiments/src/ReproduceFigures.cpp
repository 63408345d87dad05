// One SVG per thesis scenario: the map, and every algorithm's representative run overlaid in its own colour
// (T1-T3 the planned paths; T4-T6 the flown trajectories, the global plans dashed, the moving obstacles'
// tracks and the centres they followed in the drawn runs). A legend strip above the map names the colours.
#include <cstdio>
#include <string>
#include <vector>

#include "bgonav/harness/Reproduce.h"
#include "bgonav/harness/SimConfig.h"
#include "bgonav/harness/SvgWriter.h"
#include "bgonav/world/Scenario.h"

namespace bgonav::reproduce
{
    namespace
    {
        const std::vector<std::string> palette = {"#1f77b4", "#ff7f0e", "#9467bd", "#2ca02c", "#d62728", "#8c564b"};
        constexpr double widthPixels = 860.0;
        constexpr double linePixels = 17.0;

        std::string fixed(double value, int decimals)
        {
            char buffer[64];
            std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
            return buffer;
        }

        /** World point at picture pixel (px, py) of svg. */
        Eigen::Vector2d atPixels(const SvgWriter &svg, double px, double py)
        {
            const Eigen::Vector2d origin = svg.toPixels(Eigen::Vector2d::Zero());
            const double s = svg.pixelsPerMetre();
            return {(px - origin.x()) / s, (origin.y() - py) / s};
        }

        std::string legendText(const Table &table, const Row &row)
        {
            std::string text = row.algorithm;
            if (!row.drawing.available)
                return text + ": no run to draw (every run failed before moving)";
            text += ", seed " + std::to_string(row.drawing.seed) + ": ";
            text += row.drawing.success ? "" : "FAILED run (" + row.drawing.outcome + "), ";
            text += "length " + fixed(row.drawing.length, 1) + " m";
            if (!table.simulated)
            {
                text += " (median run by length; " + std::to_string(row.counts.at("failures")) + "/" +
                        std::to_string(table.runs) + " failures)";
            }
            else
            {
                text += row.drawing.success ? " (median run by flight time; " : " (no successful run; ";
                text += std::to_string(row.counts.at("failures")) + "/" + std::to_string(table.runs) + " failures)";
            }
            return text;
        }
    }  // namespace

    void writeFigure(const Table &table, const Options &options, const std::string &file)
    {
        const std::string scenarioFile = options.mapsDir + "/" + table.mapFile;
        harness::SimScenario sim;
        Scenario scenario;
        if (table.simulated)
        {
            sim = harness::loadSimScenario(scenarioFile);
            scenario = sim.scenario;
        }
        else
            scenario = loadScenario(scenarioFile);

        // Room above the map for the captions and one legend line per algorithm.
        const int lines = 2 + int(table.rows.size());
        const Eigen::Vector3d extent = scenario.bounds.size();
        const double approxScale = widthPixels / (extent.x() * 1.06);
        Box view = scenario.bounds;
        view.max.y() += (lines * linePixels + 8.0) / approxScale;
        SvgWriter svg(view, widthPixels, 0.03);

        drawScenario(svg, scenario);
        if (table.simulated)
        {
            for (const auto &mover : sim.movers)
            {
                svg.addBox(mover.trackBounds(), {"#e6550d", 0.8, "#fdd0a2", 0.3, "3 3"});
                svg.addPolyline(std::vector<Eigen::Vector2d>{mover.from, mover.to}, {"#a63603", 1.0, "none", 1.0, "2 2"});
            }
        }
        for (std::size_t i = 0; i < table.rows.size(); ++i)
        {
            const Row &row = table.rows[i];
            const std::string &colour = palette[i % palette.size()];
            if (!row.drawing.available)
                continue;
            if (table.simulated)
            {
                svg.addPolyline(row.drawing.globalPath, {colour, 1.0, "none", 0.6, "6 4"});
                for (const auto &track : row.drawing.moverTracks)
                    svg.addPolyline(track, {colour, 0.8, "none", 0.5, "1 2"});
            }
            svg.addPolyline(row.drawing.path, {colour, 2.2, "none", 0.9, row.drawing.success ? "" : "8 3"});
            if (!row.drawing.path.empty())
                svg.addMarker(row.drawing.path.back(), 3.5, {colour, 1.0, colour});
        }
        drawStartGoal(svg, scenario.start, scenario.goal);

        svg.addCaption(table.id + " (thesis " + table.section + "): " + table.title);
        svg.addCaption(table.simulated ? "flown trajectories (solid; dashed = failed run), global plans (thin dashed), "
                                         "moving-obstacle tracks (orange)"
                                       : "planned paths of one representative run per algorithm; grey dashed: "
                                         "obstacles grown by the planning radius");
        for (std::size_t i = 0; i < table.rows.size(); ++i)
        {
            const double py = (3 + double(i)) * (13.0 + 3.0) + 2.0;
            const std::string &colour = palette[i % palette.size()];
            svg.addPolyline(std::vector<Eigen::Vector2d>{atPixels(svg, 8.0, py - 4.0), atPixels(svg, 34.0, py - 4.0)},
                            {colour, 3.0, "none"});
            svg.addText(atPixels(svg, 40.0, py), legendText(table, table.rows[i]), 12.5, colour);
        }
        svg.write(file, "--out");
    }
}  // namespace bgonav::reproduce
