#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include <ompl/base/Planner.h>

#include "bgonav/harness/PlanRunner.h"

namespace bgonav
{
    /** \brief A registry planner that is built afresh for every benchmark run, so that a run depends only on its
        seed.

        ompl::tools::Benchmark keeps one planner object for all runs of a configuration and only clear()s it in
        between. Planners own RNGs created in their constructor (RRT, RRTConnect, RRTstar, PRM keep an `rng_`
        member) and OMPL 1.5.2 offers no way to reseed them, so run r would depend on runs 0..r-1. prepareRun(seed)
        instead reseeds OMPL's seed generator and builds a new planner (constructor, parameters, setProblemDefinition,
        setup), exactly in the order PlanRunner::run does. Benchmark's pre-run event calls it; solve() then only
        forwards, so the recorded time is the planner's own solve() and nothing of the rebuild.

        The parameters are those of the registry planner: each is declared here too (as a string) and forwards to
        the current planner, so Benchmark records them as the configuration's common properties.

        Progress properties: with recordProgress false (the default of `bgonav bench`) none are exposed, so
        Benchmark starts no collector thread for any planner. With true, the planner's own properties are exposed,
        and a planner that has none gets the constant property "bench run INTEGER", so that every planner pays the
        same collector-thread overhead (a fixed cost per run, whatever the number of properties; its size is in
        docs/benchmarking.md). */
    class BenchPlanner : public ompl::base::Planner
    {
    public:
        /** \brief registryName: a name from plannerNames(), also this planner's getName(). defaults are applied
            where the planner declares the key (from defaultsSource, e.g. the scenario file), then params, each of
            which must exist. Throws InputError for an unknown planner, parameter or refused value. */
        BenchPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &registryName,
                     const ParamMap &defaults, const std::string &defaultsSource, const ParamMap &params,
                     bool recordProgress);

        /** \brief Reseeds OMPL with seed (>= 1), calls afterReseed (where the caller creates its own per-run RNG
            owners, e.g. SimpleSetup's path simplifier, which OMPL 1.5.2 creates in setStartAndGoalStates, i.e. before
            the planner), then replaces the planner by a fresh, set-up one. runIndex is only reported by the
            placeholder progress property. */
        void prepareRun(std::uint32_t seed, std::uint64_t runIndex, const std::function<void()> &afterReseed = {});

        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void setup() override;
        void setProblemDefinition(const ompl::base::ProblemDefinitionPtr &pdef) override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** \brief The planner of the current run. */
        const ompl::base::PlannerPtr &current() const { return current_; }
        const std::string &registryName() const { return registryName_; }

    private:
        ompl::base::PlannerPtr build() const;

        std::string registryName_;
        ParamMap defaults_;
        std::string defaultsSource_;
        ParamMap overrides_;
        ompl::base::PlannerPtr current_;
        std::uint64_t runIndex_{0};
    };
}  // namespace bgonav
