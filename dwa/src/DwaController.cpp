#include "bgonav/dwa/DwaController.h"

#include <algorithm>
#include <cmath>

#include "bgonav/dwa/Geometry2D.h"
#include "bgonav/dwa/KeyPoints.h"
#include "bgonav/dwa/Window.h"

namespace bgonav::dwa
{
    DwaController::DwaController(const Config &config, const ClearanceSource &statics)
      : LocalPlanner(config, statics), generator_(config_, statics), movers_(config_), governor_(config_)
    {
        // Cheap critics first; a zero weight leaves a critic out, as DWB skips scale 0.
        if (config_.velocity_weight > 0.0)
            critics_.push_back(std::make_unique<VelocityCritic>(config_.velocity_weight, config_.max_speed));
        if (config_.heading_weight > 0.0)
            critics_.push_back(std::make_unique<HeadingCritic>(
                config_.heading_weight, config_.heading_lookahead,
                config_.arrival_heading ? config_.goal_tolerance : 0.0));
        if (config_.angular_change_weight > 0.0)
            critics_.push_back(std::make_unique<AngularChangeCritic>(config_.angular_change_weight,
                                                                     config_.angular_change_reference));
        if (config_.clearance_weight > 0.0)
            critics_.push_back(std::make_unique<ClearanceCritic>(config_.clearance_weight,
                                                                 config_.effectiveClearanceCap()));
        raw_.resize(critics_.size());
        const std::size_t capacity = static_cast<std::size_t>(config_.v_samples) * (config_.w_samples + 1);
        for (auto &r : raw_)
            r.reserve(capacity);
        total_.reserve(capacity);
        sample_v_.reserve(capacity);
        sample_w_.reserve(capacity);
        scratch_.poses.reserve(static_cast<std::size_t>(generator_.steps()) + 1);
    }

    int DwaController::remainingHold() const
    {
        const int perControl = std::max(1, static_cast<int>(std::lround(config_.dt / config_.sub_step)));
        return std::max(0, previous_hold_ - perControl);
    }

    bool DwaController::admit(const UavState &state, double v, double w, int hold)
    {
        if (!generator_.rollout(state, v, w, hold, forecasts_, scratch_))
            return false;
        sample_v_.push_back(v);
        sample_w_.push_back(w);
        sample_hold_.push_back(hold);
        for (std::size_t c = 0; c < critics_.size(); ++c)
            raw_[c].push_back(critics_[c]->scoreTrajectory(scratch_));
        return true;
    }

    std::string DwaController::name() const { return config_.preset.empty() ? "dwa" : config_.preset; }

    void DwaController::reset()
    {
        LocalPlanner::reset();
        in_extreme_ = false;
        stop_pending_ = false;
        has_previous_ = false;
        has_origin_ = false;
        movers_.reset();
    }

    std::size_t DwaController::sampleWindow(const UavState &state, const VelocityWindow &window)
    {
        const int nv = window.vMax > window.vMin ? config_.v_samples : 1;
        const int nw = window.wMax > window.wMin ? config_.w_samples : 1;
        bool zeroSampled = window.wMin > 0.0 || window.wMax < 0.0;
        std::size_t candidates = 0;
        auto evaluate = [&](double v, double w, int hold) {
            ++candidates;
            if (!admit(state, v, w, hold))
            {
                // Rank: steps until the first predicted contact; a rollout that only fails the safe-stop
                // test ranks above every contact within the horizon.
                const int rank = 2 * static_cast<int>(scratch_.poses.size() - 1) + (scratch_.minClearance > 0.0 ? 1 : 0);
                if (rank > fallback_rank_ || (rank == fallback_rank_ && v < fallback_v_))
                {
                    fallback_rank_ = rank;
                    fallback_v_ = v;
                    fallback_w_ = w;
                }
            }
        };
        for (int i = 0; i < nv; ++i)
        {
            const double v = sampleAt(window.vMin, window.vMax, nv, i);
            for (int j = 0; j < nw; ++j)
            {
                const double w = sampleAt(window.wMin, window.wMax, nw, j);
                zeroSampled = zeroSampled || w == 0.0;
                evaluate(v, w, generator_.steps());
            }
            if (!zeroSampled)
                evaluate(v, 0.0, generator_.steps());  // flying straight is always a candidate when the window allows it
        }
        // The rest of the last plan, if its target is still inside the window: continuing a plan that was
        // admissible keeps the safe-stop condition recursively feasible although the sample grid moves.
        if (has_previous_ && previous_v_ >= window.vMin && previous_v_ <= window.vMax && previous_w_ >= window.wMin &&
            previous_w_ <= window.wMax)
            evaluate(previous_v_, previous_w_, remainingHold());
        return candidates;
    }

    std::size_t DwaController::yieldingChoice(const UavState &state, std::size_t best)
    {
        const Eigen::Vector2d subGoal = tracker_.current();
        const double now = (subGoal - state.position()).norm();
        auto endDistance = [&](std::size_t k) {
            generator_.rollout(state, sample_v_[k], sample_w_[k], sample_hold_[k], forecasts_, scratch_);
            const Pose2D &end = scratch_.poses.back();
            return (subGoal - Eigen::Vector2d(end.x, end.y)).norm();
        };
        if (endDistance(best) < now)
            return best;
        std::size_t slowest = best;
        for (std::size_t k = 0; k < sample_v_.size(); ++k)
            if (sample_v_[k] < sample_v_[slowest] ||
                (sample_v_[k] == sample_v_[slowest] && std::abs(sample_w_[k]) < std::abs(sample_w_[slowest])))
                slowest = k;
        return slowest;
    }

    ControlOutput DwaController::step(const UavState &state, const std::vector<PerceivedObstacle> &movers)
    {
        const Eigen::Vector2d position = state.position();
        if (tracker_.empty())
        {
            has_previous_ = false;
            return brakingOutput(state);
        }
        if (!has_origin_)
        {
            origin_ = position;
            has_origin_ = true;
        }
        tracker_.update(position);
        movers_.update(movers);
        movers_.forecast(movers, config_.sub_step, generator_.forecastCount(), forecasts_);

        const DangerAssessment danger = governor_.assess(state, movers);
        bool replanned = false;
        if (danger.zone == DangerZone::Extreme)
        {
            // "Replan toward the next waypoint": once per entry into the zone, skip the current sub-goal
            // when the straight way to the next key point is statically free for the UAV's disc.
            if (!in_extreme_)
            {
                stop_pending_ = true;
                if (config_.replan_advance && !tracker_.atLast() &&
                    segmentKeepsClearance(position, tracker_.next(), statics_,
                                          config_.radius + config_.collision_margin, config_.keypoint_check_step))
                    replanned = tracker_.advance();
            }
            in_extreme_ = true;
        }
        else
        {
            in_extreme_ = false;
            stop_pending_ = false;
        }
        // Stopped once in this entry: go on at the controllable zone's speed toward the (re-targeted) sub-goal.
        if (stop_pending_ && state.v <= 0.0)
            stop_pending_ = false;
        const DangerZone windowZone =
            danger.zone == DangerZone::Extreme && !stop_pending_ ? DangerZone::Controllable : danger.zone;

        if (tracker_.goalReached(position))
        {
            ControlOutput out = brakingOutput(state);
            out.goalReached = true;
            has_previous_ = false;
            out.zone = danger.zone;
            out.nearestMoverDistance = danger.distance;
            return out;
        }

        CriticContext context;
        context.state = state;
        context.subGoal = tracker_.current();
        const Eigen::Vector2d legStart = tracker_.index() > 0 ? tracker_.keyPoints()[tracker_.index() - 1] : origin_;
        const Eigen::Vector2d leg = context.subGoal - ((context.subGoal - legStart).norm() > 1e-9 ? legStart : position);
        context.pathHeading = leg.squaredNorm() > 0.0 ? std::atan2(leg.y(), leg.x()) : state.heading;
        const Eigen::Vector2d sight = context.subGoal - position;
        context.lineOfSightHeading = sight.squaredNorm() > 0.0 ? std::atan2(sight.y(), sight.x()) : state.heading;
        context.route.reserve(tracker_.keyPoints().size() + 1 - tracker_.index());
        context.route.push_back(legStart);
        for (std::size_t i = tracker_.index(); i < tracker_.keyPoints().size(); ++i)
            context.route.push_back(tracker_.keyPoints()[i]);
        for (auto &critic : critics_)
            critic->prepare(context);

        const double v0 = std::clamp(state.v, 0.0, config_.max_speed);
        const double w0 = std::clamp(state.w, -config_.max_yaw_rate, config_.max_yaw_rate);
        const VelocityWindow reachable = computeWindow(config_, v0, w0);
        // Stopping in front of a mover that keeps closing in only waits for the hit: evade instead.
        const bool evadeNow = windowZone == DangerZone::Extreme && danger.closing && config_.evade_closing;
        VelocityWindow window = evadeNow ? reachable : governor_.limitWindow(reachable, windowZone);
        if (config_.goal_approach)
        {
            const double toGoal = (tracker_.keyPoints().back() - position).norm();
            const double stoppable = std::sqrt(2.0 * config_.max_accel * toGoal);
            window.vMax = std::min(window.vMax, std::max(window.vMin, stoppable));
        }
        if (config_.turn_speed_cap && sight.squaredNorm() > 0.0)
        {
            // The tightest arc through the sub-goal tangent to the heading has radius d / (2 sin|bearing|);
            // flying it needs v <= w_max * radius. Behind the UAV the bound of a half turn (radius d / 2) holds.
            // When the straight way back to the sub-goal is free, the turn must also fit where the UAV is: a
            // circle of radius c / 2 tangent to the heading stays within the free disc of radius c (the UAV's
            // clearance) around it, and c / 3 leaves slack for the speed it sheds as it turns in. Measured on
            // T6: without this bound a UAV that faced down the corridor after a dodge flew on at 6 m/s (seed 16:
            // 340 m flown for a 134 m path); at c / 2 the U-turn never cleared the wall; with a sub-goal behind
            // the pillar, turning on the spot stalled the UAV against it (seed 94), hence the line-of-sight test.
            const double bearing = std::abs(wrapAngle(context.lineOfSightHeading - state.heading));
            const double sine = bearing < M_PI / 2.0 ? std::sin(bearing) : 1.0;
            const double distance = std::sqrt(sight.squaredNorm());
            if (sine > 1e-9)
            {
                double radius = distance / (2.0 * sine);
                const double margin = config_.radius + config_.collision_margin;
                if (bearing >= M_PI / 2.0 &&
                    segmentKeepsClearance(position, context.subGoal, statics_, margin, config_.keypoint_check_step))
                {
                    const double room = staticClearance(statics_, position, margin);
                    radius = std::min(radius, std::max(0.0, room) / 3.0);
                }
                const double feasible = config_.max_yaw_rate * radius;
                window.vMax = std::min(window.vMax, std::max(window.vMin, feasible));
            }
        }
        for (auto &r : raw_)
            r.clear();
        sample_v_.clear();
        sample_w_.clear();
        sample_hold_.clear();
        fallback_rank_ = -1;
        std::size_t candidates = sampleWindow(state, window);
        bool evasive = evadeNow;
        if (sample_v_.empty() && !evadeNow && (windowZone != DangerZone::Safe || config_.least_bad_fallback))
        {
            // Slowing down or stopping is itself predicted to end in a collision (a mover closing in), or the
            // speed caps left nothing admissible: search the whole reachable window instead, i.e. evade.
            window = reachable;
            candidates += sampleWindow(state, window);
            evasive = !sample_v_.empty();
        }
        if (sample_v_.empty() && has_previous_)
        {
            // Nothing fresh is admissible: the rest of the last plan, outside the window if need be (its target
            // was reachable when chosen and the plan follows the limits since).
            ++candidates;
            if (admit(state, previous_v_, previous_w_, remainingHold()))
                evasive = true;
        }

        ControlOutput out;
        out.zone = danger.zone;
        out.nearestMoverDistance = danger.distance;
        out.stopped = windowZone == DangerZone::Extreme && !evasive;
        out.evasive = evasive;
        out.replanned = replanned;
        out.candidates = candidates;
        out.admissible = sample_v_.size();
        out.window = window;
        out.subGoal = tracker_.current();
        out.subGoalIndex = tracker_.index();

        has_previous_ = !sample_v_.empty();
        if (sample_v_.empty())
        {
            ControlOutput brake = brakingOutput(state);
            out.v = brake.v;
            out.w = brake.w;
            out.noAdmissible = true;
            if (config_.least_bad_fallback && fallback_rank_ >= 0)
            {
                out.targetV = fallback_v_;
                out.targetW = fallback_w_;
                generator_.rollout(state, out.targetV, out.targetW, forecasts_, out.chosen);
                out.v = out.targetV < v0 ? std::max(out.targetV, v0 - config_.effectiveBrakeDecel() * config_.dt)
                                         : approach(v0, out.targetV, config_.max_accel * config_.dt);
                out.w = approach(w0, out.targetW, config_.max_yaw_accel * config_.dt);
                out.evasive = true;
            }
            return out;
        }

        total_.assign(sample_v_.size(), 0.0);
        for (std::size_t c = 0; c < critics_.size(); ++c)
        {
            normalizeScoresInPlace(raw_[c], config_.normalization);
            const double scale = critics_[c]->scale();
            for (std::size_t k = 0; k < total_.size(); ++k)
                total_[k] += scale * raw_[c][k];
        }
        std::size_t best = 0;
        for (std::size_t k = 1; k < total_.size(); ++k)
            if (total_[k] > total_[best])
                best = k;
        if (config_.yield_to_movers && windowZone == DangerZone::Controllable && danger.closing && !evasive)
            best = yieldingChoice(state, best);

        previous_v_ = sample_v_[best];
        previous_w_ = sample_w_[best];
        previous_hold_ = sample_hold_[best];
        out.score = total_[best];
        generator_.rollout(state, previous_v_, previous_w_, previous_hold_, forecasts_, out.chosen);
        // A plan whose hold phase is over is braking: the target is then standstill.
        out.targetV = previous_hold_ > 0 ? previous_v_ : 0.0;
        out.targetW = previous_hold_ > 0 ? previous_w_ : 0.0;
        out.v = previous_hold_ > 0 ? approach(v0, out.targetV, config_.max_accel * config_.dt)
                                   : std::max(0.0, v0 - config_.effectiveBrakeDecel() * config_.dt);
        out.w = approach(w0, out.targetW, config_.max_yaw_accel * config_.dt);
        if (out.stopped)
            out.v = std::max(0.0, v0 - config_.effectiveBrakeDecel() * config_.dt);
        return out;
    }
}  // namespace bgonav::dwa
