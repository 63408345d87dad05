// docs/results.md and results.json of `bgonav reproduce`: every table beside the thesis's published
// numbers, the ratios between the algorithms side by side with the thesis's, rankings, and what differs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bgonav/harness/Reproduce.h"

namespace bgonav::reproduce
{
    namespace
    {
        std::string fixed(double value, int decimals)
        {
            if (!std::isfinite(value))
                return "-";
            char buffer[64];
            std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
            return buffer;
        }

        std::string percent(double ratio)
        {
            if (!std::isfinite(ratio))
                return "-";
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, "%+.1f%%", ratio * 100.0);
            return buffer;
        }

        std::string unitSuffix(const std::string &unit) { return unit.empty() ? "" : " (" + unit + ")"; }

        /** Our value of a column for a row: the mean of a statistic, or the count. */
        double oursMean(const Row &row, const Column &c)
        {
            if (c.count)
                return double(row.counts.at(c.key));
            return row.stats.at(c.key).mean;
        }

        std::string oursCell(const Row &row, const Column &c)
        {
            if (c.count)
                return std::to_string(row.counts.at(c.key));
            const Stat &s = row.stats.at(c.key);
            if (c.key == "nodes" && row.planner == "aco")
                return "- (not counted)";
            if (s.n == 0)
                return "- (no successful run)";
            return fixed(s.mean, c.decimals) + " / " + fixed(s.median, c.decimals);
        }

        int thesisDecimals(const Column &c) { return c.count ? 0 : c.key == "time_ms" ? 2 : c.decimals; }

        std::string thesisCell(const std::optional<double> &value, const Column &c)
        {
            if (!value)
                return "-";
            return fixed(*value, thesisDecimals(c));
        }

        /** "a (1) < b (2) = c (2)": the rows with a finite value, lowest first, ties joined by "=". */
        std::string ranking(const Table &t, const std::vector<double> &values, int decimals)
        {
            std::vector<std::pair<double, std::string>> ranked;
            for (std::size_t i = 0; i < t.rows.size(); ++i)
                if (std::isfinite(values[i]))
                    ranked.emplace_back(values[i], t.rows[i].algorithm);
            std::stable_sort(ranked.begin(), ranked.end(),
                             [](const auto &a, const auto &b) { return a.first < b.first; });
            std::string out;
            for (std::size_t i = 0; i < ranked.size(); ++i)
                out += (i == 0 ? "" : ranked[i].first == ranked[i - 1].first ? " = " : " < ") + ranked[i].second +
                       " (" + fixed(ranked[i].first, decimals) + ")";
            return out.empty() ? "-" : out;
        }

        /** Pairs of rows (both values finite on both sides) ordered the same way (<, = or >) by a and b. */
        std::pair<int, int> agreeingPairs(const std::vector<double> &a, const std::vector<double> &b)
        {
            int agree = 0, pairs = 0;
            auto sign = [](double x) { return (x > 0.0) - (x < 0.0); };
            for (std::size_t i = 0; i < a.size(); ++i)
                for (std::size_t j = i + 1; j < a.size(); ++j)
                {
                    if (!std::isfinite(a[i]) || !std::isfinite(a[j]) || !std::isfinite(b[i]) || !std::isfinite(b[j]))
                        continue;
                    ++pairs;
                    agree += sign(a[i] - a[j]) == sign(b[i] - b[j]) ? 1 : 0;
                }
            return {agree, pairs};
        }

        void writeTable(std::ostringstream &md, const Table &t, const Options &options)
        {
            md << "\n## " << t.id << ": " << t.title << " (thesis " << t.section << ")\n\n";
            md << "Scenario `" << options.mapsDir << "/" << t.mapFile << "`, " << t.runs
               << " runs per algorithm (thesis: " << t.thesisRuns << "), seeds " << options.seed << ".."
               << options.seed + t.runs - 1 << " for every algorithm, wall time " << fixed(t.wallSeconds, 1)
               << " s. Ours: **mean / median** over the successful runs; counts over all runs.\n\n";

            md << "| Algorithm |";
            for (const Column &c : t.columns)
            {
                if (c.hasThesis)
                    md << " " << c.title << ": thesis" << unitSuffix(c.thesisUnit) << " |";
                md << " " << c.title << ": ours" << unitSuffix(c.oursUnit) << " |";
            }
            md << "\n|---|";
            for (const Column &c : t.columns)
                md << (c.hasThesis ? "---:|---:|" : "---:|");
            md << "\n";
            for (const Row &r : t.rows)
            {
                md << "| " << (&r == &t.rows[t.proposed] ? "**" + r.algorithm + "**" : r.algorithm) << " |";
                for (std::size_t k = 0; k < t.columns.size(); ++k)
                {
                    const Column &c = t.columns[k];
                    if (c.hasThesis)
                        md << " " << thesisCell(r.thesis[k], c) << " |";
                    md << " " << oursCell(r, c) << " |";
                }
                md << "\n";
            }

            // Ratios of the proposed algorithm to each other one, thesis beside ours.
            const Row &p = t.rows[t.proposed];
            std::vector<std::size_t> ratioColumns;
            for (std::size_t k = 0; k < t.columns.size(); ++k)
                if (t.columns[k].hasThesis && !t.columns[k].count)
                    ratioColumns.push_back(k);
            md << "\nRatios, " << p.algorithm << " / other - 1 (thesis from its published averages; ours from "
               << "our means, medians in brackets):\n\n| " << p.algorithm << " vs |";
            for (std::size_t k : ratioColumns)
                md << " " << t.columns[k].title << ": thesis | " << t.columns[k].title << ": ours |";
            md << "\n|---|";
            for (std::size_t i = 0; i < ratioColumns.size(); ++i)
                md << "---:|---:|";
            md << "\n";
            for (std::size_t i = 0; i < t.rows.size(); ++i)
            {
                if (i == t.proposed)
                    continue;
                const Row &o = t.rows[i];
                md << "| " << o.algorithm << " |";
                for (std::size_t k : ratioColumns)
                {
                    const Column &c = t.columns[k];
                    const double thesis = p.thesis[k] && o.thesis[k] ? *p.thesis[k] / *o.thesis[k] - 1.0 : NAN;
                    const Stat &a = p.stats.at(c.key), &b = o.stats.at(c.key);
                    md << " " << percent(thesis) << " | " << percent(a.mean / b.mean - 1.0) << " ("
                       << percent(a.median / b.median - 1.0) << ") |";
                }
                md << "\n";
            }

            // Rankings and where we differ.
            md << "\nRankings (lowest first; ours by mean), and how many pairs of algorithms are in the same order:\n\n";
            std::vector<std::string> differs;
            for (std::size_t k = 0; k < t.columns.size(); ++k)
            {
                const Column &c = t.columns[k];
                if (!c.hasThesis)
                    continue;
                std::vector<double> thesis, ours;
                for (const Row &r : t.rows)
                {
                    thesis.push_back(r.thesis[k] ? *r.thesis[k] : NAN);
                    ours.push_back(oursMean(r, c));
                }
                const auto [agree, pairs] = agreeingPairs(thesis, ours);
                md << "- " << c.title << ": thesis " << ranking(t, thesis, thesisDecimals(c)) << "; ours "
                   << ranking(t, ours, c.count ? 0 : c.decimals) << ". ";
                if (pairs == 0)
                    md << "Not comparable (fewer than two algorithms with a value on both sides).\n";
                else
                    md << agree << " of " << pairs << " pairs in the same order" << (agree == pairs ? "." : " (**differs**).")
                       << "\n";
                if (pairs == 0 || agree < pairs)
                    differs.push_back(c.title + (pairs == 0 ? " (not comparable)" : ""));
            }
            md << "\nWhere ours differs from the thesis: "
               << (differs.empty() ? std::string("nowhere in the order of the columns the thesis prints.")
                                   : [&] {
                                         std::string s;
                                         for (std::size_t i = 0; i < differs.size(); ++i)
                                             s += (i ? ", " : "") + differs[i];
                                         return s;
                                     }() + ".");
            md << "\n\n";
            for (const auto &note : t.notes)
                md << "- " << note << "\n";
            if (!t.simulated)
            {
                md << "- Nodes: vertices of the planner's graph after solve() (both trees for RRT-Connect and "
                      "BGO-RRT-Connect); for A* the expanded (closed) lattice nodes plus the goal. The thesis prints "
                      "no node count for ACO, nor do we (its graph is only the best ant's path). A* and ACO search "
                      "a lattice at the map's cell size (the thesis's grid). Time limit "
                   << fixed(options.timeLimit, 1) << " s per run; a run without an exact path, or whose path fails the "
                   << "exact collision check, is a failure.\n";
                int invalid = 0;
                for (const Row &r : t.rows)
                    invalid += r.counts.at("invalid_paths");
                if (invalid > 0)
                    md << "- " << invalid << " returned paths failed the exact collision check (counted as failures).\n";
            }
            else
            {
                md << "- Failures by cause:";
                for (const Row &r : t.rows)
                    md << " " << r.algorithm << ": " << r.counts.at("collision_runs") << " collided, "
                       << r.counts.at("timeouts") << " timed out, " << r.counts.at("no_global_path")
                       << " without a global path;";
                md << " compute time = global planning + the sum of every control step (wall clock).\n";
            }
            md << "\n![" << t.id << "](figures/" << t.figure << ")\n";
            if (!t.plots.empty())
            {
                md << "\n";
                for (const std::string &plot : t.plots)
                    md << "<img src=\"figures/" << plot << "\" width=\"32%\" alt=\"" << t.id << " " << plot << "\">";
                md << "\n";
            }
        }
    }  // namespace

    std::string resultsMarkdown(const std::vector<Table> &tables, const Options &options, const RunInfo &info)
    {
        std::ostringstream md;
        md << "# Thesis experiments T1-T6, reproduced\n\n"
           << "Generated by `bgonav reproduce`; do not edit by hand (re-run the command). The sections after T6 "
              "are copied from the fragments that the benchmark programs write into the same folder (public maps, "
              "scaling, anytime); each names the command that wrote it.\n\n"
           << "- Command: `" << options.command << "`\n"
           << "- Date: " << info.date << "\n"
           << "- Machine: " << info.machine << "\n";
        if (!info.commit.empty())
            md << "- Source: git " << info.commit << "\n";
        md << "- Total wall time: " << fixed(info.wallSeconds, 1) << " s; CPU time of the process: "
           << fixed(info.cpuSeconds, 1) << " s (single-threaded; the difference is other load on the machine: load "
           << "average before: " << info.loadBefore << "; after: " << info.loadAfter << ")\n\n"
           << "Every **thesis** column is a citation of the numbers the thesis publishes (sections 3.4, 4.2, 4.5, "
              "4.6), not a result of ours. The scenario files are reconstructions that keep every number the thesis "
              "gives ([thesis.md](thesis.md) §13, maps/README.md), so compare by ranking and by ratio between "
              "algorithms. Our planning times are milliseconds of a C++/OMPL implementation on this machine, the "
              "thesis's are seconds ([thesis.md](thesis.md) §14). For the closed-loop tables T4-T6 the thesis's "
              "\"planning time\" is reported as flight (simulated) time, and our real compute time is a separate "
              "column ([thesis.md](thesis.md) §12).\n";
        for (const Table &t : tables)
            writeTable(md, t, options);
        return md.str();
    }

    std::string resultsJson(const std::vector<Table> &tables, const Options &options, const RunInfo &info)
    {
        using nlohmann::json;
        auto number = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
        json doc = {{"command", options.command},   {"date", info.date},
                    {"machine", info.machine},      {"commit", info.commit},
                    {"wall_seconds", info.wallSeconds}, {"cpu_seconds", info.cpuSeconds}, {"seed", options.seed},
                    {"time_limit_s", options.timeLimit}, {"tables", json::array()}};
        for (const Table &t : tables)
        {
            json table = {{"id", t.id},          {"section", t.section}, {"title", t.title},
                          {"scenario", t.mapFile}, {"runs", t.runs},    {"thesis_runs", t.thesisRuns},
                          {"figure", "figures/" + t.figure}, {"wall_seconds", t.wallSeconds},
                          {"proposed", t.rows[t.proposed].algorithm}, {"rows", json::array()}};
            for (const Row &r : t.rows)
            {
                json row = {{"algorithm", r.algorithm}, {"planner", r.planner}, {"local", r.local},
                            {"wall_seconds", r.wallSeconds}, {"thesis", json::object()}, {"stats", json::object()},
                            {"counts", json::object()}};
                for (std::size_t k = 0; k < t.columns.size(); ++k)
                    if (r.thesis[k])
                        row["thesis"][t.columns[k].key] = *r.thesis[k];
                for (const auto &[key, s] : r.stats)
                    row["stats"][key] = {{"n", s.n}, {"mean", number(s.mean)}, {"median", number(s.median)}};
                for (const auto &[key, n] : r.counts)
                    row["counts"][key] = n;
                json path = json::array();
                for (const auto &q : r.drawing.path)
                    path.push_back({q.x(), q.y()});
                row["drawn_run"] = {{"available", r.drawing.available}, {"success", r.drawing.success},
                                    {"seed", r.drawing.seed}, {"path", path}};
                table["rows"].push_back(row);
            }
            doc["tables"].push_back(table);
        }
        return doc.dump(1);
    }
}  // namespace bgonav::reproduce
