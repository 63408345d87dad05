#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

namespace bgonav
{
    /** \brief A lazy roadmap over the states a tree planner has already explored, searched for the shortest
        path between its roots.

        A tree's own path from start to goal is one branch of a random tree: its homotopy class is whatever the
        tree happened to grow, and pruning and corner tightening only shorten it within that class, which on
        maps with many routes can stay well above the optimum (docs/design.md). Joining each explored state to
        its nearest neighbours and searching that graph picks the shortest route the exploration has seen, often
        another class, before the local post-processing.

        Edges are directed, as OMPL's motion validators are: an edge a -> b is checked with
        `si->checkMotion(a, b)` when a path uses it in that direction. Known edges (tree edges, checked while
        the tree grew) are never re-checked; candidate edges are checked lazily, as one A* pops them (the
        edge-queue form of lazy search, as in Lazy Weighted A*, Cohen, Phillips and Likhachev 2014): the open list
        holds edges keyed by g(from) + length + h(to), with h the `si->distance` to the nearest target (consistent
        for a metric); a popped edge into an open vertex is checked, and only a valid one closes its vertex. So an
        edge is checked at most once, only if it could lie on a path shorter than the one found, and the path
        found is the shortest over the valid edges. A path of known edges alone (the trees' own) always exists
        when the caller adds it, so the result is never longer than that one. States are not owned; they must
        outlive the graph. */
    class ExploredGraph
    {
    public:
        explicit ExploredGraph(ompl::base::SpaceInformationPtr si) : si_(std::move(si))
        {
        }

        /** \brief Adds a vertex for state and returns its index (0, 1, 2, ...). */
        std::size_t addVertex(const ompl::base::State *state);

        /** \brief Edge from -> to, known valid in that direction (no check when a path uses it). */
        void addKnownEdge(std::size_t from, std::size_t to);

        /** \brief Candidate edges from -> to and to -> from, unchecked. Ignored where that direction is already an
            edge (known, candidate or refuted); a self-loop is ignored. */
        void addCandidatePair(std::size_t a, std::size_t b);

        /** \brief Shortest path from any source to any target over edges not known to be invalid, with every edge
            on it valid; appends its vertices to `path` (source first). Returns false (path untouched) if no such
            path exists or ptc fires (polled on entry and every 64 edges taken from the open list). */
        bool shortestValidPath(const std::vector<std::size_t> &sources, const std::vector<std::size_t> &targets,
                               std::vector<std::size_t> &path, const ompl::base::PlannerTerminationCondition &ptc);

        const ompl::base::State *state(std::size_t vertex) const { return states_[vertex]; }
        std::size_t vertexCount() const { return states_.size(); }
        std::size_t edgeCount() const { return edges_.size(); }
        /** \brief Motion checks made by shortestValidPath() so far, and how many of them failed. */
        std::size_t checkedEdges() const { return checked_; }
        std::size_t refutedEdges() const { return refuted_; }

    private:
        enum class Status : std::uint8_t
        {
            Unknown,
            Valid,
            Invalid
        };
        struct Edge
        {
            std::size_t to;
            double length;
            Status status;
        };

        /** \brief Adds from -> to unless that direction exists; returns its index either way. */
        std::size_t addEdge(std::size_t from, std::size_t to, Status status);

        ompl::base::SpaceInformationPtr si_;
        std::vector<const ompl::base::State *> states_;
        std::vector<Edge> edges_;
        std::vector<std::size_t> edgeFrom_;
        std::vector<std::vector<std::size_t>> out_;
        std::size_t checked_{0}, refuted_{0};
    };
}  // namespace bgonav
