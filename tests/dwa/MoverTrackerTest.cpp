#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "TestWorlds.h"
#include "bgonav/dwa/Config.h"
#include "bgonav/dwa/MoverTracker.h"
#include "bgonav/dwa/TrajectoryGenerator.h"

using namespace bgonav::dwa;
using bgonav::dwa::test::BoxClearance;

namespace
{
    bool contains(const ForecastBox &box, const Eigen::Vector2d &centre, const Eigen::Vector2d &half,
                  double tolerance = 1e-9)
    {
        return ((centre - box.centre).cwiseAbs() + half - box.halfSize).maxCoeff() <= tolerance;
    }

    /** A box going back and forth between a and b at `speed`, starting at a + phase * (b - a) toward b. */
    struct Shuttle
    {
        Eigen::Vector2d a, b;
        double speed;
        double phase;

        Eigen::Vector2d at(double t) const
        {
            const double length = (b - a).norm();
            double s = std::fmod(phase * length + speed * t, 2.0 * length);
            if (s > length)
                s = 2.0 * length - s;
            return a + (b - a) * (s / length);
        }
    };

    /** A 0.6 m box at (1, 2) moving east at 0.5 m/s. */
    PerceivedObstacle eastbound()
    {
        PerceivedObstacle m;
        m.centre = {1.0, 2.0};
        m.halfSize = {0.3, 0.3};
        m.velocity = {0.5, 0.0};
        return m;
    }

    PerceivedObstacle sensed(const Shuttle &shuttle, double t, double dt, const Eigen::Vector2d &half)
    {
        PerceivedObstacle o;
        o.id = 3;
        o.centre = shuttle.at(t);
        o.halfSize = half;
        o.velocity = t >= dt ? Eigen::Vector2d((shuttle.at(t) - shuttle.at(t - dt)) / dt) : Eigen::Vector2d::Zero();
        return o;
    }
}  // namespace

TEST(MoverTracker, ConstantVelocityPutsTheBoxWhereTheVelocityCarriesIt)
{
    Config c = makePreset("ea-dwa");
    c.mover_prediction = MoverPrediction::ConstantVelocity;
    MoverTracker tracker(c);
    const MoverForecast f = tracker.forecastOne(eastbound(), nullptr, 0.1, 31);
    ASSERT_EQ(f.boxes.size(), 31u);
    EXPECT_NEAR(f.boxes[20].centre.x(), 2.0, 1e-12);
    EXPECT_NEAR(f.boxes[20].halfSize.x(), 0.3, 1e-12);
}

TEST(MoverTracker, ReversibleCoversBothDirectionsOfTheLine)
{
    Config c = makePreset("ea-dwa");
    c.mover_prediction = MoverPrediction::Reversible;
    MoverTracker tracker(c);
    const MoverForecast f = tracker.forecastOne(eastbound(), nullptr, 0.1, 31);
    const Eigen::Vector2d half(0.3, 0.3);
    EXPECT_TRUE(contains(f.boxes[20], {2.0, 2.0}, half));
    EXPECT_TRUE(contains(f.boxes[20], {0.0, 2.0}, half));
    EXPECT_FALSE(contains(f.boxes[20], {1.0, 2.5}, half));  // it keeps its line
    EXPECT_TRUE(std::isinf(f.ever.halfSize.x()));
    EXPECT_NEAR(f.ever.halfSize.y(), 0.3, 1e-12);
}

TEST(MoverTracker, LearnsBothEndsOfABackAndForthTrack)
{
    const Config c = makePreset("ea-dwa");
    MoverTracker tracker(c);
    const Shuttle shuttle{{1.0, 4.0}, {5.0, 4.0}, 0.5, 0.3};
    const Eigen::Vector2d half(0.3, 0.3);
    for (double t = 0.0; t < 20.0; t += c.dt)
        tracker.update({sensed(shuttle, t, c.dt, half)});
    const TrackKnowledge *k = tracker.knowledge(3);
    ASSERT_NE(k, nullptr);
    EXPECT_TRUE(k->lowIsEnd);
    EXPECT_TRUE(k->highIsEnd);
    EXPECT_NEAR(std::abs(k->axis.x()), 1.0, 1e-9);
    const double low = std::min(k->low * k->axis.x(), k->high * k->axis.x());
    const double high = std::max(k->low * k->axis.x(), k->high * k->axis.x());
    EXPECT_NEAR(low, 1.0, 0.5 * c.dt + 1e-9);
    EXPECT_NEAR(high, 5.0, 0.5 * c.dt + 1e-9);
    // Both ends known: the forecast is narrow (the footprint plus the end-point resolution per turn).
    const MoverForecast f = tracker.forecastOne(sensed(shuttle, 20.0, c.dt, half), k, 0.1, 100);
    EXPECT_LT(f.boxes[99].halfSize.x(), 0.3 + 6.0 * 0.5 * c.dt);
    EXPECT_TRUE(contains(f.ever, {1.0, 4.0}, half, 1e-6));
    EXPECT_FALSE(std::isinf(f.ever.halfSize.x()));
}

TEST(MoverTracker, OffAxisMotionForgetsTheTrack)
{
    const Config c = makePreset("ea-dwa");
    MoverTracker tracker(c);
    PerceivedObstacle m;
    m.id = 1;
    m.halfSize = {0.3, 0.3};
    m.velocity = {1.0, 0.0};
    tracker.update({m});
    m.centre = {0.1, 0.0};
    m.velocity = {-1.0, 0.0};  // reversal: the high end is now known
    tracker.update({m});
    ASSERT_TRUE(tracker.knowledge(1)->highIsEnd);
    m.velocity = {0.0, 1.0};
    tracker.update({m});
    EXPECT_FALSE(tracker.knowledge(1)->highIsEnd);
    EXPECT_NEAR(tracker.knowledge(1)->axis.y(), 1.0, 1e-12);
}

// The property the controller relies on: for a mover that goes back and forth, the forecast made at any step
// covers where the mover really is at every later instant of the forecast, whatever was learnt so far.
TEST(MoverTracker, TrackForecastAlwaysCoversTheTrueFuture)
{
    Config c = makePreset("ea-dwa");
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coordinate(0.0, 10.0), unit(0.0, 1.0), speed(0.2, 2.0);
    const Eigen::Vector2d half(0.3, 0.5);
    for (int trial = 0; trial < 40; ++trial)
    {
        Shuttle shuttle;
        shuttle.a = {coordinate(rng), coordinate(rng)};
        const bool horizontal = trial % 3 != 2;
        shuttle.b = shuttle.a + (horizontal ? Eigen::Vector2d(1.0 + 4.0 * unit(rng), 0.0)
                                            : Eigen::Vector2d(0.0, 1.0 + 4.0 * unit(rng)));
        if (trial % 5 == 4)
            shuttle.b = shuttle.a + Eigen::Vector2d(2.0 + unit(rng), 1.0 + unit(rng));  // diagonal
        shuttle.speed = speed(rng);
        shuttle.phase = unit(rng);
        MoverTracker tracker(c);
        for (int step = 0; step < 300; ++step)
        {
            const double t = step * c.dt;
            const PerceivedObstacle seen = sensed(shuttle, t, c.dt, half);
            tracker.update({seen});
            // No velocity at the first sighting; a speed first measured across a reversal is low, the next
            // period's is not (the tracker keeps the largest).
            if (step < 2)
                continue;
            const MoverForecast f = tracker.forecastOne(seen, tracker.knowledge(3), 0.1, 60);
            for (std::size_t k = 0; k < f.boxes.size(); ++k)
                ASSERT_TRUE(contains(f.boxes[k], shuttle.at(t + 0.1 * k), half, 1e-6))
                    << "trial " << trial << " step " << step << " instant " << k;
            ASSERT_TRUE(contains(f.ever, shuttle.at(t + 37.3), half, 1e-6)) << "trial " << trial;
        }
    }
}

TEST(TrajectoryGenerator, RefusesToComeToRestWhereAMoverWillPass)
{
    Config c = makePreset("ea-dwa");
    c.mover_prediction = MoverPrediction::Reversible;
    BoxClearance free;
    TrajectoryGenerator gen(c, free);
    PerceivedObstacle m;
    m.centre = {2.0, 8.0};  // far up the y axis, coming down along x = 2
    m.halfSize = {0.3, 0.3};
    m.velocity = {0.0, -0.2};
    Trajectory t;
    // Within the dwell: coming to rest on the line of a mover that arrives there while the UAV stands is refused.
    PerceivedObstacle near = m;
    near.centre = {2.0, 2.5};
    EXPECT_FALSE(gen.generate(UavState{1.2, 0, 0, 0.4, 0}, 0.4, 0.0, {near}, t));
    EXPECT_TRUE(gen.generate(UavState{0.0, 0, 0, 0.0, 0}, 0.0, 0.0, {near}, t));
    // A mover that needs far longer than the dwell to get there leaves the place to wait in.
    EXPECT_TRUE(gen.generate(UavState{1.2, 0, 0, 0.4, 0}, 0.4, 0.0, {m}, t));
    // stop_dwell 0: clear of everywhere the mover may ever be. Stopping at x ~ 2 (on the mover's line) is
    // refused; stopping well short of it is fine.
    c.stop_dwell = 0.0;
    TrajectoryGenerator forever(c, free);
    EXPECT_FALSE(forever.generate(UavState{1.2, 0, 0, 0.4, 0}, 0.4, 0.0, {m}, t));
    EXPECT_TRUE(forever.generate(UavState{0.0, 0, 0, 0.0, 0}, 0.0, 0.0, {m}, t));
    c.safe_stop_movers = false;
    TrajectoryGenerator blind(c, free);
    EXPECT_TRUE(blind.generate(UavState{1.2, 0, 0, 0.4, 0}, 0.4, 0.0, {m}, t));
}

// Detections drop out (the mover leaves the sensor's range or view); the sensor's velocity is then a difference
// over the gap. A change of direction across a gap says nothing about where the mover turned: no end may be
// learnt from it, and the forecast must still cover the truth.
TEST(MoverTracker, GapsInTheDetectionsTeachNoFalseEnds)
{
    Config c = makePreset("ea-dwa");
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const Eigen::Vector2d half(2.5, 2.5);
    for (int trial = 0; trial < 30; ++trial)
    {
        const Shuttle shuttle{{27.5, 22.5}, {27.5, 12.5}, 2.0, unit(rng)};
        MoverTracker tracker(c);
        double lastTime = -1.0;
        Eigen::Vector2d lastCentre = Eigen::Vector2d::Zero();
        int seenInARow = 0;
        for (int step = 0; step < 400; ++step)
        {
            const double t = step * c.dt;
            // Out of range whenever the mover is above y = 18 in this trial's half of the runs, else randomly.
            const bool hidden = trial % 2 == 0 ? shuttle.at(t).y() > 18.0 : unit(rng) < 0.3;
            if (hidden)
            {
                tracker.update({});
                seenInARow = 0;
                continue;
            }
            PerceivedObstacle seen;
            seen.id = 0;
            seen.centre = shuttle.at(t);
            seen.halfSize = half;
            // As the harness's sensor: a difference to the last detection, unknown (zero) after 1 s without one.
            if (lastTime >= 0.0 && t - lastTime <= 1.0 + 1e-9)
                seen.velocity = (seen.centre - lastCentre) / (t - lastTime);
            lastTime = t;
            lastCentre = seen.centre;
            tracker.update({seen});
            ++seenInARow;
            const TrackKnowledge *k = tracker.knowledge(0);
            ASSERT_NE(k, nullptr);
            if (k->hasAxis && (k->lowIsEnd || k->highIsEnd))
            {
                // A learnt end is a true end (within one period's travel).
                const double a = k->axis.y();
                if (k->lowIsEnd)
                {
                    EXPECT_TRUE(std::abs(k->low - (a > 0 ? 12.5 : -22.5)) <= 0.2 + 1e-9)
                        << "trial " << trial << " step " << step << " low " << k->low << " axis " << a;
                }
                if (k->highIsEnd)
                {
                    EXPECT_TRUE(std::abs(k->high - (a > 0 ? 22.5 : -12.5)) <= 0.2 + 1e-9)
                        << "trial " << trial << " step " << step << " high " << k->high << " axis " << a;
                }
            }
            if (seenInARow < 3)
                continue;  // velocity over a gap, then one period across a possible reversal
            std::vector<MoverForecast> forecasts;
            tracker.forecast({seen}, 0.1, 60, forecasts);
            for (std::size_t i = 0; i < forecasts[0].boxes.size(); ++i)
                ASSERT_TRUE(contains(forecasts[0].boxes[i], shuttle.at(t + 0.1 * i), half, 1e-6))
                    << "trial " << trial << " step " << step << " instant " << i;
        }
    }
}
