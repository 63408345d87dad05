#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <unordered_map>
#include <vector>

#include <ompl/base/Planner.h>

#include "bgonav/ompl_plugins/Lattice.h"
#include "bgonav/ompl_plugins/LatticeGoal.h"

namespace bgonav
{
    /**
       @anchor bgonavGridSearch
       @par Short description
       Best-first search (A* or Dijkstra) on a lattice of configurable resolution over a 2D or 3D
       RealVectorStateSpace. The lattice is anchored at the start state; nodes are checked with the
       problem's own `si->isValid`, moves (8-connected in 2D, 26-connected in 3D) with `si->checkMotion`,
       and a diagonal move also needs every "corner" node valid (no corner cutting). A lattice node
       connects to a goal state by one straight valid motion when it lies within one lattice diagonal of
       it, and any node that satisfies the goal ends a path. The result is the shortest path on that
       graph (lattice length, not the problem's optimization objective).

       The open set is a binary heap with lazy deletion; node records live in arrays indexed by lattice
       node when the lattice has at most `denseNodeLimit` nodes (reused between solves through a search
       stamp), and in a hash map otherwise. A motion is checked only when it would improve a node's cost,
       and each node's validity is checked once.

       When the open set empties without reaching the goal, solve() returns TIMEOUT, whose meaning in
       OMPL 1.5.2 is "the planner failed to find a solution" (1.5.2 has no INFEASIBLE; ABORT prints
       "Unknown status"); searchExhausted() and the planner data property "search exhausted BOOLEAN" then
       tell that no lattice path exists. With OMPL >= 1.6 INFEASIBLE is returned instead.

       @par External documentation
       P. E. Hart, N. J. Nilsson, B. Raphael, A Formal Basis for the Heuristic Determination of Minimum
       Cost Paths, IEEE Trans. SSC 4(2):100-107, 1968. DOI: 10.1109/TSSC.1968.300136<br>
       E. W. Dijkstra, A note on two problems in connexion with graphs, Numer. Math. 1:269-271, 1959.
    */
    /** \brief Lattice A* / Dijkstra (base of GridAStar and GridDijkstra) */
    class GridSearch : public ompl::base::Planner
    {
    public:
        /** \brief Node records are kept in arrays up to this many lattice nodes, in a hash map beyond. */
        static constexpr std::uint64_t denseNodeLimit = std::uint64_t(1) << 22;

        /** \brief useHeuristic = true is A* (Euclidean lower bound to the goal), false is Dijkstra. */
        GridSearch(const ompl::base::SpaceInformationPtr &si, const std::string &name, bool useHeuristic);
        ~GridSearch() override;

        using ompl::base::Planner::solve;
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void setup() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** \brief Lattice spacing in metres; 0 = automatic (1 % of the longest side of the bounds, set in
            setup()). Negative or non-finite values are refused and the old value kept. */
        void setResolution(double resolution);
        double getResolution() const
        {
            return resolution_;
        }

        /** \brief Nodes taken from the open set and expanded by the last (or current) search. */
        std::uint64_t getExpandedNodes() const
        {
            return expanded_;
        }
        /** \brief Calls of si->checkMotion made by the last search (goal connections included). */
        std::uint64_t getMotionChecks() const
        {
            return motionChecks_;
        }
        /** \brief The last search emptied its open set without reaching the goal. */
        bool searchExhausted() const
        {
            return exhausted_;
        }
        bool usesHeuristic() const
        {
            return useHeuristic_;
        }

    private:
        static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
        enum : std::uint8_t
        {
            KNOWN = 1,
            VALID = 2,
            CLOSED = 4
        };
        struct Record
        {
            double g;
            std::uint32_t parent;
            std::uint32_t stamp;
            std::uint8_t flags;
        };
        struct OpenEntry
        {
            double f;
            double g;
            std::uint32_t slot;
        };

        /** \brief Starts a new search from the first valid start; returns a failure status or UNKNOWN. */
        ompl::base::PlannerStatus startSearch(const ompl::base::PlannerTerminationCondition &ptc);
        /** \brief Empties the open set and forgets the best goal and the counters (not the node records). */
        void resetSearch();
        /** \brief Slot of a lattice node's record, creating a fresh one if the node is new to this search. */
        std::uint32_t slotOf(std::uint64_t node);
        std::uint64_t nodeOf(std::uint32_t slot) const
        {
            return dense_ ? slot : slotNodes_[slot];
        }
        bool nodeValid(std::uint32_t slot, const Lattice::Coord &c);
        void pushOpen(double f, double g, std::uint32_t slot);
        void publishSolution();
        void freeDataStates() const;

        bool useHeuristic_;
        double resolution_{0.0};

        Lattice lattice_;
        LatticeGoal goal_;
        bool searching_{false};
        bool dense_{true};
        std::uint32_t stamp_{0};
        std::vector<Record> records_;
        std::vector<std::uint64_t> slotNodes_;
        std::unordered_map<std::uint64_t, std::uint32_t> slotIndex_;
        std::vector<OpenEntry> open_;

        double bestGoalCost_{std::numeric_limits<double>::infinity()};
        std::uint32_t bestGoalSlot_{none};
        /** \brief Goal state reached from bestGoalSlot_ by a final motion, or -1 if that node is the goal. */
        int bestGoalState_{-1};

        std::uint64_t expanded_{0};
        std::uint64_t motionChecks_{0};
        bool exhausted_{false};

        ompl::base::State *stateU_{nullptr};
        ompl::base::State *stateV_{nullptr};
        ompl::base::State *stateW_{nullptr};
        /** \brief States handed out through getPlannerData(); owned here until clear(). */
        mutable std::vector<ompl::base::State *> dataStates_;
    };
}  // namespace bgonav
