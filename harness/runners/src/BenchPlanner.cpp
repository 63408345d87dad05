#include "bgonav/harness/BenchPlanner.h"

#include <ompl/base/ProblemDefinition.h>

#include "bgonav/harness/BenchSetup.h"
#include "bgonav/ompl_plugins/PlannerRegistry.h"

namespace ob = ompl::base;

bgonav::BenchPlanner::BenchPlanner(const ob::SpaceInformationPtr &si, const std::string &registryName,
                                   const ParamMap &defaults, const std::string &defaultsSource,
                                   const ParamMap &params, bool recordProgress)
  : ob::Planner(si, registryName)
  , registryName_(registryName)
  , defaults_(defaults)
  , defaultsSource_(defaultsSource)
  , overrides_(params)
{
    current_ = build();
    specs_ = current_->getSpecs();

    std::vector<std::string> names;
    current_->params().getParamNames(names);
    for (const auto &key : names)
        params_.declareParam<std::string>(
            key,
            [this, key](const std::string &value) {
                overrides_[key] = value;
                current_->params().setParam(key, value);
            },
            [this, key] { return current_->params()[key].getValue(); });
    for (const auto &key : names)
        params_[key].setRangeSuggestion(current_->params()[key].getRangeSuggestion());

    if (recordProgress)
    {
        for (const auto &property : current_->getPlannerProgressProperties())
        {
            const std::string name = property.first;
            addPlannerProgressProperty(name,
                                       [this, name] { return current_->getPlannerProgressProperties().at(name)(); });
        }
        if (getPlannerProgressProperties().empty())
            addPlannerProgressProperty("bench run INTEGER", [this] { return std::to_string(runIndex_); });
    }
}

ob::PlannerPtr bgonav::BenchPlanner::build() const
{
    ob::PlannerPtr planner = allocatePlanner(registryName_, si_);
    planner->setName(registryName_);
    for (const auto &[key, value] : defaults_)
        applyPlannerParam(*planner, registryName_, key, value, false, defaultsSource_, "planner." + key);
    for (const auto &[key, value] : overrides_)
        applyPlannerParam(*planner, registryName_, key, value, true, "", "--param " + registryName_ + "." + key);
    return planner;
}

void bgonav::BenchPlanner::prepareRun(std::uint32_t seed, std::uint64_t runIndex,
                                      const std::function<void()> &afterReseed)
{
    reseedOmpl(seed);
    if (afterReseed)
        afterReseed();
    runIndex_ = runIndex;
    ob::PlannerPtr fresh = build();
    if (pdef_)
        fresh->setProblemDefinition(pdef_);
    fresh->setup();
    current_ = std::move(fresh);
}

ob::PlannerStatus bgonav::BenchPlanner::solve(const ob::PlannerTerminationCondition &ptc)
{
    return current_->solve(ptc);
}

void bgonav::BenchPlanner::clear()
{
    ob::Planner::clear();
    current_->clear();
}

void bgonav::BenchPlanner::setup()
{
    ob::Planner::setup();
    if (!current_->isSetup())
        current_->setup();
}

void bgonav::BenchPlanner::setProblemDefinition(const ob::ProblemDefinitionPtr &pdef)
{
    ob::Planner::setProblemDefinition(pdef);
    current_->setProblemDefinition(pdef);
}

void bgonav::BenchPlanner::getPlannerData(ob::PlannerData &data) const
{
    current_->getPlannerData(data);
}
