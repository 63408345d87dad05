// Controllers side by side on generated scenario families (issue 20): t4-like and t6-like layouts from
// `bgonav generate`'s generator, each run seed labelled by the feasibility oracle, then EA-DWA, classic DWA and
// APF flown on every layout and seed with the global planner of `bgonav sim --global bgo-rrt-connect`.
// Success is counted over the layout-seeds the oracle solved; a timeout on one of them is a freezing defect.
// Collisions are verified with the oracle's own step geometry against the movers' true motion, not only taken
// from the simulator's count.
//
// Usage: controller_families_benchmark [--t4 N] [--t6 N] [--seeds K] [--generator-seed S] [--jobs J]
//                                      [--controllers a,b,c] [--work DIR] [--out FILE.md]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/util/Console.h>

#include "BenchmarkProvenance.h"
#include "bgonav/harness/FeasibilityOracle.h"
#include "bgonav/harness/Metrics.h"
#include "bgonav/harness/ParallelFor.h"
#include "bgonav/harness/ScenarioGenerator.h"
#include "bgonav/harness/SimRunner.h"
#include "bgonav/harness/Simulation.h"

using namespace bgonav::harness;

namespace
{
    struct Options
    {
        int t4{200};
        int t6{50};
        int seeds{5};
        std::uint64_t generatorSeed{1};
        int jobs{2};
        std::vector<std::string> controllers{"ea-dwa", "dwa", "apf"};
        std::string work{"/tmp/bgonav_controller_families"};
        std::string out;
    };

    std::vector<std::string> splitList(const std::string &text)
    {
        std::vector<std::string> items;
        std::stringstream s(text);
        for (std::string item; std::getline(s, item, ',');)
            if (!item.empty())
                items.push_back(item);
        return items;
    }

    Options parse(int argc, char **argv)
    {
        Options o;
        for (int i = 1; i < argc; ++i)
        {
            const std::string flag = argv[i];
            if (i + 1 >= argc)
                throw std::runtime_error("option " + flag + " needs a value");
            const std::string value = argv[++i];
            if (flag == "--t4")
                o.t4 = std::stoi(value);
            else if (flag == "--t6")
                o.t6 = std::stoi(value);
            else if (flag == "--seeds")
                o.seeds = std::stoi(value);
            else if (flag == "--generator-seed")
                o.generatorSeed = std::stoull(value);
            else if (flag == "--jobs")
                o.jobs = std::stoi(value);
            else if (flag == "--controllers")
                o.controllers = splitList(value);
            else if (flag == "--work")
                o.work = value;
            else if (flag == "--out")
                o.out = value;
            else
                throw std::runtime_error("unknown option " + flag);
        }
        if (o.t4 < 0 || o.t6 < 0 || o.seeds < 1 || o.jobs < 1 || o.controllers.empty())
            throw std::runtime_error("--t4/--t6 must be >= 0, --seeds and --jobs >= 1, --controllers not empty");
        return o;
    }

    /** A layout of a family, loaded once; its oracle labels per run seed. */
    struct Layout
    {
        ScenarioFamily family;
        SimScenario scenario;
        bgonav::World world;
        std::vector<OracleResult> labels;
        bool ringed{false};  ///< a t4-like layout whose start is ringed by tracks
    };

    /** What one run leaves for the tables (the trajectory is measured, then dropped). */
    struct RunRecord
    {
        std::string outcome;
        bool success{false};
        bool simCollision{false};
        bool verifiedContact{false};  ///< the own geometry finds a contact
        bool certainlyFree{false};    ///< the own geometry proves none
        double longestStill{0.0};     ///< s, longest stretch below 0.05 m/s
        double simTime{0.0}, pathLength{0.0}, turn{0.0}, stepMedianMs{0.0}, stepMaxMs{0.0};
    };

    double longestStill(const std::vector<TrajectorySample> &trajectory)
    {
        double longest = 0.0, current = 0.0;
        for (std::size_t k = 1; k < trajectory.size(); ++k)
        {
            current = trajectory[k].v < 0.05 ? current + (trajectory[k].t - trajectory[k - 1].t) : 0.0;
            longest = std::max(longest, current);
        }
        return longest;
    }

    RunRecord measure(const Layout &layout, const RunResult &r)
    {
        RunRecord out;
        out.outcome = r.outcome;
        out.success = r.success;
        out.simCollision = r.collisions > 0;
        out.simTime = r.simTime;
        out.pathLength = r.pathLength;
        out.turn = r.totalTurnDeg;
        out.stepMedianMs = r.stepMedianMs;
        out.stepMaxMs = r.stepMaxMs;
        out.longestStill = longestStill(r.trajectory);
        if (!r.trajectory.empty())
        {
            const auto movers = Simulation(layout.scenario, layout.world).moversForSeed(r.seed);
            const FlightClearance c = flightClearance(layout.scenario, layout.world, movers, r.trajectory);
            out.verifiedContact = c.contact;
            out.certainlyFree = c.certainlyFree;
        }
        return out;
    }

    std::vector<Layout> makeLayouts(const Options &o)
    {
        std::vector<Layout> layouts;
        for (const auto &[family, count] : {std::make_pair(ScenarioFamily::T4Like, o.t4), std::make_pair(ScenarioFamily::T6Like, o.t6)})
        {
            if (count == 0)
                continue;
            const std::string dir = (std::filesystem::path(o.work) / familyName(family)).string();
            const std::vector<std::string> files = writeGeneratedScenarios(family, count, o.generatorSeed, dir);
            for (std::size_t i = 0; i < files.size(); ++i)
            {
                SimScenario s = loadSimScenario(files[i]);
                bgonav::World world = s.scenario.makeWorld();
                layouts.push_back({family, std::move(s), std::move(world), {},
                                   generateLayout(family, o.generatorSeed, int(i)).startRinged});
            }
        }
        return layouts;
    }

    std::string fmt(const char *pattern, double value)
    {
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, pattern, value);
        return buffer;
    }

    double medianOf(std::vector<double> values) { return values.empty() ? 0.0 : median(std::move(values)); }

    /** One table row: a controller on a family. */
    struct Row
    {
        int ringedSolvable{0}, ringedSuccess{0};
        int runs{0}, solvable{0}, noWitness{0}, successSolvable{0}, successNoWitness{0}, simCollisions{0},
            verifiedCollisions{0}, simOnly{0}, ownOnly{0}, timeouts{0}, defects{0}, noGlobalPath{0};
        double defectLongestWait{0.0}, longestStill{0.0};
        std::vector<double> time, length, turn, stepMedian;
        double stepMax{0.0};

        void add(const RunRecord &r, bool solvable, bool ringed)
        {
            ++runs;
            ringedSolvable += ringed && solvable;
            ringedSuccess += ringed && solvable && r.success;
            solvable ? ++this->solvable : ++noWitness;
            if (r.success)
                (solvable ? successSolvable : successNoWitness)++;
            simCollisions += r.simCollision;
            verifiedCollisions += r.verifiedContact;
            simOnly += r.simCollision && !r.verifiedContact;
            ownOnly += r.verifiedContact && !r.simCollision;
            noGlobalPath += r.outcome == "no_global_path";
            longestStill = std::max(longestStill, r.longestStill);
            if (r.outcome == "timeout")
            {
                ++timeouts;
                if (solvable)
                {
                    ++defects;
                    defectLongestWait = std::max(defectLongestWait, r.longestStill);
                }
            }
            if (r.success)
            {
                time.push_back(r.simTime);
                length.push_back(r.pathLength);
                turn.push_back(r.turn);
            }
            if (r.outcome != "no_global_path")
            {
                stepMedian.push_back(r.stepMedianMs);
                stepMax = std::max(stepMax, r.stepMaxMs);
            }
        }
    };

    double mean(const std::vector<double> &v)
    {
        double sum = 0.0;
        for (double x : v)
            sum += x;
        return v.empty() ? 0.0 : sum / double(v.size());
    }

    std::string oracleSummary(ScenarioFamily family, const std::vector<Layout> &layouts)
    {
        int labels = 0, solvable = 0, waits = 0, budget = 0;
        double longestWait = 0.0;
        std::vector<double> expansions;
        for (const Layout &l : layouts)
            if (l.family == family)
                for (const OracleResult &r : l.labels)
                {
                    ++labels;
                    solvable += r.feasibility == Feasibility::Solvable;
                    waits += r.longestWait > 0.0;
                    budget += r.budgetExhausted;
                    longestWait = std::max(longestWait, r.longestWait);
                    expansions.push_back(double(r.expansions));
                }
        return "Oracle: " + std::to_string(solvable) + " of " + std::to_string(labels) +
               " layout-seeds solvable (a verified witness), " + std::to_string(labels - solvable) +
               " without a witness (" + std::to_string(budget) + " at the expansion budget); " + std::to_string(waits) +
               " witnesses stand still somewhere (longest " + fmt("%.1f", longestWait) + " s); expansions median " +
               fmt("%.0f", medianOf(expansions)) + ", max " +
               fmt("%.0f", expansions.empty() ? 0.0 : *std::max_element(expansions.begin(), expansions.end())) + ".\n\n";
    }

    std::string controllerFamiliesReport(const Options &o, const std::vector<Layout> &layouts,
                                         const std::vector<std::vector<RunRecord>> &records, double labelSeconds)
    {
        std::ostringstream md;
        md << "# Controllers on generated scenario families\n\n"
           << "Layouts from `bgonav generate` (generator seed " << o.generatorSeed << "), run seeds 1-" << o.seeds
           << ", global planner bgo-rrt-connect, time limit 120 s. Success is over the layout-seeds the oracle "
              "solved; a timeout on one of them is a freezing defect (its longest stand-still, below 0.05 m/s, is "
              "given); \"ringed starts\" is the same over the t4-like layouts whose start is ringed by tracks. Collisions: runs with a contact by the simulator's count / by the benchmark's own check "
              "(20 samples per step against the movers' true boxes). Flight time, path and turning are means over "
              "successful runs; step times are the median of the runs' medians and the largest step. Labelling took "
           << fmt("%.0f", labelSeconds) << " s.\n\n";
        const std::size_t controllers = o.controllers.size();
        for (const ScenarioFamily family : {ScenarioFamily::T4Like, ScenarioFamily::T6Like})
        {
            int count = 0;
            for (const Layout &l : layouts)
                count += l.family == family;
            if (count == 0)
                continue;
            md << "## " << familyName(family) << ": " << count << " layouts x " << o.seeds << " seeds\n\n"
               << oracleSummary(family, layouts)
               << "| controller | success / solvable | ringed starts | success, no witness | collisions sim / own | timeouts | "
                  "freezing defects (longest wait s) | no global path | flight time s | path m | turning deg | "
                  "step median ms | step max ms |\n"
               << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
            std::string notes;  // after the table, which a line of text would cut
            for (std::size_t c = 0; c < controllers; ++c)
            {
                Row row;
                for (std::size_t l = 0; l < layouts.size(); ++l)
                    if (layouts[l].family == family)
                        for (std::size_t k = 0; k < records[l * controllers + c].size(); ++k)
                            row.add(records[l * controllers + c][k],
                                    layouts[l].labels[k].feasibility == Feasibility::Solvable, layouts[l].ringed);
                const double rate = row.solvable ? 100.0 * row.successSolvable / row.solvable : 0.0;
                md << "| " << o.controllers[c] << " | " << row.successSolvable << "/" << row.solvable << " ("
                   << fmt("%.1f", rate) << " %) | "
                   << (row.ringedSolvable ? std::to_string(row.ringedSuccess) + "/" + std::to_string(row.ringedSolvable) : "-")
                   << " | " << row.successNoWitness << "/" << row.noWitness << " | "
                   << row.simCollisions << " / " << row.verifiedCollisions << " | " << row.timeouts << " | "
                   << row.defects << " (" << fmt("%.1f", row.defectLongestWait) << ") | " << row.noGlobalPath << " | "
                   << fmt("%.1f", mean(row.time)) << " | " << fmt("%.1f", mean(row.length)) << " | "
                   << fmt("%.0f", mean(row.turn)) << " | " << fmt("%.3f", medianOf(row.stepMedian)) << " | "
                   << fmt("%.1f", row.stepMax) << " |\n";
                if (row.simOnly + row.ownOnly > 0)
                    notes += o.controllers[c] + ": " + std::to_string(row.simOnly) + " runs with a simulator contact "
                             "the own check did not see, " + std::to_string(row.ownOnly) +
                             " with an own contact the simulator did not count.\n";
            }
            md << "\n" << notes << (notes.empty() ? "" : "\n");
        }
        return md.str();
    }
}  // namespace

int main(int argc, char **argv)
{
    try
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        const Options o = parse(argc, argv);
        const std::string loadBefore = bgonav::benchmark::loadAverage();
        const auto begin = std::chrono::steady_clock::now();
        std::vector<Layout> layouts = makeLayouts(o);
        const std::size_t seeds = std::size_t(o.seeds);

        // Oracle labels, one task per layout-seed.
        const auto labelBegin = std::chrono::steady_clock::now();
        for (Layout &l : layouts)
            l.labels.resize(seeds);
        parallelFor(layouts.size() * seeds, o.jobs, [&](std::size_t i) {
            Layout &l = layouts[i / seeds];
            l.labels[i % seeds] = findWitness(l.scenario, l.world, i % seeds + 1);
        });
        const double labelSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - labelBegin).count();
        std::fprintf(stderr, "labelled %zu layout-seeds in %.0f s\n", layouts.size() * seeds, labelSeconds);

        // Runs, one task per layout and controller (a SimRunner is not shared between threads).
        const std::size_t controllers = o.controllers.size();
        std::vector<std::vector<RunRecord>> records(layouts.size() * controllers);
        parallelFor(records.size(), o.jobs, [&](std::size_t i) {
            const Layout &l = layouts[i / controllers];
            SimRequest request;
            request.global = "bgo-rrt-connect";
            request.local = o.controllers[i % controllers];
            SimRunner runner(l.scenario, request);
            for (std::size_t k = 0; k < seeds; ++k)
                records[i].push_back(measure(l, runner.run(k + 1)));
        });
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();

        const std::string report = controllerFamiliesReport(o, layouts, records, labelSeconds);
        std::cout << report;
        if (!o.out.empty())
        {
            std::ofstream out(o.out);
            out << "<!-- generated by benchmarks/controller_families_benchmark.cpp; do not edit by hand -->\n\n"
                << bgonav::benchmark::provenanceLine(bgonav::benchmark::commandLine(argc, argv), wall, loadBefore)
                << "\n\n"
                << report;
            if (!out.flush())
                throw std::runtime_error("cannot write " + o.out);
        }
        return 0;
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "controller_families_benchmark: error: %s\n", e.what());
        return 1;
    }
}
