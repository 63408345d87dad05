#pragma once

#include <Eigen/Core>
#include <ompl/base/StateSpace.h>

namespace bgonav
{
    /** \brief Reads and writes the position (x, y[, z]) of a state, so that goal attraction, kinematic
        constraints and the B-spline work on positions whatever the state space is.

        Supported: RealVectorStateSpace of dimension 2 or 3, SE2StateSpace, SE3StateSpace. Any other space
        throws std::invalid_argument at construction (not on every state). In 2D, z is 0 on read and
        ignored on write. Orientation (SE2/SE3) is left untouched by set(). */
    class PositionAccess
    {
    public:
        explicit PositionAccess(const ompl::base::StateSpace &space);

        /** \brief True if the space is one of the supported kinds. */
        static bool supports(const ompl::base::StateSpace &space);

        /** \brief 2 or 3. */
        int dimension() const { return dimension_; }

        Eigen::Vector3d get(const ompl::base::State *state) const;
        void set(ompl::base::State *state, const Eigen::Vector3d &position) const;

    private:
        enum class Kind
        {
            RealVector,
            SE2,
            SE3
        };
        Kind kind_;
        int dimension_;
    };
}  // namespace bgonav
