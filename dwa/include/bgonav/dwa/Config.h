#pragma once

#include <string>
#include <utility>
#include <vector>

namespace bgonav::dwa
{
    /** \brief How far ahead the dynamic window reaches: one control period (classic DWA, Fox et al.)
        or the whole prediction horizon (EA-DWA, thesis 4.3.3; Nav2's StandardTrajectoryGenerator). */
    enum class WindowKind
    {
        Period,
        Horizon
    };

    /** \brief How each critic's raw scores are mapped to [0, 1] over the admissible candidates. */
    enum class Normalization
    {
        MinMax,  ///< (s - min) / (max - min); all 1 when every candidate scores the same
        Sum      ///< s / sum(s), the MATLAB-DWA lineage
    };

    /** \brief What the angular-change term Ang measures the end heading against.
        Start: the rollout's start heading (docs/thesis.md, decision 3 literally: penalises any turn within the horizon).
        Path: the bearing of the current global-path leg (previous key point -> sub-goal).
        LineOfSight: the bearing from the UAV's current position to the sub-goal.
        With the thesis weights (a4 = 0.15 > a1 = 0.05) Start outweighs Heading for every turn, so the UAV
        never turns toward an off-axis sub-goal; Path pulls it away again once it has passed a sub-goal it
        missed; LineOfSight is therefore the ea-dwa default (see the report / README deviation). */
    enum class AngularReference
    {
        Start,
        Path,
        LineOfSight
    };

    /** \brief Where a moving obstacle may be at rollout time t, from its perceived centre c, half size h
        and velocity u.
        ConstantVelocity: the box at c + u t (classic DWA; exact for a mover that never turns).
        Reversible: the mover keeps its line of motion and speed but may reverse at any instant, so it may be
        anywhere on [c - u t, c + u t]: the box swept over that segment, bounded by the axis-aligned box of
        centre c and half size h + |u| t (exact for axis-aligned motion, conservative otherwise). A mover that
        goes back and forth along a track does reverse, and the constant-velocity prediction then tells the
        UAV to pass exactly where it comes back.
        Track: what MoverTracker learns of a back-and-forth mover's track (Reversible until something is learnt). */
    enum class MoverPrediction
    {
        ConstantVelocity,
        Reversible,
        Track  ///< learnt from successive detections: see MoverTracker
    };

    enum class Method
    {
        Dwa,  ///< sampling controller (DWA and EA-DWA presets)
        Apf   ///< artificial potential field (thesis 2.3)
    };

    /** \brief Every parameter of the local controllers. Field names are the YAML keys accepted by
        setParameter() (see parameterNames()). Defaults are the thesis's T4 set and the `ea-dwa` preset. */
    struct Config
    {
        std::string preset{"ea-dwa"};
        Method method{Method::Dwa};

        // UAV (scenario `uav:` block)
        double radius{0.5};                      ///< m, disc footprint
        double max_speed{2.0};                   ///< m/s; v in [0, max_speed]
        double max_yaw_rate{0.3490658503988659}; ///< rad/s (pi/9); w in [-max, max]
        double max_accel{0.2};                   ///< m/s^2
        double max_yaw_accel{0.8726646259971648};///< rad/s^2 (5 pi/18)
        double brake_decel{0.0};                 ///< m/s^2 used to stop; 0 means max_accel
        /** \brief m: a predicted pose collides when its surface clearance is <= this (covers the error of an
            approximate ClearanceSource such as DistanceField2D: set it to at least the field's resolution). */
        double collision_margin{0.1};

        // Sampling and prediction
        double dt{0.1};        ///< s, control period
        double horizon{3.0};   ///< s, prediction horizon T
        double sub_step{0.1};  ///< s, rollout integration step
        WindowKind window{WindowKind::Horizon};
        /** \brief Safe-velocity set V_s (thesis 4.3.1): keep only rollouts from whose end the UAV can
            still brake to a standstill clear of the static obstacles. */
        bool safe_stop{true};
        int v_samples{20};
        int w_samples{21};

        // Critic weights (thesis a1..a4); 0 disables a critic
        double heading_weight{0.05};
        double clearance_weight{0.05};
        double velocity_weight{0.35};
        double angular_change_weight{0.15};
        double clearance_cap{0.0};  ///< m; 0 means r1
        Normalization normalization{Normalization::MinMax};
        AngularReference angular_change_reference{AngularReference::LineOfSight};
        /** \brief Cap the window's v at sqrt(2 max_accel d) with d the distance to the last key point
            (the thesis's safe-velocity set V_s applied to the goal), so the UAV can stop there instead of
            orbiting it at full speed (like base_local_planner's dist_to_goal / sim_time cap). */
        bool goal_approach{true};
        /** \brief Cap the window's v so that the current sub-goal is still reachable on an arc of at most
            max_yaw_rate: v <= max_yaw_rate * d / (2 sin|bearing|) (chord of a circle through the UAV, tangent
            to its heading; bearing clamped to 90 deg). Without it the UAV circles a sub-goal it approaches
            off-axis at full speed. Not part of classic DWA (off in the `dwa` preset). */
        bool turn_speed_cap{true};
        /** \brief Cap the window's v so that the UAV can slow, before the coming corners of the key-point route,
            to the speed at which each turn fits within reach_radius of its key point (cornerSpeedLimit). The
            rollouts are constant arcs over the horizon, and Ang spreads a turn over all of it: at speed the UAV
            otherwise takes a corner on a wide arc and runs wide of the next leg. Not part of classic DWA (off in
            the `dwa` preset). */
        bool corner_speed_cap{true};
        /** \brief On the last leg, cap v so that the arc Ang prefers (turning by the goal's bearing within the
            horizon) still passes through the goal, or the rollouts end short of it (goalArcSpeedLimit); faster,
            the UAV passes beside the goal and spirals in. Not part of classic DWA (off in the `dwa` preset). */
        bool goal_arc_cap{true};
        /** \brief m: Heading scores the end pose against a carrot this far along the key-point polyline beyond
            the end pose's projection on the current leg (Nav2's PathAlign/GoalAlign forward point), clamped at
            the last key point; 0 scores against the sub-goal itself (classic). A rollout that overshoots a
            sub-goal is then asked to face the next leg instead of turning back. */
        double heading_lookahead{2.0};
        /** \brief Heading gives its best score to a rollout that comes within goal_tolerance of the last key
            point: the flight ends there, so the heading at the rollout's end (past the goal, facing back to it)
            says nothing. Without it the straight rollouts near the goal overshoot it and score worst, so the
            UAV curves in and circles the goal. Off in the `dwa` preset (classic: the end pose only). */
        bool arrival_heading{true};
        /** \brief When no candidate is admissible, fly the one whose first predicted contact is latest (then
            the slowest) instead of braking straight ahead: with bounded deceleration a straight stop may
            not end short of the obstacle, a braking turn may. Off in the `dwa` preset (classic: brake). */
        bool least_bad_fallback{true};
        /** \brief Growth of a mover's predicted footprint, as a fraction of its distance travelled: at
            rollout time t the box is inflated by this * |v| * t, since a constant-velocity prediction is
            wrong as soon as the mover turns or reverses. 0 (default, both presets) trusts the prediction:
            inflating it helps against small slow movers but lets large fast ones block whole corridors, so
            it stays an option (docs/design.md). */
        double mover_uncertainty{0.0};
        MoverPrediction mover_prediction{MoverPrediction::Track};
        /** \brief With safe_stop, also require the braking continuation to stay clear of the movers' forecast
            at each instant along it, and the standstill pose to stay clear of it for stop_dwell seconds after
            the UAV comes to rest: the fallback "brake and wait" must itself be safe, or a slow UAV stops where a
            mover comes back. */
        bool safe_stop_movers{true};
        /** \brief s: how long the standstill pose of a braking continuation must stay clear of every mover's
            forecast (safe_stop_movers). A UAV standing still re-plans every control period, so it need not
            stand clear for ever, only until it can move away; a place some mover reaches at some time is then
            still a place to wait in between. 0 asks for the old guarantee: clear of every place a mover may
            ever reach (MoverForecast::ever), which freezes a UAV whose start is ringed by tracks. */
        double stop_dwell{6.0};

        // Dual danger ranges (thesis 4.3.2)
        bool danger_ranges{true};
        double r1{3.0};  ///< m, controllable danger distance (surface to surface)
        double r2{2.0};  ///< m, extreme danger distance, r2 < r1
        /** \brief In the extreme zone, re-target the sub-goal to the next key point when the straight
            segment to it is statically clear (the "replan toward the next waypoint"). */
        bool replan_advance{true};
        /** \brief In the extreme zone, do not stop while the nearest mover is closing in (the stop would
            only wait for the hit); search the whole reachable window instead. */
        bool evade_closing{true};
        /** \brief With a mover within r1, when the best candidate would end no nearer the sub-goal than the UAV
            is now (the way is blocked), fly the admissible candidate that stops soonest instead: wait for the
            mover to pass rather than circle at the capped speed, which the Vel term prefers. */
        bool yield_to_movers{true};

        // Space-time layer (ours, not the thesis's: see docs/spacetime_layer.md and SpaceTimePlanner)
        /** \brief Decide where to wait and when to go with a safe-interval search over the movers' forecast
            (SpaceTimePlanner), re-planned every spacetime_replan seconds, and hand the DWA the plan's point
            spacetime_lookahead seconds ahead as its sub-goal, not to be reached before its time. On in
            `ea-dwa`, off in `dwa` and `apf`. */
        bool spacetime_layer{true};
        double spacetime_cell{0.0};        ///< m, grid cell; 0: automatic (at least the UAV's diameter)
        double spacetime_pad{3.0};         ///< m the grid extends beyond the start and the target
        double spacetime_horizon{40.0};    ///< s of movers' forecast the search sees
        double spacetime_step{0.2};        ///< s between two forecast instants of the search
        double spacetime_margin{0.3};      ///< m a cell's disc keeps from a forecast box (beyond half a cell)
        double spacetime_replan{1.0};      ///< s between two searches (also on a new sub-goal)
        double spacetime_lookahead{3.0};   ///< s along the timed plan to the DWA's sub-goal
        double spacetime_goal_hold{2.0};   ///< s the target's cell must stay safe after the arrival
        /** \brief s: the layer steers only when its plan arrives more than this later than it would without
            movers; otherwise the movers cost no time and the DWA follows its key points. */
        double spacetime_slack{0.5};
        /** \brief Out of static pockets (ours, docs/spacetime_layer.md section 3): a rollout starting inside the
            collision margin may turn and move away, and a UAV stuck at rest beside a static obstacle flies out
            (StaticEscape). On in `ea-dwa`, off in `dwa` and `apf`. */
        bool static_escape{true};

        // Sub-goals
        double reach_radius{1.0};    ///< m, switch to the next key point within this distance
        /** \brief m: also switch once the UAV has crossed the line through the key point perpendicular
            to its leg, when within this distance of it (a missed sub-goal is not chased); 0 disables. */
        double pass_radius{2.0};
        double goal_tolerance{0.5};  ///< m, the last key point counts as reached within this distance

        // Key-point extraction (thesis 4.4)
        double keypoint_safety{1.0};            ///< m, clearance a shortcut segment must keep (from the centre)
        double keypoint_angle_tolerance{0.0873};///< rad (5 deg): turns below this are collinear
        double keypoint_check_step{0.1};        ///< m, sampling step along a shortcut segment

        // Artificial potential field (thesis 2.3)
        double apf_attractive_gain{1.0};  ///< alpha
        double apf_repulsive_gain{2.0};   ///< lambda
        double apf_influence{3.0};        ///< D0, m
        double apf_heading_gain{1.5};     ///< yaw-rate command per rad of heading error

        double effectiveClearanceCap() const { return clearance_cap > 0.0 ? clearance_cap : r1; }
        double effectiveBrakeDecel() const { return brake_decel > 0.0 ? brake_decel : max_accel; }
    };

    /** \brief Presets: `dwa` (one-period window; Heading, Dist, Vel; no danger ranges), `ea-dwa`
        (horizon window; + Ang; danger ranges), `apf`. Weights a1..a4 = 0.05, 0.05, 0.35, 0.15 (a4 = 0 for
        `dwa`). Throws InputError("", "local", ...) for an unknown name. */
    Config makePreset(const std::string &name);

    /** \brief Sets one numeric field by its YAML name (booleans as 0/1; `window` 0 = period,
        1 = horizon). Aliases a1..a4 are the four weights. Throws InputError naming the field for an
        unknown name, NaN or infinity, a negative limit, zero samples, r2 >= r1 (checked against the
        other range), ... */
    void setParameter(Config &config, const std::string &name, double value);

    /** \brief Sets an enum field by name: `window` (period|horizon), `normalization` (minmax|sum),
        `angular_change_reference` (start|path|line_of_sight), `mover_prediction`
        (constant_velocity|reversible|track), `method` (dwa|apf). Numeric fields are also accepted as text. Throws InputError. */
    void setParameter(Config &config, const std::string &name, const std::string &value);

    /** \brief Sets several parameters (text values, as read from YAML) in any order, then validates the
        result, so cross-field constraints such as r2 < r1 do not depend on the order of the keys. */
    void applyParameters(Config &config, const std::vector<std::pair<std::string, std::string>> &values,
                         const std::string &file = "");

    /** \brief All names setParameter() accepts, for 1:1 mapping from YAML. */
    std::vector<std::string> parameterNames();

    /** \brief Checks the whole config (what setParameter checks field by field, plus cross-field
        constraints such as r2 < r1 and sub_step <= horizon). Throws InputError(file, field, ...). */
    void validate(const Config &config, const std::string &file = "");
}  // namespace bgonav::dwa
