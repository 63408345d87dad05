// DistanceField2D against World::distance (exact) and hand-computed values.

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "TestSupport.h"
#include "bgonav/world/DistanceField2D.h"
#include "bgonav/world/OccupancyGrid.h"

using namespace bgonav;
using bgonav::test::box2;

namespace
{
    World randomWorld(std::uint64_t seed, int count, double extent)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(0.0, extent), size(0.3, 5.0);
        std::vector<Box> boxes;
        for (int i = 0; i < count; ++i)
        {
            const double x = u(rng), y = u(rng);
            boxes.push_back(box2(x, y, x + size(rng), y + size(rng)));
        }
        return World(2, box2(0, 0, extent, extent), boxes);
    }
}  // namespace

TEST(DistanceField2D, SamplesHoldTheExactDistanceToTheBoxes)
{
    const World w = randomWorld(11, 40, 30.0);
    for (double res : {0.1, 0.37, 1.0})
    {
        const DistanceField2D field(w, res);
        EXPECT_EQ(field.width(), int(std::ceil(30.0 / res - 1e-9)));
        for (int j = 0; j < field.height(); j += 2)
            for (int i = 0; i < field.width(); i += 3)
            {
                const Eigen::Vector2d p = field.samplePosition(i, j);
                const double exact = test::pointBoxesDistance({p.x(), p.y(), 0.0}, w.obstacles(), 2);
                // Stored as float: relative rounding only.
                ASSERT_NEAR(field.sample(i, j), exact, 1e-6 * (1.0 + exact)) << res << " " << i << "," << j;
            }
    }
}

TEST(DistanceField2D, LookupsAreWithinTheResolution)
{
    const World w = randomWorld(5, 100, 100.0);
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(0.0, 100.0);
    for (double res : {0.1, 0.5})
    {
        const DistanceField2D field(w, res);
        double worst = 0.0;
        for (int t = 0; t < 20000; ++t)
        {
            // Inside the sampled area (half a cell in from the border), the bound is res / sqrt(2).
            const Eigen::Vector3d p(0.5 * res + u(rng) * (1 - res / 100), 0.5 * res + u(rng) * (1 - res / 100), 0.0);
            worst = std::max(worst, std::abs(field.distance(p) - w.distance(p)));
        }
        EXPECT_LE(worst, res / std::sqrt(2.0) + 1e-6) << res;
        EXPECT_GT(worst, 0.0);
        // Anywhere in the bounds, border clamping included, within one resolution.
        for (int t = 0; t < 2000; ++t)
        {
            const Eigen::Vector3d p(u(rng), t % 2 ? 0.01 * u(rng) : 100.0 - 0.01 * u(rng), 0.0);
            ASSERT_NEAR(field.distance(p), w.distance(p), res) << p.transpose();
        }
    }
}

TEST(DistanceField2D, HandComputedValues)
{
    // Box [4,6]x[4,6] in [0,10]^2, resolution 0.5: samples at 0.25, 0.75, ...
    const World w(2, box2(0, 0, 10, 10), {box2(4, 4, 6, 6)});
    const DistanceField2D field(w, 0.5);
    EXPECT_EQ(field.width(), 20);
    EXPECT_EQ(field.height(), 20);
    EXPECT_NEAR(field.distance({5, 5, 0}), 0.0, 1e-6);
    EXPECT_NEAR(field.distance({2.25, 5.25, 0}), 1.75, 1e-6);  // a sample point, left of the box
    EXPECT_NEAR(field.distance({2.0, 5.0, 0}), 2.0, 1e-6);     // between samples, linear there
    EXPECT_NEAR(field.distance({7.25, 7.25, 0}), std::hypot(1.25, 1.25), 1e-6);
    EXPECT_NEAR(field.distance({3, 9, 0}), std::hypot(1.0, 3.0), 0.5 / std::sqrt(2.0));
}

TEST(DistanceField2D, ThinBoxesBetweenSampleRowsAreSeen)
{
    // A 0.05 m thick wall lies between sample rows of a 0.5 m field; a rasterised transform would
    // miss it, the exact one must not.
    const World w(2, box2(0, 0, 10, 10), {box2(1, 5.3, 9, 5.35)});
    const DistanceField2D field(w, 0.5);
    EXPECT_NEAR(field.sample(10, 10), 0.05, 1e-6);  // sample (5.25, 5.25) is 0.05 below the wall
    EXPECT_NEAR(field.distance({5.0, 5.325, 0}), w.distance({5.0, 5.325, 0}), 0.36);
    EXPECT_LT(field.distance({5.0, 5.325, 0}), 0.36);
}

TEST(DistanceField2D, GridWorldFieldMatchesExactDistance)
{
    const OccupancyGrid g = loadMovingAiMap(test::dataFile("movingai/dao/den312d.map"), 1.0);
    const World w(2, g.bounds(), mergeOccupiedCells(g));
    const DistanceField2D field(w, 0.25);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> ux(0.2, 64.8), uy(0.2, 80.8);
    for (int t = 0; t < 5000; ++t)
    {
        const Eigen::Vector3d p(ux(rng), uy(rng), 0.0);
        ASSERT_NEAR(field.distance(p), w.distance(p), 0.25 / std::sqrt(2.0) + 1e-6);
    }
}

TEST(DistanceField2D, EmptyWorldAndBadArguments)
{
    const World empty(2, box2(0, 0, 5, 5), {});
    const DistanceField2D field(empty, 0.5);
    EXPECT_TRUE(std::isinf(field.distance({1, 1, 0})));
    EXPECT_THROW(DistanceField2D(empty, 0.0), std::invalid_argument);
    EXPECT_THROW(DistanceField2D(empty, -1.0), std::invalid_argument);
    const World w3(3, test::box3(0, 0, 0, 5, 5, 5), {});
    EXPECT_THROW(DistanceField2D(w3, 0.5), std::invalid_argument);
}
