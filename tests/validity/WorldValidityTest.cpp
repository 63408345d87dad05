// OMPL bridge: state validity, exact motion validation, lastValid, and the corner cut that OMPL's
// DiscreteMotionValidator makes, each checked against an analytic reference that does not use FCL.

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "../world/TestSupport.h"
#include "bgonav/ompl_plugins/BGORRTConnect.h"
#include "bgonav/ompl_plugins/WorldValidity.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace bgonav;
using bgonav::test::box2;
using bgonav::test::box3;

namespace
{
    enum class SpaceKind
    {
        RealVector2,
        RealVector3,
        SE2,
        SE3
    };

    const char *name(SpaceKind k)
    {
        switch (k)
        {
            case SpaceKind::RealVector2:
                return "RealVector2";
            case SpaceKind::RealVector3:
                return "RealVector3";
            case SpaceKind::SE2:
                return "SE2";
            default:
                return "SE3";
        }
    }

    int dimensionOf(SpaceKind k) { return k == SpaceKind::RealVector2 || k == SpaceKind::SE2 ? 2 : 3; }

    /** \brief A space whose position part has bounds [0, extent] on every axis. */
    ob::StateSpacePtr makeSpace(SpaceKind kind, double extent)
    {
        const int dim = dimensionOf(kind);
        ob::RealVectorBounds bounds(dim);
        bounds.setLow(0.0);
        bounds.setHigh(extent);
        switch (kind)
        {
            case SpaceKind::RealVector2:
            case SpaceKind::RealVector3:
            {
                auto s = std::make_shared<ob::RealVectorStateSpace>(dim);
                s->setBounds(bounds);
                return s;
            }
            case SpaceKind::SE2:
            {
                auto s = std::make_shared<ob::SE2StateSpace>();
                s->setBounds(bounds);
                return s;
            }
            default:
            {
                auto s = std::make_shared<ob::SE3StateSpace>();
                s->setBounds(bounds);
                return s;
            }
        }
    }

    /** \brief Writes position p (and some orientation) into a state of that space. */
    void setPosition(SpaceKind kind, ob::State *state, const Eigen::Vector3d &p, double angle)
    {
        switch (kind)
        {
            case SpaceKind::RealVector2:
            case SpaceKind::RealVector3:
            {
                auto *v = state->as<ob::RealVectorStateSpace::StateType>();
                for (int i = 0; i < dimensionOf(kind); ++i)
                    v->values[i] = p[i];
                break;
            }
            case SpaceKind::SE2:
            {
                auto *s = state->as<ob::SE2StateSpace::StateType>();
                s->setXY(p.x(), p.y());
                s->setYaw(angle);
                break;
            }
            default:
            {
                auto *s = state->as<ob::SE3StateSpace::StateType>();
                s->setXYZ(p.x(), p.y(), p.z());
                s->rotation().setAxisAngle(0.3, -0.5, 0.8, angle);
                break;
            }
        }
    }

    struct ProblemWorld
    {
        SpaceKind kind;
        std::vector<Box> boxes;
        std::shared_ptr<const World> world;
        ob::SpaceInformationPtr si;
    };

    ProblemWorld makeSetup(SpaceKind kind, std::uint64_t seed, double radius, double extent = 40.0, int count = 40)
    {
        ProblemWorld s{kind, {}, nullptr, nullptr};
        const int dim = dimensionOf(kind);
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(0.0, extent), size(0.5, 4.0);
        for (int i = 0; i < count; ++i)
        {
            Box b;
            for (int k = 0; k < dim; ++k)
            {
                b.min[k] = u(rng);
                b.max[k] = b.min[k] + size(rng);
            }
            s.boxes.push_back(b);
        }
        const Bounds bounds = dim == 2 ? box2(0, 0, extent, extent) : box3(0, 0, 0, extent, extent, extent);
        s.world = std::make_shared<World>(dim, bounds, s.boxes);
        s.si = std::make_shared<ob::SpaceInformation>(makeSpace(kind, extent));
        useWorld(s.si, s.world, radius);
        s.si->setup();
        return s;
    }

    bool insideBounds(const Eigen::Vector3d &p, int dim, double extent)
    {
        for (int i = 0; i < dim; ++i)
            if (p[i] < 0.0 || p[i] > extent)
                return false;
        return true;
    }
}  // namespace

TEST(StatePosition, ReadsEverySupportedSpaceAndRejectsOthers)
{
    for (SpaceKind kind : {SpaceKind::RealVector2, SpaceKind::RealVector3, SpaceKind::SE2, SpaceKind::SE3})
    {
        const ob::StateSpacePtr space = makeSpace(kind, 10.0);
        ob::State *state = space->allocState();
        const Eigen::Vector3d p(1.5, 2.5, dimensionOf(kind) == 3 ? 3.5 : 0.0);
        setPosition(kind, state, p, 0.7);
        EXPECT_EQ(statePosition(*space, state), p) << name(kind);
        space->freeState(state);
    }
    auto rv4 = std::make_shared<ob::RealVectorStateSpace>(4);
    ob::ScopedState<> s4(rv4);
    EXPECT_THROW(statePosition(*rv4, s4.get()), std::invalid_argument);
    auto so2 = std::make_shared<ob::SO2StateSpace>();
    ob::ScopedState<> s1(so2);
    EXPECT_THROW(statePosition(*so2, s1.get()), std::invalid_argument);
}

TEST(WorldValidity, StatesAndMotionsMatchTheAnalyticReferenceInEverySpace)
{
    const double radius = 0.6, extent = 40.0;
    for (SpaceKind kind : {SpaceKind::RealVector2, SpaceKind::RealVector3, SpaceKind::SE2, SpaceKind::SE3})
    {
        const ProblemWorld s = makeSetup(kind, 100 + int(kind), radius, extent);
        const int dim = dimensionOf(kind);
        std::mt19937_64 rng(7 + int(kind));
        std::uniform_real_distribution<double> u(-1.0, extent + 1.0), step(-6.0, 6.0), angle(-3.0, 3.0);
        ob::State *a = s.si->allocState();
        ob::State *b = s.si->allocState();
        int statesChecked = 0, motionsChecked = 0, invalidMotions = 0, validMotions = 0;
        for (int t = 0; t < 3000; ++t)
        {
            Eigen::Vector3d pa = Eigen::Vector3d::Zero(), pb = Eigen::Vector3d::Zero();
            for (int k = 0; k < dim; ++k)
            {
                pa[k] = u(rng);
                pb[k] = pa[k] + step(rng);
            }
            if (t % 4 == 0)
                pb[0] = pa[0];  // axis-parallel motions
            setPosition(kind, a, pa, angle(rng));
            setPosition(kind, b, pb, angle(rng));

            const double da = test::pointBoxesDistance(pa, s.boxes, dim);
            if (std::abs(da - radius) > 1e-9)
            {
                ++statesChecked;
                ASSERT_EQ(s.si->isValid(a), insideBounds(pa, dim, extent) && da > radius) << name(kind) << " " << t;
                ASSERT_NEAR(s.si->getStateValidityChecker()->clearance(a), da - radius, 1e-9);
            }
            if (!s.si->isValid(a))
                continue;  // motions start from valid states, as in OMPL
            const double db = test::pointBoxesDistance(pb, s.boxes, dim);
            const double swept = test::segmentBoxesDistance(pa, pb, s.boxes, dim);
            if (std::abs(swept - radius) < 1e-7 || std::abs(db - radius) < 1e-7)
                continue;
            const bool expected = insideBounds(pb, dim, extent) && swept > radius;
            ++motionsChecked;
            (expected ? validMotions : invalidMotions)++;
            ASSERT_EQ(s.si->checkMotion(a, b), expected) << name(kind) << " " << t << " swept " << swept;
        }
        EXPECT_GT(statesChecked, 2900) << name(kind);
        EXPECT_GT(validMotions, 200) << name(kind);
        EXPECT_GT(invalidMotions, 100) << name(kind);
        const auto mv = s.si->getMotionValidator();
        EXPECT_EQ(mv->getValidMotionCount(), unsigned(validMotions)) << name(kind);
        EXPECT_EQ(mv->getInvalidMotionCount(), unsigned(invalidMotions)) << name(kind);
        s.si->freeState(a);
        s.si->freeState(b);
    }
}

TEST(WorldValidity, DiscreteValidatorCutsTheCornerOursDoesNot)
{
    // Box [50, 60]^2 in a 100 m square; a 0.5 m UAV passes the corner (50, 50) on the line
    // x + y = c whose distance to the corner is 0.3 m: a collision. OMPL's DiscreteMotionValidator
    // samples every 1% of the extent (1.41 m) and misses the 0.8 m long chord for most offsets.
    const double radius = 0.5, gap = 0.3;
    for (SpaceKind kind : {SpaceKind::RealVector2, SpaceKind::SE2})
    {
        auto world = std::make_shared<World>(2, box2(0, 0, 100, 100), std::vector<Box>{box2(50, 50, 60, 60)});
        auto si = std::make_shared<ob::SpaceInformation>(makeSpace(kind, 100.0));
        useWorld(si, world, radius);
        si->setup();
        auto discrete = std::make_shared<ob::DiscreteMotionValidator>(si);
        ob::State *a = si->allocState();
        ob::State *b = si->allocState();
        const double c = 100.0 - gap * std::sqrt(2.0);
        int discreteAccepted = 0;
        for (int shift = 0; shift < 40; ++shift)
        {
            const double s0 = 30.0 + 0.05 * shift;
            const Eigen::Vector3d pa(s0, c - s0, 0.0), pb(c - 30.0 + 0.03 * shift, 30.0 - 0.03 * shift, 0.0);
            setPosition(kind, a, pa, 0.0);
            setPosition(kind, b, pb, 0.0);
            ASSERT_TRUE(si->isValid(a));
            ASSERT_TRUE(si->isValid(b));
            const double exact = test::segmentBoxDistance(pa, pb, box2(50, 50, 60, 60), 2);
            ASSERT_NEAR(exact, gap, 1e-9);  // the reference sees the collision
            EXPECT_FALSE(si->checkMotion(a, b)) << name(kind) << " shift " << shift;
            discreteAccepted += discrete->checkMotion(a, b);
        }
        EXPECT_GT(discreteAccepted, 0) << name(kind) << ": the discrete validator was expected to cut the corner";
        std::cout << name(kind) << ": DiscreteMotionValidator accepted " << discreteAccepted
                  << "/40 corner-cutting motions, WorldMotionValidator 0/40\n";
        si->freeState(a);
        si->freeState(b);
    }
}

TEST(WorldValidity, LastValidIsJustBeforeTheFirstContact)
{
    for (SpaceKind kind : {SpaceKind::RealVector2, SpaceKind::RealVector3, SpaceKind::SE2, SpaceKind::SE3})
    {
        const int dim = dimensionOf(kind);
        const Box box = dim == 2 ? box2(2, 2, 4, 4) : box3(2, 2, 2, 4, 4, 4);
        auto world = std::make_shared<World>(dim, dim == 2 ? box2(0, 0, 10, 10) : box3(0, 0, 0, 10, 10, 10),
                                             std::vector<Box>{box});
        auto si = std::make_shared<ob::SpaceInformation>(makeSpace(kind, 10.0));
        useWorld(si, world, 0.5);
        si->setup();
        ob::State *a = si->allocState();
        ob::State *b = si->allocState();
        ob::State *last = si->allocState();
        const double z = dim == 3 ? 3.0 : 0.0;

        // Head-on: from x = 0 to x = 10 at y = 3: contact when x = 1.5, t = 0.15.
        setPosition(kind, a, {0, 3, z}, 0.0);
        setPosition(kind, b, {10, 3, z}, 1.0);
        std::pair<ob::State *, double> lastValid{last, -1.0};
        EXPECT_FALSE(si->checkMotion(a, b, lastValid));
        EXPECT_LE(lastValid.second, 0.15);
        EXPECT_GE(lastValid.second, 0.15 - 1e-3);
        const Eigen::Vector3d pl = statePosition(*si->getStateSpace(), last);
        EXPECT_NEAR(pl.x(), 10.0 * lastValid.second, 1e-9);
        EXPECT_TRUE(world->isSegmentFree({0, 3, z}, pl, 0.5));

        // Grazing the corner (2, 4) from above: first contact from the analytic reference, by bisection.
        const Eigen::Vector3d pa(0, 4.1, z), pb(8, 5.1, z);
        setPosition(kind, a, pa, 0.0);
        setPosition(kind, b, pb, 0.0);
        ASSERT_LT(test::segmentBoxDistance(pa, pb, box, dim), 0.5);
        double lo = 0.0, hi = 1.0;
        for (int i = 0; i < 60; ++i)
        {
            const double mid = 0.5 * (lo + hi);
            (test::segmentBoxDistance(pa, pa + mid * (pb - pa), box, dim) > 0.5 ? lo : hi) = mid;
        }
        lastValid = {last, -1.0};
        EXPECT_FALSE(si->checkMotion(a, b, lastValid));
        EXPECT_LE(lastValid.second, hi) << name(kind);
        EXPECT_GE(lastValid.second, lo - 1e-3) << name(kind);

        // Leaving the bounds: from y = 9 to y = 11 at x = 8 leaves at t = 0.5.
        setPosition(kind, a, {8, 9, z}, 0.0);
        setPosition(kind, b, {8, 11, z}, 0.0);
        lastValid = {nullptr, -1.0};
        EXPECT_FALSE(si->checkMotion(a, b, lastValid));
        EXPECT_LE(lastValid.second, 0.5);
        EXPECT_GE(lastValid.second, 0.5 - 1e-3);

        // A valid motion returns true and counts as valid.
        setPosition(kind, a, {8, 1, z}, 0.0);
        setPosition(kind, b, {8, 9, z}, 0.0);
        lastValid = {last, -1.0};
        EXPECT_TRUE(si->checkMotion(a, b, lastValid));
        EXPECT_EQ(si->getMotionValidator()->getValidMotionCount(), 1u);
        EXPECT_EQ(si->getMotionValidator()->getInvalidMotionCount(), 3u);
        si->freeState(a);
        si->freeState(b);
        si->freeState(last);
    }
}

TEST(WorldValidity, PlannedPathIsCollisionFreeUnderTheAnalyticReference)
{
    ompl::RNG::setSeed(42);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const double radius = 1.0;
    std::vector<Box> boxes{box2(20, 0, 30, 70), box2(50, 30, 60, 100), box2(70, 0, 75, 60), box2(35, 75, 45, 85)};
    for (int i = 0; i < 12; ++i)  // small blocks for the corner tightening and the B-spline to work around
        boxes.push_back(box2(32 + 3 * i, 10 + 5 * (i % 4), 33.5 + 3 * i, 12 + 5 * (i % 4)));
    auto world = std::make_shared<World>(2, box2(0, 0, 100, 100), boxes);
    og::SimpleSetup ss(makeSpace(SpaceKind::RealVector2, 100.0));
    useWorld(ss.getSpaceInformation(), world, radius);
    ob::ScopedState<> start(ss.getStateSpace()), goal(ss.getStateSpace());
    start[0] = 1.0;
    start[1] = 1.0;
    goal[0] = 85.0;
    goal[1] = 30.0;
    ss.setStartAndGoalStates(start, goal);
    // BGO-RRT-Connect's post-processing skips the checks that exact validation makes redundant
    // (exactWorldValidation): audited here against the analytic reference, with and without the graph search.
    const auto &si = ss.getSpaceInformation();
    auto bgo = std::make_shared<BGORRTConnect>(si);
    auto bgoGraph = std::make_shared<BGORRTConnect>(si);
    bgoGraph->setGraphNeighbors(10);
    for (const ob::PlannerPtr &planner :
         std::vector<ob::PlannerPtr>{std::make_shared<og::RRTConnect>(si), bgo, bgoGraph})
    {
        ss.setPlanner(planner);
        for (int run = 0; run < 5; ++run)
        {
            ss.clear();
            ASSERT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
            if (planner->getName() == "RRTConnect")
                ss.simplifySolution();
            const og::PathGeometric &path = ss.getSolutionPath();
            ASSERT_GE(path.getStateCount(), 2u);
            for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            {
                const Eigen::Vector3d p = statePosition(*ss.getStateSpace(), path.getState(i));
                const Eigen::Vector3d q = statePosition(*ss.getStateSpace(), path.getState(i + 1));
                EXPECT_GT(test::segmentBoxesDistance(p, q, boxes, 2), radius)
                    << planner->getName() << " run " << run << " segment " << i;
            }
        }
    }
}

TEST(WorldValidity, InstallationAndArguments)
{
    auto world2 = std::make_shared<World>(2, box2(0, 0, 10, 10), std::vector<Box>{box2(2, 2, 4, 4)});
    auto si = std::make_shared<ob::SpaceInformation>(makeSpace(SpaceKind::SE2, 10.0));
    useWorld(si, world2, 0.25);
    si->setup();
    const auto checker = std::dynamic_pointer_cast<WorldValidityChecker>(si->getStateValidityChecker());
    ASSERT_TRUE(checker);
    EXPECT_EQ(checker->radius(), 0.25);
    EXPECT_EQ(&checker->world(), world2.get());
    EXPECT_TRUE(checker->getSpecs().clearanceComputationType == ob::StateValidityCheckerSpecs::EXACT);
    EXPECT_TRUE(std::dynamic_pointer_cast<WorldMotionValidator>(si->getMotionValidator()));

    auto si3 = std::make_shared<ob::SpaceInformation>(makeSpace(SpaceKind::SE3, 10.0));
    EXPECT_THROW(useWorld(si3, world2, 0.5), std::invalid_argument);  // 3D space, 2D world
    EXPECT_THROW(WorldValidityChecker(si, nullptr, 0.5), std::invalid_argument);
    EXPECT_THROW(WorldMotionValidator(si, world2, -0.1), std::invalid_argument);
}

namespace
{
    /** A user's own validity checker: the world's test plus a forbidden half-plane x > 5 that the world lacks. */
    class StricterChecker : public ob::StateValidityChecker
    {
    public:
        StricterChecker(const ob::SpaceInformationPtr &si, std::shared_ptr<const World> world)
          : ob::StateValidityChecker(si), inner_(si, std::move(world), 0.25)
        {
        }
        bool isValid(const ob::State *state) const override
        {
            return inner_.isValid(state) && statePosition(*si_->getStateSpace(), state).x() <= 5.0;
        }

    private:
        WorldValidityChecker inner_;
    };
}  // namespace

TEST(WorldValidity, MotionEndStateAsksAForeignValidityCheckerAndExactnessIsReportedOnlyForOneWorld)
{
    auto world = std::make_shared<World>(2, box2(0, 0, 10, 10), std::vector<Box>{box2(2, 2, 4, 4)});
    auto si = std::make_shared<ob::SpaceInformation>(makeSpace(SpaceKind::RealVector2, 10.0));
    useWorld(si, world, 0.25);
    si->setup();
    EXPECT_TRUE(exactWorldValidation(*si));
    ob::ScopedState<> a(si), b(si);
    a[0] = 1.0, a[1] = 8.0, b[0] = 8.0, b[1] = 8.0;  // free of the box, ends in the user's forbidden half-plane
    EXPECT_TRUE(si->checkMotion(a.get(), b.get()));

    // The motion validator's end-state shortcut holds only for its own world's checker: a user's checker is asked.
    si->setStateValidityChecker(std::make_shared<StricterChecker>(si, world));
    EXPECT_FALSE(exactWorldValidation(*si));
    EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
    b[0] = 4.5;
    EXPECT_TRUE(si->checkMotion(a.get(), b.get()));

    // Same world, another radius: not exact either (the capsule of 0.25 does not contain a sphere of 0.5).
    si->setStateValidityChecker(std::make_shared<WorldValidityChecker>(si, world, 0.5));
    EXPECT_FALSE(exactWorldValidation(*si));
    a[0] = 3.0, a[1] = 8.0, b[0] = 3.0, b[1] = 4.4;  // ends 0.4 above the box: free at 0.25, not at 0.5
    EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
    si->setStateValidityChecker(std::make_shared<WorldValidityChecker>(si, world, 0.25));
    EXPECT_TRUE(si->checkMotion(a.get(), b.get()));
    EXPECT_TRUE(exactWorldValidation(*si));
}
