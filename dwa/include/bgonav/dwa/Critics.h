#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "bgonav/dwa/Config.h"
#include "bgonav/dwa/Types.h"

namespace bgonav::dwa
{
    /** \brief What critics may look at once per control step (like Nav2's prepare()). */
    struct CriticContext
    {
        UavState state;
        Eigen::Vector2d subGoal{Eigen::Vector2d::Zero()};
        double pathHeading{0.0};         ///< bearing of the current global-path leg (previous key point -> sub-goal)
        double lineOfSightHeading{0.0};  ///< bearing from the UAV's position to the sub-goal
        /** \brief The rest of the route: the current leg's start, the sub-goal, then the later key points. */
        std::vector<Eigen::Vector2d> route;
    };

    /** \brief A scoring term in the style of Nav2 DWB: a name, a scale (the thesis weight) and a raw
        score per candidate. Unlike DWB, a raw score is a goodness measure (higher is better); the
        controller normalises each critic's scores over the admissible candidates to [0, 1] and
        maximises the weighted sum (docs/thesis.md, decision 3). Scoring is side-effect free. */
    class TrajectoryCritic
    {
    public:
        TrajectoryCritic(std::string name, double scale) : name_(std::move(name)), scale_(scale) {}
        virtual ~TrajectoryCritic() = default;

        const std::string &name() const { return name_; }
        double scale() const { return scale_; }
        void setScale(double scale) { scale_ = scale; }

        virtual void prepare(const CriticContext &context) { context_ = context; }
        virtual double scoreTrajectory(const Trajectory &trajectory) const = 0;

    protected:
        CriticContext context_;

    private:
        std::string name_;
        double scale_;
    };

    /** \brief Heading = 1 - |angle from the predicted end pose's heading to the bearing of the sub-goal| / pi;
        1 for a rollout that arrives: one that comes within arrivalRadius of the route's last point (0: never). */
    class HeadingCritic : public TrajectoryCritic
    {
    public:
        explicit HeadingCritic(double scale, double lookahead = 0.0, double arrivalRadius = 0.0)
          : TrajectoryCritic("Heading", scale), lookahead_(lookahead), arrival_radius_(arrivalRadius) {}
        double scoreTrajectory(const Trajectory &trajectory) const override;
        /** \brief The point the end pose p is scored against: the sub-goal when lookahead is 0, else the point
            lookahead metres along the route beyond p's projection on the current leg. */
        Eigen::Vector2d target(const Eigen::Vector2d &p) const;

        /** \brief The rollout comes within arrivalRadius of the route's last point (the goal). */
        bool arrives(const Trajectory &trajectory) const;

    private:
        double lookahead_;
        double arrival_radius_;
    };

    /** \brief Dist = min clearance along the rollout (already capped by the generator) / cap. */
    class ClearanceCritic : public TrajectoryCritic
    {
    public:
        ClearanceCritic(double scale, double cap) : TrajectoryCritic("Dist", scale), cap_(cap) {}
        double scoreTrajectory(const Trajectory &trajectory) const override;

    private:
        double cap_;
    };

    /** \brief Vel = sampled v / max_speed. */
    class VelocityCritic : public TrajectoryCritic
    {
    public:
        VelocityCritic(double scale, double maxSpeed) : TrajectoryCritic("Vel", scale), max_speed_(maxSpeed) {}
        double scoreTrajectory(const Trajectory &trajectory) const override;

    private:
        double max_speed_;
    };

    /** \brief Ang = (pi - |theta_end - theta_ref|) / pi. Reference Start: theta_ref is the rollout's start
        heading and the accumulated turn is clamped at pi (docs/thesis.md, decision 3). Reference Path / LineOfSight: theta_ref
        is the context's pathHeading / lineOfSightHeading and the difference is wrapped. */
    class AngularChangeCritic : public TrajectoryCritic
    {
    public:
        explicit AngularChangeCritic(double scale, AngularReference reference = AngularReference::Start)
          : TrajectoryCritic("Ang", scale), reference_(reference) {}
        double scoreTrajectory(const Trajectory &trajectory) const override;

    private:
        AngularReference reference_;
    };

    /** \brief Maps raw scores to [0, 1] over the candidates (see Normalization). Empty in, empty out. */
    std::vector<double> normalizeScores(const std::vector<double> &raw, Normalization kind);
    /** \brief In-place variant used in the control loop (no allocation). */
    void normalizeScoresInPlace(std::vector<double> &scores, Normalization kind);
}  // namespace bgonav::dwa
