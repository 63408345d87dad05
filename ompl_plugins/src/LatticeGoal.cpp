#include "bgonav/ompl_plugins/LatticeGoal.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ompl/base/goals/GoalLazySamples.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

bool bgonav::LatticeGoal::collect(ompl::base::PlannerInputStates &pis, const ompl::base::ProblemDefinitionPtr &pdef,
                                  unsigned int dimension, const ompl::base::PlannerTerminationCondition &ptc)
{
    states_.clear();
    positions_.clear();
    boundPositions_.clear();
    goal_ = pdef->getGoal().get();
    dimension_ = dimension;
    region_ = dynamic_cast<const ompl::base::GoalRegion *>(goal_);
    threshold_ = region_ ? region_->getThreshold() : 0.0;
    const auto *lazy = dynamic_cast<const ompl::base::GoalLazySamples *>(goal_);
    // Later lazy samples may be closer than the current ones, so only plain state goals give a bound.
    ballUnion_ = !lazy && (dynamic_cast<const ompl::base::GoalState *>(goal_) != nullptr ||
                           dynamic_cast<const ompl::base::GoalStates *>(goal_) != nullptr);
    // The bound uses every goal state, valid or not: an invalid one still spans part of the region.
    auto position = [dimension](const ompl::base::State *s)
    {
        const auto *v = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        return std::vector<double>(v, v + dimension);
    };
    if (ballUnion_)
    {
        if (const auto *single = dynamic_cast<const ompl::base::GoalState *>(goal_))
            boundPositions_.push_back(position(single->getState()));
        else if (const auto *many = dynamic_cast<const ompl::base::GoalStates *>(goal_))
            for (std::size_t i = 0; i < many->getStateCount(); ++i)
                boundPositions_.push_back(position(many->getState(i)));
    }
    const auto *sampleable = dynamic_cast<const ompl::base::GoalSampleableRegion *>(goal_);
    if (!sampleable)
        return true;

    auto add = [this, &position](const ompl::base::State *s)
    {
        states_.push_back(s);
        positions_.push_back(position(s));
    };
    while (const ompl::base::State *s = pis.nextGoal())
        add(s);
    if (states_.empty() && lazy)
        if (const ompl::base::State *s = pis.nextGoal(ptc))
            add(s);
    return !states_.empty() || (lazy && ptc);
}

namespace
{
    double euclidean(const double *p, const std::vector<double> &q)
    {
        double sum = 0.0;
        for (std::size_t k = 0; k < q.size(); ++k)
        {
            const double d = p[k] - q[k];
            sum += d * d;
        }
        return std::sqrt(sum);
    }
}  // namespace

double bgonav::LatticeGoal::distanceTo(const double *p, std::size_t i) const
{
    return euclidean(p, positions_[i]);
}

double bgonav::LatticeGoal::lowerBound(const double *p, const ompl::base::State *s) const
{
    if (ballUnion_)
    {
        double best = std::numeric_limits<double>::infinity();
        for (const auto &q : boundPositions_)
            best = std::min(best, euclidean(p, q));
        return std::max(0.0, best - threshold_);
    }
    if (region_ && !dynamic_cast<const ompl::base::GoalLazySamples *>(goal_))
        return std::max(0.0, region_->distanceGoal(s) - threshold_);
    return 0.0;
}
