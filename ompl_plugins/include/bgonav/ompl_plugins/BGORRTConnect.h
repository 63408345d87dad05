#pragma once

#include <limits>
#include <stdexcept>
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
       BGO-RRT-Connect is RRT-Connect whose extension step is attracted toward the other tree, followed by the
       BGO post-processing of its path: greedy pruning, corner tightening and a clamped cubic B-spline (as
       BGORRT). Use it as any OMPL planner: `auto planner = std::make_shared<BGORRTConnect>(si);`, set its
       parameters (range, attraction, attraction_target, ...) through setters or params(), then solve().

       @par Details
       - The two trees alternate as in RRT-Connect. The extension step of the active tree is
         P_new = P_near + μ û(P_rand − P_near) + w α û(P_target − P_near), rescaled to length μ; the connect
         step of the other tree is RRT-Connect's greedy, unattracted step.
       - `attraction_target` "root" (the default, docs/thesis.md, decision 6) attracts each tree to the
         nearest root of the other (a goal state for the start tree, a start for the goal tree); "nearest"
         attracts it to the nearest node of the other tree, as the thesis words it.
       - An AttractionSchedule per tree keeps the planner probabilistically complete: failed extensions decay
         the weight w, progress toward the target restores it.
       - Kinematic constraints (BGOSettings) hold on every edge of both trees and at their junction.
       - `graph_neighbors` k > 0 replaces the trees' path by the shortest path over both trees' states joined
         to their k nearest in each tree (ExploredGraph, lazily checked); `explore_factor` f > 1 first grows the
         trees on to f times their size at the first connection. Both are off by default.
       - `anytime` reports the first connection's path at once, then keeps growing the trees and searches the
         graph each time they grow by `anytime_growth`, reporting every shorter path through the problem
         definition and its intermediate-solution callback, as RRT* and BIT* do.
       - Goals: any GoalSampleableRegion; approximate solutions are not reported.
       - On a plain RealVectorStateSpace the trees are EuclideanNearestNeighbors; setNearestNeighbors()
         chooses another structure. Either gives the same trees for the same seed.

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
        /** \brief k of the explored graph, at most 100000 (std::invalid_argument otherwise): the k-nearest query
            reserves k entries, and no tree query needs more. */
        void setGraphNeighbors(unsigned int k)
        {
            if (k > 100000)
                throw std::invalid_argument("graph_neighbors must be at most 100000, got " + std::to_string(k));
            graphNeighbors_ = k;
        }
        unsigned int getGraphNeighbors() const { return graphNeighbors_; }
        /** \brief With graph_neighbors > 0, keep growing both trees after the first connection until they hold
            explore_factor times the states they held then, so the graph search has more routes (1 = stop at the
            first connection). Counted in states, not time, so a run does not depend on the machine. Refused
            (false, OMPL_ERROR, old value kept) below 1 or not finite. */
        bool setExploreFactor(double factor);
        double getExploreFactor() const { return exploreFactor_; }
        /** \brief Anytime mode (off by default): after the first path, grow on until the termination condition
            and search the graph whenever the trees reach explore_factor x anytime_growth^i times their size at
            the first connection, reporting each shorter path. Needs graph_neighbors > 0 (setup() uses
            kAnytimeGraphNeighbors when it is 0); off under kinematic constraints, like the graph. */
        void setAnytime(bool anytime) { anytime_ = anytime; }
        bool getAnytime() const { return anytime_; }
        /** \brief Growth of the trees between two searches of anytime mode (default 1.25). Refused (false,
            OMPL_ERROR, old value kept) at or below 1 or not finite. */
        bool setAnytimeGrowth(double growth);
        double getAnytimeGrowth() const { return anytimeGrowth_; }
        /** \brief graph_neighbors that setup() uses for anytime mode when none is set (the large-map setting's k). */
        static constexpr unsigned int kAnytimeGraphNeighbors = 6;
        unsigned long failedExtensions() const { return failedExtensions_; }

        /** \brief Step adaptation (an addition to the thesis): each tree's step starts at the range; an extension
            that is blocked (invalid motion, bounds, kinematic refusal) multiplies that tree's step by step_shrink,
            down to step_floor times the space's maximum extent (or the minimum segment length if that is more;
            never above the range), and each added state multiplies it by step_growth, up to the range again.
            The attraction α scales with the step, and the connect phase steps at the connecting tree's current
            step. Only until the first connection of a solve() call: the exploration after it (explore_factor,
            anytime mode) grows at the range, whose spread-out states give the graph search its routes. A range
            at or below the floor (a small range chosen for a map with narrow passages or traps, where short
            steps would slow the exploration) is never adapted. With the automatic range (a fifth
            of the extent) among many obstacles the step settles where extensions pass between them, so the
            trees follow the straight line between the obstacles instead of detouring around the free regions
            that long steps need: on random forests the first connection's route is much more often the
            shortest one (docs/forest_first_path.md). step_shrink = 1 switches it off (the thesis's fixed step).
            Refused (false, OMPL_ERROR, old value kept) outside (0, 1]. */
        bool setStepShrink(double shrink);
        double getStepShrink() const { return stepShrink_; }
        /** \brief See setStepShrink(); refused below 1 or not finite. */
        bool setStepGrowth(double growth);
        double getStepGrowth() const { return stepGrowth_; }
        /** \brief See setStepShrink(): the smallest step as a fraction of the space's maximum extent; refused
            outside (0, 1] (a floor of 0 would let the steps, and with them the trees' progress, vanish). */
        bool setStepFloor(double fraction);
        double getStepFloor() const { return stepFloor_; }
        static constexpr double kDefaultStepShrink = 0.6;
        static constexpr double kDefaultStepGrowth = 2.;
        static constexpr double kDefaultStepFloor = 0.04;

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
        /** \brief Replaces path (the trees' own; startMotion -> goalMotion is the junction) by the shortest path
            over the explored graph, which new tree states join with their graphNeighbors_ nearest in each tree.
            Returns false, leaving path unchanged, if ptc fires (the roadmap is then incomplete and must not be
            searched again) or if the route found is no shorter than path or the previous call's route (it is
            the same route, and post-processing it again would give the same path). */
        bool shortestExploredPath(ExploredRoadmap &roadmap, ompl::geometric::PathGeometric &path,
                                  const Motion *startMotion, const Motion *goalMotion,
                                  const ompl::base::PlannerTerminationCondition &ptc);
        /** \brief The trees' own path through the connection startMotion -> goalMotion (same state kept once). */
        std::shared_ptr<ompl::geometric::PathGeometric> treePath(const Motion *startMotion,
                                                                 const Motion *goalMotion) const;
        /** \brief Attraction target for an extension from nmotion of the given tree (nullptr: none). */
        const ompl::base::State *attractionTarget(const Motion *nmotion, bool startSide) const;

        /** \brief What one solve() call carries between its iterations. */
        struct SolveContext;
        enum class Iteration
        {
            Continue,  ///< go on growing
            Done,      ///< the trees connected and the call's path is due
            NoGoal     ///< no valid goal state could be sampled
        };
        /** \brief One iteration of solve(): a goal state if due, an extension of the active tree, and the
            other tree's connect step toward the new node. */
        Iteration iterate(SolveContext &ctx);
        /** \brief A new root of tree holding a copy of state, also listed in roots. */
        Motion *addRoot(TreeData &tree, std::vector<const ompl::base::State *> &roots, const ompl::base::State *state);
        /** \brief The attracted extension step of tree toward a sample (goal-biased toward the other tree's
            roots); the new node, or nullptr when the step failed. adaptStep: update the tree's step
            (setStepShrink()). */
        Motion *extendActiveTree(TreeData &tree, TreeGrowingInfo &tgi, Motion *rmotion, bool adaptStep);
        /** \brief The step that step adaptation does not go below (setStepFloor()). */
        double smallestStep() const;
        /** \brief Declares step_shrink, step_growth and step_floor in params_ (BGORRTConnectStepAdaptation.cpp). */
        void declareStepAdaptationParams();
        /** \brief RRT-Connect's connect loop: tree steps greedily toward rmotion until it reaches it or is
            trapped. */
        GrowState connectTree(TreeData &tree, TreeGrowingInfo &tgi, Motion *rmotion,
                              const ompl::base::PlannerTerminationCondition &ptc);
        /** \brief Records a connection of the two trees; true when solve() should stop growing (no graph, or
            the exploration reached its size). */
        bool onConnection(SolveContext &ctx, Motion *startMotion, Motion *goalMotion);
        /** \brief Adds path to the problem definition and tells the intermediate-solution callback, if it is
            shorter than every path this call reported before. */
        void report(SolveContext &ctx, const std::shared_ptr<ompl::geometric::PathGeometric> &path);
        /** \brief Processes and reports the path through this call's first connection (the explored graph's when
            the graph is on). */
        void reportConnectionPath(SolveContext &ctx);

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
        double stepShrink_{kDefaultStepShrink};
        double stepGrowth_{kDefaultStepGrowth};
        double stepFloor_{kDefaultStepFloor};
        // Each tree's current step (μ after shrinking and growing), reset to the range by solve().
        double startStep_{0.}, goalStep_{0.};
        double exploreFactor_{1.};
        bool anytime_{false};
        double anytimeGrowth_{1.25};
        ompl::RNG rng_;
    };
}  // namespace bgonav
