#pragma once

#include <limits>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

namespace bgonav
{
    /** \brief The state among candidates nearest to p under si's distance (the first of equally near ones),
        nullptr when there are none. The BGO planners use it to pick the root a tree is attracted to. */
    template <typename StatePointer>
    const ompl::base::State *nearestState(const ompl::base::SpaceInformation &si, const ompl::base::State *p,
                                          const std::vector<StatePointer> &candidates)
    {
        const ompl::base::State *best = nullptr;
        double bestDistance = std::numeric_limits<double>::infinity();
        for (const ompl::base::State *candidate : candidates)
        {
            const double d = si.distance(p, candidate);
            if (d < bestDistance)
            {
                bestDistance = d;
                best = candidate;
            }
        }
        return best;
    }

    /** \brief Appends to path the states from the root of motion's tree down to motion, in that order.
        Motion: a tree node with `state` and `parent` members, as in OMPL's tree planners. */
    template <typename Motion>
    void appendFromRoot(ompl::geometric::PathGeometric &path, const Motion *motion)
    {
        // A tree is linked from the leaves up, so the chain is collected first and appended in reverse.
        std::vector<const Motion *> chain;
        for (; motion; motion = motion->parent)
            chain.push_back(motion);
        for (auto it = chain.rbegin(); it != chain.rend(); ++it)
            path.append((*it)->state);
    }
}  // namespace bgonav
