#pragma once

#include <limits>

#include <Eigen/Core>

namespace bgonav
{
    /** \brief The goal-attracted step of thesis §3.2.1 / docs/thesis.md §6, on positions:
        P_new = P_near + μ û(P_rand − P_near) + α û(P_target − P_near), then rescaled so that
        |P_new − P_near| = μ. A zero vector (P_rand or P_target equal to P_near) contributes nothing.
        Returns false when the combined direction vanishes (the sample pulls exactly against the target). */
    bool attractedStep(const Eigen::Vector3d &near, const Eigen::Vector3d &rand, const Eigen::Vector3d &target,
                       double mu, double alpha, Eigen::Vector3d &out);

    /** \brief Keeps the attraction from costing probabilistic completeness.

        With α >= μ the step of attractedStep() never has a component away from the target
        (û_rand + û_target lies within 90° of û_target), so a tree whose only way out first leads away
        from the goal (a U-shaped trap, a maze) would never leave. The schedule scales α by a weight w:

        - every failed extension (invalid motion, out of bounds, refused by the kinematic constraints,
          vanishing direction) multiplies w by `decay`;
        - every extension that brings the tree closer to its target than it has ever been (progress)
          restores w = 1;
        - below `floor` the weight is 0, i.e. the step is a plain RRT step toward the sample.

        So in free space the planner is the thesis's BGO-RRT; once it is stuck, it degrades to plain
        RRT, which is probabilistically complete, until it makes progress again. decay = 1 switches the
        mechanism off (pure thesis behaviour). One schedule per tree. The default decay 0.5 was chosen with
        `planner_benchmark sweep` (docs/design.md). */
    class AttractionSchedule
    {
    public:
        explicit AttractionSchedule(double decay = 0.5, double floor = 1e-3) : decay_(decay), floor_(floor)
        {
        }

        void setDecay(double decay) { decay_ = decay; }
        double decay() const { return decay_; }

        /** \brief The factor to apply to α now (1, decayed, or 0 below the floor). */
        double weight() const { return weight_ < floor_ ? 0. : weight_; }

        void onFailure() { weight_ *= decay_; }

        /** \brief Reports the distance from a new node to its target; restores the weight on progress. */
        void onNewNode(double distanceToTarget)
        {
            if (distanceToTarget < bestDistance_)
            {
                bestDistance_ = distanceToTarget;
                weight_ = 1.;
            }
        }

        void reset()
        {
            weight_ = 1.;
            bestDistance_ = std::numeric_limits<double>::infinity();
        }

    private:
        double decay_;
        double floor_;
        double weight_{1.};
        double bestDistance_{std::numeric_limits<double>::infinity()};
    };
}  // namespace bgonav
