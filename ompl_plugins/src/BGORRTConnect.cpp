#include "bgonav/ompl_plugins/BGORRTConnect.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/tools/config/SelfConfig.h>

#include "BGORRTConnectRoadmap.h"
#include "bgonav/ompl_plugins/ExploredGraph.h"
#include "bgonav/ompl_plugins/PathPostProcessing.h"
#include "bgonav/ompl_plugins/TreeNearestNeighbors.h"
#include "bgonav/ompl_plugins/TreeSupport.h"
#include "bgonav/ompl_plugins/WorldValidity.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

bgonav::BGORRTConnect::BGORRTConnect(const ob::SpaceInformationPtr &si)
  : ob::Planner(si, "BGORRTConnect"), settings_("BGORRTConnect")
{
    specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
    specs_.directed = true;
    specs_.approximateSolutions = false;
    settings_.declare(params_);
    params_.declareParam<std::string>(
        "attraction_target",
        throwingSetter<std::string>("attraction_target",
                                    [this](const std::string &mode) { return trySetAttractionTarget(mode); }),
        [this] { return getAttractionTarget(); });
    params_["attraction_target"].setRangeSuggestion("root,nearest");
    params_.declareParam<unsigned int>(
        "graph_neighbors", [this](unsigned int k) { setGraphNeighbors(k); }, [this] { return getGraphNeighbors(); });
    params_["graph_neighbors"].setRangeSuggestion("0:1:64");
    params_.declareParam<double>(
        "explore_factor", throwingSetter<double>("explore_factor", [this](double f) { return setExploreFactor(f); }),
        [this] { return getExploreFactor(); });
    params_["explore_factor"].setRangeSuggestion("1.:.5:16.");
    params_.declareParam<bool>(
        "anytime", [this](bool anytime) { setAnytime(anytime); }, [this] { return getAnytime(); });
    params_["anytime"].setRangeSuggestion("0,1");
    params_.declareParam<double>(
        "anytime_growth", throwingSetter<double>("anytime_growth", [this](double g) { return setAnytimeGrowth(g); }),
        [this] { return getAnytimeGrowth(); });
    params_["anytime_growth"].setRangeSuggestion("1.05:.05:4.");
    declareStepAdaptationParams();
}

bool bgonav::BGORRTConnect::setAnytimeGrowth(double growth)
{
    if (!(growth > 1.) || !std::isfinite(growth))
    {
        OMPL_ERROR("%s: refused anytime_growth = %g (expected a finite value > 1); keeping %g", getName().c_str(),
                   growth, anytimeGrowth_);
        return false;
    }
    anytimeGrowth_ = growth;
    return true;
}

bool bgonav::BGORRTConnect::setExploreFactor(double factor)
{
    if (!(factor >= 1.) || !std::isfinite(factor))
    {
        OMPL_ERROR("%s: refused explore_factor = %g (expected a finite value >= 1, 1 = stop at the first connection); "
                   "keeping %g",
                   getName().c_str(), factor, exploreFactor_);
        return false;
    }
    exploreFactor_ = factor;
    return true;
}

bgonav::BGORRTConnect::~BGORRTConnect()
{
    freeMemory();
}

bool bgonav::BGORRTConnect::trySetAttractionTarget(const std::string &mode)
{
    if (mode == "root")
        attractToNearest_ = false;
    else if (mode == "nearest")
        attractToNearest_ = true;
    else
    {
        OMPL_ERROR("%s: refused attraction_target = '%s' (expected 'root' or 'nearest'); keeping '%s'",
                   getName().c_str(), mode.c_str(), getAttractionTarget().c_str());
        return false;
    }
    return true;
}

void bgonav::BGORRTConnect::setup()
{
    Planner::setup();
    ompl::tools::SelfConfig sc(si_, getName());
    sc.configurePlannerRange(settings_.rangeRef());
    auto distance = [this](const Motion *a, const Motion *b) { return distanceFunction(a, b); };
    if (!tStart_)
        tStart_.reset(allocTreeNearestNeighbors<Motion>(this));
    if (!tGoal_)
        tGoal_.reset(allocTreeNearestNeighbors<Motion>(this));
    tStart_->setDistanceFunction(distance);
    tGoal_->setDistanceFunction(distance);
    if (PositionAccess::supports(*si_->getStateSpace()))
        position_ = std::make_unique<PositionAccess>(*si_->getStateSpace());
    else
    {
        position_.reset();
        OMPL_WARN("%s: state space '%s' has no position part BGO-RRT-Connect knows; running without attraction, "
                  "kinematic constraints and smoothing",
                  getName().c_str(), si_->getStateSpace()->getName().c_str());
    }
    settings_.setOwner(getName());
    if (anytime_ && graphNeighbors_ == 0)
    {
        // Without the graph, growing on cannot shorten the first connection's path.
        graphNeighbors_ = kAnytimeGraphNeighbors;
        OMPL_INFORM("%s: anytime needs graph_neighbors > 0; using %u", getName().c_str(), graphNeighbors_);
    }
    if (exploreFactor_ > 1. && graphNeighbors_ == 0)
        OMPL_WARN("%s: explore_factor = %g has no effect without graph_neighbors > 0 (the path would still be the "
                  "first connection's)",
                  getName().c_str(), exploreFactor_);
}

void bgonav::BGORRTConnect::freeMemory()
{
    for (TreeData *tree : {&tStart_, &tGoal_})
    {
        if (!*tree)
            continue;
        std::vector<Motion *> motions;
        (*tree)->list(motions);
        for (auto *m : motions)
        {
            if (m->state)
                si_->freeState(m->state);
            delete m;
        }
    }
}

void bgonav::BGORRTConnect::clear()
{
    Planner::clear();
    sampler_.reset();
    freeMemory();
    if (tStart_)
        tStart_->clear();
    if (tGoal_)
        tGoal_->clear();
    startRoots_.clear();
    goalRoots_.clear();
    startSchedule_.reset();
    goalSchedule_.reset();
    startTree_ = true;
    bridges_.clear();
    failedExtensions_ = 0;
}

bool bgonav::BGORRTConnect::edgeAllowed(const Motion *from, const ob::State *to) const
{
    const KinematicConstraints &kc = settings_.constraints();
    if (!position_ || !kc.any())
        return true;
    const Eigen::Vector3d a = position_->get(from->state);
    const Eigen::Vector3d b = position_->get(to);
    // Length and climb are symmetric, and so is the turn angle at `from` under reversal of the path, so the
    // same test serves the goal tree, whose edges run toward the root in path order.
    if (!kc.segmentAllowed(a, b))
        return false;
    return !from->parent || kc.turnAllowed(position_->get(from->parent->state), a, b);
}

bool bgonav::BGORRTConnect::junctionAllowed(const Motion *startMotion, const Motion *goalMotion) const
{
    const KinematicConstraints &kc = settings_.constraints();
    if (!position_ || kc.maxTurnAngle <= 0. || !startMotion->parent || !goalMotion->parent)
        return true;
    return kc.turnAllowed(position_->get(startMotion->parent->state), position_->get(startMotion->state),
                          position_->get(goalMotion->parent->state));
}

const ob::State *bgonav::BGORRTConnect::attractionTarget(const Motion *nmotion, bool startSide) const
{
    if (attractToNearest_)
    {
        const TreeData &other = startSide ? tGoal_ : tStart_;
        return other->size() == 0 ? nullptr : other->nearest(const_cast<Motion *>(nmotion))->state;
    }
    return nearestState(*si_, nmotion->state, startSide ? goalRoots_ : startRoots_);
}

bgonav::BGORRTConnect::GrowState bgonav::BGORRTConnect::growTree(TreeData &tree, TreeGrowingInfo &tgi,
                                                                 Motion *rmotion, bool attract, Motion *nearest)
{
    Motion *nmotion = nearest ? nearest : tree->nearest(rmotion);
    // The tree's current step (setStepShrink()): the range, or less after blocked extensions.
    const double mu = tgi.start ? startStep_ : goalStep_;
    bool reach = true;
    ob::State *dstate = rmotion->state;
    const double d = si_->distance(nmotion->state, rmotion->state);
    tgi.nearestDistance = d;
    if (d > mu)
    {
        si_->getStateSpace()->interpolate(nmotion->state, rmotion->state, mu / d, tgi.xstate);
        dstate = tgi.xstate;
        reach = false;
    }
    if (attract && position_)
    {
        const AttractionSchedule &schedule = tgi.start ? startSchedule_ : goalSchedule_;
        // α shrinks with the step, so the pull keeps the ratio to the step that the settings give it.
        const double alpha = schedule.weight() * settings_.effectiveAttraction() * (mu / settings_.getRange());
        const ob::State *target = alpha > 0. ? attractionTarget(nmotion, tgi.start) : nullptr;
        if (target)
        {
            Eigen::Vector3d attracted;
            if (!attractedStep(position_->get(nmotion->state), position_->get(rmotion->state),
                               position_->get(target), mu, alpha, attracted))
                return TRAPPED;
            if (dstate != tgi.xstate)
                si_->copyState(tgi.xstate, rmotion->state);
            position_->set(tgi.xstate, attracted);
            dstate = tgi.xstate;
            reach = false;
        }
    }
    // No progress is possible (as in constrained spaces): do not add a duplicate state.
    if (si_->equalStates(nmotion->state, dstate))
        return TRAPPED;
    if (!si_->satisfiesBounds(dstate) || !edgeAllowed(nmotion, dstate))
        return TRAPPED;
    // Check motions in path order: start tree n -> x, goal tree x -> n. A motion validator may assume its first
    // state valid, so x is checked on its own, unless the exact world validator's swept check already covers it.
    const bool valid = tgi.start ? si_->checkMotion(nmotion->state, dstate)
                                 : (exactValidation_ || si_->isValid(dstate)) && si_->checkMotion(dstate, nmotion->state);
    if (!valid)
        return TRAPPED;
    auto *motion = new Motion(si_);
    si_->copyState(motion->state, dstate);
    motion->parent = nmotion;
    motion->root = nmotion->root;
    tree->add(motion);
    tgi.xmotion = motion;
    return reach ? REACHED : ADVANCED;
}

ob::PlannerStatus bgonav::BGORRTConnect::solve(const ob::PlannerTerminationCondition &ptc)
{
    checkValidity();
    auto *goal = dynamic_cast<ob::GoalSampleableRegion *>(pdef_->getGoal().get());
    if (!goal)
    {
        OMPL_ERROR("%s: Unknown type of goal", getName().c_str());
        return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    }
    while (const ob::State *st = pis_.nextStart())
        addRoot(tStart_, startRoots_, st);
    if (tStart_->size() == 0)
    {
        OMPL_ERROR("%s: Motion planning start tree could not be initialized!", getName().c_str());
        return ob::PlannerStatus::INVALID_START;
    }
    if (!goal->couldSample())
    {
        OMPL_ERROR("%s: Insufficient states in sampleable goal region", getName().c_str());
        return ob::PlannerStatus::INVALID_GOAL;
    }
    if (!sampler_)
        sampler_ = si_->allocStateSampler();
    exactValidation_ = exactWorldValidation(*si_);
    startStep_ = goalStep_ = settings_.getRange();
    startSchedule_.setDecay(settings_.getAttractionDecay());
    goalSchedule_.setDecay(settings_.getAttractionDecay());
    OMPL_INFORM("%s: Starting planning with %d states already in datastructure", getName().c_str(),
                static_cast<int>(tStart_->size() + tGoal_->size()));

    SolveContext ctx(si_, goal, ptc);
    ctx.firstBridge = bridges_.size();
    ctx.kc = position_ ? settings_.constraints() : KinematicConstraints{};
    ctx.steps = settings_.postProcessingSteps();
    // The graph search joins states without the turn test, so it is left out under kinematic constraints.
    ctx.useGraph = graphNeighbors_ > 0 && !ctx.kc.any();
    ctx.anytime = anytime_ && ctx.useGraph;
    if (ctx.useGraph)
        ctx.roadmap = std::make_unique<ExploredRoadmap>(si_);

    bool noGoal = false;
    while (!ptc && !ctx.objectiveSatisfied)
    {
        if (ctx.anytime && ctx.firstPath && tStart_->size() + tGoal_->size() >= ctx.exploreTarget)
        {
            // One anytime stage: the shortest path over everything explored so far; the next after anytime_growth
            // times the states.
            reportConnectionPath(ctx);
            ctx.exploreTarget = std::max(ctx.exploreTarget + 1, static_cast<std::size_t>(std::ceil(
                                                                    anytimeGrowth_ * static_cast<double>(ctx.exploreTarget))));
            continue;
        }
        const Iteration outcome = iterate(ctx);
        noGoal = outcome == Iteration::NoGoal;
        if (outcome != Iteration::Continue)
            break;
    }

    // Anytime mode searched at its stages; a search here would only meet the termination condition.
    if (bridges_.size() > ctx.firstBridge && !ctx.anytime)
        reportConnectionPath(ctx);

    si_->freeState(ctx.tgi.xstate);
    si_->freeState(ctx.rmotion->state);
    delete ctx.rmotion;
    OMPL_INFORM("%s: Created %u states (%u start + %u goal)", getName().c_str(), tStart_->size() + tGoal_->size(),
                tStart_->size(), tGoal_->size());
    if (ctx.solved)
        return ob::PlannerStatus::EXACT_SOLUTION;
    return noGoal ? ob::PlannerStatus::INVALID_GOAL : ob::PlannerStatus::TIMEOUT;
}

bgonav::BGORRTConnect::Motion *bgonav::BGORRTConnect::addRoot(TreeData &tree,
                                                              std::vector<const ob::State *> &roots,
                                                              const ob::State *state)
{
    auto *motion = new Motion(si_);
    si_->copyState(motion->state, state);
    motion->root = motion->state;
    tree->add(motion);
    roots.push_back(motion->state);
    return motion;
}

bgonav::BGORRTConnect::Iteration bgonav::BGORRTConnect::iterate(SolveContext &ctx)
{
    TreeGrowingInfo &tgi = ctx.tgi;
    TreeData &tree = startTree_ ? tStart_ : tGoal_;
    tgi.start = startTree_;
    startTree_ = !startTree_;
    TreeData &otherTree = startTree_ ? tStart_ : tGoal_;

    // As RRTConnect: a new goal state while the goal tree is small against the goals sampled so far.
    if (tGoal_->size() == 0 || pis_.getSampledGoalsCount() < tGoal_->size() / 2)
    {
        if (const ob::State *st = tGoal_->size() == 0 ? pis_.nextGoal(ctx.ptc) : pis_.nextGoal())
            addRoot(tGoal_, goalRoots_, st);
        if (tGoal_->size() == 0)
        {
            OMPL_ERROR("%s: Unable to sample any valid states for goal tree", getName().c_str());
            return Iteration::NoGoal;
        }
    }

    Motion *addedMotion = extendActiveTree(tree, tgi, ctx.rmotion, ctx.adaptSteps);
    if (!addedMotion)
        return Iteration::Continue;
    // CONNECT: the other tree grows greedily (unattracted) toward the new node.
    si_->copyState(ctx.rmotion->state, addedMotion->state);
    tgi.start = !tgi.start;
    const GrowState gsc = connectTree(otherTree, tgi, ctx.rmotion, ctx.ptc);
    // Restore the side even if the connect was TRAPPED (fixed in OMPL after 1.5.2).
    tgi.start = !tgi.start;
    if (gsc != REACHED)
        return Iteration::Continue;

    Motion *startMotion = tgi.start ? addedMotion : tgi.xmotion;
    Motion *goalMotion = tgi.start ? tgi.xmotion : addedMotion;
    if (!junctionAllowed(startMotion, goalMotion) ||
        !ctx.goal->isStartGoalPairValid(startMotion->root, goalMotion->root))
        return Iteration::Continue;
    return onConnection(ctx, startMotion, goalMotion) ? Iteration::Done : Iteration::Continue;
}

bgonav::BGORRTConnect::Motion *bgonav::BGORRTConnect::extendActiveTree(TreeData &tree, TreeGrowingInfo &tgi,
                                                                       Motion *rmotion, bool adaptStep)
{
    ob::State *rstate = rmotion->state;
    const std::vector<const ob::State *> &otherRoots = tgi.start ? goalRoots_ : startRoots_;
    if (!otherRoots.empty() && rng_.uniform01() < settings_.getGoalBias())
        si_->copyState(rstate, otherRoots[rng_.uniformInt(0, static_cast<int>(otherRoots.size()) - 1)]);
    else
        sampler_->sampleUniform(rstate);

    AttractionSchedule &schedule = tgi.start ? startSchedule_ : goalSchedule_;
    double &step = tgi.start ? startStep_ : goalStep_;
    if (growTree(tree, tgi, rmotion, true) == TRAPPED)
    {
        if (adaptStep)
            step = std::max(step * stepShrink_, smallestStep());
        schedule.onFailure();
        ++failedExtensions_;
        return nullptr;
    }
    if (adaptStep)
        step = std::min(step * stepGrowth_, settings_.getRange());
    Motion *addedMotion = tgi.xmotion;
    if (const ob::State *target = attractionTarget(addedMotion, tgi.start))
        schedule.onNewNode(si_->distance(addedMotion->state, target));
    return addedMotion;
}

bgonav::BGORRTConnect::GrowState bgonav::BGORRTConnect::connectTree(TreeData &tree, TreeGrowingInfo &tgi,
                                                                    Motion *rmotion,
                                                                    const ob::PlannerTerminationCondition &ptc)
{
    GrowState gsc = ADVANCED;
    Motion *knownNearest = nullptr;
    while (gsc == ADVANCED && !ptc)
    {
        gsc = growTree(tree, tgi, rmotion, false, knownNearest);
        // Every node of the tree is at least nearestDistance from the target (that node was the nearest);
        // a new node strictly closer is therefore the nearest one, exactly what the next query would return,
        // so the query is skipped.
        knownNearest = nullptr;
        if (gsc == ADVANCED && si_->distance(tgi.xmotion->state, rmotion->state) < tgi.nearestDistance)
            knownNearest = tgi.xmotion;
    }
    return gsc;
}

bool bgonav::BGORRTConnect::onConnection(SolveContext &ctx, Motion *startMotion, Motion *goalMotion)
{
    // The two motions hold the same state; keep it once.
    if (startMotion->parent)
        startMotion = startMotion->parent;
    else
        goalMotion = goalMotion->parent;
    bridges_.emplace_back(startMotion, goalMotion);
    if (bridges_.size() == ctx.firstBridge + 1)
    {
        ctx.exploreTarget = static_cast<std::size_t>(
            std::ceil(exploreFactor_ * static_cast<double>(tStart_->size() + tGoal_->size())));
        // Step adaptation serves the first connection; the exploration after it (explore_factor, anytime) grows
        // at the range, whose spread-out states give the graph search its routes.
        startStep_ = goalStep_ = settings_.getRange();
        ctx.adaptSteps = false;
    }
    // With the graph search, states grown after the first connection are more routes to choose from.
    if (!ctx.useGraph || (!ctx.anytime && tStart_->size() + tGoal_->size() >= ctx.exploreTarget))
        return true;
    if (!ctx.firstPath)
    {
        // The first connection's path is a solution already: a budget that runs out while the trees
        // explore still returns it, processed.
        ctx.firstPath = treePath(startMotion, goalMotion);
        postProcessPath(*ctx.firstPath, ctx.steps, ctx.kc, ctx.ptc);
        report(ctx, ctx.firstPath);
    }
    return false;
}

void bgonav::BGORRTConnect::getPlannerData(ob::PlannerData &data) const
{
    Planner::getPlannerData(data);
    std::vector<Motion *> motions;
    if (tStart_)
        tStart_->list(motions);
    for (auto *m : motions)
    {
        if (!m->parent)
            data.addStartVertex(ob::PlannerDataVertex(m->state, 1));
        else
            data.addEdge(ob::PlannerDataVertex(m->parent->state, 1), ob::PlannerDataVertex(m->state, 1));
    }
    motions.clear();
    if (tGoal_)
        tGoal_->list(motions);
    for (auto *m : motions)
    {
        if (!m->parent)
            data.addGoalVertex(ob::PlannerDataVertex(m->state, 2));
        else
            // Goal-tree edges point toward the goal, i.e. in path order.
            data.addEdge(ob::PlannerDataVertex(m->state, 2), ob::PlannerDataVertex(m->parent->state, 2));
    }
    for (const auto &[from, to] : bridges_)
        data.addEdge(data.vertexIndex(from->state), data.vertexIndex(to->state));
}
