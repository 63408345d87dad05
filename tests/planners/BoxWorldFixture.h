#pragma once

// Test-only world: axis-aligned boxes, an analytic validity checker and an analytic motion validator, and an
// exact segment test used to audit every returned path independently of the code under test.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

namespace bgotest
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    struct P3
    {
        double x{0}, y{0}, z{0};
    };

    struct AABB
    {
        P3 lo, hi;
    };

    enum class SpaceKind
    {
        R2,
        R3,
        SE2,
        SE3
    };

    inline std::string kindName(SpaceKind k)
    {
        switch (k)
        {
            case SpaceKind::R2:
                return "R2";
            case SpaceKind::R3:
                return "R3";
            case SpaceKind::SE2:
                return "SE2";
            default:
                return "SE3";
        }
    }

    inline bool is3D(SpaceKind k)
    {
        return k == SpaceKind::R3 || k == SpaceKind::SE3;
    }

    /** Reads the position of a state, written here independently of bgonav::PositionAccess. */
    inline P3 positionOf(SpaceKind k, const ob::State *s)
    {
        switch (k)
        {
            case SpaceKind::R2:
            {
                const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
                return {v[0], v[1], 0.};
            }
            case SpaceKind::R3:
            {
                const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
                return {v[0], v[1], v[2]};
            }
            case SpaceKind::SE2:
            {
                const auto *t = s->as<ob::SE2StateSpace::StateType>();
                return {t->getX(), t->getY(), 0.};
            }
            default:
            {
                const auto *t = s->as<ob::SE3StateSpace::StateType>();
                return {t->getX(), t->getY(), t->getZ()};
            }
        }
    }

    /** Liang–Barsky: does the closed segment a-b touch the closed box? Only x, y in 2D. */
    inline bool segmentHitsBox(const P3 &a, const P3 &b, const AABB &box, bool threeD)
    {
        double t0 = 0., t1 = 1.;
        const std::array<double, 3> pa{a.x, a.y, a.z}, pb{b.x, b.y, b.z}, lo{box.lo.x, box.lo.y, box.lo.z},
            hi{box.hi.x, box.hi.y, box.hi.z};
        for (int i = 0; i < (threeD ? 3 : 2); ++i)
        {
            const double d = pb[i] - pa[i];
            if (std::abs(d) < 1e-15)
            {
                if (pa[i] < lo[i] || pa[i] > hi[i])
                    return false;
                continue;
            }
            double ta = (lo[i] - pa[i]) / d, tb = (hi[i] - pa[i]) / d;
            if (ta > tb)
                std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
            if (t0 > t1)
                return false;
        }
        return true;
    }

    class BoxWorld
    {
    public:
        BoxWorld(SpaceKind kind, std::vector<AABB> boxes, P3 lo, P3 hi, double inflation = 0.5)
          : kind_(kind), lo_(lo), hi_(hi)
        {
            for (auto b : boxes)
            {
                b.lo = {b.lo.x - inflation, b.lo.y - inflation, b.lo.z - inflation};
                b.hi = {b.hi.x + inflation, b.hi.y + inflation, b.hi.z + inflation};
                inflated_.push_back(b);
            }
        }

        SpaceKind kind() const { return kind_; }
        const std::vector<AABB> &inflatedBoxes() const { return inflated_; }

        bool pointFree(const P3 &p) const { return segmentFree(p, p); }

        bool segmentFree(const P3 &a, const P3 &b) const
        {
            for (const auto &box : inflated_)
                if (segmentHitsBox(a, b, box, is3D(kind_)))
                    return false;
            return true;
        }

        /** The independent audit: every segment of the path is exactly collision-free and inside the bounds. */
        bool pathFree(const og::PathGeometric &path, std::string *why = nullptr) const
        {
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
            {
                const P3 p = positionOf(kind_, path.getState(i));
                if (p.x < lo_.x - 1e-9 || p.y < lo_.y - 1e-9 || p.x > hi_.x + 1e-9 || p.y > hi_.y + 1e-9 ||
                    (is3D(kind_) && (p.z < lo_.z - 1e-9 || p.z > hi_.z + 1e-9)))
                {
                    if (why)
                        *why = "state " + std::to_string(i) + " out of bounds";
                    return false;
                }
                if (i + 1 < path.getStateCount() && !segmentFree(p, positionOf(kind_, path.getState(i + 1))))
                {
                    if (why)
                        *why = "segment " + std::to_string(i) + " hits a box";
                    return false;
                }
            }
            return true;
        }

        ob::SpaceInformationPtr makeSpaceInformation() const;

    private:
        SpaceKind kind_;
        P3 lo_, hi_;
        std::vector<AABB> inflated_;
    };

    /** Exact motion validation against the (inflated) boxes. */
    class BoxMotionValidator : public ob::MotionValidator
    {
    public:
        BoxMotionValidator(const ob::SpaceInformationPtr &si, const BoxWorld &world)
          : ob::MotionValidator(si), world_(world)
        {
        }

        bool checkMotion(const ob::State *s1, const ob::State *s2) const override
        {
            if (!si_->isValid(s2))
            {
                ++invalid_;
                return false;
            }
            const bool ok = world_.segmentFree(positionOf(world_.kind(), s1), positionOf(world_.kind(), s2));
            ok ? ++valid_ : ++invalid_;
            return ok;
        }

        bool checkMotion(const ob::State *s1, const ob::State *s2,
                         std::pair<ob::State *, double> &lastValid) const override
        {
            if (checkMotion(s1, s2))
                return true;
            // Bisection for the last valid fraction; precise enough for planners that use it.
            double lo = 0., hi = 1.;
            ob::State *probe = si_->allocState();
            for (int i = 0; i < 40; ++i)
            {
                const double mid = 0.5 * (lo + hi);
                si_->getStateSpace()->interpolate(s1, s2, mid, probe);
                if (si_->isValid(probe) &&
                    world_.segmentFree(positionOf(world_.kind(), s1), positionOf(world_.kind(), probe)))
                    lo = mid;
                else
                    hi = mid;
            }
            if (lastValid.first)
                si_->getStateSpace()->interpolate(s1, s2, lo, lastValid.first);
            lastValid.second = lo;
            si_->freeState(probe);
            return false;
        }

    private:
        const BoxWorld &world_;
    };

    inline ob::SpaceInformationPtr BoxWorld::makeSpaceInformation() const
    {
        ob::StateSpacePtr space;
        const int dim = is3D(kind_) ? 3 : 2;
        ob::RealVectorBounds bounds(dim);
        bounds.setLow(0, lo_.x);
        bounds.setHigh(0, hi_.x);
        bounds.setLow(1, lo_.y);
        bounds.setHigh(1, hi_.y);
        if (dim == 3)
        {
            bounds.setLow(2, lo_.z);
            bounds.setHigh(2, hi_.z);
        }
        switch (kind_)
        {
            case SpaceKind::R2:
            case SpaceKind::R3:
            {
                auto s = std::make_shared<ob::RealVectorStateSpace>(dim);
                s->setBounds(bounds);
                space = s;
                break;
            }
            case SpaceKind::SE2:
            {
                auto s = std::make_shared<ob::SE2StateSpace>();
                s->setBounds(bounds);
                space = s;
                break;
            }
            default:
            {
                auto s = std::make_shared<ob::SE3StateSpace>();
                s->setBounds(bounds);
                space = s;
            }
        }
        auto si = std::make_shared<ob::SpaceInformation>(space);
        const BoxWorld *self = this;
        si->setStateValidityChecker([si_raw = si.get(), self](const ob::State *s)
                                    { return si_raw->satisfiesBounds(s) && self->pointFree(positionOf(self->kind_, s)); });
        si->setMotionValidator(std::make_shared<BoxMotionValidator>(si, *this));
        si->setup();
        return si;
    }

    /** A state at position p (orientation identity / yaw 0). */
    inline ob::ScopedState<> stateAt(const ob::SpaceInformationPtr &si, SpaceKind k, const P3 &p)
    {
        ob::ScopedState<> s(si);
        switch (k)
        {
            case SpaceKind::R2:
                s[0] = p.x;
                s[1] = p.y;
                break;
            case SpaceKind::R3:
                s[0] = p.x;
                s[1] = p.y;
                s[2] = p.z;
                break;
            case SpaceKind::SE2:
            {
                auto *t = s->as<ob::SE2StateSpace::StateType>();
                t->setXY(p.x, p.y);
                t->setYaw(0.);
                break;
            }
            default:
            {
                auto *t = s->as<ob::SE3StateSpace::StateType>();
                t->setXYZ(p.x, p.y, p.z);
                t->rotation().setIdentity();
            }
        }
        return s;
    }

    /** The references §2.5 map: 100×100, four boxes; in 3D boxes span z in [0, 15] of a [0, 20] space. */
    inline std::vector<AABB> referenceBoxes()
    {
        return {{{20, 0, 0}, {30, 70, 15}}, {{50, 30, 0}, {60, 100, 15}}, {{35, 80, 0}, {45, 95, 15}},
                {{70, 5, 0}, {80, 20, 15}}};
    }

    /** Connections between the two trees in a bidirectional planner's data: edges from a start-tree vertex (tag 1)
        to a goal-tree vertex (tag 2), as BGORRTConnect exports its bridges. */
    inline int treeBridges(const ob::PlannerData &data)
    {
        int count = 0;
        for (unsigned int i = 0; i < data.numVertices(); ++i)
        {
            std::vector<unsigned int> out;
            data.getEdges(i, out);
            for (unsigned int j : out)
                count += data.getVertex(i).getTag() == 1 && data.getVertex(j).getTag() == 2 ? 1 : 0;
        }
        return count;
    }

    /** Ends an anytime solve once `costs` (filled by the intermediate-solution callback) holds `reports` entries;
        the minute is a guard against a broken build only, never what ends a passing test. */
    inline ob::PlannerTerminationCondition afterReports(const std::vector<double> &costs, std::size_t reports)
    {
        return ob::plannerOrTerminationCondition(
            ob::PlannerTerminationCondition([&costs, reports] { return costs.size() >= reports; }),
            ob::timedPlannerTerminationCondition(60.));
    }

    inline double dist(const P3 &a, const P3 &b)
    {
        return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
    }
}  // namespace bgotest
