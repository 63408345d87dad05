#pragma once

#include <memory>

#include <Eigen/Core>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include "bgonav/world/World.h"

namespace bgonav
{
    /** \brief Position (x, y[, z]) of a state of a RealVectorStateSpace of dimension 2 or 3, or the
        position part of an SE2StateSpace / SE3StateSpace. z = 0 in 2D. Throws std::invalid_argument
        for any other space. */
    Eigen::Vector3d statePosition(const ompl::base::StateSpace &space, const ompl::base::State *state);

    /** \brief OMPL state validity on a bgonav::World: inside the space bounds and a sphere of radius
        `radius` at the state's position touches no obstacle. clearance() is exact (fcl::distance) minus
        the radius: negative inside the inflated obstacles. The constructors throw std::invalid_argument
        for a null world, a negative radius, or a space whose dimension differs from the world's. */
    class WorldValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        WorldValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const World> world,
                             double radius);

        bool isValid(const ompl::base::State *state) const override;
        double clearance(const ompl::base::State *state) const override;

        const World &world() const { return *world_; }
        double radius() const { return radius_; }

    private:
        std::shared_ptr<const World> world_;
        double radius_;
    };

    /** \brief Exact motion validation: the sphere swept along the straight motion (a capsule) touches no
        obstacle and the end state is valid (si->isValid, so the bounds too). Unlike OMPL's
        DiscreteMotionValidator it cannot cut corners. Rotation in SE2/SE3 is ignored (the body is a
        sphere). As OMPL's validators, s1 is assumed valid and valid_/invalid_ count the motions checked.
        When si's validity checker is a WorldValidityChecker on the same world and radius, the end state's
        obstacle test is implied by the capsule (it contains the sphere at s2) and only its bounds are
        checked: one broad-phase query per motion instead of two, same answers.
        The lastValid overload, on an invalid motion, bisects on the swept check for the last time t in
        [0, 1] up to which the motion is free and inside the bounds (to 1e-4 of the motion, never past
        the first contact), and sets lastValid.second = t and, if lastValid.first is not null, that state. */
    class WorldMotionValidator : public ompl::base::MotionValidator
    {
    public:
        WorldMotionValidator(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const World> world,
                             double radius);

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

        const World &world() const { return *world_; }
        double radius() const { return radius_; }

    private:
        /** \brief s2 is valid given that the capsule s1 -> s2 is free. */
        bool endStateValid(const ompl::base::State *s2) const;

        std::shared_ptr<const World> world_;
        double radius_;
    };

    /** \brief True when si validates states and motions exactly on one World (a WorldValidityChecker and a
        WorldMotionValidator on the same world and radius, as useWorld() installs). Then every state on a valid
        straight motion is valid and every part of a valid motion is a valid motion, which path post-processing
        uses to skip checks that a sampling validator (OMPL's DiscreteMotionValidator) would need. */
    bool exactWorldValidation(const ompl::base::SpaceInformation &si);

    /** \brief Installs a WorldValidityChecker and a WorldMotionValidator on si (call before si->setup()). */
    void useWorld(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const World> world, double radius);
}  // namespace bgonav
