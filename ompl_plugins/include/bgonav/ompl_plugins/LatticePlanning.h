#pragma once

#include <initializer_list>

#include <ompl/base/Planner.h>

#include "bgonav/ompl_plugins/Lattice.h"
#include "bgonav/ompl_plugins/LatticeGoal.h"

namespace bgonav
{
    /** \brief The part of setup() that the lattice planners (GridSearch, AntColony) share, called after
        Planner::setup(). A space the Lattice does not support is reported with OMPL's error log, naming the
        planner, and nothing else happens (solve() then aborts, see latticePlannerReady). Otherwise an
        automatic resolution (<= 0) is replaced by Lattice::autoResolution of the space bounds, and each
        scratch state that is still null is allocated from the planner's SpaceInformation (the planner frees
        them). Returns whether the space is supported. */
    bool setupLatticePlanner(const ompl::base::Planner &planner, double &resolution,
                             std::initializer_list<ompl::base::State **> scratch);

    /** \brief What a lattice planner's solve() checks first: the space is supported and setup() has
        allocated the scratch states (`scratch` is any one of them). Logs the same error as
        setupLatticePlanner when not; the caller then returns ABORT. */
    bool latticePlannerReady(const ompl::base::Planner &planner, const ompl::base::State *scratch);

    /** \brief The start of a lattice search: `lattice` anchored at the first valid start state of `pis`
        with `resolution` (automatic when <= 0), and `goal` collected for it (LatticeGoal::collect).
        Returns INVALID_START (no valid start), ABORT (the Lattice refused the bounds or resolution),
        INVALID_GOAL (a sampleable goal without a valid state) with OMPL's error log naming the planner, or
        UNKNOWN when the search can begin; `start` is then the anchor state. */
    ompl::base::PlannerStatus anchorLattice(const ompl::base::Planner &planner, ompl::base::PlannerInputStates &pis,
                                            double resolution, const ompl::base::PlannerTerminationCondition &ptc,
                                            Lattice &lattice, LatticeGoal &goal, const ompl::base::State *&start);
}  // namespace bgonav
