#include <gtest/gtest.h>

#include "bgonav/dwa/SubGoalTracker.h"

using namespace bgonav::dwa;

TEST(SubGoalTracker, SwitchesWithinTheReachRadiusButNeverPastTheLast)
{
    SubGoalTracker t(1.0, 0.5);
    t.setKeyPoints({{0, 0}, {5, 0}, {5, 5}});
    t.update({0, 0});
    EXPECT_EQ(t.index(), 1u);
    t.update({3.9, 0});
    EXPECT_EQ(t.index(), 1u);
    t.update({4.1, 0});
    EXPECT_EQ(t.index(), 2u);
    t.update({5, 5});
    EXPECT_EQ(t.index(), 2u);
    EXPECT_TRUE(t.atLast());
    EXPECT_TRUE(t.goalReached({5.0, 4.6}));
    EXPECT_FALSE(t.goalReached({5.0, 4.4}));
    EXPECT_FALSE(t.advance());
    t.reset();
    EXPECT_EQ(t.index(), 0u);
}

TEST(SubGoalTracker, APassedKeyPointWithinThePassRadiusIsNotChased)
{
    SubGoalTracker noPass(1.0, 0.5, 0.0), pass(1.0, 0.5, 2.0);
    noPass.setKeyPoints({{0, 0}, {5, 0}, {5, 5}});
    pass.setKeyPoints({{0, 0}, {5, 0}, {5, 5}});
    noPass.update({0, 0});
    pass.update({0, 0});
    // 1.1 m from the key point, beyond its perpendicular, on the outside of the corner (not beside the next leg).
    noPass.update({5.5, -1.0});
    pass.update({5.5, -1.0});
    EXPECT_EQ(noPass.index(), 1u);
    EXPECT_EQ(pass.index(), 2u);
    // Before the perpendicular (and nearer the current leg than the next): keep the key point.
    SubGoalTracker before(1.0, 0.5, 2.0);
    before.setKeyPoints({{0, 0}, {5, 0}, {5, 5}});
    before.update({0, 0});
    before.update({4.0, 0.8});
    EXPECT_EQ(before.index(), 1u);
    EXPECT_TRUE(before.advance());
    EXPECT_EQ(before.index(), 2u);
}

TEST(SubGoalTracker, BesideTheNextLegPastItsKeyPointTheKeyPointIsBehind)
{
    // The UAV went round an obstacle on the far side of key point (10, 0), more than the 2 m pass radius
    // from it.
    SubGoalTracker t(1.0, 0.5, 2.0);
    t.setKeyPoints({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
    t.update({0, 0});
    // Nearer the current leg than the next one: keep (10, 0).
    t.update({8, -3});
    EXPECT_EQ(t.index(), 1u);
    // Beyond the next leg's end along it is not beside it: keep (10, 0).
    t.update({13, -1});
    EXPECT_EQ(t.index(), 1u);
    // 4 m beside the next leg, 6.4 m from (10, 0): (10, 0) is behind, the sub-goal is (10, 10).
    t.update({14, 5});
    EXPECT_EQ(t.index(), 2u);
    // Never back: near the first leg again, the sub-goal stays.
    t.update({5, 0.5});
    EXPECT_EQ(t.index(), 2u);
}

TEST(SubGoalTracker, ReachingALaterKeyPointSkipsTheOnesBehindIt)
{
    // The UAV went round an obstacle on the far side of key point (10, 0), 4 m from it (beyond the 2 m pass
    // radius), on a side farther from the next leg than from the current one, and arrives at (10, 10): the
    // next key point is (0, 10), not (10, 0) behind it.
    SubGoalTracker t(1.0, 0.5, 2.0);
    t.setKeyPoints({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 20}});
    t.update({0, 0});
    EXPECT_EQ(t.index(), 1u);
    t.update({10, -4});
    EXPECT_EQ(t.index(), 1u);
    t.update({10.5, 10.5});
    EXPECT_EQ(t.index(), 3u);
    // Within reach of the goal itself, whatever the key point: the goal.
    t.update({0.5, 19.5});
    EXPECT_EQ(t.index(), 4u);
    EXPECT_TRUE(t.atLast());
    // No key points: nothing to do, and nothing breaks.
    SubGoalTracker empty(1.0, 0.5);
    empty.update({0, 0});
    EXPECT_TRUE(empty.atLast());
}
