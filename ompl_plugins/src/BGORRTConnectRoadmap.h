#pragma once

// Private to BGORRTConnect*.cpp (not installed): what one solve() call carries between iterations, and the graph
// over its explored states.

#include <cstddef>
#include <limits>
#include <memory>
#include <unordered_map>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>

#include "bgonav/ompl_plugins/BGORRTConnect.h"
#include "bgonav/ompl_plugins/ExploredGraph.h"

struct bgonav::BGORRTConnect::ExploredRoadmap
{
    explicit ExploredRoadmap(const ompl::base::SpaceInformationPtr &si) : graph(si)
    {
    }
    ExploredGraph graph;
    std::unordered_map<const Motion *, std::size_t> index;
    std::size_t bridgesAdded{0};
    // Length, before post-processing, of the route the last search returned (infinite before the first).
    double lastRouteLength{std::numeric_limits<double>::infinity()};
};

// Everything one solve() call carries from one iteration to the next.
struct bgonav::BGORRTConnect::SolveContext
{
    SolveContext(const ompl::base::SpaceInformationPtr &si, ompl::base::GoalSampleableRegion *goalRegion,
                 const ompl::base::PlannerTerminationCondition &condition)
      : goal(goalRegion), ptc(condition), tgi{si->allocState(), nullptr, true}, rmotion(new Motion(si))
    {
    }
    ompl::base::GoalSampleableRegion *goal;
    const ompl::base::PlannerTerminationCondition &ptc;
    TreeGrowingInfo tgi;
    Motion *rmotion;
    // Connections made by earlier solve() calls stay in the trees (and in the graph); this call's path starts
    // from its own first one.
    std::size_t firstBridge{0};
    // Tree size (both trees' states) at which the exploration ends or the next anytime stage is due.
    std::size_t exploreTarget{0};
    std::shared_ptr<ompl::geometric::PathGeometric> firstPath;
    KinematicConstraints kc;
    PostProcessingSteps steps{};
    bool useGraph{false};
    bool anytime{false};
    bool adaptSteps{true};
    double bestLength{std::numeric_limits<double>::infinity()};
    bool solved{false};
    bool objectiveSatisfied{false};
    std::unique_ptr<ExploredRoadmap> roadmap;
};
