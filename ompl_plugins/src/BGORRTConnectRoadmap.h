#pragma once

// Private to BGORRTConnect*.cpp (not installed): the graph over the explored states of one solve() call.

#include <cstddef>
#include <limits>
#include <unordered_map>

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
