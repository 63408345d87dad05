// Soak test: many plan and sim runs over generated scenarios in one process, resident memory sampled throughout.
// A leak or an unbounded cache shows as growth after the first thousand runs (the allocator and OMPL's one-time
// set-up are warm by then); a crash ends the program. Prints the resident set at every sample and the growth
// between the sample at run 1000 (or the first, for fewer runs) and the last.
// Usage: soak_benchmark [sim runs (default 1000)] [plan runs (default 10000)] [first seed (default 1)]
// The full size is `soak_benchmark 10000 100000`.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <ompl/util/Console.h>

#include "bgonav/harness/PlanRunner.h"
#include "bgonav/harness/SimRunner.h"
#include "bgonav/world/Errors.h"
#include "bgonav/world/Scenario.h"

namespace
{
    /** Resident set in MB, from /proc/self/statm (second field, in pages). */
    double residentMb()
    {
        std::ifstream statm("/proc/self/statm");
        long size = 0, resident = 0;
        statm >> size >> resident;
        return double(resident) * double(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
    }

    /** A 40 m x 40 m scenario of 3-12 random boxes kept off the start (2, 2) and the goal (37, 37), with up to
        two movers for the simulation: different for every seed, the same for the same seed. */
    std::string generateScenario(std::uint32_t seed, bool movers)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> position(4.0, 34.0), extent(0.5, 4.0);
        std::string text = "bounds: [0, 0, 40, 40]\nuav: {radius: 0.4, max_speed: 2.0}\ninflation: 0.2\n"
                           "start: [2, 2]\ngoal: [37, 37]\nsim: {time_limit: 120}\nboxes:\n";
        const int boxes = 3 + int(rng() % 10);
        for (int i = 0; i < boxes; ++i)
        {
            const double x = position(rng), y = position(rng);
            text += "  - [" + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(x + extent(rng)) +
                    ", " + std::to_string(y + extent(rng)) + "]\n";
        }
        if (movers)
        {
            text += "dynamic_obstacles:\n";
            const int count = 1 + int(rng() % 2);
            for (int i = 0; i < count; ++i)
            {
                const double x = position(rng);
                text += "  - {size: [1, 1], from: [" + std::to_string(x) + ", 20], to: [" + std::to_string(x) +
                        ", 30], speed: 0.8}\n";
            }
        }
        return text;
    }

    struct Soak
    {
        std::string name;
        long runs{0};
        long failures{0};     // runs that found no path or did not reach the goal (results, not errors)
        long inputErrors{0};  // generated scenarios refused (a box on the start, say)
        std::vector<std::pair<long, double>> samples;

        void sample(long run)
        {
            samples.emplace_back(run, residentMb());
            std::printf("%s run %ld: resident %.1f MB\n", name.c_str(), run, samples.back().second);
            std::fflush(stdout);
        }

        void report() const
        {
            if (samples.empty())
                return;
            // The growth is measured from the sample at run 1000 (allocator and one-time set-up warm), or from the
            // first sample when there are fewer runs.
            std::size_t base = 0;
            while (base + 1 < samples.size() && samples[base].first < 1000 && samples.back().first >= 1000)
                ++base;
            const auto &first = samples[base], &last = samples.back();
            std::printf("%s: %ld runs, %ld without success, %ld generated scenarios refused; resident %.1f MB at run "
                        "%ld, %.1f MB at run %ld: growth %+.1f MB; peak of samples %.1f MB\n",
                        name.c_str(), runs, failures, inputErrors, first.second, first.first, last.second, last.first,
                        last.second - first.second, peak());
        }

        double peak() const
        {
            double p = 0.0;
            for (const auto &s : samples)
                p = std::max(p, s.second);
            return p;
        }
    };

    std::string writeScenario(const std::string &text)
    {
        static const std::string file = "/tmp/bgonav_soak_" + std::to_string(::getpid()) + ".yaml";
        std::ofstream(file) << text;
        return file;
    }

    void soakPlans(Soak &soak, long runs, std::uint32_t seed)
    {
        const long every = std::max(1L, runs / 20);
        for (long i = 0; i < runs; ++i)
        {
            try
            {
                const bgonav::Scenario scenario =
                    bgonav::loadScenario(writeScenario(generateScenario(seed + std::uint32_t(i), false)));
                const bgonav::PlanRunner runner(scenario);
                bgonav::PlanRequest request;
                request.planner = i % 2 == 0 ? "bgo-rrt-connect" : "rrt-connect";
                request.timeLimit = 0.5;
                soak.failures += runner.run(request, seed + std::uint32_t(i)).solved ? 0 : 1;
            }
            catch (const bgonav::InputError &)
            {
                ++soak.inputErrors;
            }
            ++soak.runs;
            if ((i + 1) % every == 0 || i == 0 || i + 1 == 1000)
                soak.sample(i + 1);
        }
    }

    void soakSims(Soak &soak, long runs, std::uint32_t seed)
    {
        const long every = std::max(1L, runs / 20);
        for (long i = 0; i < runs; ++i)
        {
            try
            {
                bgonav::harness::SimRequest request;
                request.global = "bgo-rrt-connect";
                request.globalTimeLimit = 0.5;
                request.local = i % 2 == 0 ? "ea-dwa" : "dwa";
                bgonav::harness::SimRunner runner(
                    bgonav::harness::loadSimScenario(writeScenario(generateScenario(seed + std::uint32_t(i), true))),
                    request);
                soak.failures += runner.run(seed + std::uint64_t(i)).success ? 0 : 1;
            }
            catch (const bgonav::InputError &)
            {
                ++soak.inputErrors;
            }
            ++soak.runs;
            if ((i + 1) % every == 0 || i == 0 || i + 1 == 1000)
                soak.sample(i + 1);
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    const long simRuns = argc > 1 ? std::atol(argv[1]) : 1000;
    const long planRuns = argc > 2 ? std::atol(argv[2]) : 10000;
    const auto seed = std::uint32_t(argc > 3 ? std::atol(argv[3]) : 1);
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    Soak sims, plans;
    sims.name = "sim";
    plans.name = "plan";
    soakSims(sims, simRuns, seed);
    soakPlans(plans, planRuns, seed);
    sims.report();
    plans.report();
    std::remove(("/tmp/bgonav_soak_" + std::to_string(::getpid()) + ".yaml").c_str());
    return 0;
}
