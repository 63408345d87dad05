#pragma once

#include <memory>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/RandomNumbers.h>

namespace bgonav
{
    /**
       @anchor bgonavAPFRRT
       @par Short description
       RRT whose extension direction follows an artificial potential field (the thesis's reference [57],
       with the field of its section 2.3). From the tree node P nearest to a random sample P_rand (the goal
       with probability goal_bias), the new node is

           P_new = P + mu * unit( unit(P_rand - P) + F_att(P) + F_rep(P) ),

       with F_att = alpha (P_g - P) (the negative gradient of U_att = alpha D^2 / 2) and, when the clearance
       D(P) is below the influence distance D0, F_rep = lambda (1/D - 1/D0) / D^2 * grad D (the negative
       gradient of U_rep = lambda (1/D - 1/D0)^2 / 2). D is the validity checker's clearance() and grad D a
       central finite difference of it; without a clearance (checker reports none and returns 0) the
       repulsion is switched off with a warning. A node within mu of a goal state tries a straight motion
       to it (so a point goal is reached exactly). Works on RealVectorStateSpace of any dimension.
       Random samples are drawn uniformly in the bounds from the member ompl::RNG (not from a separate
       state sampler), so setLocalSeed() or ompl::RNG::setSeed() fixes a run. When the time runs out
       without a path, solve() returns TIMEOUT.

       @par External documentation
       O. Khatib, Real-time obstacle avoidance for manipulators and mobile robots, IJRR 5(1):90-98, 1986.
       DOI: 10.1177/027836498600500106<br>
       S. M. LaValle, Rapidly-exploring random trees: a new tool for path planning, TR 98-11, 1998.
    */
    /** \brief RRT steered by an artificial potential field */
    class APFRRT : public ompl::base::Planner
    {
    public:
        explicit APFRRT(const ompl::base::SpaceInformationPtr &si);
        ~APFRRT() override;

        using ompl::base::Planner::solve;
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void setup() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** \brief Step length mu (metres); 0 = automatic (SelfConfig: 20 % of the space's maximum extent). */
        void setRange(double range);
        double getRange() const
        {
            return range_;
        }
        /** \brief Probability of sampling the goal instead of a uniform state, in [0, 1]. */
        void setGoalBias(double bias);
        double getGoalBias() const
        {
            return goalBias_;
        }
        /** \brief Attractive gain alpha (1/m, >= 0): at a distance of 1/alpha the attraction equals the
            random unit direction. */
        void setAttraction(double alpha);
        double getAttraction() const
        {
            return attraction_;
        }
        /** \brief Repulsive gain lambda (>= 0). */
        void setRepulsion(double lambda);
        double getRepulsion() const
        {
            return repulsion_;
        }
        /** \brief Influence distance D0 of the obstacles (metres); 0 = automatic (equal to the range). */
        void setInfluence(double d0);
        double getInfluence() const
        {
            return influence_;
        }

        /** \brief Seeds this planner's random number generator. */
        void setLocalSeed(std::uint_fast32_t seed)
        {
            rng_.setLocalSeed(seed);
        }
        /** \brief Tree nodes whose growth step was bent by a non-zero repulsive force. */
        std::uint64_t getRepelledSteps() const
        {
            return repelledSteps_;
        }

    private:
        struct Motion
        {
            ompl::base::State *state{nullptr};
            Motion *parent{nullptr};
        };

        double distanceFunction(const Motion *a, const Motion *b) const
        {
            return si_->distance(a->state, b->state);
        }
        void freeMemory();
        /** \brief The total potential force at s, written into force (dimension values). */
        void potentialForce(const ompl::base::State *s, const double *target, std::vector<double> &force);
        Motion *tryGoalConnection(Motion *m);

        double range_{0.0};
        double goalBias_{0.05};
        double attraction_{0.02};
        double repulsion_{1.0};
        double influence_{0.0};

        bool repulsionEnabled_{true};
        std::uint64_t repelledSteps_{0};
        std::shared_ptr<ompl::NearestNeighbors<Motion *>> nn_;
        std::vector<const ompl::base::State *> goalStates_;
        Motion *lastGoalMotion_{nullptr};
        ompl::base::State *probe_{nullptr};
        ompl::RNG rng_;
    };
}  // namespace bgonav
