#include "bgonav/ompl_plugins/WorldValidity.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

namespace ob = ompl::base;

namespace
{
    /** \brief Relative precision (fraction of the motion) of the last valid time from bisection. */
    constexpr double kLastValidTolerance = 1e-4;

    int positionDimension(const ob::StateSpace &space)
    {
        switch (space.getType())
        {
            case ob::STATE_SPACE_REAL_VECTOR:
                if (space.getDimension() == 2 || space.getDimension() == 3)
                    return int(space.getDimension());
                break;
            case ob::STATE_SPACE_SE2:
                return 2;
            case ob::STATE_SPACE_SE3:
                return 3;
            default:
                break;
        }
        throw std::invalid_argument("bgonav: state space '" + space.getName() +
                                    "' is not RealVector(2|3), SE2 or SE3");
    }

    void checkArguments(const ob::SpaceInformationPtr &si, const std::shared_ptr<const bgonav::World> &world,
                        double radius, const char *who)
    {
        if (!si)
            throw std::invalid_argument(std::string(who) + ": null SpaceInformation");
        if (!world)
            throw std::invalid_argument(std::string(who) + ": null World");
        if (!(radius >= 0.0) || !std::isfinite(radius))
            throw std::invalid_argument(std::string(who) + ": radius must be finite and >= 0");
        const int dim = positionDimension(*si->getStateSpace());
        if (dim != world->dimension())
            throw std::invalid_argument(std::string(who) + ": a " + std::to_string(dim) +
                                        "D state space cannot use a " + std::to_string(world->dimension()) +
                                        "D world");
    }
}  // namespace

Eigen::Vector3d bgonav::statePosition(const ob::StateSpace &space, const ob::State *state)
{
    switch (space.getType())
    {
        case ob::STATE_SPACE_REAL_VECTOR:
        {
            const double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
            if (space.getDimension() == 2)
                return {v[0], v[1], 0.0};
            if (space.getDimension() == 3)
                return {v[0], v[1], v[2]};
            break;
        }
        case ob::STATE_SPACE_SE2:
        {
            const auto *s = state->as<ob::SE2StateSpace::StateType>();
            return {s->getX(), s->getY(), 0.0};
        }
        case ob::STATE_SPACE_SE3:
        {
            const auto *s = state->as<ob::SE3StateSpace::StateType>();
            return {s->getX(), s->getY(), s->getZ()};
        }
        default:
            break;
    }
    throw std::invalid_argument("bgonav::statePosition: state space '" + space.getName() +
                                "' is not RealVector(2|3), SE2 or SE3");
}

bgonav::WorldValidityChecker::WorldValidityChecker(const ob::SpaceInformationPtr &si,
                                                   std::shared_ptr<const World> world, double radius)
  : ob::StateValidityChecker(si), world_(std::move(world)), radius_(radius)
{
    checkArguments(si, world_, radius_, "bgonav::WorldValidityChecker");
    specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
}

bool bgonav::WorldValidityChecker::isValid(const ob::State *state) const
{
    return si_->satisfiesBounds(state) && world_->isFree(statePosition(*si_->getStateSpace(), state), radius_);
}

double bgonav::WorldValidityChecker::clearance(const ob::State *state) const
{
    return world_->distance(statePosition(*si_->getStateSpace(), state)) - radius_;
}

bgonav::WorldMotionValidator::WorldMotionValidator(const ob::SpaceInformationPtr &si,
                                                   std::shared_ptr<const World> world, double radius)
  : ob::MotionValidator(si), world_(std::move(world)), radius_(radius)
{
    checkArguments(si, world_, radius_, "bgonav::WorldMotionValidator");
}

namespace
{
    /** The validity checker of si when it is a WorldValidityChecker on `world` at `radius`, else null. */
    const bgonav::WorldValidityChecker *checkerOnWorld(const ob::SpaceInformation &si, const bgonav::World &world,
                                                       double radius)
    {
        const auto *checker = dynamic_cast<const bgonav::WorldValidityChecker *>(si.getStateValidityChecker().get());
        return checker && &checker->world() == &world && checker->radius() == radius ? checker : nullptr;
    }
}  // namespace

bool bgonav::WorldMotionValidator::endStateValid(const ob::State *s2) const
{
    return checkerOnWorld(*si_, *world_, radius_) ? si_->satisfiesBounds(s2) : si_->isValid(s2);
}

bool bgonav::exactWorldValidation(const ob::SpaceInformation &si)
{
    const auto *validator = dynamic_cast<const WorldMotionValidator *>(si.getMotionValidator().get());
    return validator && checkerOnWorld(si, validator->world(), validator->radius());
}

bool bgonav::WorldMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
{
    // As OMPL's validators: s1 is assumed valid, s2 is checked with the installed validity checker.
    const ob::StateSpace &space = *si_->getStateSpace();
    const bool ok = endStateValid(s2) &&
                    world_->isSegmentFree(statePosition(space, s1), statePosition(space, s2), radius_);
    if (ok)
        ++valid_;
    else
        ++invalid_;
    return ok;
}

bool bgonav::WorldMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                               std::pair<ob::State *, double> &lastValid) const
{
    const ob::StateSpace &space = *si_->getStateSpace();
    const Eigen::Vector3d from = statePosition(space, s1), to = statePosition(space, s2);
    if (endStateValid(s2) && world_->isSegmentFree(from, to, radius_))
    {
        ++valid_;
        return true;
    }
    ++invalid_;

    // The position of every space here interpolates linearly, so the motion up to time t is the segment
    // from -> from + t (to - from). "Free up to t" is monotone in t (a prefix of a free segment is
    // free; the bounds are convex), so bisection finds the last valid time.
    ob::State *probe = si_->allocState();
    const auto prefixValid = [&](double t) {
        space.interpolate(s1, s2, t, probe);
        return si_->satisfiesBounds(probe) && world_->isSegmentFree(from, statePosition(space, probe), radius_);
    };
    double lo = 0.0, hi = 1.0;
    if (!prefixValid(0.0))
        hi = 0.0;  // s1 itself collides: nothing of the motion is valid
    while (hi - lo > kLastValidTolerance)
    {
        const double mid = 0.5 * (lo + hi);
        if (prefixValid(mid))
            lo = mid;
        else
            hi = mid;
    }
    si_->freeState(probe);
    lastValid.second = lo;
    if (lastValid.first != nullptr)
        space.interpolate(s1, s2, lo, lastValid.first);
    return false;
}

void bgonav::useWorld(const ob::SpaceInformationPtr &si, std::shared_ptr<const World> world, double radius)
{
    si->setStateValidityChecker(std::make_shared<WorldValidityChecker>(si, world, radius));
    si->setMotionValidator(std::make_shared<WorldMotionValidator>(si, std::move(world), radius));
}
