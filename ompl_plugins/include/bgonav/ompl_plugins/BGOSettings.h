#pragma once

#include <functional>
#include <stdexcept>
#include <string>

#include <ompl/base/GenericParam.h>

#include "bgonav/ompl_plugins/KinematicConstraints.h"
#include "bgonav/ompl_plugins/PathPostProcessing.h"

namespace bgonav
{
    /** \brief Binds a checked setter (false = refused, after its own OMPL_ERROR) for ParamSet::declareParam, so
        that a refused value makes ParamSet::setParam return false: the bound setter throws
        std::invalid_argument, which OMPL's SpecificParam::setValue catches and reports. */
    template <typename T, typename Setter>
    std::function<void(T)> throwingSetter(const std::string &name, Setter setter)
    {
        return [name, setter](T value)
        {
            if (!setter(value))
                throw std::invalid_argument("value refused for parameter '" + name + "'");
        };
    }

    /** \brief The parameters BGO-RRT and BGO-RRT-Connect share, with their validation.

        Every setter returns false, logs OMPL_ERROR and keeps the old value for a refused value (NaN,
        negative, out of range). declare() registers them in a planner's ParamSet so that
        `params().setParam("range", "2")` works as in MoveIt and ompl::tools::Benchmark; a refused value
        makes setParam() return false (the setter throws std::invalid_argument, which OMPL's
        SpecificParam::setValue catches and reports).

        | name | meaning | default |
        |---|---|---|
        | range | step μ; 0 = auto (SelfConfig: 20 % of the space extent) | 0 |
        | attraction | α in the same units as μ; 0 = auto (α = μ, the thesis's setting) | 0 |
        | goal_bias | probability of sampling the goal instead of a uniform state | 0.05 |
        | attraction_decay | per-failure decay of α (AttractionSchedule); 1 = never decay | 0.5 |
        | prune | greedy pruning of the solution | true |
        | tighten | corner cutting after pruning (tightenCorners; not in the thesis) | true |
        | smooth | clamped cubic B-spline of the pruned solution | true |
        | clearance_margin | distance that pruning, tightening and the spline keep from invalid states, in the space's position units; -1 = auto (half the space's longest valid segment with OMPL's DiscreteMotionValidator, else 0) | -1 |
        | max_turn_angle | θmax in degrees, (0, 180]; 0 = off | 0 |
        | min_segment_length | L; 0 = off | 0 |
        | max_climb_angle | φmax in degrees, (0, 90); 0 = off (3D only) | 0 | */
    class BGOSettings
    {
    public:
        explicit BGOSettings(std::string owner) : owner_(std::move(owner))
        {
        }

        /** \brief Declares all parameters above in params (setters/getters bound to this object). */
        void declare(ompl::base::ParamSet &params);

        bool setRange(double range);
        double getRange() const { return range_; }
        /** \brief The α actually used: attraction, or range when attraction is 0 (auto). */
        double effectiveAttraction() const { return attraction_ > 0. ? attraction_ : range_; }
        bool setAttraction(double alpha);
        double getAttraction() const { return attraction_; }
        bool setGoalBias(double bias);
        double getGoalBias() const { return goalBias_; }
        bool setAttractionDecay(double decay);
        double getAttractionDecay() const { return attractionDecay_; }
        void setPrune(bool prune) { prune_ = prune; }
        bool getPrune() const { return prune_; }
        void setTighten(bool tighten) { tighten_ = tighten; }
        bool getTighten() const { return tighten_; }
        void setSmooth(bool smooth) { smooth_ = smooth; }
        bool getSmooth() const { return smooth_; }
        /** \brief margin >= 0, or kAutoClearanceMargin (-1). See PostProcessingSteps::clearanceMargin. */
        bool setClearanceMargin(double margin);
        double getClearanceMargin() const { return clearanceMargin_; }
        /** \brief Where post-processing adds its stage times (null = not measured; see PostProcessingTimes). The
            object must outlive the planner's solve() calls. */
        void setPostProcessingTimes(PostProcessingTimes *times) { times_ = times; }
        /** \brief The stages, margin and timing that the planners pass to postProcessPath(). */
        PostProcessingSteps postProcessingSteps() const
        {
            return {prune_, tighten_, smooth_, times_, clearanceMargin_};
        }
        bool setMaxTurnAngle(double degrees);
        double getMaxTurnAngle() const { return maxTurnDeg_; }
        bool setMinSegmentLength(double length);
        double getMinSegmentLength() const { return constraints_.minSegmentLength; }
        bool setMaxClimbAngle(double degrees);
        double getMaxClimbAngle() const { return maxClimbDeg_; }

        /** \brief The kinematic constraints in radians, as used by the tree and the post-processing. */
        const KinematicConstraints &constraints() const { return constraints_; }

        /** \brief Mutable so that setup() can write the auto-configured range. */
        double &rangeRef() { return range_; }

        const std::string &owner() const { return owner_; }
        void setOwner(const std::string &owner) { owner_ = owner; }

    private:
        bool refuse(const char *name, double value, const char *expected) const;

        std::string owner_;
        double range_{0.};
        double attraction_{0.};
        double goalBias_{0.05};
        double attractionDecay_{0.5};
        bool prune_{true};
        bool smooth_{true};
        bool tighten_{true};
        double clearanceMargin_{kAutoClearanceMargin};
        PostProcessingTimes *times_{nullptr};
        double maxTurnDeg_{0.};
        double maxClimbDeg_{0.};
        KinematicConstraints constraints_;
    };
}  // namespace bgonav
