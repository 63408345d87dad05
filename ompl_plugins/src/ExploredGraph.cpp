#include "bgonav/ompl_plugins/ExploredGraph.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <queue>

namespace ob = ompl::base;

namespace
{
    constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
    constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

std::size_t bgonav::ExploredGraph::addVertex(const ob::State *state)
{
    states_.push_back(state);
    out_.emplace_back();
    return states_.size() - 1;
}

std::size_t bgonav::ExploredGraph::addEdge(std::size_t from, std::size_t to, Status status)
{
    // Degrees stay small (tree edges and 2 (k + 1) candidates each way), so a scan beats a hash of every edge,
    // which for 10^5 states took longer to free than a search took to run.
    for (std::size_t e : out_[from])
        if (edges_[e].to == to)
            return e;
    edges_.push_back({to, si_->distance(states_[from], states_[to]), status});
    edgeFrom_.push_back(from);
    out_[from].push_back(edges_.size() - 1);
    return edges_.size() - 1;
}

void bgonav::ExploredGraph::addKnownEdge(std::size_t from, std::size_t to)
{
    edges_[addEdge(from, to, Status::Valid)].status = Status::Valid;
}

void bgonav::ExploredGraph::addCandidatePair(std::size_t a, std::size_t b)
{
    if (a == b)
        return;
    addEdge(a, b, Status::Unknown);
    addEdge(b, a, Status::Unknown);
}

bool bgonav::ExploredGraph::shortestValidPath(const std::vector<std::size_t> &sources,
                                              const std::vector<std::size_t> &targets, std::vector<std::size_t> &path,
                                              const ob::PlannerTerminationCondition &ptc)
{
    if (ptc)
        return false;
    const std::size_t n = states_.size();
    std::vector<bool> isTarget(n, false), closed(n, false);
    for (std::size_t t : targets)
        isTarget[t] = true;
    std::vector<double> heuristic(n, -1.), g(n, kInf);
    auto h = [&](std::size_t v)
    {
        if (heuristic[v] < 0.)
        {
            double best = kInf;
            for (std::size_t t : targets)
                best = std::min(best, si_->distance(states_[v], states_[t]));
            heuristic[v] = best;
        }
        return heuristic[v];
    };
    std::vector<std::size_t> via(n, kNone);
    // Entries are edges, not vertices: a vertex stays reachable through its other edges when the one that
    // reached it first turns out invalid, which is what lets one search check edges as it pops them.
    struct Entry
    {
        double f;
        std::size_t vertex, edge;
        bool operator>(const Entry &other) const { return f > other.f; }
    };
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    for (std::size_t s : sources)
        open.push({h(s), s, kNone});
    std::size_t popped = 0;
    while (!open.empty())
    {
        const Entry entry = open.top();
        open.pop();
        const std::size_t v = entry.vertex;
        if (closed[v])
            continue;
        if ((++popped & 63u) == 0 && ptc)
            return false;
        if (entry.edge != kNone)
        {
            Edge &edge = edges_[entry.edge];
            if (edge.status == Status::Unknown)
            {
                ++checked_;
                const bool valid = si_->checkMotion(states_[edgeFrom_[entry.edge]], states_[v]);
                edge.status = valid ? Status::Valid : Status::Invalid;
                refuted_ += valid ? 0 : 1;
            }
            if (edge.status == Status::Invalid)
                continue;
            g[v] = g[edgeFrom_[entry.edge]] + edge.length;
        }
        else
            g[v] = 0.;
        // With a consistent heuristic the first valid entry of a vertex carries its shortest distance.
        closed[v] = true;
        via[v] = entry.edge;
        if (isTarget[v])
        {
            std::vector<std::size_t> reversed;
            for (std::size_t u = v;; u = edgeFrom_[via[u]])
            {
                reversed.push_back(u);
                if (via[u] == kNone)
                    break;
            }
            path.insert(path.end(), reversed.rbegin(), reversed.rend());
            return true;
        }
        for (std::size_t e : out_[v])
        {
            const Edge &edge = edges_[e];
            if (edge.status != Status::Invalid && !closed[edge.to])
                open.push({g[v] + edge.length + h(edge.to), edge.to, e});
        }
    }
    return false;
}
