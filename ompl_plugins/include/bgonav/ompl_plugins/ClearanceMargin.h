#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/SpaceInformation.h>

namespace bgonav
{
    class PositionAccess;
    class WorldMotionValidator;

    /** \brief The clearance margin that post-processing uses for `requested` (PostProcessingSteps::clearanceMargin):
        requested itself when >= 0; for kAutoClearanceMargin, half the space's longest valid segment when the
        motion validator is OMPL's DiscreteMotionValidator (its spacing: it can miss a contact between two of its
        samples by about that much), and 0 for any other validator (the exact world validator of useWorld, or a
        user's own), whose answer on a path along the boundary is taken as it is. Also 0 for a space without a position
        (PositionAccess::supports), where a margin has no direction to be kept in. */
    double resolvedClearanceMargin(const ompl::base::SpaceInformation &si, double requested);

    /** \brief A motion check that also keeps `margin` (in position units) from invalid states, for the
        shortcuts, cuts and chords of post-processing. Like si->checkMotion, the first state is assumed valid.

        How the margin is checked depends on what si offers:
        - exact world validation (useWorld): the swept disc/sphere is grown by the margin (World::isSegmentFree
          with radius + margin), exact and as cheap as the plain check;
        - a validity checker that computes clearance (StateValidityCheckerSpecs::clearanceComputationType other
          than NONE): the motion passes si->checkMotion and the clearance is at least the margin at states spaced
          at most the margin apart along it (so the whole motion keeps at least half the margin);
        - otherwise (e.g. a rectangular robot with OMPL's discrete validator): the motion passes si->checkMotion
          and so do its copies shifted sideways by +-margin (perpendicular in the xy plane, and along a second
          perpendicular in 3D), orientation unchanged. A conservative test for obstacles wider than the margin.
        With margin 0 it is si->checkMotion. */
    class MarginMotionCheck
    {
    public:
        MarginMotionCheck(const ompl::base::SpaceInformationPtr &si, double margin);
        ~MarginMotionCheck();
        MarginMotionCheck(const MarginMotionCheck &) = delete;
        MarginMotionCheck &operator=(const MarginMotionCheck &) = delete;

        double margin() const { return margin_; }
        bool operator()(const ompl::base::State *a, const ompl::base::State *b) const;

    private:
        enum class Mode
        {
            Plain,
            World,
            Clearance,
            Offsets
        };
        bool clearanceAlong(const ompl::base::State *a, const ompl::base::State *b) const;
        bool offsetsValid(const ompl::base::State *a, const ompl::base::State *b) const;

        const ompl::base::SpaceInformationPtr &si_;
        double margin_;
        Mode mode_{Mode::Plain};
        const WorldMotionValidator *world_{nullptr};
        std::unique_ptr<PositionAccess> access_;
        ompl::base::State *scratchA_{nullptr};
        ompl::base::State *scratchB_{nullptr};
    };
}  // namespace bgonav
