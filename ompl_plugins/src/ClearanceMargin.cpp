#include "bgonav/ompl_plugins/ClearanceMargin.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/StateValidityChecker.h>

#include "bgonav/ompl_plugins/PositionAccess.h"
#include "bgonav/ompl_plugins/WorldValidity.h"

namespace ob = ompl::base;

double bgonav::resolvedClearanceMargin(const ob::SpaceInformation &si, double requested)
{
    if (!PositionAccess::supports(*si.getStateSpace()))
        return 0.;
    if (requested >= 0.)
        return requested;
    // Only OMPL's discrete validator is known to miss contacts between its samples; any other validator (the
    // world's, or a user's own exact one) is taken at its word.
    if (!dynamic_cast<const ob::DiscreteMotionValidator *>(si.getMotionValidator().get()))
        return 0.;
    return 0.5 * si.getStateSpace()->getLongestValidSegmentLength();
}

bgonav::MarginMotionCheck::MarginMotionCheck(const ob::SpaceInformationPtr &si, double margin)
  : si_(si), margin_(std::max(margin, 0.))
{
    if (margin_ <= 0. || !PositionAccess::supports(*si->getStateSpace()))
    {
        margin_ = 0.;
        return;
    }
    access_ = std::make_unique<PositionAccess>(*si->getStateSpace());
    if (exactWorldValidation(*si))
    {
        mode_ = Mode::World;
        world_ = dynamic_cast<const WorldMotionValidator *>(si->getMotionValidator().get());
        return;
    }
    const auto &checker = si->getStateValidityChecker();
    mode_ = checker && checker->getSpecs().clearanceComputationType != ob::StateValidityCheckerSpecs::NONE
                ? Mode::Clearance
                : Mode::Offsets;
    scratchA_ = si->allocState();
    scratchB_ = si->allocState();
}

bgonav::MarginMotionCheck::~MarginMotionCheck()
{
    if (scratchA_)
        si_->freeState(scratchA_);
    if (scratchB_)
        si_->freeState(scratchB_);
}

bool bgonav::MarginMotionCheck::operator()(const ob::State *a, const ob::State *b) const
{
    switch (mode_)
    {
        case Mode::Plain:
            return si_->checkMotion(a, b);
        case Mode::World:
            // The grown sweep contains the plain one; the end state's bounds are what checkMotion adds to it.
            return si_->satisfiesBounds(b) &&
                   world_->world().isSegmentFree(access_->get(a), access_->get(b), world_->radius() + margin_);
        case Mode::Clearance:
            return si_->checkMotion(a, b) && clearanceAlong(a, b);
        case Mode::Offsets:
            return si_->checkMotion(a, b) && offsetsValid(a, b);
    }
    return false;
}

bool bgonav::MarginMotionCheck::clearanceAlong(const ob::State *a, const ob::State *b) const
{
    const double length = (access_->get(b) - access_->get(a)).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(length / margin_)));
    const auto &checker = *si_->getStateValidityChecker();
    for (int k = 0; k <= steps; ++k)
    {
        si_->getStateSpace()->interpolate(a, b, static_cast<double>(k) / steps, scratchA_);
        if (checker.clearance(scratchA_) < margin_)
            return false;
    }
    return true;
}

bool bgonav::MarginMotionCheck::offsetsValid(const ob::State *a, const ob::State *b) const
{
    const Eigen::Vector3d pa = access_->get(a), pb = access_->get(b);
    const Eigen::Vector3d dir = pb - pa;
    Eigen::Vector3d side(-dir.y(), dir.x(), 0.);
    if (side.norm() < 1e-12)
        side = Eigen::Vector3d::UnitX();  // a vertical (3D) or zero-length motion: any horizontal side
    side.normalize();
    std::vector<Eigen::Vector3d> offsets{side, -side};
    if (access_->dimension() == 3 && dir.norm() > 1e-12)
    {
        const Eigen::Vector3d up = dir.cross(side).normalized();
        offsets.push_back(up);
        offsets.push_back(-up);
    }
    for (const Eigen::Vector3d &offset : offsets)
    {
        si_->copyState(scratchA_, a);
        si_->copyState(scratchB_, b);
        access_->set(scratchA_, pa + margin_ * offset);
        access_->set(scratchB_, pb + margin_ * offset);
        if (!si_->isValid(scratchA_) || !si_->checkMotion(scratchA_, scratchB_))
            return false;
    }
    return true;
}
