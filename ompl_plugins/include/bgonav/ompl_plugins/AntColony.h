#pragma once

#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/util/RandomNumbers.h>

#include "bgonav/ompl_plugins/Lattice.h"
#include "bgonav/ompl_plugins/LatticeGoal.h"

namespace bgonav
{
    /**
       @anchor bgonavAntColony
       @par Short description
       Ant System path search on the same lattice as GridAStar (anchored at the start, 8/26-connected, no
       corner cutting; nodes checked with si->isValid, moves with si->checkMotion, both cached). Each
       iteration sends `ants` ants from the start. An ant at node i moves to an unvisited valid
       neighbour j with probability proportional to tau_ij^alpha * eta_j^beta, where tau is the pheromone
       on the lattice edge and eta_j = 1 / (distance from j to the goal). It stops when it reaches the
       goal (a node satisfying it, or one straight valid motion to a goal state within one lattice
       diagonal), and is abandoned at a dead end or after `max_steps` moves. After each iteration every
       edge evaporates, tau <- (1 - rho) tau (kept above initial_pheromone * 1e-9), and each successful
       ant k deposits Q / L_k on the edges it used. The shortest path any ant found is returned.

       Randomness comes from the member ompl::RNG (seed it with ompl::RNG::setSeed before construction,
       or with setLocalSeed()). A repeated solve() continues with the pheromone it has; clear() resets it.
       When no ant reached the goal, solve() returns TIMEOUT ("failed to find a solution").

       @par External documentation
       M. Dorigo, V. Maniezzo, A. Colorni, Ant system: optimization by a colony of cooperating agents,
       IEEE Trans. SMC-B 26(1):29-41, 1996. DOI: 10.1109/3477.484436
    */
    /** \brief Ant colony optimisation on a lattice */
    class AntColony : public ompl::base::Planner
    {
    public:
        explicit AntColony(const ompl::base::SpaceInformationPtr &si);
        ~AntColony() override;

        using ompl::base::Planner::solve;
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void setup() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** \brief Lattice spacing in metres; 0 = automatic (1 % of the longest side of the bounds). */
        void setResolution(double resolution);
        double getResolution() const
        {
            return resolution_;
        }
        /** \brief Ants per iteration (>= 1). */
        void setAnts(int ants);
        int getAnts() const
        {
            return ants_;
        }
        /** \brief Iterations per solve() call (>= 1). */
        void setIterations(int iterations);
        int getIterations() const
        {
            return iterations_;
        }
        /** \brief Pheromone exponent alpha (>= 0). */
        void setAlpha(double alpha);
        double getAlpha() const
        {
            return alpha_;
        }
        /** \brief Heuristic exponent beta (>= 0). */
        void setBeta(double beta);
        double getBeta() const
        {
            return beta_;
        }
        /** \brief Evaporation rate rho in [0, 1]. */
        void setEvaporation(double rho);
        double getEvaporation() const
        {
            return evaporation_;
        }
        /** \brief Deposit constant Q (> 0): an ant with a path of length L adds Q / L to each of its edges. */
        void setDeposit(double q);
        double getDeposit() const
        {
            return deposit_;
        }
        /** \brief Pheromone on every edge before the first iteration (> 0). */
        void setInitialPheromone(double tau0);
        double getInitialPheromone() const
        {
            return initialPheromone_;
        }
        /** \brief Moves after which an ant is abandoned; 0 = automatic (20 times the straight-line number
            of lattice steps to the goal, at least 1000, at most the lattice size). */
        void setMaxSteps(int steps);
        int getMaxSteps() const
        {
            return maxSteps_;
        }

        /** \brief Seeds this planner's random number generator. */
        void setLocalSeed(std::uint_fast32_t seed)
        {
            rng_.setLocalSeed(seed);
        }

        std::uint64_t getSuccessfulAnts() const
        {
            return successfulAnts_;
        }
        std::uint64_t getDeadEnds() const
        {
            return deadEnds_;
        }
        /** \brief Iterations run since the last clear(). */
        std::uint64_t getIterationsRun() const
        {
            return iteration_;
        }
        double getBestLength() const
        {
            return bestLength_;
        }

    private:
        struct Walk
        {
            std::vector<std::uint64_t> nodes;
            std::vector<int> moves;  // moves[i] leads from nodes[i] to nodes[i+1]
            int goalState{-1};       // >= 0: a final motion to that goal state
            double length{0.0};
        };

        /** \brief Builds the lattice and goal; returns a failure status or UNKNOWN. */
        ompl::base::PlannerStatus prepare(const ompl::base::PlannerTerminationCondition &ptc);
        /** \brief Forgets pheromone, validity caches, counters and the best walk. */
        void resetColony();
        bool nodeValid(std::uint64_t node);
        bool moveValid(std::uint64_t node, const Lattice::Coord &from, int move);
        bool goalMotionValid(std::uint64_t node, std::size_t goalIndex);
        double pheromone(std::uint64_t node, int move) const;
        bool walk(Walk &w, const ompl::base::PlannerTerminationCondition &ptc);
        void publish(const Walk &w);
        void freeDataStates() const;

        double resolution_{0.0};
        int ants_{20};
        int iterations_{100};
        double alpha_{1.0};
        double beta_{5.0};
        double evaporation_{0.2};
        double deposit_{100.0};
        double initialPheromone_{1.0};
        int maxSteps_{0};

        ompl::RNG rng_;
        Lattice lattice_;
        LatticeGoal goal_;
        bool prepared_{false};
        std::uint64_t startNode_{0};
        unsigned int stepLimit_{0};

        struct Trail
        {
            double tau;
            std::uint64_t iteration;
        };
        std::unordered_map<std::uint64_t, Trail> trails_;
        std::unordered_map<std::uint64_t, std::uint8_t> nodeValidity_;
        std::unordered_map<std::uint64_t, std::uint8_t> moveValidity_;
        std::unordered_map<std::uint64_t, std::uint8_t> goalValidity_;
        std::vector<std::uint32_t> visitStamp_;
        std::uint32_t visitCounter_{0};

        std::uint64_t iteration_{0};
        std::uint64_t successfulAnts_{0};
        std::uint64_t deadEnds_{0};
        double bestLength_{std::numeric_limits<double>::infinity()};
        Walk best_;

        ompl::base::State *stateA_{nullptr};
        ompl::base::State *stateB_{nullptr};
        mutable std::vector<ompl::base::State *> dataStates_;
    };
}  // namespace bgonav
