#pragma once

#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/goals/GoalRegion.h>

namespace bgonav
{
    /** \brief What a lattice planner needs to know about the goal: concrete goal states to connect to
        with a final straight motion, an admissible (and consistent) lower bound on the distance to the
        goal for A*, and the goal test itself.

        The lower bound is exact for GoalState / GoalStates (the goal is a union of balls of radius
        `threshold` around the states: min |p - g_i| - threshold). For any other GoalRegion it is
        distanceGoal() - threshold; for a bare Goal it is 0. */
    class LatticeGoal
    {
    public:
        /** \brief Collects valid goal states from pis (without blocking, except for GoalLazySamples, which
            is waited for until ptc). Returns false if the goal is sampleable but yields no valid state
            (the caller then reports INVALID_GOAL). */
        bool collect(ompl::base::PlannerInputStates &pis, const ompl::base::ProblemDefinitionPtr &pdef,
                     unsigned int dimension, const ompl::base::PlannerTerminationCondition &ptc);

        const ompl::base::Goal &goal() const
        {
            return *goal_;
        }
        /** \brief Goal states collected so far, and their positions (dimension() values each). */
        const std::vector<const ompl::base::State *> &states() const
        {
            return states_;
        }
        const std::vector<double> &position(std::size_t i) const
        {
            return positions_[i];
        }

        /** \brief Admissible lower bound on the distance from position p (with state s at p) to the goal. */
        double lowerBound(const double *p, const ompl::base::State *s) const;

        /** \brief Euclidean distance between p and goal state i. */
        double distanceTo(const double *p, std::size_t i) const;

        /** \brief The first goal position, used as the attraction target; nullptr if there is none. */
        const std::vector<double> *target() const
        {
            return positions_.empty() ? nullptr : &positions_.front();
        }

    private:
        const ompl::base::Goal *goal_{nullptr};
        const ompl::base::GoalRegion *region_{nullptr};
        bool ballUnion_{false};
        double threshold_{0.0};
        unsigned int dimension_{0};
        std::vector<const ompl::base::State *> states_;
        std::vector<std::vector<double>> positions_;
        std::vector<std::vector<double>> boundPositions_;
    };
}  // namespace bgonav
