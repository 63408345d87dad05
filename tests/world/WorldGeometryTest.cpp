// World: collision, swept and distance queries against hand-computed geometry and an analytic
// reference (TestSupport.h) that does not use FCL.

#include <cmath>
#include <random>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "bgonav/world/World.h"

using namespace bgonav;
using bgonav::test::box2;
using bgonav::test::box3;

namespace
{
    World squareWorld()
    {
        // One 2x2 box [2,4]x[2,4] in a 10x10 workspace.
        return World(2, box2(0, 0, 10, 10), {box2(2, 2, 4, 4)});
    }

    Eigen::Vector3d p2(double x, double y) { return {x, y, 0.0}; }
}  // namespace

TEST(WorldGeometry, SphereAgainstBoxMatchesHandComputedDistances)
{
    const World w = squareWorld();
    EXPECT_TRUE(w.isFree(p2(1, 3), 0.9));    // 1 m from the left face
    EXPECT_FALSE(w.isFree(p2(1, 3), 1.0));   // touching counts as collision
    EXPECT_FALSE(w.isFree(p2(1, 3), 1.1));
    EXPECT_FALSE(w.isFree(p2(3, 3), 0.0));   // inside
    EXPECT_TRUE(w.isFree(p2(5, 5), 1.41));   // sqrt(2) = 1.4142 from the corner (4,4)
    EXPECT_FALSE(w.isFree(p2(5, 5), 1.42));
    EXPECT_TRUE(w.isFree(p2(1.5, 1.5), 0.0));
}

TEST(WorldGeometry, DistanceIsExactAndZeroInside)
{
    const World w = squareWorld();
    EXPECT_NEAR(w.distance(p2(1, 3)), 1.0, 1e-12);
    EXPECT_NEAR(w.distance(p2(1, 1)), std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(w.distance(p2(5, 5)), std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(w.distance(p2(3, 7)), 3.0, 1e-12);
    EXPECT_EQ(w.distance(p2(3, 3)), 0.0);
    EXPECT_EQ(w.distance(p2(2, 3)), 0.0);  // on the surface
}

TEST(WorldGeometry, TwoDimensionalQueriesIgnoreZ)
{
    const World w = squareWorld();
    EXPECT_TRUE(w.isFree({1, 3, 100.0}, 0.9));
    EXPECT_FALSE(w.isFree({3, 3, -50.0}, 0.0));
    EXPECT_NEAR(w.distance({1, 1, 7.0}), std::sqrt(2.0), 1e-12);
    EXPECT_FALSE(w.isSegmentFree({0, 3, 5}, {10, 3, -5}, 0.0));
    EXPECT_TRUE(w.inBounds({10, 10, 99}));
    EXPECT_FALSE(w.inBounds({10.01, 5, 0}));
    EXPECT_FALSE(w.inBounds({5, -0.01, 0}));
}

TEST(WorldGeometry, SweptCheckNeverCutsACorner)
{
    const World w = squareWorld();
    // The segment (3, 5.5) -> (5.5, 3) lies on x + y = 8.5; its closest point to the box is the corner
    // (4, 4), at (8.5 - 8) / sqrt(2) = 0.35355 m, while both end points are 1.5 m away.
    const Eigen::Vector3d a = p2(3, 5.5), b = p2(5.5, 3);
    const double gap = 0.5 / std::sqrt(2.0);
    ASSERT_TRUE(w.isFree(a, 0.5));
    ASSERT_TRUE(w.isFree(b, 0.5));
    EXPECT_FALSE(w.isSegmentFree(a, b, 0.5));            // corner at 0.354 < 0.5: rejected
    EXPECT_FALSE(w.isSegmentFree(a, b, gap + 1e-6));
    EXPECT_TRUE(w.isSegmentFree(a, b, gap - 1e-6));      // corner just outside the radius: accepted
    EXPECT_TRUE(w.isSegmentFree(a, b, 0.3));
    // Same in the other direction.
    EXPECT_FALSE(w.isSegmentFree(b, a, 0.5));
    EXPECT_TRUE(w.isSegmentFree(b, a, 0.3));
}

TEST(WorldGeometry, SweptCheckAgainstFacesAndThroughBoxes)
{
    const World w = squareWorld();
    EXPECT_FALSE(w.isSegmentFree(p2(0, 3), p2(10, 3), 0.0));   // straight through
    EXPECT_FALSE(w.isSegmentFree(p2(0, 4.5), p2(10, 4.5), 0.5));  // grazes the top face: touching
    EXPECT_TRUE(w.isSegmentFree(p2(0, 4.5), p2(10, 4.5), 0.49));
    EXPECT_TRUE(w.isSegmentFree(p2(0, 4.5), p2(1.5, 4.5), 0.6));  // stops 0.707 from the corner (2, 4)
    EXPECT_FALSE(w.isSegmentFree(p2(0, 4.5), p2(1.7, 4.5), 0.6)); // end point 0.583 from the corner
    // Long thin motion over the box, far from both end points.
    EXPECT_FALSE(w.isSegmentFree(p2(3, 0), p2(3, 10), 0.01));
}

TEST(WorldGeometry, DegenerateSegmentIsTheSphere)
{
    const World w = squareWorld();
    for (double r : {0.0, 0.5, 0.99, 1.0, 1.5})
        EXPECT_EQ(w.isSegmentFree(p2(1, 3), p2(1, 3), r), w.isFree(p2(1, 3), r)) << r;
}

TEST(WorldGeometry, PolylineIsFreeWhenEverySegmentIs)
{
    const World w = squareWorld();
    // Around the box [2,4]x[2,4] below and to its right: every leg keeps 1 m from it.
    EXPECT_TRUE(w.isPolylineFree({p2(1, 1), p2(5, 1), p2(5, 5)}, 0.5));
    // The same route with one leg cut through the box's corner.
    EXPECT_FALSE(w.isPolylineFree({p2(1, 1), p2(5, 1), p2(3, 5), p2(5, 5)}, 0.5));
    // A single point or none has no segment to refuse.
    EXPECT_TRUE(w.isPolylineFree({p2(3, 3)}, 0.5));
    EXPECT_TRUE(w.isPolylineFree({}, 0.5));
}

TEST(WorldGeometry, ThreeDimensionalBoxes)
{
    const World w(3, box3(0, 0, 0, 10, 10, 10), {box3(2, 2, 2, 4, 4, 4)});
    EXPECT_NEAR(w.distance({5, 5, 5}), std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(w.distance({3, 3, 6}), 2.0, 1e-12);
    EXPECT_FALSE(w.isFree({3, 3, 5}, 1.0));
    EXPECT_TRUE(w.isFree({3, 3, 5}, 0.99));
    EXPECT_TRUE(w.isFree({3, 3, 0}, 1.99));  // z matters in 3D
    // Segment over the edge y = 4, z = 4 (parallel to x), 0.5 m above it diagonally.
    const double off = 0.5 / std::sqrt(2.0);
    const Eigen::Vector3d a(0, 4 + off, 4 + off), b(6, 4 + off, 4 + off);
    EXPECT_FALSE(w.isSegmentFree(a, b, 0.51));
    EXPECT_TRUE(w.isSegmentFree(a, b, 0.49));
    // Diagonal past the corner (4, 4, 4): the line x + y + z = 12.5 passes it at 0.5 / sqrt(3).
    const Eigen::Vector3d c(4.5 + 1, 4.5 - 1, 3.5), d(4.5 - 1, 4.5 + 1, 3.5);  // x + y + z = 12.5
    const double gap = 0.5 / std::sqrt(3.0);
    const double truth = test::segmentBoxDistance(c, d, box3(2, 2, 2, 4, 4, 4), 3);
    EXPECT_TRUE(w.isSegmentFree(c, d, truth - 1e-6));
    EXPECT_FALSE(w.isSegmentFree(c, d, truth + 1e-6));
    EXPECT_LE(truth, gap + 0.5);  // sanity: the reference is near the corner
    EXPECT_TRUE(w.inBounds({1, 1, 10}));
    EXPECT_FALSE(w.inBounds({1, 1, 10.5}));
}

TEST(WorldGeometry, RandomQueriesAgreeWithAnalyticReference)
{
    for (int dim : {2, 3})
    {
        std::mt19937_64 rng(42 + dim);
        std::uniform_real_distribution<double> coord(0.0, 50.0), size(0.2, 4.0), step(-8.0, 8.0),
            radius(0.0, 1.5);
        std::vector<Box> boxes;
        for (int i = 0; i < 60; ++i)
        {
            Box b;
            for (int k = 0; k < dim; ++k)
            {
                b.min[k] = coord(rng);
                b.max[k] = b.min[k] + size(rng);
            }
            boxes.push_back(b);
        }
        const World w(dim, dim == 2 ? box2(0, 0, 50, 50) : box3(0, 0, 0, 50, 50, 50), boxes);
        int checked = 0, blocked = 0;
        for (int t = 0; t < 6000; ++t)
        {
            Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
            for (int k = 0; k < dim; ++k)
            {
                a[k] = coord(rng);
                b[k] = a[k] + step(rng);
            }
            if (t % 5 == 0)
                b[1] = a[1];  // axis-parallel motions, common on grid maps
            const double r = t % 7 == 0 ? 0.0 : radius(rng);
            const double exact = test::segmentBoxesDistance(a, b, boxes, dim);
            if (std::abs(exact - r) < 1e-7)
                continue;  // touching within rounding: either answer is acceptable
            ++checked;
            blocked += exact <= r;
            ASSERT_EQ(w.isSegmentFree(a, b, r), exact > r) << "dim " << dim << " t " << t << " distance " << exact
                                                           << " radius " << r;
            const double pointExact = test::pointBoxesDistance(a, boxes, dim);
            ASSERT_NEAR(w.distance(a), pointExact, 1e-9);
            if (std::abs(pointExact - r) > 1e-9)
            {
                ASSERT_EQ(w.isFree(a, r), pointExact > r);
            }
        }
        EXPECT_GT(checked, 5000);
        EXPECT_GT(blocked, 300);  // the sample exercises both answers
        EXPECT_LT(blocked, checked - 300);
    }
}

// Long motions across a map of many unit cells (a Moving AI map's shape): the swept check culls the AABB tree
// by the segment itself, and must still find every box within the radius, grazing ones included.
TEST(WorldGeometry, LongMotionsAcrossAGridMapAgreeWithAnalyticReference)
{
    std::mt19937_64 rng(11);
    std::bernoulli_distribution blocked(0.25);
    std::vector<Box> boxes;
    for (int x = 0; x < 48; ++x)
        for (int y = 0; y < 48; ++y)
            if (blocked(rng))
                boxes.push_back(box2(x, y, x + 1, y + 1));
    const World w(2, box2(0, 0, 48, 48), boxes);
    std::uniform_real_distribution<double> coord(0.0, 48.0), radius(0.0, 0.4);
    int checked = 0, free = 0;
    for (int t = 0; t < 1500; ++t)
    {
        const Eigen::Vector3d a = p2(coord(rng), coord(rng));
        Eigen::Vector3d b = p2(coord(rng), coord(rng));
        if (t % 4 == 0)
            b.y() = a.y();
        // Short motions are mostly free and long ones mostly blocked; both answers need enough cases.
        if (t % 2 == 0)
            b = a + (b - a) * 0.1;
        const double r = t % 3 == 0 ? 1e-3 : radius(rng);
        const double exact = test::segmentBoxesDistance(a, b, boxes, 2);
        if (std::abs(exact - r) < 1e-7)
            continue;
        ++checked;
        free += exact > r;
        ASSERT_EQ(w.isSegmentFree(a, b, r), exact > r) << "t " << t << " distance " << exact << " radius " << r;
    }
    EXPECT_GT(checked, 1450);
    EXPECT_GT(free, 150);
    EXPECT_LT(free, checked - 150);

    // Grazing exactly at the radius (binary-exact values): touching counts as collision, a hair less is free.
    const World one(2, box2(0, 0, 48, 48), {box2(20, 20, 21, 21)});
    EXPECT_FALSE(one.isSegmentFree(p2(0, 21.5), p2(48, 21.5), 0.5));
    EXPECT_TRUE(one.isSegmentFree(p2(0, 21.5), p2(48, 21.5), 0.5 - 1e-9));
    EXPECT_FALSE(one.isSegmentFree(p2(21.25, 0), p2(21.25, 48), 0.25));
    // Past the corner (21, 21) along the diagonal x + y = 43: the distance is sqrt(0.5) from the corner.
    EXPECT_FALSE(one.isSegmentFree(p2(43, 0), p2(0, 43), std::sqrt(0.5) + 1e-9));
    EXPECT_TRUE(one.isSegmentFree(p2(43, 0), p2(0, 43), std::sqrt(0.5) - 1e-9));
}

TEST(WorldGeometry, ConcurrentQueriesGiveTheSerialAnswers)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 40.0);
    std::vector<Box> boxes;
    for (int i = 0; i < 80; ++i)
    {
        const double x = u(rng), y = u(rng);
        boxes.push_back(box2(x, y, x + 1.5, y + 0.7));
    }
    const World w(2, box2(0, 0, 41.5, 41.5), boxes);
    std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> motions;
    for (int i = 0; i < 4000; ++i)
        motions.emplace_back(p2(u(rng), u(rng)), p2(u(rng), u(rng)));
    std::vector<char> serial;
    std::vector<double> serialDistance;
    for (const auto &m : motions)
    {
        serial.push_back(w.isSegmentFree(m.first, m.second, 0.3));
        serialDistance.push_back(w.distance(m.first));
    }
    std::vector<int> mismatches(4, 0);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&, t] {
            for (std::size_t i = 0; i < motions.size(); ++i)
            {
                const auto &m = motions[(i + 997 * t) % motions.size()];
                const std::size_t k = (i + 997 * t) % motions.size();
                mismatches[t] += w.isSegmentFree(m.first, m.second, 0.3) != bool(serial[k]);
                mismatches[t] += w.distance(m.first) != serialDistance[k];
                mismatches[t] += w.isFree(m.first, 0.3) != (serialDistance[k] > 0.3);
            }
        });
    for (auto &th : threads)
        th.join();
    for (int t = 0; t < 4; ++t)
        EXPECT_EQ(mismatches[t], 0) << "thread " << t;
}

TEST(WorldGeometry, EmptyWorldIsFreeEverywhere)
{
    const World w(2, box2(0, 0, 10, 10), {});
    EXPECT_TRUE(w.isFree(p2(5, 5), 3.0));
    EXPECT_TRUE(w.isSegmentFree(p2(0, 0), p2(10, 10), 3.0));
    EXPECT_TRUE(std::isinf(w.distance(p2(5, 5))));
}

TEST(WorldGeometry, MovedWorldKeepsWorking)
{
    World a = squareWorld();
    World b = std::move(a);
    EXPECT_FALSE(b.isFree(p2(3, 3), 0.0));
    World c(2, box2(0, 0, 1, 1), {});
    c = std::move(b);
    EXPECT_NEAR(c.distance(p2(1, 3)), 1.0, 1e-12);
    EXPECT_EQ(c.obstacles().size(), 1u);
}

TEST(WorldGeometry, BadConstructionArgumentsAreInputErrors)
{
    EXPECT_INPUT_ERROR(World(2, box2(0, 0, 10, 10), {box2(1, 1, 2, 2), box2(3, 3, 3, 5)}), "", "boxes[1]",
                       "positive");
    EXPECT_INPUT_ERROR(World(2, box2(0, 0, 10, 10), {box2(1, 1, 0, 2)}), "", "boxes[0]", "positive");
    EXPECT_INPUT_ERROR(World(2, box2(0, 0, 10, 10), {box2(1, NAN, 2, 2)}), "", "boxes[0]", "finite");
    EXPECT_INPUT_ERROR(World(2, box2(0, 0, 0, 10), {}), "", "bounds", "positive");
    EXPECT_INPUT_ERROR(World(3, box3(0, 0, 0, 10, 10, 0), {}), "", "bounds", "positive");
    EXPECT_INPUT_ERROR(World(4, box2(0, 0, 10, 10), {}), "", "dimension", "2 or 3");
    const World w = squareWorld();
    EXPECT_THROW(w.isFree(p2(1, 1), -0.1), std::invalid_argument);
    EXPECT_THROW(w.isSegmentFree(p2(1, 1), p2(2, 1), NAN), std::invalid_argument);
}
