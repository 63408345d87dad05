#include <cmath>

#include <gtest/gtest.h>

#include "bgonav/dwa/Config.h"
#include "bgonav/dwa/DangerGovernor.h"

using namespace bgonav::dwa;

namespace
{
    // UAV disc radius 0.5 at the origin; mover box half-size 0.5 centred at (x, 0): d = x - 1.
    PerceivedObstacle moverAt(double x) { return PerceivedObstacle{{x, 0.0}, {0.5, 0.5}, {0.0, 0.0}}; }
    constexpr double kTiny = 1e-9;
}  // namespace

TEST(DangerGovernor, ZonesSwitchExactlyAtR1AndR2)
{
    const Config c = makePreset("ea-dwa");  // r1 = 3, r2 = 2, radius 0.5
    DangerGovernor g(c);
    const UavState s{0, 0, 0, 1.0, 0};
    EXPECT_EQ(g.assess(s, {}).zone, DangerZone::Safe);
    EXPECT_EQ(g.assess(s, {moverAt(4.0 + kTiny)}).zone, DangerZone::Safe);
    EXPECT_EQ(g.assess(s, {moverAt(4.0)}).zone, DangerZone::Controllable);  // d == r1
    EXPECT_EQ(g.assess(s, {moverAt(4.0 - kTiny)}).zone, DangerZone::Controllable);
    EXPECT_EQ(g.assess(s, {moverAt(3.0 + kTiny)}).zone, DangerZone::Controllable);
    EXPECT_EQ(g.assess(s, {moverAt(3.0)}).zone, DangerZone::Extreme);  // d == r2
    EXPECT_EQ(g.assess(s, {moverAt(3.0 - kTiny)}).zone, DangerZone::Extreme);
    const DangerAssessment a = g.assess(s, {moverAt(10.0), moverAt(3.5)});
    EXPECT_EQ(a.nearest, 1u);
    EXPECT_NEAR(a.distance, 2.5, 1e-12);
}

TEST(DangerGovernor, DistanceIsSurfaceToSurfaceIncludingCorners)
{
    const Config c = makePreset("ea-dwa");
    DangerGovernor g(c);
    // Corner of the box at (3, 4): centre-to-corner 5, minus the UAV radius.
    const PerceivedObstacle m{{3.5, 4.5}, {0.5, 0.5}, {1.0, 0.0}};
    EXPECT_NEAR(g.assess(UavState{}, {m}).distance, 4.5, 1e-12);
}

TEST(DangerGovernor, DisabledRangesAlwaysReportSafe)
{
    const Config c = makePreset("dwa");
    DangerGovernor g(c);
    const DangerAssessment a = g.assess(UavState{}, {moverAt(1.5)});
    EXPECT_EQ(a.zone, DangerZone::Safe);
    EXPECT_NEAR(a.distance, 0.5, 1e-12);
}

TEST(DangerGovernor, ControllableZoneHalvesTheSpeedAndExtremeZoneStops)
{
    const Config c = makePreset("ea-dwa");  // max_speed 2
    DangerGovernor g(c);
    const VelocityWindow horizon{0.4, 1.6, -0.3, 0.3};
    VelocityWindow w = g.limitWindow(horizon, DangerZone::Controllable);
    EXPECT_DOUBLE_EQ(w.vMin, 0.4);
    EXPECT_DOUBLE_EQ(w.vMax, 1.0);
    EXPECT_DOUBLE_EQ(w.wMin, -0.3);
    EXPECT_DOUBLE_EQ(w.wMax, 0.3);
    // Half speed not reachable within the window: the slowest reachable speed.
    const VelocityWindow period{1.48, 1.52, -0.1, 0.1};
    w = g.limitWindow(period, DangerZone::Controllable);
    EXPECT_DOUBLE_EQ(w.vMax, 1.48);
    w = g.limitWindow(horizon, DangerZone::Extreme);
    EXPECT_DOUBLE_EQ(w.vMin, 0.0);
    EXPECT_DOUBLE_EQ(w.vMax, 0.0);
    w = g.limitWindow(horizon, DangerZone::Safe);
    EXPECT_DOUBLE_EQ(w.vMax, 1.6);
}

TEST(DangerGovernor, ClosingTellsApproachingFromReceding)
{
    const Config c = makePreset("ea-dwa");
    DangerGovernor g(c);
    const UavState s{0, 0, 0, 1.0, 0};
    EXPECT_TRUE(g.assess(s, {PerceivedObstacle{{3.0, 0.0}, {0.5, 0.5}, {-0.5, 0.0}}}).closing);
    EXPECT_TRUE(g.assess(s, {PerceivedObstacle{{3.0, 0.0}, {0.5, 0.5}, {0.5, 0.0}}}).closing);   // UAV faster
    EXPECT_FALSE(g.assess(s, {PerceivedObstacle{{3.0, 0.0}, {0.5, 0.5}, {1.5, 0.0}}}).closing);
    EXPECT_FALSE(g.assess(UavState{0, 0, M_PI, 1.0, 0}, {PerceivedObstacle{{3.0, 0.0}, {0.5, 0.5}, {0, 0}}}).closing);
}
