#include <cmath>

#include <gtest/gtest.h>

#include "bgonav/dwa/Config.h"
#include "bgonav/dwa/Window.h"

using namespace bgonav::dwa;

namespace
{
    constexpr double kEps = 1e-12;
}

TEST(Window, PeriodWindowIsReachableInOneControlPeriod)
{
    Config c = makePreset("dwa");  // T4 limits: 2 m/s, pi/9 rad/s, 0.2 m/s^2, 5pi/18 rad/s^2, dt 0.1
    const VelocityWindow w = computeWindow(c, 1.0, 0.0);
    EXPECT_NEAR(w.vMin, 0.98, kEps);
    EXPECT_NEAR(w.vMax, 1.02, kEps);
    EXPECT_NEAR(w.wMin, -5 * M_PI / 18 * 0.1, kEps);
    EXPECT_NEAR(w.wMax, 5 * M_PI / 18 * 0.1, kEps);
}

TEST(Window, PeriodWindowClampsAtZeroSpeedAndMaxLimits)
{
    Config c = makePreset("dwa");
    VelocityWindow w = computeWindow(c, 0.01, 0.3);
    EXPECT_DOUBLE_EQ(w.vMin, 0.0);
    EXPECT_NEAR(w.vMax, 0.03, kEps);
    EXPECT_NEAR(w.wMin, 0.3 - 0.08726646259971648, kEps);
    EXPECT_DOUBLE_EQ(w.wMax, M_PI / 9);
    w = computeWindow(c, 2.0, -0.3);
    EXPECT_NEAR(w.vMin, 1.98, kEps);
    EXPECT_DOUBLE_EQ(w.vMax, 2.0);
    EXPECT_DOUBLE_EQ(w.wMin, -M_PI / 9);
    // A current state outside the admissible set is clamped into it first.
    w = computeWindow(c, 5.0, 1.0);
    EXPECT_NEAR(w.vMin, 1.98, kEps);
    EXPECT_DOUBLE_EQ(w.vMax, 2.0);
    EXPECT_DOUBLE_EQ(w.wMax, M_PI / 9);
}

TEST(Window, HorizonWindowSpansTheWholePredictionHorizon)
{
    Config c = makePreset("ea-dwa");  // T = 3 s
    VelocityWindow w = computeWindow(c, 1.0, 0.0);
    EXPECT_NEAR(w.vMin, 0.4, kEps);
    EXPECT_NEAR(w.vMax, 1.6, kEps);
    EXPECT_DOUBLE_EQ(w.wMin, -M_PI / 9);  // 5pi/18 * 3 saturates
    EXPECT_DOUBLE_EQ(w.wMax, M_PI / 9);
    w = computeWindow(c, 0.5, 0.0);
    EXPECT_DOUBLE_EQ(w.vMin, 0.0);
    EXPECT_NEAR(w.vMax, 1.1, kEps);
    c.max_yaw_accel = 0.05;
    w = computeWindow(c, 0.5, 0.1);
    EXPECT_NEAR(w.wMin, -0.05, kEps);
    EXPECT_NEAR(w.wMax, 0.25, kEps);
}

TEST(Window, KindIsSelectableIndependentlyOfThePreset)
{
    Config c = makePreset("dwa");
    setParameter(c, "window", std::string("horizon"));
    EXPECT_NEAR(computeWindow(c, 1.0, 0.0).vMax, 1.6, kEps);
    setParameter(c, "window", std::string("period"));
    EXPECT_NEAR(computeWindow(c, 1.0, 0.0).vMax, 1.02, kEps);
}

TEST(Window, SamplesIncludeBothEnds)
{
    EXPECT_DOUBLE_EQ(sampleAt(0.4, 1.6, 5, 0), 0.4);
    EXPECT_DOUBLE_EQ(sampleAt(0.4, 1.6, 5, 2), 1.0);
    EXPECT_DOUBLE_EQ(sampleAt(0.4, 1.6, 5, 4), 1.6);
    EXPECT_DOUBLE_EQ(sampleAt(0.4, 1.6, 1, 0), 0.4);
    EXPECT_DOUBLE_EQ(sampleAt(0.7, 0.7, 5, 3), 0.7);
}
