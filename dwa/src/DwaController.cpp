#include "bgonav/dwa/DwaController.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bgonav/dwa/CornerSpeed.h"
#include "bgonav/dwa/Geometry2D.h"
#include "bgonav/dwa/KeyPoints.h"
#include "bgonav/dwa/Window.h"

namespace bgonav::dwa
{
    DwaController::DwaController(const Config &config, const ClearanceSource &statics)
      : LocalPlanner(config, statics)
      , generator_(config_, statics)
      , movers_(config_)
      , governor_(config_)
      , spacetime_(config_, statics)
      , escape_(config_, statics)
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
        steps_taken_ = 0;
        plan_time_ = -1.0;
        plan_ = SpaceTimePlan{};
        escape_.reset();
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

    std::size_t DwaController::escapeChoice(const UavState &state)
    {
        // A recovery, not a trade-off of the critics (whose Vel and Ang terms outweigh turning on the spot): the
        // admissible candidate that ends facing the escape point best, then the one that ends nearest it.
        const Eigen::Vector2d point = escape_.point();
        std::size_t best = 0;
        double bestError = std::numeric_limits<double>::infinity(), bestDistance = bestError;
        for (std::size_t k = 0; k < sample_v_.size(); ++k)
        {
            generator_.rollout(state, sample_v_[k], sample_w_[k], sample_hold_[k], forecasts_, scratch_);
            const Pose2D &end = scratch_.poses.back();
            const Eigen::Vector2d to = point - Eigen::Vector2d(end.x, end.y);
            const double error = std::abs(wrapAngle(std::atan2(to.y(), to.x()) - end.heading));
            const double distance = to.norm();
            // Headings within a few degrees count as one, so that the nearer end decides among them.
            if (error < bestError - 0.05 || (error < bestError + 0.05 && distance < bestDistance))
            {
                best = k;
                bestError = std::min(error, bestError);
                bestDistance = distance;
            }
        }
        return best;
    }

    DwaController::DangerStage DwaController::assessDanger(const UavState &state,
                                                           const std::vector<PerceivedObstacle> &movers)
    {
        DangerStage stage;
        stage.danger = governor_.assess(state, movers);
        if (stage.danger.zone == DangerZone::Extreme)
        {
            // "Replan toward the next waypoint": once per entry into the zone, skip the current sub-goal
            // when the straight way to the next key point is statically free for the UAV's disc.
            if (!in_extreme_)
            {
                stop_pending_ = true;
                if (config_.replan_advance && !tracker_.atLast() &&
                    segmentKeepsClearance(state.position(), tracker_.next(), statics_,
                                          config_.radius + config_.collision_margin, config_.keypoint_check_step))
                    stage.replanned = tracker_.advance();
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
        stage.windowZone = stage.danger.zone == DangerZone::Extreme && !stop_pending_ ? DangerZone::Controllable
                                                                                      : stage.danger.zone;
        return stage;
    }

    CriticContext DwaController::makeContext(const UavState &state, const std::vector<PerceivedObstacle> &movers,
                                             double &layerCap)
    {
        const Eigen::Vector2d position = state.position();
        CriticContext context;
        context.state = state;
        context.subGoal = tracker_.current();
        const Eigen::Vector2d legStart = tracker_.index() > 0 ? tracker_.keyPoints()[tracker_.index() - 1] : origin_;
        context.route.reserve(tracker_.keyPoints().size() + 3 - tracker_.index());
        context.route.push_back(legStart);
        for (std::size_t i = tracker_.index(); i < tracker_.keyPoints().size(); ++i)
            context.route.push_back(tracker_.keyPoints()[i]);
        layerCap = config_.spacetime_layer ? applySpaceTimeLayer(state, movers, context)
                                           : std::numeric_limits<double>::infinity();
        if (escape_.active())
        {
            // Out of the pocket first: straight away from the obstacle, then the sub-goal again (but a wait the
            // layer asks for still holds).
            if (layerCap > 0.0)
                layerCap = std::numeric_limits<double>::infinity();
            context.subGoal = escape_.point();
            context.route.assign({position, escape_.point()});
        }
        const Eigen::Vector2d start = context.route.front();
        const Eigen::Vector2d leg = context.subGoal - ((context.subGoal - start).norm() > 1e-9 ? start : position);
        context.pathHeading = leg.squaredNorm() > 0.0 ? std::atan2(leg.y(), leg.x()) : state.heading;
        const Eigen::Vector2d sight = context.subGoal - position;
        context.lineOfSightHeading = sight.squaredNorm() > 0.0 ? std::atan2(sight.y(), sight.x()) : state.heading;
        return context;
    }

    double DwaController::applySpaceTimeLayer(const UavState &state, const std::vector<PerceivedObstacle> &movers,
                                              CriticContext &context)
    {
        constexpr double kNoCap = std::numeric_limits<double>::infinity();
        const double now = static_cast<double>(steps_taken_) * config_.dt;
        const Eigen::Vector2d target = tracker_.current();
        const bool due = plan_time_ < 0.0 || now - plan_time_ >= config_.spacetime_replan - 1e-9 ||
                         plan_sub_goal_ != tracker_.index() || (plan_target_ - target).squaredNorm() > 1e-12;
        if (due)
        {
            // The key points' legs are statically free, but a UAV that dodged off its leg may face its sub-goal
            // across an obstacle: the Heading critic then pulls it into the obstacle (DWA's local minimum), and
            // the grid plan, which goes round, is the way out.
            plan_detour_ = !segmentKeepsClearance(state.position(), target, statics_,
                                                  config_.radius + config_.collision_margin, config_.keypoint_check_step);
            if (movers.empty() && !plan_detour_)
            {
                plan_time_ = -1.0;  // nothing to wait for or to go round: the DWA alone
                return kNoCap;
            }
            const auto instants = static_cast<std::size_t>(std::ceil(config_.spacetime_horizon / config_.spacetime_step)) + 1;
            movers_.forecast(movers, config_.spacetime_step, instants, plan_forecasts_);
            plan_ = spacetime_.plan(state.position(), std::max(0.0, state.v), target, plan_forecasts_);
            // The layer steps in only when the movers cost time or the way is blocked: a plan as fast as the one
            // without them leaves the DWA to follow its key points (its own path is smoother than the grid's).
            if (plan_.found)
                plan_hindered_ = plan_detour_ || plan_.arrival() > plan_.unhinderedArrival + config_.spacetime_slack;
            plan_time_ = now;
            plan_sub_goal_ = tracker_.index();
            plan_target_ = target;
        }
        if (!plan_.found || !plan_hindered_)
            return kNoCap;
        const double elapsed = now - plan_time_;
        const double ahead = elapsed + config_.spacetime_lookahead;
        const Eigen::Vector2d position = state.position();
        const Eigen::Vector2d carrot = plan_.positionAt(ahead);
        if (plan_.waitingAt(elapsed) && plan_.waitingAt(ahead))
        {
            // Wait where the plan waits, facing the way it will go.
            Eigen::Vector2d next = carrot;
            for (const TimedWaypoint &w : plan_.waypoints)
                if (w.time > ahead && (w.position - carrot).squaredNorm() > 1e-12)
                {
                    next = w.position;
                    break;
                }
            if ((next - position).squaredNorm() > 1e-12)
                context.subGoal = next;
            return 0.0;
        }
        if ((carrot - position).norm() < 1e-6)
            return kNoCap;
        context.subGoal = carrot;
        context.route.insert(context.route.begin() + 1, carrot);
        context.route.front() = position;
        // Not before its time: a UAV ahead of its plan is slowed to reach the carrot in no less than the lookahead.
        return 2.0 * (carrot - position).norm() / config_.spacetime_lookahead;
    }

    double DwaController::turnSpeedLimit(const UavState &state, const CriticContext &context) const
    {
        const Eigen::Vector2d position = state.position();
        const Eigen::Vector2d sight = context.subGoal - position;
        if (sight.squaredNorm() <= 0.0)
            return std::numeric_limits<double>::infinity();
        // The tightest arc through the sub-goal tangent to the heading has radius d / (2 sin|bearing|);
        // flying it needs v <= w_max * radius. Behind the UAV the bound of a half turn (radius d / 2) holds.
        // When the straight way back to the sub-goal is free, the turn must also fit where the UAV is: a
        // circle of radius c / 2 tangent to the heading stays within the free disc of radius c (the UAV's
        // clearance) around it, and c / 3 leaves slack for the speed it sheds as it turns in. Without this
        // bound a UAV that faced away from its sub-goal after a dodge flies on at full speed; with the sub-goal
        // behind an obstacle, turning on the spot stalls the UAV against it, hence the line-of-sight test.
        const double bearing = std::abs(wrapAngle(context.lineOfSightHeading - state.heading));
        const double sine = bearing < M_PI / 2.0 ? std::sin(bearing) : 1.0;
        if (sine <= 1e-9)
            return std::numeric_limits<double>::infinity();
        double radius = std::sqrt(sight.squaredNorm()) / (2.0 * sine);
        const double margin = config_.radius + config_.collision_margin;
        if (bearing >= M_PI / 2.0 &&
            segmentKeepsClearance(position, context.subGoal, statics_, margin, config_.keypoint_check_step))
        {
            const double room = staticClearance(statics_, position, margin);
            radius = std::min(radius, std::max(0.0, room) / 3.0);
        }
        return config_.max_yaw_rate * radius;
    }

    VelocityWindow DwaController::limitWindow(const UavState &state, const CriticContext &context,
                                              const DangerStage &stage, const VelocityWindow &reachable,
                                              bool evadeNow, double layerCap) const
    {
        VelocityWindow window = evadeNow ? reachable : governor_.limitWindow(reachable, stage.windowZone);
        auto cap = [&window](double limit) { window.vMax = std::min(window.vMax, std::max(window.vMin, limit)); };
        if (config_.goal_approach)
        {
            const double toGoal = (tracker_.keyPoints().back() - state.position()).norm();
            cap(std::sqrt(2.0 * config_.max_accel * toGoal));
        }
        if (config_.turn_speed_cap)
            cap(turnSpeedLimit(state, context));
        if (config_.corner_speed_cap)
            cap(cornerSpeedLimit(tracker_.keyPoints(), tracker_.index(), state.position(),
                                 {config_.max_yaw_rate, config_.effectiveBrakeDecel(), config_.reach_radius,
                                  config_.max_speed}));
        if (config_.goal_arc_cap && tracker_.atLast())
            cap(goalArcSpeedLimit(state.position(), state.heading, tracker_.current(), config_.horizon,
                                  config_.goal_tolerance, config_.reach_radius));
        if (std::isfinite(layerCap) && !evadeNow)
            cap(layerCap);
        return window;
    }

    DwaController::SamplingStage DwaController::coreScoringAlgorithm(const UavState &state,
                                                                     const VelocityWindow &window,
                                                                     const VelocityWindow &reachable,
                                                                     const DangerStage &stage, bool evadeNow)
    {
        for (auto &r : raw_)
            r.clear();
        sample_v_.clear();
        sample_w_.clear();
        sample_hold_.clear();
        fallback_rank_ = -1;
        SamplingStage sampling{window, sampleWindow(state, window), evadeNow};
        if (sample_v_.empty() && !evadeNow && (stage.windowZone != DangerZone::Safe || config_.least_bad_fallback))
        {
            // Slowing down or stopping is itself predicted to end in a collision (a mover closing in), or the
            // speed caps left nothing admissible: search the whole reachable window instead, i.e. evade.
            sampling.window = reachable;
            sampling.candidates += sampleWindow(state, reachable);
            sampling.evasive = !sample_v_.empty();
        }
        if (sample_v_.empty() && has_previous_)
        {
            // Nothing fresh is admissible: the rest of the last plan, outside the window if need be (its target
            // was reachable when chosen and the plan follows the limits since).
            ++sampling.candidates;
            if (admit(state, previous_v_, previous_w_, remainingHold()))
                sampling.evasive = true;
        }
        return sampling;
    }

    std::size_t DwaController::bestCandidate()
    {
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
        return best;
    }

    void DwaController::fallbackCommand(const UavState &state, ControlOutput &out)
    {
        const double v0 = std::clamp(state.v, 0.0, config_.max_speed);
        const double w0 = std::clamp(state.w, -config_.max_yaw_rate, config_.max_yaw_rate);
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
    }

    void DwaController::chosenCommand(const UavState &state, std::size_t best, ControlOutput &out)
    {
        const double v0 = std::clamp(state.v, 0.0, config_.max_speed);
        const double w0 = std::clamp(state.w, -config_.max_yaw_rate, config_.max_yaw_rate);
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
    }

    ControlOutput DwaController::step(const UavState &state, const std::vector<PerceivedObstacle> &movers)
    {
        ++steps_taken_;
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

        const DangerStage stage = assessDanger(state, movers);
        if (tracker_.goalReached(position))
        {
            ControlOutput out = brakingOutput(state);
            out.goalReached = true;
            has_previous_ = false;
            out.zone = stage.danger.zone;
            out.nearestMoverDistance = stage.danger.distance;
            return out;
        }

        double layerCap = 0.0;
        const CriticContext context = makeContext(state, movers, layerCap);
        for (auto &critic : critics_)
            critic->prepare(context);

        const double v0 = std::clamp(state.v, 0.0, config_.max_speed);
        const double w0 = std::clamp(state.w, -config_.max_yaw_rate, config_.max_yaw_rate);
        const VelocityWindow reachable = computeWindow(config_, v0, w0);
        // Stopping in front of a mover that keeps closing in only waits for the hit: evade instead.
        const bool evadeNow = stage.windowZone == DangerZone::Extreme && stage.danger.closing && config_.evade_closing;
        const VelocityWindow window = limitWindow(state, context, stage, reachable, evadeNow, layerCap);
        const SamplingStage sampling = coreScoringAlgorithm(state, window, reachable, stage, evadeNow);

        ControlOutput out;
        out.zone = stage.danger.zone;
        out.nearestMoverDistance = stage.danger.distance;
        out.stopped = stage.windowZone == DangerZone::Extreme && !sampling.evasive;
        out.evasive = sampling.evasive;
        out.replanned = stage.replanned;
        out.candidates = sampling.candidates;
        out.admissible = sample_v_.size();
        out.window = sampling.window;
        out.subGoal = tracker_.current();
        out.subGoalIndex = tracker_.index();

        // Stuck: at rest, free to move by every cap, and yet nothing but turning on the spot is admissible (with
        // nothing admissible at all the movers are the danger, and the fallback deals with it).
        const bool forward = std::any_of(sample_v_.begin(), sample_v_.end(), [](double v) { return v > 0.0; });
        escape_.observe(position, config_.static_escape && state.v <= 0.02 && window.vMax > 0.0 && layerCap > 0.0 &&
                                      stage.windowZone != DangerZone::Extreme && !sample_v_.empty() && !forward);
        has_previous_ = !sample_v_.empty();
        if (sample_v_.empty())
        {
            fallbackCommand(state, out);
            return out;
        }
        std::size_t best = bestCandidate();
        if (config_.yield_to_movers && stage.windowZone == DangerZone::Controllable && stage.danger.closing &&
            !sampling.evasive)
            best = yieldingChoice(state, best);
        if (escape_.active())
            best = escapeChoice(state);
        chosenCommand(state, best, out);
        return out;
    }
}  // namespace bgonav::dwa
