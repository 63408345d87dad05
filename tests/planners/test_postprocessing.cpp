// Greedy pruning, the clamped B-spline and the kinematic constraints, audited with the analytic box test.

#include <cmath>
#include <memory>

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "BoxWorldFixture.h"
#include "bgonav/ompl_plugins/BGORRT.h"
#include "bgonav/ompl_plugins/BGORRTConnect.h"
#include "bgonav/ompl_plugins/KinematicConstraints.h"
#include "bgonav/ompl_plugins/PathPostProcessing.h"

using namespace bgotest;

namespace
{
    constexpr double kPi = 3.14159265358979323846;

    struct Scene
    {
        std::unique_ptr<BoxWorld> world;
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
    };

    Scene referenceSetup(SpaceKind kind)
    {
        Scene s;
        s.world = std::make_unique<BoxWorld>(kind, referenceBoxes(), P3{0, 0, 0}, P3{100, 100, 20});
        s.si = s.world->makeSpaceInformation();
        s.pdef = std::make_shared<ob::ProblemDefinition>(s.si);
        s.pdef->setStartAndGoalStates(stateAt(s.si, kind, {0, 0, is3D(kind) ? 5. : 0.}),
                                      stateAt(s.si, kind, {85, 30, is3D(kind) ? 5. : 0.}));
        return s;
    }

    og::PathGeometric rawRRTConnectPath(const Scene &s, double range)
    {
        auto rrtc = std::make_shared<og::RRTConnect>(s.si);
        rrtc->setRange(range);
        ob::PlannerPtr planner = rrtc;
        planner->setProblemDefinition(s.pdef);
        s.pdef->clearSolutionPaths();
        EXPECT_EQ(planner->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
        return *s.pdef->getSolutionPath()->as<og::PathGeometric>();
    }

    double turnDegrees(const P3 &a, const P3 &b, const P3 &c)
    {
        const double ux = b.x - a.x, uy = b.y - a.y, uz = b.z - a.z, vx = c.x - b.x, vy = c.y - b.y, vz = c.z - b.z;
        const double nu = std::sqrt(ux * ux + uy * uy + uz * uz), nv = std::sqrt(vx * vx + vy * vy + vz * vz);
        if (nu < 1e-12 || nv < 1e-12)
            return 0.;
        return std::acos(std::max(-1., std::min(1., (ux * vx + uy * vy + uz * vz) / (nu * nv)))) * 180. / kPi;
    }
}  // namespace

TEST(GreedyPrune, NeverLengthensAndStaysExactlyValid)
{
    Scene s = referenceSetup(SpaceKind::R2);
    for (int run = 0; run < 20; ++run)
    {
        og::PathGeometric path = rawRRTConnectPath(s, 2.);
        const double before = path.length();
        const std::size_t states = path.getStateCount();
        ASSERT_TRUE(bgonav::greedyPrune(path));
        EXPECT_LE(path.length(), before + 1e-9);
        EXPECT_LE(path.getStateCount(), states);
        EXPECT_TRUE(s.world->pathFree(path));
        // Greedy: no kept vertex can be skipped by a straight valid motion to the one two ahead... from the goal
        // side, the first kept predecessor of the goal is the farthest visible one.
        const auto &st = path.getStates();
        for (std::size_t j = 0; j + 1 < path.getStateCount() - 1; ++j)
            EXPECT_FALSE(s.si->checkMotion(st[j], st.back())) << "a farther state than the kept one sees the goal";
    }
}

TEST(GreedyPrune, StopsEarlyOnTerminationAndKeepsAValidPath)
{
    Scene s = referenceSetup(SpaceKind::R2);
    og::PathGeometric path = rawRRTConnectPath(s, 2.);
    og::PathGeometric original = path;
    EXPECT_FALSE(bgonav::greedyPrune(path, {}, ob::plannerAlwaysTerminatingCondition()));
    EXPECT_EQ(path.getStateCount(), original.getStateCount());
    EXPECT_TRUE(s.world->pathFree(path));
}

TEST(BSpline, ClampedCurveStartsAndEndsAtTheEndControlPoints)
{
    const std::vector<Eigen::Vector3d> ctrl{{0, 0, 0}, {1, 2, 0}, {3, 3, 0}, {4, 0, 0}, {6, 1, 0}};
    EXPECT_LT((bgonav::evaluateClampedBSpline(ctrl, 3, 0.) - ctrl.front()).norm(), 1e-12);
    EXPECT_LT((bgonav::evaluateClampedBSpline(ctrl, 3, 1.) - ctrl.back()).norm(), 1e-12);
    // Four control points: the clamped cubic B-spline is the cubic Bézier curve.
    const std::vector<Eigen::Vector3d> four{{0, 0, 0}, {1, 2, 0}, {3, 3, 0}, {4, 0, 0}};
    const double t = 0.3;
    const Eigen::Vector3d bezier = std::pow(1 - t, 3) * four[0] + 3 * t * std::pow(1 - t, 2) * four[1] +
                                   3 * t * t * (1 - t) * four[2] + t * t * t * four[3];
    EXPECT_LT((bgonav::evaluateClampedBSpline(four, 3, t) - bezier).norm(), 1e-12);
    // Partition of unity / convex hull: every point lies in the bounding box of the control points.
    for (double u = 0.; u <= 1.; u += 0.01)
    {
        const Eigen::Vector3d c = bgonav::evaluateClampedBSpline(ctrl, 3, u);
        EXPECT_GE(c.x(), -1e-12);
        EXPECT_LE(c.x(), 6. + 1e-12);
        EXPECT_GE(c.y(), -1e-12);
        EXPECT_LE(c.y(), 3. + 1e-12);
    }
}

TEST(BSpline, SmoothedPrunedPathsAreExactlyValid)
{
    for (SpaceKind kind : {SpaceKind::R2, SpaceKind::SE2, SpaceKind::R3})
    {
        Scene s = referenceSetup(kind);
        for (int run = 0; run < 10; ++run)
        {
            og::PathGeometric path = rawRRTConnectPath(s, 2.);
            bgonav::greedyPrune(path);
            const std::size_t corners = path.getStateCount();
            const bool smoothed = bgonav::clampedBSplineSmooth(path);
            std::string why;
            EXPECT_TRUE(s.world->pathFree(path, &why)) << kindName(kind) << ": " << why;
            if (corners >= 3)
            {
                EXPECT_TRUE(smoothed);
            }
            EXPECT_LT(dist(positionOf(kind, path.getState(0)), {0, 0, is3D(kind) ? 5. : 0.}), 1e-9);
            EXPECT_LT(dist(positionOf(kind, path.getStates().back()), {85, 30, is3D(kind) ? 5. : 0.}), 1e-9);
        }
    }
}

TEST(BSpline, RepairsACurveThatWouldCutAnObstacleCorner)
{
    // A polyline hugging the corner of a box: the unrepaired spline would cut through the box.
    BoxWorld world(SpaceKind::R2, {{{10, 0, 0}, {20, 10, 0}}}, {0, 0, 0}, {40, 40, 0}, 0.);
    auto si = world.makeSpaceInformation();
    og::PathGeometric path(si);
    for (const P3 &p : {P3{0, 10.01, 0}, P3{20.01, 10.01, 0}, P3{20.01, 0, 0}})
        path.append(stateAt(si, SpaceKind::R2, p).get());
    ASSERT_TRUE(world.pathFree(path));
    // Without repair the plain curve enters the box:
    const std::vector<Eigen::Vector3d> ctrl{{0, 10.01, 0}, {20.01, 10.01, 0}, {20.01, 0, 0}};
    bool plainHits = false;
    for (double u = 0.; u < 1.; u += 0.01)
    {
        const Eigen::Vector3d a = bgonav::evaluateClampedBSpline(ctrl, 2, u);
        const Eigen::Vector3d b = bgonav::evaluateClampedBSpline(ctrl, 2, u + 0.01);
        plainHits = plainHits || !world.segmentFree({a.x(), a.y(), 0}, {b.x(), b.y(), 0});
    }
    ASSERT_TRUE(plainHits);
    EXPECT_TRUE(bgonav::clampedBSplineSmooth(path));
    EXPECT_TRUE(world.pathFree(path));
    // The repair made the corner a triple control point, which the curve interpolates: a sample sits on it.
    bool throughCorner = false;
    for (const auto *st : path.getStates())
        throughCorner = throughCorner || dist(positionOf(SpaceKind::R2, st), {20.01, 10.01, 0}) < 1e-9;
    EXPECT_TRUE(throughCorner);
}

TEST(BSpline, AdaptiveSamplingIsValidEndsExactlyAndNeedsFewerStatesThanDense)
{
    for (SpaceKind kind : {SpaceKind::R2, SpaceKind::R3})
    {
        Scene s = referenceSetup(kind);
        for (int run = 0; run < 10; ++run)
        {
            og::PathGeometric polyline = rawRRTConnectPath(s, 2.);
            bgonav::greedyPrune(polyline);
            if (polyline.getStateCount() < 3)
                continue;
            og::PathGeometric adaptive(polyline), dense(polyline);
            bgonav::BSplineOptions denseOptions;
            denseOptions.maxChordLength = polyline.length() / 200.;
            denseOptions.chordTolerance = 1e-4;
            ASSERT_TRUE(bgonav::clampedBSplineSmooth(adaptive));
            ASSERT_TRUE(bgonav::clampedBSplineSmooth(dense, {}, denseOptions));
            std::string why;
            EXPECT_TRUE(s.world->pathFree(adaptive, &why)) << kindName(kind) << ": " << why;
            EXPECT_TRUE(s.world->pathFree(dense, &why)) << kindName(kind) << ": " << why;
            // First and last states are the input's, bit for bit.
            EXPECT_TRUE(s.si->getStateSpace()->equalStates(adaptive.getState(0), polyline.getState(0)));
            EXPECT_TRUE(s.si->getStateSpace()->equalStates(adaptive.getStates().back(), polyline.getStates().back()));
            EXPECT_LT(adaptive.getStateCount(), dense.getStateCount());
            // Same curve: the coarse polyline is at most slightly shorter than the dense one (chords under-run arcs)
            // and both are no longer than the input polyline by more than rounding.
            EXPECT_NEAR(adaptive.length(), dense.length(), 5e-3 * dense.length());
        }
    }
}

TEST(BSpline, ChordToleranceBoundsTheDistanceFromTheCurve)
{
    // An L-shaped control polygon in free space: no repair, so the samples lie on the plain curve.
    BoxWorld world(SpaceKind::R2, {}, {0, 0, 0}, {40, 40, 0}, 0.);
    auto si = world.makeSpaceInformation();
    const std::vector<Eigen::Vector3d> ctrl{{1, 1, 0}, {30, 1, 0}, {30, 30, 0}, {5, 30, 0}};
    for (double tolerance : {0.5, 0.05, 0.005})
    {
        og::PathGeometric path(si);
        for (const auto &c : ctrl)
            path.append(stateAt(si, SpaceKind::R2, {c.x(), c.y(), 0}).get());
        bgonav::BSplineOptions options;
        options.chordTolerance = tolerance;
        options.maxSampleTurn = 180.;
        ASSERT_TRUE(bgonav::clampedBSplineSmooth(path, {}, options));
        // Every chord midpoint is close to the curve: the distance to a dense evaluation of it.
        double worst = 0.;
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const P3 a = positionOf(SpaceKind::R2, path.getState(i)), b = positionOf(SpaceKind::R2, path.getState(i + 1));
            const Eigen::Vector3d mid(0.5 * (a.x + b.x), 0.5 * (a.y + b.y), 0.);
            double nearest = 1e9;
            for (int k = 0; k <= 20000; ++k)
                nearest = std::min(nearest, (bgonav::evaluateClampedBSpline(ctrl, 3, k / 20000.) - mid).norm());
            worst = std::max(worst, nearest);
        }
        // The criterion is tested at the parameter midpoint; allow a factor 2 for the chord midpoint.
        EXPECT_LE(worst, 2. * tolerance + 2e-3) << "tolerance " << tolerance;
    }
}

TEST(Kinematics, TreeAndFinalPathRespectTurnLengthAndClimbLimits)
{
    for (bool connect : {false, true})
        for (SpaceKind kind : {SpaceKind::R2, SpaceKind::R3})
        {
            Scene s = referenceSetup(kind);
            ob::PlannerPtr planner;
            if (connect)
                planner = std::make_shared<bgonav::BGORRTConnect>(s.si);
            else
                planner = std::make_shared<bgonav::BGORRT>(s.si);
            auto &params = planner->params();
            ASSERT_TRUE(params.setParam("range", "2"));
            ASSERT_TRUE(params.setParam("max_turn_angle", "90"));
            ASSERT_TRUE(params.setParam("min_segment_length", "1"));
            if (is3D(kind))
            {
                ASSERT_TRUE(params.setParam("max_climb_angle", "30"));
            }
            bgonav::KinematicConstraints kc;
            kc.maxTurnAngle = 90. * kPi / 180.;
            kc.minSegmentLength = 1.;
            kc.maxClimbAngle = is3D(kind) ? 30. * kPi / 180. : 0.;
            planner->setProblemDefinition(s.pdef);
            for (bool smooth : {false, true})
            {
                params.setParam("smooth", smooth ? "true" : "false");
                planner->clear();
                s.pdef->clearSolutionPaths();
                const ob::PlannerStatus status = planner->solve(10.0);
                ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION)
                    << (connect ? "connect " : "rrt ") << kindName(kind) << (smooth ? " smooth" : "");
                ob::PlannerData data(s.si);
                planner->getPlannerData(data);
                for (unsigned int i = 0; i < data.numVertices(); ++i)
                {
                    std::vector<unsigned int> out;
                    data.getEdges(i, out);
                    const P3 b = positionOf(kind, data.getVertex(i).getState());
                    for (unsigned int j : out)
                    {
                        if (data.getVertex(i).getTag() != data.getVertex(j).getTag())
                            continue;  // the bridge duplicates a state; the junction is checked on the path
                        const P3 c = positionOf(kind, data.getVertex(j).getState());
                        // The closing edge into the goal is exempt from the minimum length (documented).
                        if (!(data.isGoalVertex(j) && !connect))
                        {
                            EXPECT_GE(dist(b, c), 1. - 1e-9);
                        }
                        EXPECT_LE(std::abs(c.z - b.z), std::hypot(c.x - b.x, c.y - b.y) * std::tan(kc.maxClimbAngle) + 1e-9);
                        std::vector<unsigned int> in;
                        data.getIncomingEdges(i, in);
                        for (unsigned int h : in)
                            if (data.getVertex(h).getTag() == data.getVertex(i).getTag())
                            {
                                EXPECT_LE(turnDegrees(positionOf(kind, data.getVertex(h).getState()), b, c), 90. + 1e-6);
                            }
                    }
                }
                og::PathGeometric path = *s.pdef->getSolutionPath()->as<og::PathGeometric>();
                EXPECT_TRUE(s.world->pathFree(path));
                const bgonav::KinematicViolation v = bgonav::checkKinematics(kc, path, !smooth);
                EXPECT_TRUE(v.ok) << (connect ? "connect " : "rrt ") << kindName(kind) << (smooth ? " smooth: " : ": ")
                                  << v.what;
            }
        }
}

TEST(Kinematics, PruningDoesNotCreateViolations)
{
    Scene s = referenceSetup(SpaceKind::R2);
    bgonav::KinematicConstraints kc;
    kc.maxTurnAngle = 90. * kPi / 180.;
    kc.minSegmentLength = 1.;
    auto planner = std::make_shared<bgonav::BGORRT>(s.si);
    planner->setRange(2.);
    planner->setMaxTurnAngle(90.);
    planner->setMinSegmentLength(1.);
    planner->setPrune(false);
    planner->setSmooth(false);
    planner->setProblemDefinition(s.pdef);
    for (int run = 0; run < 10; ++run)
    {
        planner->clear();
        s.pdef->clearSolutionPaths();
        ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
        og::PathGeometric path = *s.pdef->getSolutionPath()->as<og::PathGeometric>();
        ASSERT_TRUE(bgonav::checkKinematics(kc, path).ok);
        const double before = path.length();
        bgonav::greedyPrune(path, kc);
        EXPECT_LE(path.length(), before + 1e-9);
        const auto v = bgonav::checkKinematics(kc, path);
        EXPECT_TRUE(v.ok) << v.what;
        EXPECT_TRUE(s.world->pathFree(path));
    }
}

TEST(TightenCorners, ShortensPrunedPathsAndKeepsThemExactlyValid)
{
    Scene s = referenceSetup(SpaceKind::R2);
    int shorter = 0;
    for (int run = 0; run < 10; ++run)
    {
        og::PathGeometric path = rawRRTConnectPath(s, 2.);
        bgonav::greedyPrune(path);
        const double pruned = path.length();
        EXPECT_TRUE(bgonav::tightenCorners(path));
        EXPECT_LE(path.length(), pruned + 1e-9);
        shorter += path.length() < pruned - 1e-3;
        std::string why;
        EXPECT_TRUE(s.world->pathFree(path, &why)) << why;
    }
    EXPECT_GT(shorter, 0);
}

TEST(Kinematics, ATurnAndClimbLimitedTreeClosesOnTheGoalInR3)
{
    // Under turn and climb limits the node nearest the goal may face the wrong way for the closing edge. Measured
    // before the fix, 200 runs of this setup: 9 found no exact path in 400000 iterations (34 of 200 in 3 s);
    // after it the most any of 300 runs needed was 33572. The budget is counted in iterations (one per call of
    // the termination condition), so that the test does not depend on the machine's speed.
    for (int run = 0; run < 60; ++run)
    {
        Scene s = referenceSetup(SpaceKind::R3);
        auto planner = std::make_shared<bgonav::BGORRT>(s.si);
        planner->setRange(2.);
        planner->setMaxTurnAngle(90.);
        planner->setMinSegmentLength(1.);
        planner->setMaxClimbAngle(30.);
        planner->setProblemDefinition(s.pdef);
        long iterations = 0;
        const ob::PlannerStatus status =
            planner->solve(ob::PlannerTerminationCondition([&] { return ++iterations > 200000; }));
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << "run " << run << ", " << iterations << " iterations";
        og::PathGeometric path = *s.pdef->getSolutionPath()->as<og::PathGeometric>();
        EXPECT_TRUE(s.world->pathFree(path));
        bgonav::KinematicConstraints kc;
        kc.maxTurnAngle = 90. * kPi / 180.;
        kc.minSegmentLength = 1.;
        kc.maxClimbAngle = 30. * kPi / 180.;
        const bgonav::KinematicViolation v = bgonav::checkKinematics(kc, path, false);
        EXPECT_TRUE(v.ok) << "run " << run << ": " << v.what;
    }
}
