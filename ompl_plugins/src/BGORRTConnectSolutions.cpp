// BGO-RRT-Connect's solutions: the tree path of a connection, processed and reported to the problem definition
// and the intermediate-solution callback when it is shorter than the best so far.
#include <vector>

#include <ompl/base/OptimizationObjective.h>

#include "BGORRTConnectRoadmap.h"
#include "bgonav/ompl_plugins/TreeSupport.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

void bgonav::BGORRTConnect::report(SolveContext &ctx, const std::shared_ptr<og::PathGeometric> &path)
{
    // Only a path shorter than the best so far is reported: the problem definition keeps it and the
    // intermediate-solution callback hears of it, as RRT* and BIT* call it.
    const double length = path->length();
    if (!(length < ctx.bestLength))
        return;
    ctx.bestLength = length;
    pdef_->addSolutionPath(path, false, 0., getName());
    ctx.solved = true;
    const ob::OptimizationObjectivePtr objective =
        pdef_->hasOptimizationObjective() ? pdef_->getOptimizationObjective() : nullptr;
    const ob::Cost cost = objective ? path->cost(objective) : ob::Cost(length);
    ctx.objectiveSatisfied = objective && objective->isSatisfied(cost);
    if (const auto &callback = pdef_->getIntermediateSolutionCallback())
    {
        const std::vector<ob::State *> &states = path->getStates();
        callback(this, std::vector<const ob::State *>(states.begin(), states.end()), cost);
    }
}

void bgonav::BGORRTConnect::reportConnectionPath(SolveContext &ctx)
{
    // The path of this call's first connection, replaced by the explored graph's when that search completes;
    // processed and reported unless it is the unchanged first path, which is reported already.
    const auto [startMotion, goalMotion] = bridges_[ctx.firstBridge];
    auto path = treePath(startMotion, goalMotion);
    const bool graphed =
        ctx.useGraph && shortestExploredPath(*ctx.roadmap, *path, startMotion, goalMotion, ctx.ptc);
    if (!ctx.firstPath || graphed)
    {
        postProcessPath(*path, ctx.steps, ctx.kc, ctx.ptc);
        report(ctx, path);
    }
}

std::shared_ptr<og::PathGeometric> bgonav::BGORRTConnect::treePath(const Motion *startMotion,
                                                                  const Motion *goalMotion) const
{
    auto path = std::make_shared<og::PathGeometric>(si_);
    appendFromRoot(*path, startMotion);
    for (const Motion *m = goalMotion; m; m = m->parent)
        path->append(m->state);
    return path;
}
