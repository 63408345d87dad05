// BGO-RRT-Connect's step adaptation (setStepShrink()): its parameters and the smallest step.
#include <algorithm>
#include <cmath>

#include "bgonav/ompl_plugins/BGORRTConnect.h"

namespace
{
    /** Stores value in slot if ok; otherwise logs what was expected and keeps the old value (false). */
    bool acceptValue(const std::string &planner, const char *name, double value, bool ok, const char *expected,
                     double &slot)
    {
        if (!ok)
        {
            OMPL_ERROR("%s: refused %s = %g (expected %s); keeping %g", planner.c_str(), name, value, expected, slot);
            return false;
        }
        slot = value;
        return true;
    }
}  // namespace

void bgonav::BGORRTConnect::declareStepAdaptationParams()
{
    auto declare = [this](const std::string &name, bool (BGORRTConnect::*set)(double),
                          double (BGORRTConnect::*get)() const, const std::string &range)
    {
        params_.declareParam<double>(name,
                                     throwingSetter<double>(name, [this, set](double v) { return (this->*set)(v); }),
                                     [this, get] { return (this->*get)(); });
        params_[name].setRangeSuggestion(range);
    };
    declare("step_shrink", &BGORRTConnect::setStepShrink, &BGORRTConnect::getStepShrink, "0.1:.05:1.");
    declare("step_growth", &BGORRTConnect::setStepGrowth, &BGORRTConnect::getStepGrowth, "1.:.05:4.");
    declare("step_floor", &BGORRTConnect::setStepFloor, &BGORRTConnect::getStepFloor, "0.01:.01:1.");
}

bool bgonav::BGORRTConnect::setStepShrink(double shrink)
{
    return acceptValue(getName(), "step_shrink", shrink, shrink > 0. && shrink <= 1.,
                       "a factor in (0, 1], 1 = fixed step", stepShrink_);
}

bool bgonav::BGORRTConnect::setStepGrowth(double growth)
{
    return acceptValue(getName(), "step_growth", growth, growth >= 1. && std::isfinite(growth),
                       "a finite factor >= 1", stepGrowth_);
}

bool bgonav::BGORRTConnect::setStepFloor(double fraction)
{
    return acceptValue(getName(), "step_floor", fraction, fraction > 0. && fraction <= 1.,
                       "a fraction of the space's extent in (0, 1]", stepFloor_);
}

double bgonav::BGORRTConnect::smallestStep() const
{
    // Never below the minimum segment length either: shorter steps would all be refused.
    const double floor = std::max(stepFloor_ * si_->getMaximumExtent(), settings_.constraints().minSegmentLength);
    return std::min(settings_.getRange(), floor);
}
