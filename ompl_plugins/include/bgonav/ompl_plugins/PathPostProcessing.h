#pragma once

#include <chrono>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include "bgonav/ompl_plugins/KinematicConstraints.h"

namespace bgonav
{
    /** \brief Greedy pruning of thesis §3.2.2 / docs/thesis.md §7, on any path of a supported space (PositionAccess).

        Deterministic: from the last state, connect to the farthest earlier state (lowest index) whose straight
        motion passes `si->checkMotion`, make that the current state, repeat until the first state. A shortcut
        is also refused if it breaks a kinematic constraint: its length (except for the segment into the goal, as in
        checkKinematics) and climb, the turn at its end (with the
        segment already kept after it) and the turn at its start (with the original segment before it), so the
        original segment is always a feasible fallback and pruning never creates a violation that the input did
        not have. The result is never longer than the input (triangle inequality; checked). A shortcut must also
        keep clearanceMargin from invalid states (MarginMotionCheck); 0 = the plain motion check.

        Polls ptc before every vertex; when it fires, the part pruned so far is joined to the untouched rest of
        the input (still valid) and false is returned. Returns true when pruning ran to completion. */
    bool greedyPrune(ompl::geometric::PathGeometric &path, const KinematicConstraints &constraints = {},
                     const ompl::base::PlannerTerminationCondition &ptc =
                         ompl::base::plannerNonTerminatingCondition(),
                     double clearanceMargin = 0.);

    /** rief Deterministic corner cutting after greedyPrune() (not in the thesis; an addition): each interior vertex v between u and w is replaced by P = v + t(u − v) and Q = v + t(w − v)
        with the largest t in (0, 1) found by bisection for which P → Q passes `si->checkMotion` (with
        clearanceMargin kept from invalid states, MarginMotionCheck) and the
        kinematic constraints (length of the three new segments, turns at P and Q, climb). Greedy pruning only
        keeps tree vertices, which lie off the obstacle corners; cutting the corners pulls the polyline taut
        around them. The bisection stops at a resolution of 5e-4 of the input length (distance along the shorter leg),
        and the smallest useful cut is tested first, so a corner that is already taut costs one motion check.
        `rounds` passes, each followed by a linear pass that drops vertices whose neighbours see each other (O(n)
        motion checks, where a full greedyPrune() per round would cost O(n^2));
        stops early when a pass gains less than the resolution. Never lengthens the path;
        keeps it valid. Returns false if ptc fired (the path is still valid). */
    bool tightenCorners(ompl::geometric::PathGeometric &path, const KinematicConstraints &constraints = {},
                        unsigned int rounds = 4,
                        const ompl::base::PlannerTerminationCondition &ptc =
                            ompl::base::plannerNonTerminatingCondition(),
                        double clearanceMargin = 0.);

    /** \brief The clearance margin value that asks for the automatic choice (resolvedClearanceMargin()). */
    constexpr double kAutoClearanceMargin = -1.;

    /** \brief Wall-clock seconds (steady clock) spent in each post-processing stage, accumulated over calls.
        Filled only when a caller asks for it (PostProcessingSteps::times, BSplineOptions::times, or a planner's
        setPostProcessingTimes()); a null pointer costs one branch per stage. Benchmarks read it to show where
        the first-path time goes. */
    struct PostProcessingTimes
    {
        double prune{0.};
        double tighten{0.};
        double spline{0.};          ///< building and sampling the curve of the first round
        double splineValidity{0.};  ///< checking the first round's chords
        double repair{0.};          ///< every round after the first (sampling and checks)
        double revalidation{0.};    ///< isPathValidInOrder() after a stage, with a sampling validator only
        unsigned long calls{0};     ///< postProcessPath() calls
        unsigned long repairRounds{0};

        double total() const { return prune + tighten + spline + splineValidity + repair + revalidation; }
    };

    /** \brief Adds the steady-clock time of its own lifetime to *slot; does nothing (reads no clock) for null. */
    class StageTimer
    {
    public:
        explicit StageTimer(double *slot) : slot_(slot)
        {
            if (slot_)
                start_ = std::chrono::steady_clock::now();
        }
        ~StageTimer()
        {
            switchTo(nullptr);
        }
        /** \brief Charges the time so far to the current slot and the time from now on to `slot`. */
        void switchTo(double *slot)
        {
            if (!slot_ && !slot)
                return;
            const auto now = std::chrono::steady_clock::now();
            if (slot_)
                *slot_ += std::chrono::duration<double>(now - start_).count();
            slot_ = slot;
            start_ = now;
        }
        StageTimer(const StageTimer &) = delete;
        StageTimer &operator=(const StageTimer &) = delete;

    private:
        double *slot_;
        std::chrono::steady_clock::time_point start_{};
    };

    /** \brief Options of clampedBSplineSmooth(). The curve is sampled adaptively: each span is halved until every
        piece is within chordTolerance of the curve at its parameter midpoint, turns by at most maxSampleTurn
        between its halves and is no longer than maxChordLength. Straight spans (collinear control points, as next
        to a triple control point) become one chord. */
    struct BSplineOptions
    {
        /** \brief Longest chord between consecutive sampled states; 0 = no limit. */
        double maxChordLength{0.};
        /** \brief Largest distance between a chord and the curve at its parameter midpoint; 0 = auto, 2e-4 of the
            polyline length (0.023 m on a 115 m path). */
        double chordTolerance{0.};
        /** \brief Largest turn in degrees between the two halves of a chord; capped at half the max turn angle
            constraint when that is on. */
        double maxSampleTurn{10.};
        /** \brief Upper bound on repair rounds (each raises some control-point multiplicity). */
        unsigned int maxRepairRounds{64};
        /** \brief Distance the curved chords keep from invalid states (MarginMotionCheck); chords of straight
            spans lie on the input polyline and get the plain check (none under exact world validation, where
            the valid input already covers them). */
        double clearanceMargin{0.};
        /** \brief When not null, the time of the spline's stages is added to it. */
        PostProcessingTimes *times{nullptr};
    };

    /** \brief Clamped (open uniform) cubic B-spline of thesis §3.2.3 / docs/thesis.md §8 through the path's vertices as
        control points, evaluated span by span with de Boor's algorithm and sampled adaptively (BSplineOptions)
        into states. The curve starts at the first state and ends at the last (both copied exactly).

        Validity is guaranteed, not hoped for: every chord between consecutive samples must pass
        `si->checkMotion`, satisfy the climb-angle limit, and every sampled vertex the turn-angle limit.
        Where a chord fails, the control points that shape that span get a higher multiplicity (up to 3).
        A triple control point makes the curve pass through it and the spans next to it lie on the
        polyline's own segments, so repeated repair converges to the (valid) input polyline locally while
        staying smooth elsewhere. A repair round re-checks only the chords it changed: spans are evaluated
        from their own control points and knots, so an untouched span gives bit-identical states, whose
        checkMotion answers are remembered. If it still fails (e.g. a discretising motion validator disagreeing with
        itself on sub-segments), or ptc fires, the path is left unchanged and false is returned.

        Orientation of SE2/SE3 states is interpolated along the input path; only positions are fitted.
        The minimum segment length is not applied to the samples (they are dense by design). Implemented in
        BSplineSmoothing.cpp. */
    bool clampedBSplineSmooth(ompl::geometric::PathGeometric &path, const KinematicConstraints &constraints = {},
                              const BSplineOptions &options = {},
                              const ompl::base::PlannerTerminationCondition &ptc =
                                  ompl::base::plannerNonTerminatingCondition());

    /** \brief Evaluates the clamped B-spline of the given degree over control points at u in [0, 1]
        (Cox–de Boor). Exposed for tests. */
    Eigen::Vector3d evaluateClampedBSpline(const std::vector<Eigen::Vector3d> &controlPoints, int degree, double u);
    /** \brief Every motion of the path, in path order, passes si->checkMotion, and its first state is valid. */
    bool isPathValidInOrder(const ompl::geometric::PathGeometric &path);

    /** \brief Which post-processing stages postProcessPath() runs. */
    struct PostProcessingSteps
    {
        bool prune{true};
        bool tighten{true};  ///< only after pruning
        bool smooth{true};
        /** \brief When not null, the time of each stage is added to it. */
        PostProcessingTimes *times{nullptr};
        /** \brief Distance that pruning's shortcuts, tightening's cuts and the spline's chords keep from invalid
            states (resolvedClearanceMargin()); kAutoClearanceMargin picks one from the space information. */
        double clearanceMargin{kAutoClearanceMargin};
    };

    /** \brief The BGO planners' pipeline on any path: greedyPrune(), tightenCorners(), clampedBSplineSmooth().
        A stage whose result fails isPathValidInOrder() is undone (with a warning), so a valid input stays valid
        under the problem's motion validator whatever kind it is. Tightening and smoothing need a space with a
        position (PositionAccess::supports). */
    void postProcessPath(ompl::geometric::PathGeometric &path, const PostProcessingSteps &steps,
                         const KinematicConstraints &constraints = {},
                         const ompl::base::PlannerTerminationCondition &ptc =
                             ompl::base::plannerNonTerminatingCondition());

}  // namespace bgonav
