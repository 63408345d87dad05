#pragma once

#include <vector>

#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/geometric/planners/PlannerIncludes.h>

#include "bgonav/ompl_plugins/BGOSettings.h"
#include "bgonav/ompl_plugins/GoalAttraction.h"
#include "bgonav/ompl_plugins/PositionAccess.h"

namespace bgonav
{
    /**
       @anchor gBGORRT
       @par Short description
       BGO-RRT: an RRT whose extension step is attracted toward the goal (thesis §3.2.1, docs/thesis.md §6), followed by
       greedy pruning (§3.2.2), corner tightening (tightenCorners(), an addition: param `tighten`, default on;
       pruning keeps only tree vertices, which lie off the obstacle corners, and tightening pulls the polyline
       taut around them, docs/design.md) and a clamped
       cubic B-spline (§3.2.3) of the solution. The UAV kinematic
       constraints of §2.4 (docs/thesis.md §9) are enforced on every tree edge.

       @par Details
       - Extension: P_new = P_near + μ û(P_rand − P_near) + w α û(P_goal − P_near), rescaled to |P_new − P_near| = μ,
         on the position part of the state (RealVector 2/3, SE2, SE3; orientation interpolated toward the sample).
         P_goal is the nearest goal state taken so far from `pis_.nextGoal()` (GoalState, GoalStates, any
         GoalSampleableRegion, GoalLazySamples as samples arrive). With a goal that cannot be sampled the
         planner logs it and runs plain RRT extension.
       - Completeness: w comes from an AttractionSchedule (see GoalAttraction.h): it decays by
         `attraction_decay` on every failed extension and is restored on progress toward the goal, so a trap that
         must first be left away from the goal degrades the planner to plain RRT until it gets out.
       - Each new node within μ of a goal state tries an explicit straight connection to it (OMPL's default goal
         threshold is 2.2e-16, so an attracted step would never land on the goal by chance).
       - Under kinematic limits a goal sample closes from the nearest node within μ whose closing edge the limits
         allow; if there is none, it becomes an approach point: a random point one allowed closing edge before
         the goal (length in [L, μ], elevation within the climb limit), stepped onto from a nearby node from
         which the turn into the closing edge is allowed. Without this the node nearest the goal, facing the
         wrong way, took every goal sample and the tree could circle the goal for seconds.
       - Approximate solutions: yes. If time runs out, the branch closest to the goal is returned as
         APPROXIMATE_SOLUTION (TIMEOUT when the tree never grew beyond the start).
       - Kinematic constraints on the returned path: on the pruned polyline every constraint holds, except that the
         final segment into the goal is exempt from the minimum segment length (it ends the flight; without the
         exemption nodes piling up within L of the goal could never close); the B-spline
         samples keep the climb and turn limits (checked per chord) but are exempt from the minimum segment length.
       - The termination condition is polled in every loop, pruning and smoothing included; when it fires during
         post-processing the best valid path so far is returned.
       - The tree: an EuclideanNearestNeighbors on a plain RealVectorStateSpace, OMPL's default structure
         elsewhere (as BGORRTConnect; setNearestNeighbors() chooses another).

       @par External documentation
       The bgo-nav thesis, "BGO-RRT and BGO-RRT-Connect", sections 3.2–3.3 (docs/thesis.md).
    */
    class BGORRT : public ompl::base::Planner
    {
    public:
        explicit BGORRT(const ompl::base::SpaceInformationPtr &si);
        ~BGORRT() override;

        using ompl::base::Planner::solve;
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void setup() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** \brief Step μ (0 = auto in setup()). */
        void setRange(double range) { settings_.setRange(range); }
        double getRange() const { return settings_.getRange(); }
        /** \brief Attraction α (0 = equal to the range). */
        void setAttraction(double alpha) { settings_.setAttraction(alpha); }
        double getAttraction() const { return settings_.getAttraction(); }
        void setGoalBias(double bias) { settings_.setGoalBias(bias); }
        double getGoalBias() const { return settings_.getGoalBias(); }
        void setAttractionDecay(double decay) { settings_.setAttractionDecay(decay); }
        double getAttractionDecay() const { return settings_.getAttractionDecay(); }
        void setPrune(bool prune) { settings_.setPrune(prune); }
        bool getPrune() const { return settings_.getPrune(); }
        /** \brief Corner cutting after pruning (tightenCorners(); an addition to the thesis). */
        void setTighten(bool tighten) { settings_.setTighten(tighten); }
        bool getTighten() const { return settings_.getTighten(); }
        void setSmooth(bool smooth) { settings_.setSmooth(smooth); }
        bool getSmooth() const { return settings_.getSmooth(); }
        /** \brief See BGOSettings::setClearanceMargin (parameter clearance_margin). */
        bool setClearanceMargin(double margin) { return settings_.setClearanceMargin(margin); }
        double getClearanceMargin() const { return settings_.getClearanceMargin(); }
        /** \brief Stage times of post-processing are added to *times (null = off); for benchmarks. */
        void setPostProcessingTimes(PostProcessingTimes *times) { settings_.setPostProcessingTimes(times); }
        void setMaxTurnAngle(double degrees) { settings_.setMaxTurnAngle(degrees); }
        double getMaxTurnAngle() const { return settings_.getMaxTurnAngle(); }
        void setMinSegmentLength(double length) { settings_.setMinSegmentLength(length); }
        double getMinSegmentLength() const { return settings_.getMinSegmentLength(); }
        void setMaxClimbAngle(double degrees) { settings_.setMaxClimbAngle(degrees); }
        double getMaxClimbAngle() const { return settings_.getMaxClimbAngle(); }

        /** \brief Number of failed extensions since the last clear() (for measurements). */
        unsigned long failedExtensions() const { return failedExtensions_; }

        /** \brief Keep the tree in NN, an OMPL nearest-neighbour structure (ompl::NearestNeighborsGNAT, ...),
            instead of the default (allocTreeNearestNeighbors: EuclideanNearestNeighbors on a RealVectorStateSpace).
            Clears the planner, as RRT's does. */
        template <template <typename T> class NN>
        void setNearestNeighbors()
        {
            if (nn_ && nn_->size() != 0)
                OMPL_WARN("Calling setNearestNeighbors will clear all states.");
            clear();
            nn_ = std::make_shared<NN<Motion *>>();
            setup();
        }

    protected:
        class Motion
        {
        public:
            Motion() = default;
            explicit Motion(const ompl::base::SpaceInformationPtr &si) : state(si->allocState())
            {
            }
            ompl::base::State *state{nullptr};
            Motion *parent{nullptr};
        };

        void freeMemory();
        double distanceFunction(const Motion *a, const Motion *b) const
        {
            return si_->distance(a->state, b->state);
        }
        /** \brief The goal state (attraction target) nearest to p, or nullptr. */
        const ompl::base::State *nearestGoalTarget(const ompl::base::State *p) const;
        /** \brief Kinematic test of the edge from → to, given the parent of from (or nullptr). */
        bool edgeAllowed(const Motion *from, const ompl::base::State *to, bool closing = false) const;
        /** \brief Tries a straight edge from motion to the goal target; returns the goal motion or nullptr. */
        Motion *tryConnectToGoal(Motion *motion, const ompl::base::State *target);
        /** \brief Under kinematic limits: the nearest node within mu of a goal sample whose closing edge the
            limits allow, or nullptr. */
        Motion *closingParent(Motion *goalSample, double mu);
        /** \brief Moves a goal sample back to a random point from which a closing edge of length at most mu keeps
            the climb limit. */
        void sampleApproachPoint(ompl::base::State *goalSample, double mu);
        /** \brief Under kinematic limits: the nearest node within mu of an approach point that may step onto it
            and from which the closing edge to goal would keep the turn limit, with the motion onto it checked, or
            nullptr. */
        Motion *approachParent(Motion *approach, const Eigen::Vector3d &goal, double mu);
        void takeGoalTargets(bool force);

        BGOSettings settings_;
        std::shared_ptr<ompl::NearestNeighbors<Motion *>> nn_;
        ompl::base::StateSamplerPtr sampler_;
        std::unique_ptr<PositionAccess> position_;
        std::vector<ompl::base::State *> goalTargets_;
        std::vector<Motion *> closingCandidates_;
        AttractionSchedule schedule_;
        Motion *lastGoalMotion_{nullptr};
        unsigned long failedExtensions_{0};
        bool fallbackReported_{false};
        ompl::RNG rng_;
    };
}  // namespace bgonav
