#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace bgonav
{
    class Progress;
}

namespace bgonav::reproduce
{
    /** \brief What `bgonav reproduce` runs and where it writes. */
    struct Options
    {
        std::string outDir{"docs"};     ///< results.md, results.json and figures/*.svg go here
        std::string mapsDir{"maps"};    ///< folder of the t1..t6 scenario files
        int runsStatic{50};             ///< runs per algorithm of T1-T3 (the thesis: 50)
        int runsDynamic{100};           ///< runs per algorithm of T4-T6
        long long seed{1};              ///< run i of every algorithm uses seed + i (paired comparison)
        double timeLimit{5.0};          ///< s of global planning per run; a run without a path is a failure
        std::string command;            ///< the command line, as written at the top of results.md
    };

    /** \brief Mean and median of a metric over the runs it is defined for (NaN when there are none). */
    struct Stat
    {
        std::size_t n{0};
        double mean{std::numeric_limits<double>::quiet_NaN()};
        double median{std::numeric_limits<double>::quiet_NaN()};
    };
    Stat statOf(const std::vector<double> &values);

    /** \brief A column of a thesis table: a statistic (mean / median over the successful runs) or a count
        (failures, collisions) over all runs. hasThesis: the thesis prints this column. */
    struct Column
    {
        std::string key;         ///< metric key in Row::stats / Row::counts and in results.json
        std::string title;       ///< e.g. "nodes"
        std::string thesisUnit;  ///< unit of the thesis's figure, e.g. "s"
        std::string oursUnit;    ///< unit of ours, e.g. "ms"
        bool count{false};
        bool hasThesis{true};
        int decimals{1};
    };

    /** \brief What a figure shows of one algorithm: one representative run (the successful run closest to
        the median of the table's main metric), its path or flown trajectory, and the moving obstacles. */
    struct Drawing
    {
        bool available{false};
        bool success{false};
        std::string outcome;  ///< T4-T6: goal, collision, timeout, no_global_path
        std::uint64_t seed{0};
        std::vector<Eigen::Vector2d> path;        ///< planned path (T1-T3) or flown trajectory (T4-T6)
        std::vector<Eigen::Vector2d> globalPath;  ///< T4-T6: the global plan that was flown
        std::vector<std::vector<Eigen::Vector2d>> moverTracks;  ///< T4-T6: obstacle centres over the run
        double length{0.0};
    };

    struct Row
    {
        std::string algorithm;  ///< the thesis's row name
        std::string planner;    ///< PlanRunner planner, or "none"
        std::string local;      ///< T4-T6: dwa, ea-dwa, apf
        std::vector<std::optional<double>> thesis;  ///< per column; nullopt where the thesis prints nothing
        std::map<std::string, Stat> stats;
        std::map<std::string, int> counts;
        /** \brief Per-run values behind some of the stats (time_ms and length of T1-T3, sim_time and length of
            T4-T6), for the box plots. */
        std::map<std::string, std::vector<double>> samples;
        Drawing drawing;
        double wallSeconds{0.0};
    };

    /** \brief One thesis table, its reference numbers and (after run()) ours. */
    struct Table
    {
        std::string id;        ///< "T1"
        std::string section;   ///< "3.4"
        std::string title;
        std::string mapFile;   ///< file name under Options::mapsDir
        bool simulated{false}; ///< T4-T6: closed loop (SimRunner); else planning only (PlanRunner)
        int thesisRuns{50};
        int runs{0};
        std::vector<Column> columns;
        std::vector<Row> rows;
        std::size_t proposed{0};  ///< index of the thesis's proposed algorithm (ratios are against it)
        std::vector<std::string> notes;  ///< what differs from the thesis and why
        std::string figure;              ///< file name under figures/
        std::vector<std::string> plots;  ///< box plots and bar charts under figures/ (writePlots)
        double wallSeconds{0.0};
    };

    /** \brief The six tables T1-T6 with the thesis's published numbers (citations, hard-coded) and no
        results of ours yet. */
    std::vector<Table> thesisTables();

    /** \brief Runs every row of a table with runs runs (seeds seed .. seed+runs-1) from the maps folder and
        fills stats, counts and the drawing. Progress lines go to progress (may be null). */
    void runTable(Table &table, const Options &options, int runs, std::ostream *progress, Progress *bar = nullptr);

    /** \brief Writes the table's plots into figuresDir (box plots of the per-run samples, a bar chart of the
        successes per algorithm) and lists them in table.plots. */
    void writePlots(Table &table, const std::string &figuresDir);

    /** \brief Writes figures/<table.figure>: the scenario and every algorithm's representative run. */
    void writeFigure(const Table &table, const Options &options, const std::string &file);

    /** \brief Facts about this run for the header of results.md. */
    struct RunInfo
    {
        std::string date;       ///< UTC, ISO 8601
        std::string machine;    ///< "N cores, CPU model"
        std::string commit;     ///< git describe of the source tree, or empty
        std::string loadBefore, loadAfter;  ///< /proc/loadavg
        double wallSeconds{0.0};
        double cpuSeconds{0.0};  ///< user + system CPU time of the process (the machine may be shared)
    };

    std::string resultsMarkdown(const std::vector<Table> &tables, const Options &options, const RunInfo &info);
    std::string resultsJson(const std::vector<Table> &tables, const Options &options, const RunInfo &info);

    /** \brief A markdown fragment that a benchmark program writes into the output folder (e.g. public_maps.md)
        and results.md includes at its end. */
    struct Fragment
    {
        std::string file;     ///< name in the output folder
        std::string title;    ///< heading in results.md
        std::string command;  ///< the command that writes it there (shown when it is missing)
    };

    /** \brief public_maps.md, scaling.md and anytime.md, with commands that write them into outDir. */
    std::vector<Fragment> benchmarkFragments(const std::string &outDir);

    /** \brief One section per fragment: its text verbatim when outDir holds it, else one line saying it is
        missing and the command that makes it. */
    std::string fragmentsMarkdown(const std::string &outDir);

    /** \brief Checks the options (InputError naming the option), creates outDir/figures and makes sure both
        can be written, before any experiment runs. */
    void validate(const Options &options);

    /** \brief The whole reproduction: validate, run T1-T6, write results.md, results.json and the figures. */
    void reproduceAll(const Options &options, std::ostream &progress);
}  // namespace bgonav::reproduce
