#include "bgonav/ompl_plugins/APFRRT.h"

#include <cmath>
#include <limits>

#include <ompl/base/goals/GoalLazySamples.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/config/SelfConfig.h>

#include "bgonav/ompl_plugins/TreeSupport.h"

namespace
{
    double *valuesOf(ompl::base::State *s)
    {
        return s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    }
    const double *valuesOf(const ompl::base::State *s)
    {
        return s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    }

    bool accept(const std::string &planner, const char *param, double value, bool ok)
    {
        if (!ok)
            OMPL_WARN("%s: invalid value %g for %s; keeping the old value", planner.c_str(), value, param);
        return ok;
    }
}  // namespace

bgonav::APFRRT::APFRRT(const ompl::base::SpaceInformationPtr &si) : ompl::base::Planner(si, "APFRRT")
{
    specs_.approximateSolutions = false;
    specs_.directed = true;
    declareParam<double>("range", this, &APFRRT::setRange, &APFRRT::getRange, "0.:1.:10000.");
    declareParam<double>("goal_bias", this, &APFRRT::setGoalBias, &APFRRT::getGoalBias, "0.:.05:1.");
    declareParam<double>("attraction", this, &APFRRT::setAttraction, &APFRRT::getAttraction, "0.:0.01:10.");
    declareParam<double>("repulsion", this, &APFRRT::setRepulsion, &APFRRT::getRepulsion, "0.:0.1:100.");
    declareParam<double>("influence", this, &APFRRT::setInfluence, &APFRRT::getInfluence, "0.:0.5:100.");
}

bgonav::APFRRT::~APFRRT()
{
    freeMemory();
    if (probe_)
        si_->freeState(probe_);
}

void bgonav::APFRRT::setRange(double range)
{
    if (accept(getName(), "range", range, std::isfinite(range) && range >= 0.0))
        range_ = range;
}
void bgonav::APFRRT::setGoalBias(double bias)
{
    if (accept(getName(), "goal_bias", bias, bias >= 0.0 && bias <= 1.0))
        goalBias_ = bias;
}
void bgonav::APFRRT::setAttraction(double alpha)
{
    if (accept(getName(), "attraction", alpha, std::isfinite(alpha) && alpha >= 0.0))
        attraction_ = alpha;
}
void bgonav::APFRRT::setRepulsion(double lambda)
{
    if (accept(getName(), "repulsion", lambda, std::isfinite(lambda) && lambda >= 0.0))
        repulsion_ = lambda;
}
void bgonav::APFRRT::setInfluence(double d0)
{
    if (accept(getName(), "influence", d0, std::isfinite(d0) && d0 >= 0.0))
        influence_ = d0;
}

void bgonav::APFRRT::setup()
{
    Planner::setup();
    if (si_->getStateSpace()->getType() != ompl::base::STATE_SPACE_REAL_VECTOR)
    {
        OMPL_ERROR("%s: needs a RealVectorStateSpace", getName().c_str());
        return;
    }
    ompl::tools::SelfConfig sc(si_, getName());
    sc.configurePlannerRange(range_);
    if (influence_ <= 0.0)
        influence_ = range_;
    if (!nn_)
        nn_.reset(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion *>(this));
    nn_->setDistanceFunction([this](const Motion *a, const Motion *b) { return distanceFunction(a, b); });
    if (!probe_)
        probe_ = si_->allocState();
}

void bgonav::APFRRT::freeMemory()
{
    if (!nn_)
        return;
    std::vector<Motion *> motions;
    nn_->list(motions);
    for (auto *m : motions)
    {
        if (m->state)
            si_->freeState(m->state);
        delete m;
    }
}

void bgonav::APFRRT::clear()
{
    Planner::clear();
    freeMemory();
    if (nn_)
        nn_->clear();
    goalStates_.clear();
    lastGoalMotion_ = nullptr;
    repelledSteps_ = 0;
}

void bgonav::APFRRT::potentialForce(const ompl::base::State *s, const double *target, std::vector<double> &force)
{
    const unsigned int dim = si_->getStateDimension();
    const double *p = valuesOf(s);
    force.assign(dim, 0.0);
    if (target)
        for (unsigned int i = 0; i < dim; ++i)
            force[i] = attraction_ * (target[i] - p[i]);
    if (!repulsionEnabled_ || repulsion_ <= 0.0)
        return;
    const auto &checker = si_->getStateValidityChecker();
    const double d = checker->clearance(s);
    if (!(d > 0.0) || d >= influence_)
        return;
    // Central differences of the clearance; the step is small against the range but far above rounding.
    const double h = std::max(1e-6, 1e-2 * range_);
    const double magnitude = repulsion_ * (1.0 / d - 1.0 / influence_) / (d * d);
    double *q = valuesOf(probe_);
    for (unsigned int i = 0; i < dim; ++i)
        q[i] = p[i];
    for (unsigned int i = 0; i < dim; ++i)
    {
        q[i] = p[i] + h;
        const double up = checker->clearance(probe_);
        q[i] = p[i] - h;
        const double down = checker->clearance(probe_);
        q[i] = p[i];
        force[i] += magnitude * (up - down) / (2.0 * h);
    }
    ++repelledSteps_;
}

bgonav::APFRRT::Motion *bgonav::APFRRT::tryGoalConnection(Motion *m)
{
    for (const ompl::base::State *g : goalStates_)
    {
        if (si_->distance(m->state, g) > range_ || !si_->checkMotion(m->state, g))
            continue;
        auto *last = new Motion;
        last->state = si_->cloneState(g);
        last->parent = m;
        nn_->add(last);
        return last;
    }
    return nullptr;
}

ompl::base::PlannerStatus bgonav::APFRRT::solve(const ompl::base::PlannerTerminationCondition &ptc)
{
    checkValidity();
    if (si_->getStateSpace()->getType() != ompl::base::STATE_SPACE_REAL_VECTOR || !nn_)
    {
        OMPL_ERROR("%s: needs a RealVectorStateSpace", getName().c_str());
        return ompl::base::PlannerStatus::ABORT;
    }
    ompl::base::Goal *goal = pdef_->getGoal().get();
    auto *goalSampleable = dynamic_cast<ompl::base::GoalSampleableRegion *>(goal);

    while (const ompl::base::State *st = pis_.nextStart())
    {
        auto *m = new Motion;
        m->state = si_->cloneState(st);
        nn_->add(m);
    }
    if (nn_->size() == 0)
    {
        OMPL_ERROR("%s: there is no valid start state", getName().c_str());
        return ompl::base::PlannerStatus::INVALID_START;
    }
    while (const ompl::base::State *g = pis_.nextGoal())
        goalStates_.push_back(g);
    const bool lazyGoal = dynamic_cast<ompl::base::GoalLazySamples *>(goal) != nullptr;
    if (goalSampleable && goalStates_.empty() && !lazyGoal)
    {
        OMPL_ERROR("%s: the goal yields no valid goal state", getName().c_str());
        return ompl::base::PlannerStatus::INVALID_GOAL;
    }
    const double *target = goalStates_.empty() ? nullptr : valuesOf(goalStates_.front());
    if (!target)
        OMPL_WARN("%s: no goal state to attract to; attraction is off", getName().c_str());
    const auto &bounds = si_->getStateSpace()->as<ompl::base::RealVectorStateSpace>()->getBounds();

    std::vector<Motion *> roots;  // on a repeated solve(), the whole tree
    nn_->list(roots);
    const auto &checker = si_->getStateValidityChecker();
    repulsionEnabled_ = checker->getSpecs().clearanceComputationType !=
                            ompl::base::StateValidityCheckerSpecs::NONE ||
                        checker->clearance(roots.front()->state) > 0.0;
    if (!repulsionEnabled_)
        OMPL_WARN("%s: the validity checker computes no clearance; repulsion is off", getName().c_str());

    Motion *solution = nullptr;
    for (std::size_t i = 0; i < roots.size() && !solution; ++i)
        solution = goal->isSatisfied(roots[i]->state) ? roots[i] : tryGoalConnection(roots[i]);

    const unsigned int dim = si_->getStateDimension();
    ompl::base::State *rstate = si_->allocState();
    ompl::base::State *xstate = si_->allocState();
    Motion probe;
    probe.state = rstate;
    std::vector<double> force;
    while (!solution && !ptc)
    {
        if (goalSampleable && goalSampleable->canSample() && rng_.uniform01() < goalBias_)
            goalSampleable->sampleGoal(rstate);
        else
        {
            // Uniform in the bounds from rng_, so that setLocalSeed() fixes the whole run.
            double *r = valuesOf(rstate);
            for (unsigned int i = 0; i < dim; ++i)
                r[i] = rng_.uniformReal(bounds.low[i], bounds.high[i]);
        }
        Motion *near = nn_->nearest(&probe);
        const double *p = valuesOf(near->state);
        const double *r = valuesOf(rstate);

        potentialForce(near->state, target, force);
        const double toSample = si_->distance(near->state, rstate);
        double norm = 0.0;
        for (unsigned int i = 0; i < dim; ++i)
        {
            force[i] += toSample > 0.0 ? (r[i] - p[i]) / toSample : 0.0;
            norm += force[i] * force[i];
        }
        norm = std::sqrt(norm);
        if (!(norm > 1e-12))
            continue;
        double *x = valuesOf(xstate);
        for (unsigned int i = 0; i < dim; ++i)
            x[i] = p[i] + range_ * force[i] / norm;
        if (!si_->satisfiesBounds(xstate) || !si_->isValid(xstate) || !si_->checkMotion(near->state, xstate))
            continue;
        auto *m = new Motion;
        m->state = si_->cloneState(xstate);
        m->parent = near;
        nn_->add(m);
        if (goal->isSatisfied(m->state))
            solution = m;
        else
            solution = tryGoalConnection(m);
    }
    si_->freeState(rstate);
    si_->freeState(xstate);

    OMPL_INFORM("%s: %u states in the tree", getName().c_str(), nn_->size());
    if (!solution)
        return ompl::base::PlannerStatus::TIMEOUT;
    lastGoalMotion_ = solution;
    auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
    appendFromRoot(*path, solution);
    pdef_->addSolutionPath(path, false, 0.0, getName());
    return ompl::base::PlannerStatus::EXACT_SOLUTION;
}

void bgonav::APFRRT::getPlannerData(ompl::base::PlannerData &data) const
{
    Planner::getPlannerData(data);
    data.properties["repelled steps INTEGER"] = std::to_string(repelledSteps_);
    if (!nn_)
        return;
    std::vector<Motion *> motions;
    nn_->list(motions);
    if (lastGoalMotion_)
        data.addGoalVertex(ompl::base::PlannerDataVertex(lastGoalMotion_->state));
    for (const Motion *m : motions)
    {
        if (!m->parent)
            data.addStartVertex(ompl::base::PlannerDataVertex(m->state));
        else
            data.addEdge(ompl::base::PlannerDataVertex(m->parent->state), ompl::base::PlannerDataVertex(m->state));
    }
}
