#include "bgonav/ompl_plugins/BGOSettings.h"

#include <cmath>

#include <ompl/util/Console.h>

namespace
{
    constexpr double kPi = 3.14159265358979323846;
}  // namespace

bool bgonav::BGOSettings::refuse(const char *name, double value, const char *expected) const
{
    OMPL_ERROR("%s: refused %s = %g (expected %s); keeping the old value", owner_.c_str(), name, value, expected);
    return false;
}

bool bgonav::BGOSettings::setRange(double range)
{
    if (!std::isfinite(range) || range < 0.)
        return refuse("range", range, "a finite value >= 0, 0 = auto");
    range_ = range;
    return true;
}

bool bgonav::BGOSettings::setAttraction(double alpha)
{
    if (!std::isfinite(alpha) || alpha < 0.)
        return refuse("attraction", alpha, "a finite value >= 0, 0 = same as range");
    attraction_ = alpha;
    return true;
}

bool bgonav::BGOSettings::setGoalBias(double bias)
{
    if (!(bias >= 0. && bias <= 1.))
        return refuse("goal_bias", bias, "a probability in [0, 1]");
    goalBias_ = bias;
    return true;
}

bool bgonav::BGOSettings::setAttractionDecay(double decay)
{
    if (!(decay > 0. && decay <= 1.))
        return refuse("attraction_decay", decay, "a factor in (0, 1], 1 = never decay");
    attractionDecay_ = decay;
    return true;
}

bool bgonav::BGOSettings::setClearanceMargin(double margin)
{
    if (!(margin == kAutoClearanceMargin || (std::isfinite(margin) && margin >= 0.)))
        return refuse("clearance_margin", margin, "a finite distance >= 0, or -1 = auto");
    clearanceMargin_ = margin;
    return true;
}

bool bgonav::BGOSettings::setMaxTurnAngle(double degrees)
{
    if (!(degrees >= 0. && degrees <= 180.))
        return refuse("max_turn_angle", degrees, "degrees in [0, 180], 0 = off");
    maxTurnDeg_ = degrees;
    constraints_.maxTurnAngle = degrees * kPi / 180.;
    return true;
}

bool bgonav::BGOSettings::setMinSegmentLength(double length)
{
    if (!std::isfinite(length) || length < 0.)
        return refuse("min_segment_length", length, "a finite length >= 0, 0 = off");
    constraints_.minSegmentLength = length;
    return true;
}

bool bgonav::BGOSettings::setMaxClimbAngle(double degrees)
{
    if (!(degrees >= 0. && degrees < 90.))
        return refuse("max_climb_angle", degrees, "degrees in [0, 90), 0 = off");
    maxClimbDeg_ = degrees;
    constraints_.maxClimbAngle = degrees * kPi / 180.;
    return true;
}

void bgonav::BGOSettings::declare(ompl::base::ParamSet &params)
{
    auto dbl = [&](const std::string &name, bool (BGOSettings::*set)(double), double (BGOSettings::*get)() const,
                   const std::string &range)
    {
        params.declareParam<double>(name, throwingSetter<double>(name, [this, set](double v) { return (this->*set)(v); }),
                                    [this, get] { return (this->*get)(); });
        params[name].setRangeSuggestion(range);
    };
    dbl("range", &BGOSettings::setRange, &BGOSettings::getRange, "0.:1.:10000.");
    dbl("attraction", &BGOSettings::setAttraction, &BGOSettings::getAttraction, "0.:1.:10000.");
    dbl("goal_bias", &BGOSettings::setGoalBias, &BGOSettings::getGoalBias, "0.:.05:1.");
    dbl("attraction_decay", &BGOSettings::setAttractionDecay, &BGOSettings::getAttractionDecay, "0.05:.05:1.");
    dbl("max_turn_angle", &BGOSettings::setMaxTurnAngle, &BGOSettings::getMaxTurnAngle, "0.:1.:180.");
    dbl("min_segment_length", &BGOSettings::setMinSegmentLength, &BGOSettings::getMinSegmentLength,
        "0.:.1:100.");
    dbl("clearance_margin", &BGOSettings::setClearanceMargin, &BGOSettings::getClearanceMargin, "-1.:.01:10.");
    dbl("max_climb_angle", &BGOSettings::setMaxClimbAngle, &BGOSettings::getMaxClimbAngle, "0.:1.:89.");
    params.declareParam<bool>("prune", [this](bool v) { setPrune(v); }, [this] { return getPrune(); });
    params["prune"].setRangeSuggestion("0,1");
    params.declareParam<bool>("tighten", [this](bool v) { setTighten(v); }, [this] { return getTighten(); });
    params["tighten"].setRangeSuggestion("0,1");
    params.declareParam<bool>("smooth", [this](bool v) { setSmooth(v); }, [this] { return getSmooth(); });
    params["smooth"].setRangeSuggestion("0,1");
}
