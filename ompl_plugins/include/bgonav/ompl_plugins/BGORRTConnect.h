#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/geometric/planners/PlannerIncludes.h>

#include "bgonav/ompl_plugins/BGOSettings.h"
#include "bgonav/ompl_plugins/GoalAttraction.h"
#include "bgonav/ompl_plugins/PositionAccess.h"

namespace bgonav
{
    /**
       @anchor gBGORRTConnect
       @par Short description
       BGO-RRT-Connect (thesis §4.2, NOTES §6): RRT-Connect whose extension step in each tree is attracted
       toward the other tree, followed by greedy pruning, corner tightening and a clamped cubic B-spline (as
       BGORRT).

       @par Details
       - Trees alternate as in RRT-Connect (the alternation survives repeated solve() calls). The extension step
         of the active tree is P_new = P_near + μ û(P_rand − P_near) + w α û(P_target − P_near), rescaled to μ;
         the connect step of the other tree stays the greedy, unattracted RRT-Connect step.
       - `attraction_target`: "root" (default, NOTES §6): the start tree is attracted to the nearest goal-tree
         root (a goal state), the goal tree to the nearest start. "nearest": toward the nearest node of the
         opposite tree (thesis §4.2 wording; one more nearest-neighbour query per extension).
       - Completeness: one AttractionSchedule per tree (GoalAttraction.h); failed extensions decay w by
         `attraction_decay`, progress toward the target restores it.
       - The connect loop queries the nearest-neighbour structure only for its first step: after a step toward the
         target that ends strictly closer to it than the node it grew from (which was the nearest of the whole
         tree), the new node is the tree's nearest, so the query would return it. Same tree, same path as with
         the queries; on T3 the queries were 55 % of the solve time (callgrind).
       - Kinematic constraints are enforced on every edge of both trees and at the junction of the two trees
         (turn angle); the goal tree checks its edges in path order, so its constraints hold on the path.
       - Mirrors the RRT-Connect fixes made after OMPL 1.5.2: intermediate states (not used here) cannot be
         reversed, `startTree_` is a member, the TreeGrowingInfo side is restored after a TRAPPED connect,
         INVALID_GOAL when no goal state is valid, and no approximate solutions from the goal tree (in fact
         none at all: specs().approximateSolutions is false).
       - `graph_neighbors` (0 = off, the default: the path is the trees' own, as in the thesis) and `explore_factor`
         (1 = return at the first connection): an addition for large maps with many routes. The trees' path is
         one branch of random trees and post-processing only shortens it within its homotopy class (GPPC
         AcrosstheCape: 1.21x the optimum in the median). With graph_neighbors = k, the path is instead the
         shortest over both trees' states joined to their k nearest in each tree (ExploredGraph, lazily checked);
         with explore_factor = f the trees first keep growing to f times their size at the first connection.
         Measured in benchmarks/anytime_benchmark (docs/anytime.md): on AcrosstheCape k = 6, f = 4 (the
         "large-map setting") reach 5 % of the optimum in most runs in 0.45-0.6 s; on small maps the first path
         is already within 5 % and the graph costs more than it gains, hence off by default.
       - `anytime` (off by default): one setting for maps of both kinds. The first connection's processed path is
         reported at once, as without it; then the trees grow on and the graph is searched each time they grow by
         `anytime_growth` (1.25), every shorter path reported through the intermediate-solution callback (and
         added to the problem definition), until the termination condition
         or a satisfied optimization objective ends the solve (as RRT* and BIT* run). The graph is kept between
         searches: new states join it with their neighbours, checked edges are not checked again.
       - Goals: any GoalSampleableRegion (GoalState, GoalStates, GoalLazySamples); other goals give
         UNRECOGNIZED_GOAL_TYPE, as RRTConnect does.
       - Trees: on a plain RealVectorStateSpace each tree is an EuclideanNearestNeighbors (a contiguous scan while
         small, a GNAT past 512 states), elsewhere OMPL's default structure; setNearestNeighbors() chooses another.
         Both are exact and draw OMPL's seeds alike, so a seed grows the same trees either way. Median first path
         against the GNAT's (anytime_benchmark, 100-200 runs each, alternated): T3 (range 2) 0.46-0.48 ms against
         0.97-1.02, T1 0.10-0.16 against 0.14-0.21, AR0011SR's held-out query (78 states in the median) 0.60
         against 0.68, den312d 0.26 against 0.28.

       @par External documentation
       J. Kuffner and S.M. LaValle, RRT-connect: An efficient approach to single-query path planning, ICRA 2000,
       and the bgo-nav thesis §4.2.
    */
    class BGORRTConnect : public ompl::base::Planner
    {
    public:
        explicit BGORRTConnect(const ompl::base::SpaceInformationPtr &si);
        ~BGORRTConnect() override;

        using ompl::base::Planner::solve;
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void clear() override;
        void setup() override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        void setRange(double range) { settings_.setRange(range); }
        double getRange() const { return settings_.getRange(); }
        void setAttraction(double alpha) { settings_.setAttraction(alpha); }
        double getAttraction() const { return settings_.getAttraction(); }
        /** \brief Probability of extending toward a goal sample (start tree) or start (goal tree). */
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
        /** \brief "root" or "nearest"; anything else is refused (OMPL_ERROR, old value kept). */
        void setAttractionTarget(const std::string &mode) { trySetAttractionTarget(mode); }
        std::string getAttractionTarget() const { return attractToNearest_ ? "nearest" : "root"; }

        /** \brief Neighbours per explored state in the graph searched after the trees connect (0 = off: the
            path is the trees' own, as in the thesis). See shortestExploredPath(). */
        void setGraphNeighbors(unsigned int k) { graphNeighbors_ = k; }
        unsigned int getGraphNeighbors() const { return graphNeighbors_; }
        /** \brief With graph_neighbors > 0: after the first connection, keep growing both trees (and connecting
            them) until they hold explore_factor times the states they held then, so that the graph search has
            more routes to choose from (1 = stop at the first connection). Counted in states, not time, so the
            same seed gives the same path. The first connection's processed path is added to the problem
            definition before the exploration and the graph's only if shorter, so a time limit that ends the
            exploration still leaves a processed path. Refused (false, OMPL_ERROR, old value kept) below 1 or not finite. */
        bool setExploreFactor(double factor);
        double getExploreFactor() const { return exploreFactor_; }
        /** \brief Anytime mode (off by default): after the first connection's processed path, the trees keep
            growing until the termination condition (or until the problem's optimization objective is satisfied),
            and each time they hold explore_factor x g^i times the states they held at the first connection
            (g = anytime_growth, i = 0, 1, 2, ...) the shortest path over the explored graph is processed and
            reported if shorter:
            added to the problem definition and passed to its intermediate-solution callback, as RRT* and BIT* do.
            Needs graph_neighbors > 0 (setup() sets kAnytimeGraphNeighbors when it is 0); off under kinematic
            constraints, like the graph. Stages are counted in states, so the same seed gives the same sequence
            of paths; which of them a time limit lets through depends on the machine. */
        void setAnytime(bool anytime) { anytime_ = anytime; }
        bool getAnytime() const { return anytime_; }
        /** \brief Growth of the trees between two searches of anytime mode (default 1.25: on Berlin_0_256's first
            validation query, 10 runs, 2 / 1.4 / 1.2 / 1.1 reached 5 % in a median 270 / 204 / 146 / 236 ms; on
            AcrosstheCape 2 and 1.25 were level). Refused (false, OMPL_ERROR, old value kept) at or below 1 or not
            finite. */
        bool setAnytimeGrowth(double growth);
        double getAnytimeGrowth() const { return anytimeGrowth_; }
        /** \brief graph_neighbors that setup() uses for anytime mode when none is set (the large-map setting's k). */
        static constexpr unsigned int kAnytimeGraphNeighbors = 6;
        unsigned long failedExtensions() const { return failedExtensions_; }

        /** \brief Keep both trees in NN, an OMPL nearest-neighbour structure (ompl::NearestNeighborsGNAT, ...),
            instead of the default (allocTreeNearestNeighbors: EuclideanNearestNeighbors on a RealVectorStateSpace).
            Clears the planner, as RRTConnect's does. */
        template <template <typename T> class NN>
        void setNearestNeighbors()
        {
            if ((tStart_ && tStart_->size() != 0) || (tGoal_ && tGoal_->size() != 0))
                OMPL_WARN("Calling setNearestNeighbors will clear all states.");
            clear();
            tStart_ = std::make_shared<NN<Motion *>>();
            tGoal_ = std::make_shared<NN<Motion *>>();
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
            const ompl::base::State *root{nullptr};
            ompl::base::State *state{nullptr};
            Motion *parent{nullptr};
        };
        using TreeData = std::shared_ptr<ompl::NearestNeighbors<Motion *>>;

        struct TreeGrowingInfo
        {
            ompl::base::State *xstate;
            Motion *xmotion;
            bool start;
            /** \brief Distance from the tree node the last step grew from to the target of that step. */
            double nearestDistance{std::numeric_limits<double>::infinity()};
        };

        enum GrowState
        {
            TRAPPED,
            ADVANCED,
            REACHED
        };

        bool trySetAttractionTarget(const std::string &mode);
        void freeMemory();
        double distanceFunction(const Motion *a, const Motion *b) const
        {
            return si_->distance(a->state, b->state);
        }
        /** \brief One step of tree toward rmotion; attracted when `attract` (the extension step). `nearest`, when
            given, must be the tree's nearest node to rmotion (the connect loop knows it; see solve()). */
        GrowState growTree(TreeData &tree, TreeGrowingInfo &tgi, Motion *rmotion, bool attract,
                           Motion *nearest = nullptr);
        /** \brief Kinematic test of the edge between from (a tree node) and to (its new child), in path order. */
        bool edgeAllowed(const Motion *from, const ompl::base::State *to) const;
        /** \brief Turn at the junction of the two trees (startMotion and goalMotion hold the same state). */
        bool junctionAllowed(const Motion *startMotion, const Motion *goalMotion) const;
        /** \brief The graph over the explored states of one solve() call, grown at each search. */
        struct ExploredRoadmap;
        /** \brief Replaces path (the trees' own, startMotion -> goalMotion the junction) by the shortest path over
            both trees' states joined to their graphNeighbors_ nearest in each tree (ExploredGraph, lazily
            checked). States added to the trees since the last call on roadmap join it with their neighbours;
            edges it checked before are not checked again. Never longer; left unchanged (false) if ptc fires
            (the roadmap is then incomplete and must not be searched again), and also (false) if the shortest
            route is no shorter than path or than the route the previous call returned: that is the same route,
            and post-processing, which is deterministic, would only make the same path again. On forest0
            processing a path costs about 0.6 ms (corner tightening 0.4, smoothing 0.2) against 0.1-0.5 ms for a
            search, and consecutive anytime stages often find the same route. */
        bool shortestExploredPath(ExploredRoadmap &roadmap, ompl::geometric::PathGeometric &path,
                                  const Motion *startMotion, const Motion *goalMotion,
                                  const ompl::base::PlannerTerminationCondition &ptc);
        /** \brief The trees' own path through the connection startMotion -> goalMotion (same state kept once). */
        std::shared_ptr<ompl::geometric::PathGeometric> treePath(const Motion *startMotion,
                                                                 const Motion *goalMotion) const;
        /** \brief Attraction target for an extension from nmotion of the given tree (nullptr: none). */
        const ompl::base::State *attractionTarget(const Motion *nmotion, bool startSide) const;

        BGOSettings settings_;
        bool attractToNearest_{false};
        ompl::base::StateSamplerPtr sampler_;
        TreeData tStart_;
        TreeData tGoal_;
        std::vector<const ompl::base::State *> startRoots_;
        std::vector<const ompl::base::State *> goalRoots_;
        AttractionSchedule startSchedule_;
        AttractionSchedule goalSchedule_;
        std::unique_ptr<PositionAccess> position_;
        bool startTree_{true};
        /** \brief Every connection of the trees (start-tree motion, goal-tree motion: a valid motion in path
            order), in the order found. */
        std::vector<std::pair<Motion *, Motion *>> bridges_;
        unsigned long failedExtensions_{0};
        /// si validates states and motions exactly on one World (set by solve(); see exactWorldValidation).
        bool exactValidation_{false};
        unsigned int graphNeighbors_{0};
        double exploreFactor_{1.};
        bool anytime_{false};
        double anytimeGrowth_{1.25};
        ompl::RNG rng_;
    };
}  // namespace bgonav
