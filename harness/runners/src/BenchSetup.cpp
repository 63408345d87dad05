#include "bgonav/harness/BenchSetup.h"

#include <cmath>
#include <stdexcept>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "bgonav/ompl_plugins/WorldValidity.h"
#include "bgonav/world/Errors.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    bool readsAsNumber(const std::string &text)
    {
        if (text.empty())
            return false;
        try
        {
            std::size_t used = 0;
            std::stod(text, &used);
            return used == text.size();
        }
        catch (const std::exception &)
        {
            return false;
        }
    }

    /** Keeps the first warning or error OMPL logs while installed: a refused parameter explains itself that way. */
    class FirstOmplMessage : public ompl::msg::OutputHandler
    {
    public:
        FirstOmplMessage() : previous_(ompl::msg::getOutputHandler())
        {
            ompl::msg::useOutputHandler(this);
        }
        ~FirstOmplMessage() override
        {
            ompl::msg::useOutputHandler(previous_);
        }
        FirstOmplMessage(const FirstOmplMessage &) = delete;
        FirstOmplMessage &operator=(const FirstOmplMessage &) = delete;

        void log(const std::string &text, ompl::msg::LogLevel level, const char *, int) override
        {
            if (level >= ompl::msg::LOG_WARN && text_.empty())
                text_ = text;
        }
        const std::string &text() const { return text_; }

    private:
        ompl::msg::OutputHandler *previous_;
        std::string text_;
    };
}  // namespace

std::shared_ptr<og::SimpleSetup> bgonav::buildScenarioSetup(const Scenario &scenario,
                                                           std::shared_ptr<const World> world, double radius,
                                                           const Eigen::Vector3d &start, const Eigen::Vector3d &goal)
{
    const int dimension = scenario.dimension;
    auto space = std::make_shared<ob::RealVectorStateSpace>(dimension);
    ob::RealVectorBounds bounds(dimension);
    for (int i = 0; i < dimension; ++i)
    {
        bounds.setLow(i, scenario.bounds.min[i]);
        bounds.setHigh(i, scenario.bounds.max[i]);
    }
    space->setBounds(bounds);

    auto setup = std::make_shared<og::SimpleSetup>(space);
    useWorld(setup->getSpaceInformation(), std::move(world), radius);

    ob::ScopedState<> startState(space), goalState(space);
    for (int i = 0; i < dimension; ++i)
    {
        startState[i] = start[i];
        goalState[i] = goal[i];
    }
    setup->setStartAndGoalStates(startState, goalState);
    return setup;
}

std::shared_ptr<og::SimpleSetup> bgonav::makeScenarioSetup(const Scenario &scenario, std::shared_ptr<const World> world,
                                                          double radius, const Eigen::Vector3d &start,
                                                          const Eigen::Vector3d &goal)
{
    auto setup = buildScenarioSetup(scenario, std::move(world), radius, start, goal);
    const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
    const ob::ProblemDefinitionPtr &problem = setup->getProblemDefinition();
    const char *why = "not valid (out of bounds or within the planning radius of an obstacle)";
    if (!si->isValid(problem->getStartState(0)))
        throw InputError(scenario.file, "start", why);
    if (!si->isValid(problem->getGoal()->as<ob::GoalState>()->getState()))
        throw InputError(scenario.file, "goal", why);
    return setup;
}

void bgonav::applyPlannerParam(ob::Planner &planner, const std::string &plannerName, const std::string &key,
                               const std::string &value, bool mustExist, const std::string &file,
                               const std::string &field)
{
    auto &params = planner.params();
    if (!params.hasParam(key))
    {
        if (!mustExist)
            return;
        std::vector<std::string> names;
        params.getParamNames(names);
        throw InputError(file, field,
                         "planner '" + plannerName + "' has no parameter '" + key + "'" + didYouMean(key, names) +
                             "; its parameters are: " + joinNames(names));
    }
    if (readsAsNumber(params[key].getValue()) && !readsAsNumber(value))
        throw InputError(file, field, "expected a number, got '" + value + "'");
    bool accepted = false;
    std::string why;
    {
        FirstOmplMessage log;
        try
        {
            accepted = params.setParam(key, value);
        }
        catch (const std::exception &e)
        {
            why = e.what();
        }
        if (why.empty())
            why = log.text();
    }
    if (!accepted)
        throw InputError(file, field, "planner '" + plannerName + "' refused the value '" + value + "'" +
                                          (why.empty() ? std::string() : ": " + why));
}

void bgonav::requireTimeLimit(double seconds, const std::string &field)
{
    if (!(seconds > 0.0) || !(seconds <= kMaxTimeLimit))
        throw InputError("", field, "must be a positive number of seconds (finite), at most 1e7 s");
}

void bgonav::requireSeedRange(long long seed, long long runs, const std::string &field)
{
    constexpr long long kMaxSeed = 0xffffffffLL;
    if (runs < 1 || seed < 1 || seed > kMaxSeed || runs - 1 > kMaxSeed - seed)
        throw InputError("", field, "must be between 1 and 4294967295 for every run (seed + runs - 1 <= 4294967295)");
}

void bgonav::reseedOmpl(std::uint32_t seed)
{
    if (seed == 0)
        throw std::invalid_argument("reseedOmpl: OMPL cannot use seed 0");
    const auto level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(seed);
    ompl::msg::setLogLevel(level);
}
