#pragma once

#include <memory>
#include <vector>

#include "bgonav/dwa/Critics.h"
#include "bgonav/dwa/DangerGovernor.h"
#include "bgonav/dwa/LocalPlanner.h"
#include "bgonav/dwa/SpaceTimePlanner.h"
#include "bgonav/dwa/StaticEscape.h"
#include "bgonav/dwa/TrajectoryGenerator.h"

namespace bgonav::dwa
{
    /** \brief DWA / EA-DWA. Each step: sub-goal switching; danger assessment (governor caps the window);
        window (period or horizon); v_samples x w_samples targets (+ an exact w = 0 when the window
        crosses it, + the rest of the last plan when its target is still inside the window); rollouts that collide are discarded; each critic's raw scores are normalised over
        the admissible set and the weighted sum is maximised (ties: the first sample in v-major order).
        When nothing fresh is admissible, the rest of the last chosen plan (held until its own horizon, then
        braking) is flown if it is still admissible: it was when chosen, so this keeps the safe-stop condition
        recursively feasible.
        When the governor's slowed or stopped window has no admissible candidate (a mover would hit the
        slowing UAV), the whole reachable window is searched instead (evasive). No admissible candidate at
        all: brake at brake_decel. Extreme zone with the mover closing in (evade_closing): evasive at once.
        Extreme zone otherwise: stop (brake) once per entry into the zone and, when replan_advance
        is on and the straight segment to the next key point keeps clearance > radius, re-target the
        sub-goal to it; once stopped, go on under the controllable zone's cap while still in the zone (a UAV
        that stays stopped while a mover shuttles within r2 of it never arrives). Movers are forecast once per step by a MoverTracker
        (mover_prediction), which learns their tracks across steps. With Config::spacetime_layer a
        SpaceTimePlanner above the DWA decides where to wait and when to go; the DWA gets its timed sub-goal.

        step() runs the stages in the order of DWB's computeVelocityCommands: assessDanger, makeContext (with
        the layer), limitWindow, coreScoringAlgorithm (sampleWindow / admit = scoreTrajectory), then
        bestCandidate and the command. */
    class DwaController : public LocalPlanner
    {
    public:
        DwaController(const Config &config, const ClearanceSource &statics);

        std::string name() const override;
        void reset() override;
        ControlOutput step(const UavState &state, const std::vector<PerceivedObstacle> &movers) override;

        const std::vector<std::unique_ptr<TrajectoryCritic>> &critics() const { return critics_; }

    private:
        /** \brief What the danger stage decides for this step. */
        struct DangerStage
        {
            DangerAssessment danger;
            DangerZone windowZone{DangerZone::Safe};  ///< the zone whose caps the window gets
            bool replanned{false};
        };
        /** \brief What the sampling stage found: the window searched and whether it was the evasive one. */
        struct SamplingStage
        {
            VelocityWindow window;
            std::size_t candidates{0};
            bool evasive{false};
        };

        /** \brief Danger ranges (thesis 4.3.2): the zone, the once-per-entry stop and the re-targeting. */
        DangerStage assessDanger(const UavState &state, const std::vector<PerceivedObstacle> &movers);
        /** \brief The critics' context: sub-goal (from the space-time layer when it has a plan), leg, route;
            layerCap receives the layer's speed cap (+inf without one). */
        CriticContext makeContext(const UavState &state, const std::vector<PerceivedObstacle> &movers,
                                  double &layerCap);
        /** \brief Config::spacetime_layer: re-plans when due and, with a plan, replaces the context's sub-goal
            by the plan's point spacetime_lookahead ahead; returns the speed cap that keeps the UAV from
            arriving early (+inf without a plan; 0 while the plan waits). */
        double applySpaceTimeLayer(const UavState &state, const std::vector<PerceivedObstacle> &movers,
                                   CriticContext &context);
        /** \brief The reachable window capped by the governor, goal_approach, turn_speed_cap and the layer. */
        VelocityWindow limitWindow(const UavState &state, const CriticContext &context, const DangerStage &stage,
                                   const VelocityWindow &reachable, bool evadeNow, double layerCap) const;
        /** \brief Config::turn_speed_cap: the speed at which the sub-goal can still be reached on an arc. */
        double turnSpeedLimit(const UavState &state, const CriticContext &context) const;
        /** \brief Samples the window (then the reachable window, then the rest of the last plan, as needed),
            leaving the admissible candidates and their raw scores in the sample buffers (DWB's
            coreScoringAlgorithm). */
        SamplingStage coreScoringAlgorithm(const UavState &state, const VelocityWindow &window,
                                           const VelocityWindow &reachable, const DangerStage &stage, bool evadeNow);
        /** \brief Normalises the raw scores and returns the index of the best total (ties: the first). */
        std::size_t bestCandidate();
        /** \brief The command when nothing is admissible: brake, or fly the least-bad candidate. */
        void fallbackCommand(const UavState &state, ControlOutput &out);
        /** \brief The command for candidate `best`: ramp toward its target (or brake past its hold phase). */
        void chosenCommand(const UavState &state, std::size_t best, ControlOutput &out);
        /** \brief Rolls out and scores the window's samples, appending the admissible ones; returns how
            many were sampled. */
        std::size_t sampleWindow(const UavState &state, const VelocityWindow &window);
        /** \brief Rolls out (v, w) held for `hold` sub-steps; if admissible, appends it and its critics' raw
            scores to the samples (DWB's scoreTrajectory). scratch_ holds the rollout either way. */
        bool admit(const UavState &state, double v, double w, int hold);
        /** \brief Config::yield_to_movers: best when its rollout ends nearer the sub-goal than the UAV is,
            else the admissible sample with the lowest v (then the lowest |w|). */
        std::size_t yieldingChoice(const UavState &state, std::size_t best);
        /** \brief While escaping a pocket (StaticEscape): the admissible sample that ends facing the escape
            point best, then nearest it. */
        std::size_t escapeChoice(const UavState &state);
        /** \brief Sub-steps of the last plan's hold phase left after one more control period. */
        int remainingHold() const;

        TrajectoryGenerator generator_;
        MoverTracker movers_;
        std::vector<MoverForecast> forecasts_;  ///< this step's forecast of every perceived mover
        DangerGovernor governor_;
        std::vector<std::unique_ptr<TrajectoryCritic>> critics_;
        bool in_extreme_{false};
        bool stop_pending_{false};  ///< entered the extreme zone and not yet stood still
        bool has_previous_{false};
        bool has_origin_{false};
        // The space-time layer (Config::spacetime_layer): its planner, last plan and when it was made.
        SpaceTimePlanner spacetime_;
        SpaceTimePlan plan_;
        bool plan_hindered_{false};  ///< the plan arrives later than it would without movers
        bool plan_detour_{false};    ///< the straight way to the sub-goal was statically blocked when planned
        std::vector<MoverForecast> plan_forecasts_;
        std::size_t steps_taken_{0};  ///< control steps since reset(): the controller's clock is steps x dt
        double plan_time_{-1.0};      ///< controller time of the last search (< 0: none yet)
        std::size_t plan_sub_goal_{0};
        Eigen::Vector2d plan_target_{Eigen::Vector2d::Zero()};
        Eigen::Vector2d origin_{Eigen::Vector2d::Zero()};  ///< where the UAV was when it took its first key point
        StaticEscape escape_;  ///< out of a pocket by a static obstacle (a DWA local minimum)
        // The least-bad rejected candidate (latest first contact, then slowest), for least_bad_fallback.
        int fallback_rank_{-1};
        double fallback_v_{0.0};
        double fallback_w_{0.0};
        // The plan chosen last: its target and how many sub-steps of its hold phase remain. Continuing it keeps
        // the safe-stop condition recursively feasible: a fresh rollout holds its target a full horizon before
        // braking, the rest of the last plan brakes when that plan would have.
        double previous_v_{0.0};
        double previous_w_{0.0};
        int previous_hold_{0};
        int chosen_hold_{0};
        std::vector<int> sample_hold_;
        // Scratch reused across steps (no allocation in the loop once sized).
        Trajectory scratch_;
        std::vector<double> sample_v_, sample_w_;
        std::vector<std::vector<double>> raw_;
        std::vector<double> total_;
    };
}  // namespace bgonav::dwa
