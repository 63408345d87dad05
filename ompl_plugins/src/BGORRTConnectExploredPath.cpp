// BGO-RRT-Connect's search of the explored graph (graph_neighbors > 0): the shortest path over both trees'
// states joined to their nearest in each tree, grown incrementally between the searches of one solve() call.
#include <algorithm>
#include <utility>
#include <vector>

#include "BGORRTConnectRoadmap.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

bool bgonav::BGORRTConnect::shortestExploredPath(ExploredRoadmap &roadmap, og::PathGeometric &path,
                                                 const Motion *startMotion, const Motion *goalMotion,
                                                 const ob::PlannerTerminationCondition &ptc)
{
    ExploredGraph &graph = roadmap.graph;
    auto &index = roadmap.index;
    // Only states grown since the last search join the graph; edges already checked keep their verdict.
    std::vector<Motion *> freshStarts, freshGoals;
    for (auto [tree, fresh] : {std::pair{&tStart_, &freshStarts}, std::pair{&tGoal_, &freshGoals}})
    {
        std::vector<Motion *> motions;
        (*tree)->list(motions);
        for (Motion *m : motions)
            if (index.emplace(m, graph.vertexCount()).second)
            {
                graph.addVertex(m->state);
                fresh->push_back(m);
            }
    }
    // Tree edges in path order: start tree parent -> child, goal tree child -> parent; and the junctions.
    for (Motion *m : freshStarts)
        if (m->parent)
            graph.addKnownEdge(index.at(m->parent), index.at(m));
    for (Motion *m : freshGoals)
        if (m->parent)
            graph.addKnownEdge(index.at(m), index.at(m->parent));
    for (; roadmap.bridgesAdded < bridges_.size(); ++roadmap.bridgesAdded)
        graph.addKnownEdge(index.at(bridges_[roadmap.bridgesAdded].first),
                           index.at(bridges_[roadmap.bridgesAdded].second));

    std::vector<Motion *> neighbours;
    for (const auto *fresh : {&freshStarts, &freshGoals})
        for (Motion *m : *fresh)
        {
            if (ptc)
                return false;
            for (TreeData *tree : {&tStart_, &tGoal_})
            {
                (*tree)->nearestK(m, graphNeighbors_ + 1, neighbours);
                for (Motion *n : neighbours)
                    graph.addCandidatePair(index.at(m), index.at(n));
            }
        }

    auto rootOf = [](const Motion *m)
    {
        while (m->parent)
            m = m->parent;
        return m;
    };
    std::vector<std::size_t> vertices;
    if (!graph.shortestValidPath({index.at(rootOf(startMotion))}, {index.at(rootOf(goalMotion))}, vertices, ptc))
        return false;
    og::PathGeometric shortest(si_);
    for (std::size_t v : vertices)
        shortest.append(graph.state(v));
    OMPL_DEBUG("%s: explored graph %zu vertices, %zu edges, %zu checked (%zu invalid); %g -> %g",
               getName().c_str(), graph.vertexCount(), graph.edgeCount(), graph.checkedEdges(),
               graph.refutedEdges(), path.length(), shortest.length());
    // The graph only grows, so its shortest route never lengthens; one no shorter than the route processed last
    // is that route again (or one of equal length through collinear states), and processing it again would only
    // reproduce that path.
    const double processedLength = std::min(path.length(), roadmap.lastRouteLength);
    if (!(shortest.length() < processedLength * (1. - 1e-9)))
        return false;
    roadmap.lastRouteLength = shortest.length();
    path = shortest;
    return true;
}
