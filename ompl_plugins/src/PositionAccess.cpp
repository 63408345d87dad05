#include "bgonav/ompl_plugins/PositionAccess.h"

#include <stdexcept>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

namespace ob = ompl::base;

bool bgonav::PositionAccess::supports(const ob::StateSpace &space)
{
    switch (space.getType())
    {
        case ob::STATE_SPACE_REAL_VECTOR:
            return space.getDimension() == 2 || space.getDimension() == 3;
        case ob::STATE_SPACE_SE2:
        case ob::STATE_SPACE_SE3:
            return true;
        default:
            return false;
    }
}

bgonav::PositionAccess::PositionAccess(const ob::StateSpace &space)
{
    if (!supports(space))
        throw std::invalid_argument("bgonav::PositionAccess: state space '" + space.getName() +
                                    "' is not RealVector(2|3), SE2 or SE3");
    switch (space.getType())
    {
        case ob::STATE_SPACE_SE2:
            kind_ = Kind::SE2;
            dimension_ = 2;
            break;
        case ob::STATE_SPACE_SE3:
            kind_ = Kind::SE3;
            dimension_ = 3;
            break;
        default:
            kind_ = Kind::RealVector;
            dimension_ = static_cast<int>(space.getDimension());
    }
}

Eigen::Vector3d bgonav::PositionAccess::get(const ob::State *state) const
{
    switch (kind_)
    {
        case Kind::SE2:
        {
            const auto *s = state->as<ob::SE2StateSpace::StateType>();
            return {s->getX(), s->getY(), 0.};
        }
        case Kind::SE3:
        {
            const auto *s = state->as<ob::SE3StateSpace::StateType>();
            return {s->getX(), s->getY(), s->getZ()};
        }
        default:
        {
            const double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
            return {v[0], v[1], dimension_ == 3 ? v[2] : 0.};
        }
    }
}

void bgonav::PositionAccess::set(ob::State *state, const Eigen::Vector3d &p) const
{
    switch (kind_)
    {
        case Kind::SE2:
            state->as<ob::SE2StateSpace::StateType>()->setXY(p.x(), p.y());
            break;
        case Kind::SE3:
            state->as<ob::SE3StateSpace::StateType>()->setXYZ(p.x(), p.y(), p.z());
            break;
        default:
        {
            double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
            v[0] = p.x();
            v[1] = p.y();
            if (dimension_ == 3)
                v[2] = p.z();
        }
    }
}
