#include "bgonav/ompl_plugins/BGORRT.h"

#include <limits>

#include <boost/math/constants/constants.hpp>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/tools/config/SelfConfig.h>

#include "bgonav/ompl_plugins/PathPostProcessing.h"
#include "bgonav/ompl_plugins/TreeNearestNeighbors.h"
#include "bgonav/ompl_plugins/TreeSupport.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    // A continuous goal region can yield unboundedly many samples; a few spread targets are enough for attraction.
    constexpr std::size_t kMaxGoalTargets = 32;
}  // namespace

bgonav::BGORRT::BGORRT(const ob::SpaceInformationPtr &si) : ob::Planner(si, "BGORRT"), settings_("BGORRT")
{
    specs_.approximateSolutions = true;
    specs_.directed = true;
    specs_.recognizedGoal = ob::GOAL_ANY;
    settings_.declare(params_);
}

bgonav::BGORRT::~BGORRT()
{
    freeMemory();
}

void bgonav::BGORRT::setup()
{
    Planner::setup();
    ompl::tools::SelfConfig sc(si_, getName());
    sc.configurePlannerRange(settings_.rangeRef());
    if (!nn_)
        nn_.reset(allocTreeNearestNeighbors<Motion>(this));
    nn_->setDistanceFunction([this](const Motion *a, const Motion *b) { return distanceFunction(a, b); });
    if (PositionAccess::supports(*si_->getStateSpace()))
        position_ = std::make_unique<PositionAccess>(*si_->getStateSpace());
    else
    {
        position_.reset();
        OMPL_WARN("%s: state space '%s' has no position part BGO-RRT knows; running without attraction, "
                  "kinematic constraints and smoothing",
                  getName().c_str(), si_->getStateSpace()->getName().c_str());
    }
    settings_.setOwner(getName());
}

void bgonav::BGORRT::freeMemory()
{
    if (nn_)
    {
        std::vector<Motion *> motions;
        nn_->list(motions);
        for (auto *m : motions)
        {
            if (m->state)
                si_->freeState(m->state);
            delete m;
        }
    }
    for (auto *s : goalTargets_)
        si_->freeState(s);
    goalTargets_.clear();
}

void bgonav::BGORRT::clear()
{
    Planner::clear();
    sampler_.reset();
    freeMemory();
    if (nn_)
        nn_->clear();
    lastGoalMotion_ = nullptr;
    closingCandidates_.clear();
    schedule_.reset();
    failedExtensions_ = 0;
    fallbackReported_ = false;
}

const ob::State *bgonav::BGORRT::nearestGoalTarget(const ob::State *p) const
{
    return nearestState(*si_, p, goalTargets_);
}

bool bgonav::BGORRT::edgeAllowed(const Motion *from, const ob::State *to, bool closing) const
{
    const KinematicConstraints &kc = settings_.constraints();
    if (!position_ || !kc.any())
        return true;
    const Eigen::Vector3d a = position_->get(from->state);
    const Eigen::Vector3d b = position_->get(to);
    if (!kc.segmentAllowed(a, b, closing))
        return false;
    return !from->parent || kc.turnAllowed(position_->get(from->parent->state), a, b);
}

bgonav::BGORRT::Motion *bgonav::BGORRT::tryConnectToGoal(Motion *motion, const ob::State *target)
{
    // The closing edge ends the flight, so it is exempt from the minimum segment length (see header).
    if (!edgeAllowed(motion, target, true) || !si_->checkMotion(motion->state, target))
        return nullptr;
    auto *goalMotion = new Motion(si_);
    si_->copyState(goalMotion->state, target);
    goalMotion->parent = motion;
    nn_->add(goalMotion);
    return pdef_->getGoal()->isSatisfied(goalMotion->state) ? goalMotion : nullptr;
}

bgonav::BGORRT::Motion *bgonav::BGORRT::closingParent(Motion *goalSample, double mu)
{
    nn_->nearestR(goalSample, mu, closingCandidates_);
    for (Motion *candidate : closingCandidates_)
        if (edgeAllowed(candidate, goalSample->state, true))
            return candidate;
    return nullptr;
}

bgonav::BGORRT::Motion *bgonav::BGORRT::approachParent(Motion *approach, const Eigen::Vector3d &goal, double mu)
{
    const KinematicConstraints &kc = settings_.constraints();
    if (!si_->satisfiesBounds(approach->state))
        return nullptr;
    const Eigen::Vector3d point = position_->get(approach->state);
    nn_->nearestR(approach, mu, closingCandidates_);
    for (Motion *candidate : closingCandidates_)
        if (edgeAllowed(candidate, approach->state) && kc.turnAllowed(position_->get(candidate->state), point, goal) &&
            si_->checkMotion(candidate->state, approach->state))
            return candidate;
    return nullptr;
}

void bgonav::BGORRT::sampleApproachPoint(ob::State *goalSample, double mu)
{
    const KinematicConstraints &kc = settings_.constraints();
    const Eigen::Vector3d goal = position_->get(goalSample);
    const double pi = boost::math::constants::pi<double>();
    const double azimuth = rng_.uniformReal(-pi, pi);
    // Uniform over the directions whose elevation the climb limit allows (a band of the sphere).
    const double sinLimit = position_->dimension() < 3 ? 0. : kc.maxClimbAngle > 0. ? std::sin(kc.maxClimbAngle) : 1.;
    const double sinElevation = rng_.uniformReal(-sinLimit, sinLimit);
    const double cosElevation = std::sqrt(1. - sinElevation * sinElevation);
    const Eigen::Vector3d direction(cosElevation * std::cos(azimuth), cosElevation * std::sin(azimuth), sinElevation);
    const double shortest = std::min(std::max(kc.minSegmentLength, 1e-3 * mu), mu);
    position_->set(goalSample, goal - rng_.uniformReal(shortest, mu) * direction);
}

void bgonav::BGORRT::takeGoalTargets(bool force)
{
    if (!dynamic_cast<const ob::GoalSampleableRegion *>(pdef_->getGoal().get()))
        return;
    if (goalTargets_.size() >= kMaxGoalTargets || !pis_.haveMoreGoalStates())
        return;
    if (!force && !goalTargets_.empty() && pis_.getSampledGoalsCount() >= nn_->size() / 2)
        return;
    if (const ob::State *g = pis_.nextGoal())
        goalTargets_.push_back(si_->cloneState(g));
}

ob::PlannerStatus bgonav::BGORRT::solve(const ob::PlannerTerminationCondition &ptc)
{
    checkValidity();
    ob::Goal *goal = pdef_->getGoal().get();
    auto *goalSampleable = dynamic_cast<ob::GoalSampleableRegion *>(goal);

    std::vector<Motion *> newRoots;
    while (const ob::State *st = pis_.nextStart())
    {
        auto *motion = new Motion(si_);
        si_->copyState(motion->state, st);
        nn_->add(motion);
        newRoots.push_back(motion);
    }
    if (nn_->size() == 0)
    {
        OMPL_ERROR("%s: There are no valid initial states!", getName().c_str());
        return ob::PlannerStatus::INVALID_START;
    }
    if (!sampler_)
        sampler_ = si_->allocStateSampler();
    if (!goalSampleable && !fallbackReported_)
    {
        OMPL_WARN("%s: the goal cannot be sampled, so there is no attraction target; "
                  "falling back to plain RRT extension",
                  getName().c_str());
        fallbackReported_ = true;
    }
    schedule_.setDecay(settings_.getAttractionDecay());
    takeGoalTargets(true);
    OMPL_INFORM("%s: Starting planning with %u states already in datastructure", getName().c_str(), nn_->size());

    const double mu = settings_.getRange();
    const double alpha = settings_.effectiveAttraction();
    const double goalBias = settings_.getGoalBias();
    const bool kinematicLimits = position_ && settings_.constraints().any();
    Motion *solution = nullptr;
    Motion *approximation = nullptr;
    double approximationDistance = std::numeric_limits<double>::infinity();

    for (auto *root : newRoots)
    {
        if (goal->isSatisfied(root->state))
        {
            solution = root;
            break;
        }
        const ob::State *target = nearestGoalTarget(root->state);
        if (target && si_->distance(root->state, target) <= mu)
            if ((solution = tryConnectToGoal(root, target)))
                break;
    }

    auto *rmotion = new Motion(si_);
    ob::State *rstate = rmotion->state;
    ob::State *xstate = si_->allocState();
    while (!solution && !ptc)
    {
        takeGoalTargets(false);
        bool goalSample = false;
        if (goalSampleable && !goalTargets_.empty() && rng_.uniform01() < goalBias && goalSampleable->canSample())
        {
            goalSampleable->sampleGoal(rstate);
            goalSample = true;
        }
        else
            sampler_->sampleUniform(rstate);

        Motion *nmotion = nn_->nearest(rmotion);
        bool approachStep = false;
        if (goalSample && kinematicLimits)
        {
            // Under the limits the goal's own samples would keep choosing the node that owns the goal's Voronoi
            // cell, whose heading or height may forbid the closing edge: the tree could sit beside the goal for
            // seconds. So close from any node within one step that may, or else step onto a random point one
            // allowed closing edge before the goal from a node whose heading lets it turn there.
            Motion *parent = si_->distance(nmotion->state, rstate) <= mu ? closingParent(rmotion, mu) : nullptr;
            if (!parent)
            {
                const Eigen::Vector3d goalPosition = position_->get(rstate);
                sampleApproachPoint(rstate, mu);
                goalSample = false;
                parent = approachParent(rmotion, goalPosition, mu);
                approachStep = parent != nullptr;
            }
            nmotion = parent ? parent : nn_->nearest(rmotion);
        }
        const ob::State *target = position_ ? nearestGoalTarget(nmotion->state) : nullptr;
        const double weight = schedule_.weight();
        const double d = si_->distance(nmotion->state, rstate);
        ob::State *dstate = rstate;
        if (d > mu)
        {
            si_->getStateSpace()->interpolate(nmotion->state, rstate, mu / d, xstate);
            dstate = xstate;
        }
        bool ok = true;
        // A goal sample within one step: the re-projected attracted step would overshoot it, so step onto it
        // (plain RRT's goal step), which lets a turn-constrained tree end exactly on the goal. Only for goal
        // samples, so that nodes near the goal keep exploring toward uniform samples.
        const bool closingStep = goalSample && d <= mu;
        if (closingStep || approachStep)
            dstate = rstate;
        else if (target && weight > 0. && alpha > 0.)
        {
            Eigen::Vector3d attracted;
            ok = attractedStep(position_->get(nmotion->state), position_->get(rstate), position_->get(target), mu,
                               weight * alpha, attracted);
            if (ok)
            {
                if (dstate != xstate)
                    si_->copyState(xstate, rstate);
                position_->set(xstate, attracted);
                dstate = xstate;
            }
        }
        ok = ok && !si_->equalStates(nmotion->state, dstate) && si_->satisfiesBounds(dstate) &&
             edgeAllowed(nmotion, dstate, closingStep) && (approachStep || si_->checkMotion(nmotion->state, dstate));
        if (!ok)
        {
            schedule_.onFailure();
            ++failedExtensions_;
            continue;
        }

        auto *motion = new Motion(si_);
        si_->copyState(motion->state, dstate);
        motion->parent = nmotion;
        nn_->add(motion);

        double distance = 0.;
        if (goal->isSatisfied(motion->state, &distance))
        {
            solution = motion;
            break;
        }
        if (distance < approximationDistance)
        {
            approximationDistance = distance;
            approximation = motion;
        }
        if (const ob::State *near = nearestGoalTarget(motion->state))
        {
            const double toTarget = si_->distance(motion->state, near);
            schedule_.onNewNode(toTarget);
            if (toTarget <= mu)
                solution = tryConnectToGoal(motion, near);
        }
    }
    si_->freeState(xstate);
    si_->freeState(rmotion->state);
    delete rmotion;

    bool approximate = false;
    if (!solution && approximation)
    {
        solution = approximation;
        approximate = true;
    }
    if (!solution)
    {
        OMPL_INFORM("%s: Created %u states, no solution", getName().c_str(), nn_->size());
        return ob::PlannerStatus::TIMEOUT;
    }
    lastGoalMotion_ = solution;

    auto path = std::make_shared<og::PathGeometric>(si_);
    appendFromRoot(*path, solution);
    const KinematicConstraints kc = position_ ? settings_.constraints() : KinematicConstraints{};
    postProcessPath(*path, settings_.postProcessingSteps(), kc, ptc);
    pdef_->addSolutionPath(path, approximate, approximate ? approximationDistance : 0., getName());
    OMPL_INFORM("%s: Created %u states", getName().c_str(), nn_->size());
    return {true, approximate};
}

void bgonav::BGORRT::getPlannerData(ob::PlannerData &data) const
{
    Planner::getPlannerData(data);
    std::vector<Motion *> motions;
    if (nn_)
        nn_->list(motions);
    if (lastGoalMotion_)
        data.addGoalVertex(ob::PlannerDataVertex(lastGoalMotion_->state));
    for (auto *m : motions)
    {
        if (!m->parent)
            data.addStartVertex(ob::PlannerDataVertex(m->state));
        else
            data.addEdge(ob::PlannerDataVertex(m->parent->state), ob::PlannerDataVertex(m->state));
    }
}
